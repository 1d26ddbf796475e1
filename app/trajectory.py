"""Joint-space trajectories from an initial to a goal configuration.

The motion is split into ``steps`` equal time intervals (the toolbox paper
uses 30), so a trajectory has steps + 1 samples k = 0..steps at
t_k = k * duration / steps.  Each joint follows q(t) = q0 + (q1 - q0) s(t/T)
with the time-scaling s of the chosen profile:

- ``cubic``   s = 3 u^2 - 2 u^3            (zero velocity at both ends)
- ``quintic`` s = 10 u^3 - 15 u^4 + 6 u^5  (zero velocity and acceleration at both ends)
- ``linear``  s = u                        (constant velocity, zero acceleration)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from app.robot import Robot

PROFILES = ("cubic", "quintic", "linear")


@dataclass(frozen=True, eq=False)
class Trajectory:
    """Sampled joint trajectory.

    t (N,) [s]; q (N, n) [rad | m]; qd (N, n) [rad/s | m/s]; qdd (N, n)
    [rad/s^2 | m/s^2]; N = steps + 1.
    """

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    profile: str
    duration: float

    @property
    def steps(self) -> int:
        return len(self.t) - 1


def time_scaling(profile: str, u: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """s(u), ds/du, d2s/du2 of a profile for normalised time u in [0, 1]."""
    if profile == "cubic":
        return 3 * u**2 - 2 * u**3, 6 * u - 6 * u**2, 6 - 12 * u
    if profile == "quintic":
        return 10 * u**3 - 15 * u**4 + 6 * u**5, 30 * u**2 - 60 * u**3 + 30 * u**4, 60 * u - 180 * u**2 + 120 * u**3
    if profile == "linear":
        return u.copy(), np.ones_like(u), np.zeros_like(u)
    raise ValueError(f"unknown trajectory profile {profile!r}; use one of {', '.join(PROFILES)}")


def check_joint_values(robot: Robot, q: np.ndarray, what: str) -> np.ndarray:
    """``q`` as an (n,) float array inside the limits, else ValueError naming joint and value."""
    q = np.asarray(q, dtype=float)
    if q.shape != (robot.n,):
        raise ValueError(f"{what}: {robot.name} has {robot.n} joints, got {q.size} values")
    if not np.all(np.isfinite(q)):
        raise ValueError(f"{what}: values must be finite, got {q.tolist()}")
    for i, (value, joint) in enumerate(zip(q, robot.joints)):
        lo, hi = joint.limits
        if not lo - 1e-9 <= value <= hi + 1e-9:
            scale = 1.0 if joint.is_prismatic else 180.0 / np.pi
            raise ValueError(
                f"{what}: joint {i + 1} value {value * scale:g} {joint.unit} is outside its limits "
                f"[{lo * scale:g}, {hi * scale:g}] {joint.unit}"
            )
    return q


def trajectory(
    robot: Robot,
    q0: np.ndarray,
    q1: np.ndarray,
    steps: int = 30,
    duration: float = 2.0,
    profile: str = "cubic",
) -> Trajectory:
    """Trajectory from q0 to q1 (each (n,) [rad | m], within limits) in ``steps`` intervals over ``duration`` [s]."""
    q0 = check_joint_values(robot, q0, "initial joint values")
    q1 = check_joint_values(robot, q1, "goal joint values")
    if not isinstance(steps, (int, np.integer)) or steps < 1:
        raise ValueError(f"steps must be a positive integer, got {steps!r}")
    if not np.isfinite(duration) or duration <= 0.0:
        raise ValueError(f"duration must be positive, got {duration!r} s")
    t = np.linspace(0.0, float(duration), int(steps) + 1)
    s, ds, dds = time_scaling(profile, t / duration)
    delta = q1 - q0
    return Trajectory(
        t=t,
        q=q0 + np.outer(s, delta),
        qd=np.outer(ds / duration, delta),
        qdd=np.outer(dds / duration**2, delta),
        profile=profile,
        duration=float(duration),
    )
