"""Lagrange-Euler, Newton-Euler and Pinocchio agree on every quantity.

Three independent computations: NE by the recursion of the toolbox paper's
eqs. 16-28 (M by unit-acceleration columns, C by exact polarisation of c);
LE from link Jacobians with analytic dM/dq (eqs. 9-15); Pinocchio's C++
algorithms (RNEA, CRBA, ABA, its Coriolis matrix).
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import app
from factory import random_robot, random_state

METHODS = ("newton_euler", "lagrange_euler", "pinocchio")
FIELDS = ("tau", "M", "c", "C", "g", "K", "P", "J", "Jdqd", "xdd", "F", "eig", "qdd_fd", "T_tool")
TOL = 1e-9


def relative_error(a: np.ndarray, b: np.ndarray) -> float:
    """max |a - b| / max |b|: error relative to the quantity's largest entry (floor 1e-6 for all-zero b)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    return float(np.max(np.abs(a - b)) / max(float(np.max(np.abs(b))), 1e-6))


def assert_methods_agree(robot: app.Robot, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> None:
    traj = app.Trajectory(t=np.arange(len(q)) * 0.1, q=q, qd=qd, qdd=qdd, profile="random", duration=1.0)
    ref = app.analyze_trajectory(robot, traj, method="pinocchio")
    for method in METHODS[:2]:
        got = app.analyze_trajectory(robot, traj, method=method)
        for name in FIELDS:
            if name == "F" and np.any(ref.singular):
                continue
            err = relative_error(getattr(got, name), getattr(ref, name))
            assert err < TOL, f"{robot.name}: {method} {name} differs from pinocchio by {err:.2e}"


@pytest.mark.parametrize("name", app.robot_names())
def test_library_robots_agree_at_random_states(name: str) -> None:
    robot = app.load_robot(name)
    rng = np.random.default_rng(abs(hash(name)) % 2**32)
    assert_methods_agree(robot, *random_state(rng, robot, batch=8))


@given(seed=st.integers(0, 2**32 - 1), n=st.integers(1, 7), convention=st.sampled_from(["modified", "standard"]))
def test_random_robots_agree(seed: int, n: int, convention: str) -> None:
    rng = np.random.default_rng(seed)
    robot = random_robot(rng, n=n, convention=convention)
    assert_methods_agree(robot, *random_state(rng, robot, batch=3))


@given(seed=st.integers(0, 2**32 - 1))
def test_single_state_functions_agree(seed: int) -> None:
    """The public per-quantity functions, (n,) in and out, for each method."""
    rng = np.random.default_rng(seed)
    robot = random_robot(rng, n=int(rng.integers(2, 7)))
    q, qd, qdd = random_state(rng, robot)
    ref = {
        "tau": app.inverse_dynamics(robot, q, qd, qdd, method="pinocchio"),
        "M": app.mass_matrix(robot, q, method="pinocchio"),
        "c": app.coriolis_vector(robot, q, qd, method="pinocchio"),
        "C": app.coriolis_matrix(robot, q, qd, method="pinocchio"),
        "g": app.gravity_vector(robot, q, method="pinocchio"),
        "K": app.kinetic_energy(robot, q, qd, method="pinocchio"),
        "P": app.potential_energy(robot, q, method="pinocchio"),
    }
    for method in METHODS[:2]:
        got = {
            "tau": app.inverse_dynamics(robot, q, qd, qdd, method=method),
            "M": app.mass_matrix(robot, q, method=method),
            "c": app.coriolis_vector(robot, q, qd, method=method),
            "C": app.coriolis_matrix(robot, q, qd, method=method),
            "g": app.gravity_vector(robot, q, method=method),
            "K": app.kinetic_energy(robot, q, qd, method=method),
            "P": app.potential_energy(robot, q, method=method),
        }
        for name, value in got.items():
            assert np.shape(value) == np.shape(ref[name]), name
            assert relative_error(value, ref[name]) < TOL, f"{method} {name}"


def test_forward_dynamics_methods_agree() -> None:
    rng = np.random.default_rng(7)
    robot = random_robot(rng, n=6)
    q, qd, _ = random_state(rng, robot, batch=5)
    tau = rng.normal(size=q.shape) * 10
    ref = app.forward_dynamics(robot, q, qd, tau, method="pinocchio")
    for method in METHODS[:2]:
        assert relative_error(app.forward_dynamics(robot, q, qd, tau, method=method), ref) < TOL


def test_unknown_method_is_one_clear_error() -> None:
    robot = app.load_robot("NS")
    with pytest.raises(ValueError, match="unknown method 'kane'.*newton_euler"):
        app.inverse_dynamics(robot, np.zeros(6) + robot.lower, np.zeros(6), np.zeros(6), method="kane")
