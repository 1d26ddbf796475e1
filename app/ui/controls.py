"""GUI handles of the control panel, built by factories (no maths, no callbacks here).

Joint values are shown in degrees (revolute) and metres (prismatic); the
session converts to SI.  Each joint has one viser slider, which carries its
own number box, for the initial and for the goal configuration.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from app.dynamics.api import METHOD_TITLES
from app.robot import Robot
from app.robots import load_robot, robot_names

COLOURS = {"per link (as in the plots)": True, "as in the robot file": False}
PROFILES = {"cubic": "cubic (zero end velocity)", "quintic": "quintic (zero end velocity and acceleration)", "linear": "linear (constant velocity)"}


def to_user(robot: Robot, q: np.ndarray) -> np.ndarray:
    """SI joint values -> display units (deg for R, m for P)."""
    return np.where(robot.chain.prismatic, q, np.rad2deg(q))


def to_si(robot: Robot, values: np.ndarray) -> np.ndarray:
    """Display units (deg for R, m for P) -> SI."""
    return np.where(robot.chain.prismatic, values, np.deg2rad(values))


def robot_label(robot: Robot) -> str:
    """Picker label: code, family and title, e.g. "NS · Stanford arm · Stanford arm (R R P) with Euler wrist"."""
    title = robot.title.split(": ", 1)[1] if robot.title.startswith(f"{robot.name}: ") else robot.title
    family = robot.classification.family or robot.classification.status or robot.joint_types
    return f"{robot.name} · {family} · {title}"[:96]


def robot_labels() -> dict[str, str]:
    """Library robot name -> picker label, in library order."""
    return {name: robot_label(load_robot(name)) for name in robot_names()}


@dataclass
class JointSliders:
    """One slider (with number box) per joint, for one configuration."""

    folder: Any
    sliders: list[Any] = field(default_factory=list)

    def values(self, robot: Robot) -> np.ndarray:
        return to_si(robot, np.array([s.value for s in self.sliders], dtype=float))


def add_joint_sliders(gui: Any, joints: JointSliders, robot: Robot, q: np.ndarray, prefix: str) -> None:
    """Fill ``joints.folder`` with one slider per joint at q (n,) [rad | m]."""
    for s in joints.sliders:
        s.remove()
    joints.sliders.clear()
    shown = to_user(robot, q)
    with joints.folder:
        for i, joint in enumerate(robot.joints):
            lo, hi = joint.limits if joint.is_prismatic else np.rad2deg(joint.limits)
            step, precision = (0.005, 3) if joint.is_prismatic else (0.5, 1)
            symbol = f"d{i + 1} [m]" if joint.is_prismatic else f"θ{i + 1} [°]"
            joints.sliders.append(
                gui.add_slider(f"{prefix} {symbol}", min=float(np.round(lo, precision)), max=float(np.round(hi, precision)), step=step,
                               initial_value=float(np.clip(np.round(shown[i], precision), lo, hi)),
                               hint=f"joint {i + 1} ({joint.name or joint.type}), limits [{lo:g}, {hi:g}] {joint.unit}")
            )


@dataclass
class Controls:
    """Every handle of the main control panel."""

    robot: Any
    info: Any
    method: Any
    initial: JointSliders
    goal: JointSliders
    q0_text: Any
    q1_text: Any
    apply_text: Any
    profile: Any
    duration: Any
    steps: Any
    live: Any
    update: Any
    step: Any
    play: Any
    loop: Any
    speed: Any
    show_frames: Any
    show_coms: Any
    show_ghost: Any
    colors: Any
    download_csv: Any
    download_json: Any
    download_urdf: Any
    agreement: Any
    status: Any


def build_controls(gui: Any, robot: Robot, method: str) -> tuple[Controls, dict[str, str]]:
    """The control panel for ``robot`` (joint sliders are filled by the session)."""
    labels = robot_labels()
    if robot.name not in labels:
        labels[robot.name] = robot_label(robot)
    with gui.add_folder("Robot"):
        robot_h = gui.add_dropdown("Robot", options=list(labels.values()), initial_value=labels[robot.name],
                                   hint="the sixteen two-letter-code arms with Euler wrist, then classic robots")
        info = gui.add_markdown("")
        method_h = gui.add_dropdown("Method", options=list(METHOD_TITLES.values()), initial_value=METHOD_TITLES[method],
                                    hint="formulation used for every plot and table; the other two are compared below")
        agreement = gui.add_markdown("")
    initial = JointSliders(gui.add_folder("Initial joint values", expand_by_default=False))
    goal = JointSliders(gui.add_folder("Goal joint values"))
    with gui.add_folder("Edit boxes", expand_by_default=False):
        q0_text = gui.add_text("Initial", initial_value="", hint="comma-separated, deg (R) / m (P)")
        q1_text = gui.add_text("Goal", initial_value="", hint="comma-separated, deg (R) / m (P)")
        apply_text = gui.add_button("Apply edit boxes")
    with gui.add_folder("Trajectory"):
        profile = gui.add_dropdown("Profile", options=list(PROFILES), initial_value="cubic", hint=" · ".join(PROFILES.values()))
        duration = gui.add_number("Duration [s]", initial_value=2.0, min=0.1, max=60.0, step=0.1)
        steps = gui.add_number("Steps", initial_value=30, min=1, max=500, step=1, hint="time intervals; the paper uses 30")
        live = gui.add_checkbox("Live update", initial_value=True, hint="recompute while you drag a slider")
        update = gui.add_button("Update", hint="recompute the trajectory and every term")
    with gui.add_folder("Playback"):
        step = gui.add_slider("Step", min=0, max=30, step=1, initial_value=30)
        play = gui.add_button("Play")
        loop = gui.add_checkbox("Loop", initial_value=False)
        speed = gui.add_slider("Speed", min=0.1, max=4.0, step=0.1, initial_value=1.0, hint="1 = real time")
    with gui.add_folder("Show"):
        show_frames = gui.add_checkbox("Link frames", initial_value=False)
        show_coms = gui.add_checkbox("Centres of mass", initial_value=False)
        show_ghost = gui.add_checkbox("Goal ghost", initial_value=True)
        colors = gui.add_dropdown("Link colours", options=list(COLOURS), initial_value=next(iter(COLOURS)),
                                  hint="per link: link i has the colour of joint i's curves in the plots")
    with gui.add_folder("Export", expand_by_default=False):
        download_csv = gui.add_button("Download run (CSV)")
        download_json = gui.add_button("Download run (JSON)")
        download_urdf = gui.add_button("Download robot (URDF)")
    status = gui.add_markdown("")
    controls = Controls(robot_h, info, method_h, initial, goal, q0_text, q1_text, apply_text, profile, duration, steps, live, update,
                    step, play, loop, speed, show_frames, show_coms, show_ghost, colors, download_csv, download_json, download_urdf,
                        agreement, status)
    return controls, {label: name for name, label in labels.items()}
