"""One browser tab's session: its robot, inputs, run and playback.

Built on a viser *target* -- a ClientHandle (one session per tab) or the
server itself (``--shared``).  Callbacks only validate input and submit
work; two coalescing workers do the work (compute a run; show a step), and
a playback thread advances the step.  Every callback is guarded: an
exception becomes a notification in this tab and a log line, never a dead
server or a broken neighbour session.
"""

from __future__ import annotations

import functools
import logging
import threading
import time
from collections.abc import Callable
from typing import Any

import numpy as np

from app.dynamics.api import METHOD_TITLES
from app.robot import Robot
from app.robot_fields import RobotFileError
from app.robots import joint_values, load_robot
from app.trajectory import check_joint_values
from app.ui.controls import COLOURS, Controls, add_joint_sliders, build_controls, to_user
from app.ui.equations_tab import EquationsTab
from app.ui.panels import DynamicsPanel, build_dynamics_panel
from app.ui.run import Request, Run, agreement, compute
from app.ui.scene import RobotScene, add_environment, frame_camera
from app.ui.session_io import describe_robot, download_run, download_urdf, format_agreement
from app.ui.worker import LatestWorker

log = logging.getLogger(__name__)
METHOD_BY_TITLE = {title: key for key, title in METHOD_TITLES.items()}
POSE_DELAY = 0.04


