"""A coalescing background worker: only the latest submitted job runs.

A dragged slider submits many requests per second; the worker computes the
newest one when it is free and silently drops the ones overtaken while it
was busy, so no stale work queues up.  Errors go to ``on_error`` (the
session shows them in its own tab); the worker keeps running.
"""

from __future__ import annotations

import logging
import threading
from collections.abc import Callable
from typing import Any

log = logging.getLogger(__name__)


class LatestWorker:
    """Run ``job(item)`` in a daemon thread for the most recently submitted item only."""

    def __init__(self, job: Callable[[Any], None], on_error: Callable[[BaseException], None], name: str = "robodyn-worker") -> None:
        self._job = job
        self._on_error = on_error
        self._pending: Any = None
        self._has_pending = False
        self._cond = threading.Condition()
        self._closed = False
        self._busy = False
        self.dropped = 0
        self._thread = threading.Thread(target=self._loop, name=name, daemon=True)
        self._thread.start()

    def submit(self, item: Any) -> None:
        """Replace any waiting item with ``item`` and wake the worker."""
        with self._cond:
            if self._has_pending:
                self.dropped += 1
            self._pending, self._has_pending = item, True
            self._cond.notify()

    @property
    def idle(self) -> bool:
        """Nothing running and nothing waiting."""
        with self._cond:
            return not self._busy and not self._has_pending

    def close(self) -> None:
        """Stop after the current job; waiting items are dropped."""
        with self._cond:
            self._closed = True
            self._cond.notify()

    def _loop(self) -> None:
        while True:
            with self._cond:
                while not self._has_pending and not self._closed:
                    self._cond.wait()
                if self._closed:
                    return
                item, self._pending, self._has_pending = self._pending, None, False
                self._busy = True
            try:
                self._job(item)
            except Exception as exc:  # noqa: BLE001 - reported to the session, never fatal
                log.exception("background job failed")
                self._on_error(exc)
            finally:
                with self._cond:
                    self._busy = False
