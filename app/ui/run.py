"""One computed run for the app: the trajectory and every term by the chosen method,
and how far the other two methods are from it (no GUI code here)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from app.dynamics.api import METHODS
from app.dynamics.terms import TrajectoryTerms, analyze_trajectory
from app.robot import Robot
from app.trajectory import Trajectory, trajectory

COMPARED = ("tau", "M", "c", "g", "C", "K", "P", "xdd", "F", "qdd_fd")


@dataclass(frozen=True)
class Request:
    """What a session asks to compute (SI joint values)."""

    robot: Robot
    q0: np.ndarray
    q1: np.ndarray
    steps: int
    duration: float
    profile: str
    method: str


@dataclass(frozen=True, eq=False)
class Run:
    """A finished computation: id (increasing per session), the request, its trajectory and terms."""

    id: int
    request: Request
    traj: Trajectory
    terms: TrajectoryTerms
    @property
    def robot(self) -> Robot:
        return self.request.robot


def relative_difference(a: TrajectoryTerms, b: TrajectoryTerms) -> float:
    """max over quantities of max |a - b| / max |b| (floor 1e-9), skipping F where J is singular."""
    worst = 0.0
    regular = ~(a.singular | b.singular)
    for name in COMPARED:
        x, y = np.asarray(getattr(a, name)), np.asarray(getattr(b, name))
        if name == "F":
            x, y = x[regular], y[regular]
        if y.size:
            worst = max(worst, float(np.max(np.abs(x - y)) / max(float(np.max(np.abs(y))), 1e-9)))
    return worst


def compute(request: Request, run_id: int) -> Run:
    """Trajectory and terms by the requested method (agreement still empty: see :func:`agreement`)."""
    traj = trajectory(request.robot, request.q0, request.q1, request.steps, request.duration, request.profile)
    terms = analyze_trajectory(request.robot, traj, method=request.method)
    return Run(id=run_id, request=request, traj=traj, terms=terms)


def agreement(run: Run) -> dict[str, float]:
    """Other method -> largest relative difference from the run's terms over every compared quantity and
    sample, each quantity scaled by its own largest entry (computed after the run is on screen)."""
    robot, traj, terms = run.robot, run.traj, run.terms
    return {other: relative_difference(analyze_trajectory(robot, traj, method=other), terms) for other in METHODS if other != run.request.method}
