"""Forward kinematics, the geometric Jacobian and Jdot qd.

Checked against an independent product of the textbook DH matrices (both
conventions), finite differences of the tool pose, and Pinocchio.
"""

from __future__ import annotations

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

import app
from app.chain import dh_modified, dh_standard
from app.dynamics.pinocchio_backend import tool_kinematics
from factory import random_robot, random_state

seeds = st.integers(0, 2**32 - 1)


def dh_product(robot: app.Robot, q: np.ndarray) -> list[np.ndarray]:
    """Link frames by multiplying the convention's own DH matrices (eq. 1 and eq. 2)."""
    frames, T = [np.eye(4)], np.eye(4)
    for qi, j in zip(q, robot.joints):
        theta, d = (j.theta, j.d + qi) if j.is_prismatic else (j.theta + qi, j.d)
        dh = dh_modified if robot.convention == "modified" else dh_standard
        T = T @ dh(j.alpha, j.a, theta, d)
        frames.append(T)
    return frames


def rotation_log(R: np.ndarray) -> np.ndarray:
    """Axis-angle vector of a rotation close to identity."""
    angle = np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1))
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    return w / 2 if angle < 1e-12 else w * angle / (2 * np.sin(angle))


@given(seed=seeds, convention=st.sampled_from(["modified", "standard"]))
def test_link_frames_are_the_dh_product(seed: int, convention: str) -> None:
    rng = np.random.default_rng(seed)
    robot = random_robot(rng, convention=convention)
    q, _, _ = random_state(rng, robot)
    expected = dh_product(robot, q)
    got = app.link_frames(robot, q)
    assert np.allclose(got, np.array(expected), atol=1e-12)
    assert np.allclose(app.tool_pose(robot, q), expected[-1] @ robot.T_flange_tool, atol=1e-12)


@given(seed=seeds)
def test_jacobian_matches_finite_differences_of_the_tool_pose(seed: int) -> None:
    """Columns: [d p_tool / dq_j; axis-angle rate], rows [v; w] in the base frame."""
    rng = np.random.default_rng(seed)
    robot = random_robot(rng)
    q, _, _ = random_state(rng, robot)
    J = app.jacobian(robot, q)
    h = 1e-6
    for j in range(robot.n):
        e = np.zeros(robot.n)
        e[j] = h
        Tp, Tm = app.tool_pose(robot, q + e), app.tool_pose(robot, q - e)
        assert np.allclose(J[:3, j], (Tp[:3, 3] - Tm[:3, 3]) / (2 * h), atol=1e-7)
        assert np.allclose(J[3:, j], rotation_log(Tp[:3, :3] @ Tm[:3, :3].T) / (2 * h), atol=1e-7)


@given(seed=seeds)
def test_jacobian_dot_matches_finite_differences(seed: int) -> None:
    rng = np.random.default_rng(seed)
    robot = random_robot(rng)
    q, qd, _ = random_state(rng, robot)
    h = 1e-6
    fd = (app.jacobian(robot, q + h * qd) - app.jacobian(robot, q - h * qd)) / (2 * h)
    assert np.allclose(app.jacobian_dot(robot, q, qd), fd, atol=1e-6)
    assert np.allclose(app.jacobian_dot_qd(robot, q, qd), fd @ qd, atol=1e-6)


@given(seed=seeds)
def test_kinematics_match_pinocchio(seed: int) -> None:
    rng = np.random.default_rng(seed)
    robot = random_robot(rng)
    q, qd, _ = random_state(rng, robot, batch=3)
    J, Jdqd = tool_kinematics(robot.chain, q, qd)
    assert np.allclose(app.jacobian(robot, q), J, atol=1e-12)
    assert np.allclose(app.jacobian_dot_qd(robot, q, qd), Jdqd, atol=1e-10)


def test_batched_and_single_states_agree() -> None:
    rng = np.random.default_rng(3)
    robot = random_robot(rng)
    q, qd, _ = random_state(rng, robot, batch=4)
    batched = app.jacobian_dot_qd(robot, q, qd)
    assert batched.shape == (4, 6)
    for k in range(4):
        assert np.array_equal(app.jacobian_dot_qd(robot, q[k], qd[k]), batched[k])
