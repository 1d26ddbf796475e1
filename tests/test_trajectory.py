"""Trajectories: 30 intervals by default, the profiles' boundary conditions, consistent derivatives."""

from __future__ import annotations

import numpy as np
import pytest

import app


@pytest.fixture(scope="module")
def robot() -> app.Robot:
    return app.load_robot("NS")


def test_default_is_thirty_intervals(robot: app.Robot) -> None:
    traj = app.trajectory(robot, robot.pose("home"), robot.pose("goal"))
    assert traj.q.shape == (31, robot.n) and traj.steps == 30
    assert np.allclose(traj.t, np.linspace(0, 2.0, 31))
    assert np.allclose(traj.q[0], robot.pose("home")) and np.allclose(traj.q[-1], robot.pose("goal"))


@pytest.mark.parametrize("profile", ["cubic", "quintic", "linear"])
def test_velocity_and_acceleration_are_the_derivatives(robot: app.Robot, profile: str) -> None:
    fine = app.trajectory(robot, robot.pose("home"), robot.pose("goal"), steps=4000, duration=1.5, profile=profile)
    dt = fine.t[1] - fine.t[0]
    assert np.allclose(np.gradient(fine.q, dt, axis=0)[1:-1], fine.qd[1:-1], atol=1e-5)
    assert np.allclose(np.gradient(fine.qd, dt, axis=0)[1:-1], fine.qdd[1:-1], atol=1e-3)


def test_boundary_conditions(robot: app.Robot) -> None:
    q0, q1 = robot.pose("home"), robot.pose("goal")
    cubic = app.trajectory(robot, q0, q1, profile="cubic")
    assert np.allclose(cubic.qd[[0, -1]], 0.0) and not np.allclose(cubic.qdd[0], 0.0)
    quintic = app.trajectory(robot, q0, q1, profile="quintic")
    assert np.allclose(quintic.qd[[0, -1]], 0.0) and np.allclose(quintic.qdd[[0, -1]], 0.0)
    linear = app.trajectory(robot, q0, q1, profile="linear", duration=4.0)
    assert np.allclose(linear.qd, (q1 - q0) / 4.0) and np.allclose(linear.qdd, 0.0)


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"steps": 0}, "steps must be a positive integer"),
        ({"duration": -1.0}, "duration must be positive"),
        ({"profile": "bang"}, "unknown trajectory profile 'bang'"),
    ],
)
def test_bad_arguments_are_named(robot: app.Robot, kwargs: dict, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        app.trajectory(robot, robot.pose("home"), robot.pose("goal"), **kwargs)


def test_values_outside_limits_name_the_joint(robot: app.Robot) -> None:
    q1 = robot.pose("goal")
    q1[2] = robot.upper[2] + 0.5
    with pytest.raises(ValueError, match=r"goal joint values: joint 3 value .* m is outside its limits"):
        app.trajectory(robot, robot.pose("home"), q1)
    with pytest.raises(ValueError, match="has 6 joints, got 3"):
        app.trajectory(robot, np.zeros(3), q1)
