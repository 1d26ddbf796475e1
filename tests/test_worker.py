"""The coalescing worker behind every slider: only the latest request runs, errors never stop it."""

from __future__ import annotations

import threading
import time

from app.ui.worker import LatestWorker


def wait_idle(worker: LatestWorker, timeout: float = 5.0) -> None:
    deadline = time.monotonic() + timeout
    while not worker.idle and time.monotonic() < deadline:
        time.sleep(0.005)
    assert worker.idle


def test_requests_made_while_busy_collapse_to_the_latest() -> None:
    release, started, done = threading.Event(), threading.Event(), []

    def job(item: int) -> None:
        started.set()
        release.wait(5)
        done.append(item)

    worker = LatestWorker(job, on_error=lambda exc: None)
    worker.submit(0)
    assert started.wait(5)
    for item in range(1, 50):
        worker.submit(item)
    release.set()
    wait_idle(worker)
    assert done == [0, 49] and worker.dropped == 48
    worker.close()


def test_a_failing_job_is_reported_and_the_worker_goes_on() -> None:
    errors, done = [], []

    def job(item: int) -> None:
        if item == 1:
            raise RuntimeError("boom")
        done.append(item)

    worker = LatestWorker(job, on_error=errors.append)
    worker.submit(1)
    wait_idle(worker)
    worker.submit(2)
    wait_idle(worker)
    assert [str(e) for e in errors] == ["boom"] and done == [2]
    worker.close()
