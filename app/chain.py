"""The canonical chain: both DH conventions reduced to one form, in one place.

Every algorithm (kinematics, Newton-Euler, Lagrange-Euler, Pinocchio model,
symbolic derivation) works on *joint frames*: frame i has its z axis along
joint i and moves with link i.  For a Craig (modified) robot these are its
link frames.  For a standard (distal) robot, joint frame i is the distal frame
i-1 carried by link i (``Rot_z(theta_i) Trans_z(d_i)`` applied to frame i-1),
so that

    T_{J(i-1) J(i)} = Rot_x(alpha_{i-1}) Trans_x(a_{i-1}) Rot_z(theta_i) Trans_z(d_i)

which is Craig's form with the previous row's alpha and a.  The link's mass
properties are moved from the distal frame into the joint frame, and the last
row's (a_n, alpha_n) become part of the tool transform.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from app.robot import Robot
from app.transforms import rot_x, rot_z, trans


@dataclass(frozen=True, eq=False)
class Chain:
    """A serial chain in joint frames (Craig's modified DH form), SI units.

    prismatic (n,) bool; alpha, a (n,): alpha_{i-1} [rad], a_{i-1} [m] of
    joint frame i; d, theta (n,): d_i [m], theta_i [rad] (the joint variable
    adds to theta for R, to d for P); T_parent_joint (n, 4, 4): joint frame i
    in joint frame i-1 at q_i = 0; mass (n,) [kg]; com (n, 3) [m] and inertia
    (n, 3, 3) [kg m^2, about the COM] in joint frame i; gravity (3,) [m/s^2]
    in the base frame; T_last_tool (4, 4): tool frame in joint frame n;
    T_joint_link (n, 4, 4): the file's link frame i in joint frame i;
    armature (n,): joint-side rotor inertia G^2 Jm [kg m^2 | kg].
    """

    prismatic: np.ndarray
    alpha: np.ndarray
    a: np.ndarray
    d: np.ndarray
    theta: np.ndarray
    T_parent_joint: np.ndarray
    mass: np.ndarray
    com: np.ndarray
    inertia: np.ndarray
    gravity: np.ndarray
    T_last_tool: np.ndarray
    T_joint_link: np.ndarray
    armature: np.ndarray

    @property
    def n(self) -> int:
        return int(self.prismatic.shape[0])

    @property
    def revolute(self) -> np.ndarray:
        return ~self.prismatic


def dh_modified(alpha: float, a: float, theta: float, d: float) -> np.ndarray:
    """Craig's link transform (toolbox paper eq. 1): Rx(alpha) Tx(a) Rz(theta) Tz(d), (4, 4)."""
    return rot_x(alpha) @ trans(a, 0.0, 0.0) @ rot_z(theta) @ trans(0.0, 0.0, d)


def dh_standard(alpha: float, a: float, theta: float, d: float) -> np.ndarray:
    """Distal link transform: Rz(theta) Tz(d) Tx(a) Rx(alpha), (4, 4)."""
    return rot_z(theta) @ trans(0.0, 0.0, d) @ trans(a, 0.0, 0.0) @ rot_x(alpha)


def chain_of(robot: Robot) -> Chain:
    """Reduce ``robot`` (either convention) to its joint-frame chain."""
    joints = robot.joints
    n = len(joints)
    standard = robot.convention == "standard"
    alpha = np.array([j.alpha for j in joints], dtype=float)
    a = np.array([j.a for j in joints], dtype=float)
    if standard:
        alpha = np.concatenate([[0.0], alpha[:-1]])
        a = np.concatenate([[0.0], a[:-1]])
        T_joint_link = np.array([trans(j.a, 0.0, 0.0) @ rot_x(j.alpha) for j in joints])
    else:
        T_joint_link = np.broadcast_to(np.eye(4), (n, 4, 4)).copy()
    d = np.array([j.d for j in joints], dtype=float)
    theta = np.array([j.theta for j in joints], dtype=float)
    T_parent_joint = np.array([dh_modified(alpha[i], a[i], theta[i], d[i]) for i in range(n)])
    R = T_joint_link[:, :3, :3]
    com_link = np.array([j.link.com for j in joints], dtype=float).reshape(n, 3)
    com = np.einsum("nij,nj->ni", R, com_link) + T_joint_link[:, :3, 3]
    inertia = np.einsum("nij,njk,nlk->nil", R, np.array([j.link.inertia for j in joints]).reshape(n, 3, 3), R)
    return Chain(
        prismatic=np.array([j.is_prismatic for j in joints], dtype=bool),
        alpha=alpha,
        a=a,
        d=d,
        theta=theta,
        T_parent_joint=T_parent_joint,
        mass=np.array([j.link.mass for j in joints], dtype=float),
        com=com,
        inertia=inertia,
        gravity=np.asarray(robot.gravity, dtype=float),
        T_last_tool=T_joint_link[-1] @ robot.T_flange_tool,
        T_joint_link=T_joint_link,
        armature=np.array([j.motor.armature if j.motor else 0.0 for j in joints], dtype=float),
    )
