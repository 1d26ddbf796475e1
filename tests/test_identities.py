"""Identities every correct rigid-body model satisfies (spatial_v2-style checks).

tau = M qdd + c + g; forward(inverse(qdd)) = qdd; Mdot - 2C skew-symmetric;
K = qd^T M qd / 2; dP/dq = g; M symmetric positive definite; the analytic
dM/dq of Lagrange-Euler against a finite difference.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import app
from app.dynamics import lagrange_euler as le
from factory import random_robot, random_state

METHODS = ("newton_euler", "lagrange_euler", "pinocchio")
seeds = st.integers(0, 2**32 - 1)


def scale(x: np.ndarray) -> float:
    return max(float(np.max(np.abs(x))), 1e-6)


@given(seed=seeds, method=st.sampled_from(METHODS))
def test_tau_is_M_qdd_plus_c_plus_g(seed: int, method: str) -> None:
    rng = np.random.default_rng(seed)
    robot = random_robot(rng, n=int(rng.integers(1, 8)))
    q, qd, qdd = random_state(rng, robot, batch=4)
    tau = app.inverse_dynamics(robot, q, qd, qdd, method=method)
    M = app.mass_matrix(robot, q, method=method)
    rebuilt = np.einsum("bij,bj->bi", M, qdd) + app.coriolis_vector(robot, q, qd, method=method) + app.gravity_vector(robot, q, method=method)
    assert np.max(np.abs(tau - rebuilt)) < 1e-10 * scale(tau)


@given(seed=seeds, method=st.sampled_from(METHODS))
def test_forward_of_inverse_is_identity(seed: int, method: str) -> None:
    rng = np.random.default_rng(seed)
    robot = random_robot(rng, n=int(rng.integers(1, 8)))
    q, qd, qdd = random_state(rng, robot, batch=4)
    tau = app.inverse_dynamics(robot, q, qd, qdd, method=method)
    back = app.forward_dynamics(robot, q, qd, tau, method=method)
    assert np.max(np.abs(back - qdd)) < 1e-8 * scale(qdd)


@given(seed=seeds, method=st.sampled_from(METHODS))
def test_C_times_qd_is_c(seed: int, method: str) -> None:
    rng = np.random.default_rng(seed)
    robot = random_robot(rng)
    q, qd, _ = random_state(rng, robot, batch=3)
    C = app.coriolis_matrix(robot, q, qd, method=method)
    c = app.coriolis_vector(robot, q, qd, method=method)
    assert np.max(np.abs(np.einsum("bij,bj->bi", C, qd) - c)) < 1e-10 * scale(c)


def mass_matrix_rate(robot: app.Robot, q: np.ndarray, qd: np.ndarray, h: float = 1e-6) -> np.ndarray:
    """Mdot = dM/dt along qd by a central difference (independent of every method)."""
    return (app.mass_matrix(robot, q + h * qd, method="pinocchio") - app.mass_matrix(robot, q - h * qd, method="pinocchio")) / (2 * h)


@given(seed=seeds, method=st.sampled_from(METHODS))
def test_Mdot_minus_2C_is_skew_symmetric(seed: int, method: str) -> None:
    rng = np.random.default_rng(seed)
    robot = random_robot(rng)
    q, qd, _ = random_state(rng, robot)
    N = mass_matrix_rate(robot, q, qd) - 2.0 * app.coriolis_matrix(robot, q, qd, method=method)
    assert np.max(np.abs(N + N.T)) < 1e-6 * scale(N)


@given(seed=seeds)
def test_analytic_dM_dq_matches_finite_difference(seed: int) -> None:
    rng = np.random.default_rng(seed)
    robot = random_robot(rng)
    q, _, _ = random_state(rng, robot, batch=1)
    dM = le.mass_matrix_derivative(robot.chain, le.link_jacobians(robot.chain, q))[0]
    h = 1e-6
    for k in range(robot.n):
        e = np.zeros(robot.n)
        e[k] = h
        fd = (app.mass_matrix(robot, q[0] + e) - app.mass_matrix(robot, q[0] - e)) / (2 * h)
        assert np.max(np.abs(dM[k] - fd)) < 1e-6 * scale(fd) + 1e-9, f"dM/dq_{k + 1}"


@given(seed=seeds, method=st.sampled_from(METHODS))
def test_kinetic_energy_is_half_qd_M_qd(seed: int, method: str) -> None:
    rng = np.random.default_rng(seed)
    robot = random_robot(rng)
    q, qd, _ = random_state(rng, robot, batch=3)
    M = app.mass_matrix(robot, q, method="pinocchio")
    K = app.kinetic_energy(robot, q, qd, method=method)
    assert np.allclose(K, 0.5 * np.einsum("bi,bij,bj->b", qd, M, qd), rtol=1e-10, atol=1e-12)


@given(seed=seeds, method=st.sampled_from(METHODS))
def test_gradient_of_potential_energy_is_gravity_vector(seed: int, method: str) -> None:
    rng = np.random.default_rng(seed)
    robot = random_robot(rng)
    q, _, _ = random_state(rng, robot)
    h = 1e-6
    grad = np.array([(app.potential_energy(robot, q + h * e, method=method) - app.potential_energy(robot, q - h * e, method=method)) / (2 * h) for e in np.eye(robot.n)])
    g = app.gravity_vector(robot, q, method=method)
    assert np.max(np.abs(grad - g)) < 1e-6 * scale(g)


@pytest.mark.parametrize("name", app.robot_names())
def test_mass_matrix_spd_along_the_library_trajectory(name: str) -> None:
    """The paper's Figure 5 observation: M is symmetric and no eigenvalue is <= 0 at any step."""
    robot = app.load_robot(name)
    traj = app.trajectory(robot, robot.pose("home"), robot.pose("goal"))
    for method in METHODS:
        terms = app.analyze_trajectory(robot, traj, method=method)
        assert np.array_equal(terms.M, np.swapaxes(terms.M, 1, 2)), f"{method}: M not symmetric"
        assert np.all(terms.eig > 0.0), f"{method}: eigenvalue <= 0"
        assert np.all(np.diff(terms.eig, axis=1) >= 0.0), "eigenvalues not ascending"
        assert np.allclose(np.linalg.eigvalsh(terms.M), terms.eig)
