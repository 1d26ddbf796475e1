"""Forward kinematics, the geometric Jacobian and Jdot qd, vectorised over samples.

Every function takes joint values of shape (n,) or (N, n) [rad | m] and
returns arrays with the same leading sample axis (none for a single state).

Jacobian convention (one place): the geometric Jacobian of the tool frame,
rows ``[v; omega]`` -- linear velocity of the tool-frame origin [m/s] first,
then angular velocity [rad/s] -- both expressed in the base frame, so that
``[v; omega] = J(q) qd`` (6, n).  Pinocchio calls this LOCAL_WORLD_ALIGNED.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from app.chain import Chain
from app.robot import Robot


def as_batch(x: np.ndarray, n: int) -> tuple[np.ndarray, bool]:
    """(N, n) view of ``x`` and whether the input was a single (n,) state."""
    x = np.asarray(x, dtype=float)
    single = x.ndim == 1
    x = x.reshape(-1, n) if x.size or single else x.reshape(0, n)
    return x, single


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise cross product of (..., 3) arrays (cheaper than np.cross on small batches)."""
    ax, ay, az = a[..., 0], a[..., 1], a[..., 2]
    bx, by, bz = b[..., 0], b[..., 1], b[..., 2]
    return np.stack([ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx], axis=-1)


def parent_transforms(chain: Chain, q: np.ndarray) -> np.ndarray:
    """(N, n, 4, 4) transforms T_{i-1,i}(q) of joint frame i in joint frame i-1.

    R: T0_i Rot_z(q_i); P: T0_i Trans_z(q_i) (toolbox paper eq. 1 with the
    joint variable added to theta_i or d_i).
    """
    N, n = q.shape
    M = np.broadcast_to(np.eye(4), (N, n, 4, 4)).copy()
    c, s = np.cos(q), np.sin(q)
    rev = chain.revolute
    M[:, rev, 0, 0], M[:, rev, 0, 1] = c[:, rev], -s[:, rev]
    M[:, rev, 1, 0], M[:, rev, 1, 1] = s[:, rev], c[:, rev]
    M[:, ~rev, 2, 3] = q[:, ~rev]
    return chain.T_parent_joint[None] @ M


@dataclass(frozen=True)
class Frames:
    """Joint frames in the base frame for N samples.

    T (N, n, 4, 4): T_world_joint(i); z (N, n, 3): joint axes; o (N, n, 3):
    frame origins [m]; T_tool (N, 4, 4): tool frame; T_parent (N, n, 4, 4).
    """

    T: np.ndarray
    T_parent: np.ndarray
    T_tool: np.ndarray

    @property
    def z(self) -> np.ndarray:
        return self.T[..., :3, 2]

    @property
    def o(self) -> np.ndarray:
        return self.T[..., :3, 3]

    @property
    def R(self) -> np.ndarray:
        return self.T[..., :3, :3]


def joint_frames(chain: Chain, q: np.ndarray) -> Frames:
    """Forward kinematics (toolbox paper eq. 2) of all joint frames, q (N, n)."""
    T_parent = parent_transforms(chain, q)
    T = np.empty_like(T_parent)
    T[:, 0] = T_parent[:, 0]
    for i in range(1, chain.n):
        T[:, i] = T[:, i - 1] @ T_parent[:, i]
    return Frames(T=T, T_parent=T_parent, T_tool=T[:, -1] @ chain.T_last_tool)


def com_positions(frames: Frames, com: np.ndarray) -> np.ndarray:
    """(N, n, 3) base-frame positions [m] of the link COMs given in joint frames, com (n, 3)."""
    return frames.o + np.einsum("bnij,nj->bni", frames.R, com)


def jacobian_at(frames: Frames, prismatic: np.ndarray, p: np.ndarray) -> np.ndarray:
    """(N, 6, n) geometric Jacobian of the point p (N, 3) carried by the last link.

    Column j: revolute [z_j x (p - o_j); z_j], prismatic [z_j; 0].
    """
    z, o = frames.z, frames.o
    N, n, _ = z.shape
    J = np.zeros((N, 6, n))
    lin = np.where(prismatic[None, :, None], z, cross(z, p[:, None, :] - o))
    J[:, :3] = np.swapaxes(lin, 1, 2)
    J[:, 3:] = np.swapaxes(np.where(prismatic[None, :, None], 0.0, z), 1, 2)
    return J


