"""The Equations tab: closed-form equations of motion, derived in a separate process.

A derivation is CPU-bound sympy work, so it runs in its own process
(:mod:`app.ui.derive_worker`, never holding this server's GIL against other
sessions), reports progress as JSON lines, and is cancelled by terminating
that process.  At most one
derivation per core runs at a time across all sessions; finished results are
cached and shared (same robot file, joints and parameters).
"""

from __future__ import annotations

import html
import json
import os
import subprocess
import sys
import threading
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from app.robot import Robot

ROOT = Path(__file__).resolve().parent.parent.parent
SLOTS = threading.BoundedSemaphore(max(1, os.cpu_count() or 1))
_RESULTS: dict[tuple[str, str, int, str], "EquationsResult"] = {}


@dataclass(frozen=True)
class EquationsResult:
    """Rendered outputs of one derivation (strings only, so they cross process boundaries cheaply)."""

    robot: str
    joints: int
    parameters: str
    summary: str
    mathml: str
    latex: str
    python: str
    c: str


class EquationsJob:
    """One derivation in a child process, watched by a thread that forwards progress and the result."""

    def __init__(self, robot: Robot, joints: int, parameters: str, on_progress: Callable[[float, str], None],
                 on_done: Callable[[EquationsResult], None], on_error: Callable[[str], None]) -> None:
        self.key = (robot.path or robot.name, robot.name, joints, parameters)
        self.robot, self.joints, self.parameters = robot, joints, parameters
        self.on_progress, self.on_done, self.on_error = on_progress, on_done, on_error
        self.cancelled = threading.Event()
        self._process: Any = None
        threading.Thread(target=self._run, name="robodyn-derive", daemon=True).start()

    def cancel(self) -> None:
        """Stop the derivation (terminates its process); nothing is reported afterwards."""
        self.cancelled.set()
        process = self._process
        if process is not None and process.poll() is None:
            process.terminate()

    def _run(self) -> None:
        cached = _RESULTS.get(self.key)
        if cached is not None:
            self.on_done(cached)
            return
        self.on_progress(0.0, "waiting for a free core")
        with SLOTS:
            if not self.cancelled.is_set():
                self._derive()

    def _derive(self) -> None:
        command = [sys.executable, "-m", "app.ui.derive_worker", str(Path(self.robot.path).resolve()), str(self.joints), self.parameters]
        self._process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, cwd=ROOT)
        self.on_progress(0.0, "starting")
        for line in self._process.stdout:
            if self.cancelled.is_set():
                return
            record = json.loads(line)
            if "progress" in record:
                self.on_progress(record["progress"], record["message"])
            elif "error" in record:
                self.on_error(record["error"])
                return
            else:
                result = EquationsResult(robot=self.robot.name, joints=self.joints, parameters=self.parameters, **record["done"])
                _RESULTS[self.key] = result
                self.on_done(result)
                return
        if not self.cancelled.is_set():
            self.on_error("the derivation process stopped unexpectedly")


def equations_html(result: EquationsResult) -> str:
    """The MathML of a result in a scrollable box, with its summary."""
    return (
        '<div style="font:12px sans-serif;margin:4px 0">' + html.escape(result.summary).replace("\n", "<br>") + "</div>"
        '<div data-equations="1" style="overflow-x:auto;font-size:14px;line-height:1.6">' + result.mathml + "</div>"
    )