class Session:
    """State and behaviour of one tab (or of the shared lecture session)."""

    def __init__(self, target: Any, robot: Robot, method: str = "newton_euler") -> None:
        self.target, self.gui = target, target.gui
        self.robot = robot
        self.q0, self.q1 = robot.pose("home"), robot.pose("goal")
        self.run: Run | None = None
        self.step = 30
        self.playing = False
        self.closed = False
        self._run_ids = 0
        self._lock = threading.RLock()
        self._quiet = threading.local()
        self.compute_seconds = 0.0
        self.on_run: list[Callable[[Run], None]] = []
        self.gui.set_panel_label("robodyn")
        self.gui.configure_theme(control_width="large", show_share_button=False, brand_color=(30, 90, 160))
        self.controls, self.robot_by_label = build_controls(self.gui, robot, method)
        left, right = panel_widths(target)
        self.gui.main_panel.dock_left()
        self.gui.main_panel.set_width(left)
        self.panel: DynamicsPanel = build_dynamics_panel(self.gui, robot.n, right)
        self.equations = EquationsTab(self.gui, self.panel.equations_tab, self)
        add_environment(target.scene, 1.0)
        self.scene = RobotScene(target.scene, target.atomic, robot)
        self._apply_toggles()
        self._frame_camera()
        self.computer = LatestWorker(self._compute, self._worker_error, name="robodyn-compute")
        self.viewer = LatestWorker(self._show_step, self._worker_error, name="robodyn-view")
        self._player = threading.Thread(target=self._play_loop, name="robodyn-play", daemon=True)
        self._bind()
        self._load_inputs(robot)
        self._player.start()
        self.submit()

    # ----- plumbing -------------------------------------------------------------------------
    def guarded(self, fn: Callable[[Any], None]) -> Callable[[Any], None]:
        """Wrap a callback: skip our own programmatic updates; turn exceptions into a notification."""

        @functools.wraps(fn)
        def wrapper(event: Any) -> None:
            if getattr(self._quiet, "on", False) or self.closed:
                return
            try:
                fn(event)
            except (RobotFileError, ValueError) as exc:
                self.notify("Input rejected", str(exc), client=getattr(event, "client", None))
            except Exception as exc:  # noqa: BLE001 - one tab's fault must not spread
                log.exception("callback %s failed", fn.__name__)
                self.notify("Something went wrong", f"{type(exc).__name__}: {exc}", client=getattr(event, "client", None))

        return wrapper

    def quietly(self, fn: Callable[[], None]) -> None:
        """Run fn with this thread's handle assignments not triggering our callbacks."""
        self._quiet.on = True
        try:
            fn()
        finally:
            self._quiet.on = False

    def notify(self, title: str, body: str, client: Any = None, error: bool = True) -> None:
        """A notification in this tab (in shared mode: in the tab that caused it, if known)."""
        where = client if client is not None else self.target
        try:
            where.add_notification(title, body, color="red" if error else "blue", auto_close_seconds=8.0 if error else 4.0)
        except Exception:  # noqa: BLE001 - a closing tab cannot be notified; the log has it
            log.warning("could not notify: %s: %s", title, body)

    def _new_scene(self, robot: Robot) -> None:
        """Replace the 3D robot (another robot, or other colours), keeping toggles and the shown step."""
        with self._lock:
            self.scene.remove()
            self.scene = RobotScene(self.target.scene, self.target.atomic, robot, per_link_colors=COLOURS[str(self.controls.colors.value)])
        self._apply_toggles()
        run = self.run
        if run is not None and run.robot is robot:
            self.scene.set_pose(run.traj.q[min(self.step, len(run.traj.q) - 1)])
            self.scene.set_ghost(run.traj.q[-1])

    def _apply_toggles(self) -> None:
        c = self.controls
        self.scene.show(frames=c.show_frames.value, coms=c.show_coms.value, ghost=c.show_ghost.value)

    def _frame_camera(self) -> None:
        camera = getattr(self.target, "camera", None) or getattr(self.target, "initial_camera", None)
        if camera is not None:
            frame_camera(camera, self.scene.center, self.scene.size)

    def _worker_error(self, exc: BaseException) -> None:
        self.notify("Computation failed", f"{type(exc).__name__}: {exc}")

    def computer_idle(self) -> bool:
        """No run being computed or waiting (tests wait for this)."""
        return self.computer.idle and self.viewer.idle

    def close(self) -> None:
        """Free the session: stop playback and the workers (the tab has closed)."""
        self.closed = True
        self.playing = False
        self.equations.stop(None)
        self.computer.close()
        self.viewer.close()

    # ----- inputs ---------------------------------------------------------------------------
    def _bind(self) -> None:
        c = self.controls
        c.robot.on_update(self.guarded(self._on_robot))
        c.method.on_update(self.guarded(lambda e: self.submit()))
        for handle in (c.profile, c.duration, c.steps):
            handle.on_update(self.guarded(self._on_trajectory))
        c.update.on_click(self.guarded(lambda e: self.submit()))
        c.apply_text.on_click(self.guarded(self._on_edit_boxes))
        c.step.on_update(self.guarded(lambda e: self.set_step(int(c.step.value))))
        c.play.on_click(self.guarded(self._on_play))
        c.show_frames.on_update(self.guarded(lambda e: self.scene.show(frames=c.show_frames.value)))
        c.show_coms.on_update(self.guarded(lambda e: self.scene.show(coms=c.show_coms.value)))
        c.show_ghost.on_update(self.guarded(lambda e: self.scene.show(ghost=c.show_ghost.value)))
        c.colors.on_update(self.guarded(lambda e: self._new_scene(self.robot)))
        c.download_csv.on_click(self.guarded(lambda e: download_run(self, e.client, "csv")))
        c.download_json.on_click(self.guarded(lambda e: download_run(self, e.client, "json")))
        c.download_urdf.on_click(self.guarded(lambda e: download_urdf(self, e.client)))
        self.panel.mass_row.on_update(self.guarded(self._on_mass_row))

    def _load_inputs(self, robot: Robot) -> None:
        """Sliders, texts and labels for ``robot`` at the current q0, q1."""
        c = self.controls

        def fill() -> None:
            add_joint_sliders(self.gui, c.initial, robot, self.q0, "initial")
            add_joint_sliders(self.gui, c.goal, robot, self.q1, "goal")
            c.info.content = describe_robot(robot)
            self.panel.set_rows(robot.n)
            self._show_texts()

        self.quietly(fill)
        for which, group in (("initial", c.initial), ("goal", c.goal)):
            for i, slider in enumerate(group.sliders):
                slider.on_update(self.guarded(functools.partial(self._on_slider, which, i)))

    def _show_texts(self) -> None:
        fmt = lambda q: ", ".join(f"{v:g}" for v in np.round(to_user(self.robot, q), 4))  # noqa: E731
        self.controls.q0_text.value, self.controls.q1_text.value = fmt(self.q0), fmt(self.q1)

    def _on_slider(self, which: str, index: int, event: Any) -> None:
        group = self.controls.initial if which == "initial" else self.controls.goal
        old = self.q0 if which == "initial" else self.q1
        try:
            q = check_joint_values(self.robot, group.values(self.robot), f"{which} joint values")
        except ValueError:
            shown = to_user(self.robot, old)[index]
            self.quietly(lambda: setattr(group.sliders[index], "value", float(shown)))
            raise
        with self._lock:
            if which == "initial":
                self.q0 = q
            else:
                self.q1 = q
        self.quietly(self._show_texts)
        if self.controls.live.value:
            self.submit()

    def _on_edit_boxes(self, event: Any) -> None:
        c = self.controls
        q0 = joint_values(_numbers(c.q0_text.value, "Initial"), self.robot.joints, "initial edit box")
        q1 = joint_values(_numbers(c.q1_text.value, "Goal"), self.robot.joints, "goal edit box")
        with self._lock:
            self.q0, self.q1 = q0, q1

        def move() -> None:
            for group, q in ((c.initial, q0), (c.goal, q1)):
                for slider, v in zip(group.sliders, to_user(self.robot, q)):
                    slider.value = float(v)

        self.quietly(move)
        self.submit()

    def _on_robot(self, event: Any) -> None:
        label = str(self.controls.robot.value)
        try:
            robot = load_robot(self.robot_by_label.get(label, label))
        except RobotFileError:
            previous = next(k for k, v in self.robot_by_label.items() if v == self.robot.name)
            self.quietly(lambda: setattr(self.controls.robot, "value", previous))
            raise
        with self._lock:
            self.playing = False
            self.robot, self.q0, self.q1 = robot, robot.pose("home"), robot.pose("goal")
        self._new_scene(robot)
        self._frame_camera()
        self.equations.set_robot(robot)
        self._load_inputs(robot)
        self.submit()

    def _on_trajectory(self, event: Any) -> None:
        c = self.controls
        steps, duration = c.steps.value, c.duration.value
        problem = None
        if not isinstance(steps, (int, float)) or not float(steps).is_integer() or not 1 <= steps <= 500:
            problem = f"Steps must be a whole number from 1 to 500, got {steps}"
        elif not isinstance(duration, (int, float)) or not 0.1 <= duration <= 60.0:
            problem = f"Duration must be from 0.1 to 60 s, got {duration}"
        if problem:
            last = self.run.request if self.run else None
            self.quietly(lambda: (setattr(c.steps, "value", last.steps if last else 30), setattr(c.duration, "value", last.duration if last else 2.0)))
            raise ValueError(problem + "; kept the last valid value")
        self.submit()

    def _on_mass_row(self, event: Any) -> None:
        if self.run is not None:
            self.panel.show_mass_row(self.run, self.step)

    def _on_play(self, event: Any) -> None:
        self.playing = not self.playing
        if self.playing and self.run is not None and self.step >= len(self.run.traj.t) - 1:
            self.step = 0
        self.controls.play.label = "Pause" if self.playing else "Play"

    # ----- work -----------------------------------------------------------------------------
    def request(self) -> Request:
        c = self.controls
        return Request(robot=self.robot, q0=self.q0.copy(), q1=self.q1.copy(), steps=int(c.steps.value),
                       duration=float(c.duration.value), profile=str(c.profile.value), method=METHOD_BY_TITLE[str(c.method.value)])

    def submit(self) -> None:
        """Ask for a new run with the current inputs (coalesced with any waiting request)."""
        with self._lock:
            self._run_ids += 1
            self.computer.submit((self.request(), self._run_ids))

    def _compute(self, job: tuple[Request, int]) -> None:
        request, run_id = job
        t0 = time.perf_counter()
        run = compute(request, run_id)
        self.compute_seconds = time.perf_counter() - t0
        with self._lock:
            if request.robot is not self.robot or self.closed:
                return
            self.run = run
            last = len(run.traj.t) - 1
            self.step = min(self.step, last) if self.playing else last
        self.panel.show_run(run, self.step, first_done=self.target.flush)
        self._after_run(run, last)
        self._then_pose(run.traj.q[self.step], run.traj.q[-1])
        difference = agreement(run)
        if self.run is run:
            self.controls.agreement.content = format_agreement(difference)

    def _then_pose(self, q: np.ndarray, ghost: np.ndarray | None = None) -> None:
        """Send the GUI batch now and the poses a moment later.

        viser's client applies a GUI-only batch on arrival, but a batch with
        scene poses waits for (and triggers) 3D frames, which software WebGL
        draws slowly; so the numbers and plots go first and the arm follows
        POSE_DELAY seconds later.
        """
        self.target.flush()
        time.sleep(POSE_DELAY)
        self.scene.set_pose(q)
        if ghost is not None:
            self.scene.set_ghost(ghost)

    def _after_run(self, run: Run, last: int) -> None:
        c = self.controls

        def update() -> None:
            c.step.max = last
            c.step.value = self.step
            c.status.content = (f"<small>run {run.id} · {run.robot.name} · {METHOD_TITLES[run.request.method]} · "
                                f"{last + 1} samples · computed in {self.compute_seconds * 1e3:.1f} ms</small>")

        self.quietly(update)
        for callback in self.on_run:
            callback(run)

    def set_step(self, step: int) -> None:
        """Show trajectory sample ``step`` (poses, markers, tables)."""
        self.viewer.submit(step)

    def show_step_now(self, step: int) -> None:
        """Show ``step`` synchronously and move the step slider (screenshots, tests)."""
        self.quietly(lambda: setattr(self.controls.step, "value", int(step)))
        self._show_step(step)

    def _show_step(self, step: int) -> None:
        run = self.run
        if run is None or self.closed:
            return
        step = int(np.clip(step, 0, len(run.traj.t) - 1))
        self.step = step
        self.panel.show_step(run, step)
        self._then_pose(run.traj.q[step])

    def _play_loop(self) -> None:
        while not self.closed:
            run = self.run
            if not self.playing or run is None:
                time.sleep(0.05)
                continue
            last = len(run.traj.t) - 1
            dt = run.traj.t[-1] / max(last, 1) / max(float(self.controls.speed.value), 0.05)
            time.sleep(max(dt, 1 / 60))
            nxt = self.step + 1
            if nxt > last:
                if not self.controls.loop.value:
                    self.playing = False
                    self.quietly(lambda: setattr(self.controls.play, "label", "Play"))
                    continue
                nxt = 0
            self.step = nxt
            self.quietly(lambda: setattr(self.controls.step, "value", nxt))
            self.viewer.submit(nxt)


def panel_widths(target: Any) -> tuple[int, int]:
    """Widths [px] of the control and dynamics panels for the tab's window (what its camera reports)."""
    camera = getattr(target, "camera", None)
    width = getattr(camera, "image_width", 0) or 1600
    return int(np.clip(0.25 * width, 300, 400)), int(np.clip(0.375 * width, 380, 600))


def _numbers(text: str, box: str) -> list[float]:
    """Comma-separated numbers typed in an edit box, or ValueError naming the box and the bad item."""
    items = [item.strip() for item in str(text).split(",")]
    values = []
    for item in items:
        try:
            values.append(float(item))
        except ValueError:
            raise ValueError(f"{box} edit box: {item!r} is not a number (comma-separated values, deg for R, m for P)") from None
    return values