def link_velocities(frames: Frames, prismatic: np.ndarray, qd: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Angular velocities omega_i (N, n, 3) of the links and velocities of their origins (N, n, 3), base frame.

    omega_i = omega_{i-1} + qd_i z_i (R); v_oi = v_o(i-1) + omega_{i-1} x (o_i - o_{i-1}) + qd_i z_i (P).
    """
    z, o = frames.z, frames.o
    rate = qd[..., None] * z
    omega = np.cumsum(np.where(prismatic[None, :, None], 0.0, rate), axis=1)
    omega_prev = np.concatenate([np.zeros_like(omega[:, :1]), omega[:, :-1]], axis=1)
    step = cross(omega_prev, o - np.concatenate([np.zeros_like(o[:, :1]), o[:, :-1]], axis=1))
    v = np.cumsum(step + np.where(prismatic[None, :, None], rate, 0.0), axis=1)
    return omega, v


def jacobian_dot_at(frames: Frames, prismatic: np.ndarray, p: np.ndarray, qd: np.ndarray) -> np.ndarray:
    """(N, 6, n) time derivative of :func:`jacobian_at` (all links) along qd.

    zdot_j = omega_{j-1} x z_j; revolute column [zdot_j x (p - o_j) + z_j x (v_p - v_oj); zdot_j];
    prismatic column [zdot_j; 0].
    """
    z, o = frames.z, frames.o
    omega, v_o = link_velocities(frames, prismatic, qd)
    omega_prev = np.concatenate([np.zeros_like(omega[:, :1]), omega[:, :-1]], axis=1)
    zdot = cross(omega_prev, z)
    J = jacobian_at(frames, prismatic, p)
    v_p = np.einsum("nij,nj->ni", J[:, :3], qd)
    lin_r = cross(zdot, p[:, None, :] - o) + cross(z, v_p[:, None, :] - v_o)
    Jd = np.zeros_like(J)
    Jd[:, :3] = np.swapaxes(np.where(prismatic[None, :, None], zdot, lin_r), 1, 2)
    Jd[:, 3:] = np.swapaxes(np.where(prismatic[None, :, None], 0.0, zdot), 1, 2)
    return Jd


def _unbatch(x: np.ndarray, single: bool) -> np.ndarray:
    return x[0] if single else x


def link_frames(robot: Robot, q: np.ndarray) -> np.ndarray:
    """Link frames in the robot file's convention, T_world_link (n+1, 4, 4) or (N, n+1, 4, 4).

    Index 0 is the base frame; index i is link frame i (Craig's frame i, or
    the distal frame i for standard DH).
    """
    chain = robot.chain
    qb, single = as_batch(q, robot.n)
    frames = joint_frames(chain, qb)
    T = np.empty((qb.shape[0], robot.n + 1, 4, 4))
    T[:, 0] = np.eye(4)
    T[:, 1:] = frames.T @ chain.T_joint_link[None]
    return _unbatch(T, single)


def tool_pose(robot: Robot, q: np.ndarray) -> np.ndarray:
    """T_world_tool (4, 4) or (N, 4, 4)."""
    qb, single = as_batch(q, robot.n)
    return _unbatch(joint_frames(robot.chain, qb).T_tool, single)


def jacobian(robot: Robot, q: np.ndarray) -> np.ndarray:
    """Geometric Jacobian (6, n) or (N, 6, n) of the tool frame, rows [v; omega], base frame."""
    qb, single = as_batch(q, robot.n)
    frames = joint_frames(robot.chain, qb)
    return _unbatch(jacobian_at(frames, robot.chain.prismatic, frames.T_tool[:, :3, 3]), single)


def jacobian_dot(robot: Robot, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
    """dJ/dt (6, n) or (N, 6, n) along the joint velocity qd [rad/s | m/s]."""
    qb, single = as_batch(q, robot.n)
    qdb, _ = as_batch(qd, robot.n)
    frames = joint_frames(robot.chain, qb)
    return _unbatch(jacobian_dot_at(frames, robot.chain.prismatic, frames.T_tool[:, :3, 3], qdb), single)


def jacobian_dot_qd(robot: Robot, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
    """Jdot qd (6,) or (N, 6): the tool's [linear; angular] acceleration at qdd = 0, base frame."""
    qdb, single = as_batch(qd, robot.n)
    Jd = jacobian_dot(robot, q, qd).reshape(-1, 6, robot.n)
    return _unbatch(np.einsum("nij,nj->ni", Jd, qdb), single)
