"""Recursive Newton-Euler, in the toolbox paper's notation (eqs. 16-28).

Link quantities are in each link's own (joint) frame i.  The outward pass
carries angular velocity ``w``, angular acceleration ``wd`` and linear
acceleration ``vd`` of frame i from the base to the tip; the inward pass
accumulates the force ``f`` and moment ``n`` exerted on link i by link i-1
and projects them on the joint axis.  Gravity enters as a base acceleration
``vd_0 = -g``.  Everything is vectorised over a batch of B states; the only
Python loops are over the n joints.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from app.chain import Chain
from app.kinematics import com_positions, cross, joint_frames, parent_transforms


@dataclass(frozen=True)
class NewtonEulerResult:
    """Joint torques/forces and joint reactions for B states.

    tau (B, n) [N m | N]; f (B, n, 3) [N] and n (B, n, 3) [N m]: force and
    moment exerted on link i by link i-1 at the origin of frame i, in frame i
    (eqs. 25-26) -- the reactions the bearings carry.
    """

    tau: np.ndarray
    f: np.ndarray
    n: np.ndarray


def _mv(R: np.ndarray, v: np.ndarray) -> np.ndarray:
    """R v for (B, 3, 3) and (B, 3)."""
    return np.einsum("bij,bj->bi", R, v)


def _mtv(R: np.ndarray, v: np.ndarray) -> np.ndarray:
    """R^T v for (B, 3, 3) and (B, 3)."""
    return np.einsum("bji,bj->bi", R, v)


def _along_z(s: np.ndarray) -> np.ndarray:
    """(B, 3) vectors s * z_hat."""
    out = np.zeros(s.shape + (3,))
    out[:, 2] = s
    return out


def rne(chain: Chain, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray, gravity: np.ndarray) -> NewtonEulerResult:
    """Recursive Newton-Euler inverse dynamics for B states.

    q, qd, qdd: (B, n) joint positions [rad | m], velocities, accelerations;
    gravity: (B, 3) or (3,) [m/s^2] in the base frame (zeros to drop gravity).
    Returns tau = M(q) qdd + c(q, qd) + g(q) and the joint reactions.
    """
    B, n = q.shape
    T = parent_transforms(chain, q)
    R, p = T[..., :3, :3], T[..., :3, 3]
    w = np.zeros((B, 3))
    wd = np.zeros((B, 3))
    vd = -np.broadcast_to(np.asarray(gravity, dtype=float), (B, 3))
    F = np.empty((B, n, 3))
    N = np.empty((B, n, 3))
    for i in range(n):
        Ri, pi = R[:, i], p[:, i]
        vd = _mtv(Ri, cross(wd, pi) + cross(w, cross(w, pi)) + vd)  # eq. 20 / 21, first part
        w_in, wd_in = _mtv(Ri, w), _mtv(Ri, wd)
        if chain.prismatic[i]:
            w, wd = w_in, wd_in  # eqs. 17, 19
            vd = vd + cross(2.0 * w, _along_z(qd[:, i])) + _along_z(qdd[:, i])  # eq. 21
        else:
            w = w_in + _along_z(qd[:, i])  # eq. 16
            wd = wd_in + cross(w_in, _along_z(qd[:, i])) + _along_z(qdd[:, i])  # eq. 18
        pc, I = chain.com[i], chain.inertia[i]
        vdc = cross(wd, pc) + cross(w, cross(w, pc)) + vd  # eq. 22
        F[:, i] = chain.mass[i] * vdc  # eq. 23
        N[:, i] = wd @ I.T + cross(w, w @ I.T)  # eq. 24
    f_out = np.zeros((B, n, 3))
    n_out = np.zeros((B, n, 3))
    f_next = np.zeros((B, 3))
    n_next = np.zeros((B, 3))
    for i in reversed(range(n)):
        if i + 1 < n:
            R_next, p_next = R[:, i + 1], p[:, i + 1]
            Rf = _mv(R_next, f_next)
            n_here = N[:, i] + _mv(R_next, n_next) + cross(chain.com[i], F[:, i]) + cross(p_next, Rf)  # eq. 26
            f_here = Rf + F[:, i]  # eq. 25
        else:
            f_here = F[:, i]
            n_here = N[:, i] + cross(chain.com[i], F[:, i])
        f_out[:, i], n_out[:, i] = f_here, n_here
        f_next, n_next = f_here, n_here
    tau = np.where(chain.prismatic[None, :], f_out[..., 2], n_out[..., 2])  # eqs. 27, 28
    return NewtonEulerResult(tau=tau, f=f_out, n=n_out)


def mass_matrix(chain: Chain, q: np.ndarray) -> np.ndarray:
    """M(q) (B, n, n) by unit-acceleration columns: column j = rne(q, 0, e_j) without gravity."""
    B, n = q.shape
    qs = np.repeat(q, n, axis=0)
    eye = np.tile(np.eye(n), (B, 1))
    tau = rne(chain, qs, np.zeros_like(qs), eye, np.zeros(3)).tau
    M = tau.reshape(B, n, n).swapaxes(1, 2)
    return (M + M.swapaxes(1, 2)) / 2.0


def coriolis_vector(chain: Chain, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
    """c(q, qd) (B, n): rne with zero acceleration and no gravity."""
    return rne(chain, q, qd, np.zeros_like(q), np.zeros(3)).tau


def gravity_vector(chain: Chain, q: np.ndarray) -> np.ndarray:
    """g(q) (B, n): rne at rest with gravity."""
    zero = np.zeros_like(q)
    return rne(chain, q, zero, zero, chain.gravity).tau


def polarization_steps(qd: np.ndarray) -> np.ndarray:
    """(B,) step h for :func:`coriolis_matrix`: the size of qd (1 at rest), for rounding balance."""
    return np.maximum(np.linalg.norm(qd, axis=1), 1.0)


def coriolis_matrix_from(c_plus: np.ndarray, c_minus: np.ndarray, h: np.ndarray) -> np.ndarray:
    """C (B, n, n) from c(qd + h e_j) and c(qd - h e_j), each (B, n, n) with j on the last axis.

    c is exactly quadratic in qd, c_i = sum_jk Gamma_ijk qd_j qd_k with
    Gamma symmetric in (j, k) -- the Christoffel symbols of the first kind.
    Hence C_ij = sum_k Gamma_ijk qd_k = [c_i(qd + h e_j) - c_i(qd - h e_j)] / (4 h)
    exactly (no truncation error), and Mdot - 2C is skew-symmetric.
    """
    return (c_plus - c_minus) / (4.0 * h[:, None, None])


def coriolis_matrix(chain: Chain, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
    """Christoffel-consistent C(q, qd) (B, n, n) from 2n Newton-Euler calls (see :func:`coriolis_matrix_from`)."""
    B, n = q.shape
    h = polarization_steps(qd)
    steps = np.einsum("b,jk->bjk", h, np.eye(n))
    qs = np.repeat(q, 2 * n, axis=0)
    qds = np.concatenate([qd[:, None] + steps, qd[:, None] - steps], axis=1).reshape(-1, n)
    c = coriolis_vector(chain, qs, qds).reshape(B, 2, n, n)
    return coriolis_matrix_from(c[:, 0].swapaxes(1, 2), c[:, 1].swapaxes(1, 2), h)


def inverse_dynamics(chain: Chain, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> np.ndarray:
    """tau (B, n) with the chain's gravity."""
    return rne(chain, q, qd, qdd, chain.gravity).tau


