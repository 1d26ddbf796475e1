"""Forward simulation: energy is conserved without torque, and the power balance holds with it."""

from __future__ import annotations

import numpy as np
import pytest

import app
from app.simulate import simulate
from app.trajectory import time_scaling


def energy(robot: app.Robot, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
    return app.kinetic_energy(robot, q, qd, method="pinocchio") + app.potential_energy(robot, q, method="pinocchio")


@pytest.mark.parametrize("method", ["newton_euler", "lagrange_euler", "pinocchio"])
def test_passive_motion_conserves_energy(method: str) -> None:
    robot = app.load_robot("NS")
    sim = simulate(robot, robot.pose("goal"), np.full(robot.n, 0.5), duration=0.4, dt=2e-3, method=method)
    E = energy(robot, sim.q, sim.qd)
    assert np.ptp(E) < 1e-6 * max(abs(E[0]), 1.0)
    assert np.ptp(sim.q[:, 0]) > 1e-3, "the arm actually moved"


def test_work_done_by_the_torque_equals_the_energy_change() -> None:
    """E(T) - E(0) = integral of qd . tau dt (trapezoid on a fine grid)."""
    robot = app.load_robot("NS")
    rng = np.random.default_rng(0)
    tau = rng.normal(size=robot.n) * np.array([5, 5, 20, 0.5, 0.5, 0.1])
    sim = simulate(robot, robot.pose("goal"), np.zeros(robot.n), duration=0.3, dt=5e-4, tau=tau)
    E = energy(robot, sim.q, sim.qd)
    power = np.einsum("bi,bi->b", sim.qd, sim.tau)
    work = np.trapezoid(power, sim.t)
    assert E[-1] - E[0] == pytest.approx(work, rel=1e-5)


def test_feedforward_torque_reproduces_the_planned_motion() -> None:
    """Inverse-dynamics torques of a quintic trajectory, fed open loop to forward dynamics, replay it."""
    robot = app.load_robot("NS")
    q0, q1, T = robot.pose("home"), robot.pose("goal"), 1.0

    def desired(t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        s, ds, dds = time_scaling("quintic", np.array(min(t, T) / T))
        return q0 + s * (q1 - q0), ds / T * (q1 - q0), dds / T**2 * (q1 - q0)

    def tau(t: float, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        return app.inverse_dynamics(robot, *desired(t), method="newton_euler")

    sim = simulate(robot, q0, np.zeros(robot.n), duration=T, dt=1e-3, tau=tau, method="pinocchio")
    assert np.allclose(sim.q[-1], q1, atol=1e-6)
