"""robodyn: a browser-based toolbox for learning robot dynamics.

The public API (see DESIGN.md): load a robot, build a trajectory, and compute
every term of its dynamics by Newton-Euler, Lagrange-Euler or Pinocchio.

>>> import app
>>> robot = app.load_robot("NS")
>>> traj = app.trajectory(robot, robot.pose("home"), robot.pose("goal"))
>>> terms = app.analyze_trajectory(robot, traj, method="lagrange_euler")
>>> terms.M.shape
(31, 6, 6)
"""

from app.dynamics.api import (
    METHODS,
    coriolis_matrix,
    coriolis_vector,
    forward_dynamics,
    gravity_vector,
    inverse_dynamics,
    kinetic_energy,
    mass_matrix,
    potential_energy,
)
from app.dynamics.terms import DynamicsTerms, TrajectoryTerms, analyze, analyze_trajectory
from app.kinematics import jacobian, jacobian_dot, jacobian_dot_qd, link_frames, tool_pose
from app.robot import Joint, Link, Robot
from app.robot_fields import RobotFileError
from app.robots import load_robot, robot_names
from app.trajectory import Trajectory, trajectory

__all__ = [
    "METHODS",
    "DynamicsTerms",
    "Joint",
    "Link",
    "Robot",
    "RobotFileError",
    "Trajectory",
    "TrajectoryTerms",
    "analyze",
    "analyze_trajectory",
    "coriolis_matrix",
    "coriolis_vector",
    "forward_dynamics",
    "gravity_vector",
    "inverse_dynamics",
    "jacobian",
    "jacobian_dot",
    "jacobian_dot_qd",
    "kinetic_energy",
    "link_frames",
    "load_robot",
    "mass_matrix",
    "potential_energy",
    "robot_names",
    "tool_pose",
    "trajectory",
]
