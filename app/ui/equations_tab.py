"""GUI of the Equations tab: choose joints and parameters, derive (with progress and cancel), read, download."""

from __future__ import annotations

import threading
from typing import Any

from app.robot import Robot
from app.ui.equations import EquationsJob, EquationsResult, equations_html

PARAMETERS = {"numeric (the robot file's values)": "numeric", "symbolic (m_i, MX_i, XX_i, ... as symbols)": "symbolic"}
HINT = ("<small>Closed-form τ = M(q) q̈ + c(q, q̇) + g(q) by a symbolic recursive Newton-Euler (zero terms pruned as they "
        "arise, parallel-axis angles kept summed, subexpressions shared), checked against Lagrange-Euler. "
        "Derivation runs in the background; other tabs are not slowed down.</small>")


def joint_options(robot: Robot) -> list[str]:
    """'first 3 joints' (the paper's arm examples) and 'all n joints'."""
    options = [f"first {min(3, robot.n)} joints"]
    if robot.n > 3:
        options.append(f"all {robot.n} joints")
    return options


class EquationsTab:
    """Handles and behaviour of the Equations tab of one session."""

    def __init__(self, gui: Any, tab: Any, session: Any) -> None:
        self.gui, self.session = gui, session
        self.job: EquationsJob | None = None
        self.result: EquationsResult | None = None
        self._lock = threading.Lock()
        with tab:
            gui.add_markdown(HINT)
            self.joints = gui.add_dropdown("Joints", options=joint_options(session.robot))
            self.parameters = gui.add_dropdown("Parameters", options=list(PARAMETERS))
            self.derive = gui.add_button("Derive equations")
            self.cancel = gui.add_button("Cancel", disabled=True, color="gray")
            self.progress = gui.add_progress_bar(0.0, visible=False, animated=True)
            self.status = gui.add_markdown("")
            self.output = gui.add_html("")
            self.downloads = [gui.add_button(f"Download {ext}", disabled=True) for ext in (".tex", ".py", ".c")]
        self.derive.on_click(session.guarded(lambda e: self.start()))
        self.cancel.on_click(session.guarded(lambda e: self.stop("cancelled")))
        for button, ext in zip(self.downloads, ("tex", "py", "c")):
            button.on_click(session.guarded(lambda e, ext=ext: self.download(e.client, ext)))

    def set_robot(self, robot: Robot) -> None:
        """A new robot: cancel any derivation, clear the output, offer its joint counts."""
        self.stop(None)
        self.joints.options = joint_options(robot)
        self.output.content, self.status.content, self.result = "", "", None
        for button in self.downloads:
            button.disabled = True

    def start(self) -> None:
        """Derive for the current robot and choices in the background."""
        robot = self.session.robot
        joints = int(str(self.joints.value).split()[1])
        with self._lock:
            if self.job is not None:
                self.job.cancel()
            self.derive.disabled, self.cancel.disabled, self.progress.visible = True, False, True
            self.progress.value = 0.0
            self.status.content = f"deriving {robot.name}, {joints} joints ..."
            self.job = EquationsJob(robot, joints, PARAMETERS[str(self.parameters.value)], self._progress, self._done, self._error)

    def stop(self, message: str | None) -> None:
        """Cancel a running derivation."""
        with self._lock:
            job, self.job = self.job, None
        if job is not None:
            job.cancel()
            self._idle(message)

    def _idle(self, message: str | None) -> None:
        self.derive.disabled, self.cancel.disabled, self.progress.visible = False, True, False
        if message:
            self.status.content = message

    def _current(self) -> bool:
        return self.job is not None and not self.job.cancelled.is_set()

    def _progress(self, fraction: float, message: str) -> None:
        if self._current():
            self.progress.value = 100.0 * fraction
            self.status.content = f"<small>{message}</small>"

    def _done(self, result: EquationsResult) -> None:
        if not self._current() or result.robot != self.session.robot.name:
            return
        self.result, self.job = result, None
        self.output.content = equations_html(result)
        for button in self.downloads:
            button.disabled = False
        self._idle(f"{result.robot}, {result.joints} joints, {result.parameters} parameters")

    def _error(self, text: str) -> None:
        if self._current():
            self.job = None
            self._idle("derivation failed")
            self.session.notify("Derivation failed", text)

    def download(self, client: Any, ext: str) -> None:
        if self.result is None:
            raise ValueError("derive the equations first")
        content = {"tex": self.result.latex, "py": self.result.python, "c": self.result.c}[ext]
        name = f"robodyn_{self.result.robot}_{self.result.joints}dof_{self.result.parameters}.{ext}"
        (client or self.session.target).send_file_download(name, content.encode("utf-8"), save_immediately=True)
