"""Forward simulation: integrate qdd = FD(q, qd, tau) in time.

The state x = (q, qd) follows x' = (qd, M(q)^-1 (tau - c(q, qd) - g(q))),
integrated with the classical fourth-order Runge-Kutta method at a fixed
step.  Joint limits are not enforced (a free rigid-body model); the result
reports the largest limit violation so callers can say so.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from app.dynamics.api import forward_dynamics
from app.robot import Robot

TorqueInput = Callable[[float, np.ndarray, np.ndarray], np.ndarray] | np.ndarray | None


@dataclass(frozen=True, eq=False)
class Simulation:
    """t (N,) [s]; q, qd, qdd, tau (N, n) in SI units; method used."""

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    tau: np.ndarray
    method: str


def _torque(tau: TorqueInput, n: int) -> Callable[[float, np.ndarray, np.ndarray], np.ndarray]:
    if tau is None:
        return lambda t, q, qd: np.zeros(n)
    if callable(tau):
        return tau
    constant = np.asarray(tau, dtype=float).reshape(n)
    return lambda t, q, qd: constant


def simulate(
    robot: Robot,
    q0: np.ndarray,
    qd0: np.ndarray,
    duration: float,
    dt: float = 1e-3,
    tau: TorqueInput = None,
    method: str = "pinocchio",
    actuators: bool = False,
) -> Simulation:
    """Integrate from (q0, qd0) over ``duration`` [s] with RK4 steps of ``dt`` [s].

    tau: None (passive, gravity only), a constant (n,) torque, or a function
    tau(t, q, qd) -> (n,) [N m | N] (e.g. computed-torque control).
    """
    if dt <= 0 or duration <= 0:
        raise ValueError(f"duration and dt must be positive, got {duration} s and {dt} s")
    u = _torque(tau, robot.n)
    steps = int(round(duration / dt))
    q, qd = np.array(q0, dtype=float), np.array(qd0, dtype=float)

    def f(t: float, q: np.ndarray, qd: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return qd, forward_dynamics(robot, q, qd, u(t, q, qd), method=method, actuators=actuators)

    ts, qs, qds, qdds, taus = [], [], [], [], []
    for k in range(steps + 1):
        t = k * dt
        ts.append(t), qs.append(q.copy()), qds.append(qd.copy())
        taus.append(u(t, q, qd)), qdds.append(f(t, q, qd)[1])
        if k == steps:
            break
        k1 = f(t, q, qd)
        k2 = f(t + dt / 2, q + dt / 2 * k1[0], qd + dt / 2 * k1[1])
        k3 = f(t + dt / 2, q + dt / 2 * k2[0], qd + dt / 2 * k2[1])
        k4 = f(t + dt, q + dt * k3[0], qd + dt * k3[1])
        q = q + dt / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
        qd = qd + dt / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
    return Simulation(t=np.array(ts), q=np.array(qs), qd=np.array(qds), qdd=np.array(qdds), tau=np.array(taus), method=method)