def kinetic_energy(chain: Chain, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
    """K (B,) [J] = sum_i (m_i |v_ci|^2 + w_i . I_i w_i) / 2 (toolbox paper eq. 4), link velocities by the outward pass.

    v_i = R^T (v_{i-1} + w_{i-1} x p_i) (+ qd_i z for P); v_ci = v_i + w_i x pc_i; all in frame i.
    """
    B, n = q.shape
    T = parent_transforms(chain, q)
    w = np.zeros((B, 3))
    v = np.zeros((B, 3))
    K = np.zeros(B)
    for i in range(n):
        R, p = T[:, i, :3, :3], T[:, i, :3, 3]
        v = _mtv(R, v + cross(w, p))
        w = _mtv(R, w)
        if chain.prismatic[i]:
            v = v + _along_z(qd[:, i])
        else:
            w = w + _along_z(qd[:, i])
        vc = v + cross(w, np.broadcast_to(chain.com[i], (B, 3)))
        K += 0.5 * (chain.mass[i] * np.einsum("bi,bi->b", vc, vc) + np.einsum("bi,ij,bj->b", w, chain.inertia[i], w))
    return K


def potential_energy(chain: Chain, q: np.ndarray) -> np.ndarray:
    """P (B,) [J] = -sum_i m_i g . p_ci (toolbox paper eq. 11), COM positions by forward kinematics."""
    p_c = com_positions(joint_frames(chain, q), chain.com)
    return -np.einsum("i,x,bix->b", chain.mass, chain.gravity, p_c)
