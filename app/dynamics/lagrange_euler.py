"""Lagrange-Euler dynamics from the link Jacobians (toolbox paper eqs. 9-15).

M(q)   = sum_i A_i^T m_i A_i + B_i^T I_i B_i                      (eq. 10)
C_ij   = sum_k c_ijk qd_k,  c_ijk = (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i) / 2
c      = C qd (the centrifugal/Coriolis vector of eq. 13)
g_i    = -sum_j m_j g^T A_j[:, i]                                 (eq. 15)
K      = qd^T M qd / 2 (eq. 9),   P = -sum_i m_i g^T p_ci (eq. 11)

A_i (3, n) and B_i (3, n) are the linear and angular Jacobians of link i's
centre of mass in the base frame; I_i = R_i I_ci R_i^T (eq. 5).  dM/dq is
analytic: a joint k moves every vector carried by the links beyond it, so
d(col)/dq_k = z_k x col for revolute k at or before the column's joint, and
for k between the column's joint and link i only the COM end moves.

The paper's eq. 14, C_ikj = dM_ij/dq_k - dM_kj/dq_i / 2, gives the same
vector c; its symmetric (Christoffel) form used here also makes Mdot - 2C
skew-symmetric.  Shapes: B states, n joints; arrays indexed [b, i(link), ...].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from app.chain import Chain
from app.kinematics import com_positions, cross, joint_frames
from app.transforms import skew


@dataclass(frozen=True)
class LinkJacobians:
    """COM Jacobians of every link for B states.

    A, B: (B, n_link, 3, n) linear / angular; Iw: (B, n, 3, 3) inertia in
    base axes; p_c: (B, n, 3) COM positions [m]; z, o: (B, n, 3) joint axes
    and origins.
    """

    A: np.ndarray
    B: np.ndarray
    Iw: np.ndarray
    p_c: np.ndarray
    z: np.ndarray
    o: np.ndarray


def link_jacobians(chain: Chain, q: np.ndarray) -> LinkJacobians:
    """COM Jacobians A_i, B_i (eqs. 6-7) and base-frame inertias I_i (eq. 5)."""
    frames = joint_frames(chain, q)
    R, z, o = frames.R, frames.z, frames.o
    n = chain.n
    p_c = com_positions(frames, chain.com)
    Iw = R @ chain.inertia[None] @ np.swapaxes(R, -1, -2)
    lower = np.tril(np.ones((n, n), dtype=bool))  # [i, j]: joint j moves link i
    prism = chain.prismatic[None, None, :, None]
    lin = np.where(prism, z[:, None], cross(z[:, None], p_c[:, :, None] - o[:, None]))  # [b, i, j, 3]
    ang = np.where(prism, 0.0, np.broadcast_to(z[:, None], lin.shape))
    mask = lower[None, :, :, None]
    A = np.swapaxes(np.where(mask, lin, 0.0), -1, -2)
    Bj = np.swapaxes(np.where(mask, ang, 0.0), -1, -2)
    return LinkJacobians(A=A, B=Bj, Iw=Iw, p_c=p_c, z=z, o=o)


def mass_matrix_from(chain: Chain, jac: LinkJacobians) -> np.ndarray:
    """M (B, n, n), eq. 10."""
    At, Bt = np.swapaxes(jac.A, -1, -2), np.swapaxes(jac.B, -1, -2)
    M = np.einsum("i,bipk,bikj->bpj", chain.mass, At, jac.A) + np.einsum("bipk,bikl,bilj->bpj", Bt, jac.Iw, jac.B)
    return (M + np.swapaxes(M, -1, -2)) / 2.0


def jacobian_derivatives(chain: Chain, jac: LinkJacobians) -> tuple[np.ndarray, np.ndarray]:
    """dA_i/dq_k and dB_i/dq_k, each (B, k, i, 3, j), analytically.

    For k <= j (revolute k): d col_j / dq_k = z_k x col_j (both A and B).
    For j < k <= i (A only, revolute j): d/dq_k [z_j x (p_ci - o_j)] = z_j x dp_ci/dq_k
    with dp_ci/dq_k = z_k x (p_ci - o_k) (revolute k) or z_k (prismatic k).
    """
    n = chain.n
    z = jac.z
    rev = chain.revolute
    Acols = np.swapaxes(jac.A, -1, -2)  # [b, i, j, 3]
    Bcols = np.swapaxes(jac.B, -1, -2)
    zk = z[:, :, None, None, :]  # [b, k, 1, 1, 3]
    k_le_j = (np.arange(n)[:, None] <= np.arange(n)[None, :]) & rev[:, None]  # [k, j]
    k_mask = k_le_j[None, :, None, :, None]
    dA = np.where(k_mask, cross(zk, Acols[:, None]), 0.0)
    dB = np.where(k_mask, cross(zk, Bcols[:, None]), 0.0)
    dp = np.where(rev[None, :, None, None], cross(z[:, :, None], jac.p_c[:, None] - jac.o[:, :, None]), z[:, :, None])
    # dp: [b, k, i, 3] = dp_ci/dq_k (only meaningful for k <= i)
    k_idx, i_idx, j_idx = np.arange(n)[:, None, None], np.arange(n)[None, :, None], np.arange(n)[None, None, :]
    between = (j_idx < k_idx) & (k_idx <= i_idx) & rev[None, None, :]  # [k, i, j], revolute column j
    term = cross(z[:, None, None, :, :], dp[:, :, :, None, :])  # [b, k, i, j, 3]
    dA = dA + np.where(between[None, ..., None], term, 0.0)
    return np.swapaxes(dA, -1, -2), np.swapaxes(dB, -1, -2)


def mass_matrix_derivative(chain: Chain, jac: LinkJacobians) -> np.ndarray:
    """dM/dq (B, k, n, n): dM/dq_k = S_k + S_k^T with
    S_k = sum_i m_i A_i^T dA_i/dq_k + B_i^T I_i dB_i/dq_k + B_i^T dI_i/dq_k B_i / 2,
    dI_i/dq_k = [z_k]x I_i - I_i [z_k]x for revolute k <= i.
    """
    n = chain.n
    dA, dB = jacobian_derivatives(chain, jac)
    At, Bt = np.swapaxes(jac.A, -1, -2), np.swapaxes(jac.B, -1, -2)
    S = np.einsum("i,bipx,bkixj->bkpj", chain.mass, At, dA)
    S += np.einsum("bipx,bixy,bkiyj->bkpj", Bt, jac.Iw, dB)
    Z = skew(jac.z)  # [b, k, 3, 3]
    dI = Z[:, :, None] @ jac.Iw[:, None] - jac.Iw[:, None] @ Z[:, :, None]  # [b, k, i, 3, 3]
    k_le_i = (np.arange(n)[:, None] <= np.arange(n)[None, :]) & chain.revolute[:, None]
    dI = np.where(k_le_i[None, :, :, None, None], dI, 0.0)
    S += 0.5 * np.einsum("bipx,bkixy,biyj->bkpj", Bt, dI, jac.B)
    return S + np.swapaxes(S, -1, -2)


def christoffel(dM: np.ndarray) -> np.ndarray:
    """Christoffel symbols of the first kind c_ijk (B, i, j, k) from dM (B, k, i, j)."""
    dMk = np.moveaxis(dM, 1, -1)  # [b, i, j, k] = dM_ij/dq_k
    return 0.5 * (dMk + np.swapaxes(dMk, -1, -2) - np.moveaxis(dMk, -1, 1))


def coriolis_matrix_from(dM: np.ndarray, qd: np.ndarray) -> np.ndarray:
    """C (B, n, n) with C_ij = sum_k c_ijk qd_k."""
    return np.einsum("bijk,bk->bij", christoffel(dM), qd)


def gravity_vector_from(chain: Chain, jac: LinkJacobians) -> np.ndarray:
    """g (B, n), eq. 15: g_j = -sum_i m_i g . A_i[:, j]."""
    return -np.einsum("i,x,bixj->bj", chain.mass, chain.gravity, jac.A)


def potential_energy_from(chain: Chain, jac: LinkJacobians) -> np.ndarray:
    """P (B,) [J], eq. 11: P = -sum_i m_i g . p_ci (zero with every COM at the base origin)."""
    return -np.einsum("i,x,bix->b", chain.mass, chain.gravity, jac.p_c)


def mass_matrix(chain: Chain, q: np.ndarray) -> np.ndarray:
    return mass_matrix_from(chain, link_jacobians(chain, q))


def coriolis_matrix(chain: Chain, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
    return coriolis_matrix_from(mass_matrix_derivative(chain, link_jacobians(chain, q)), qd)


def coriolis_vector(chain: Chain, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
    return np.einsum("bij,bj->bi", coriolis_matrix(chain, q, qd), qd)


def gravity_vector(chain: Chain, q: np.ndarray) -> np.ndarray:
    return gravity_vector_from(chain, link_jacobians(chain, q))


def potential_energy(chain: Chain, q: np.ndarray) -> np.ndarray:
    return potential_energy_from(chain, link_jacobians(chain, q))


def kinetic_energy(chain: Chain, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
    """K (B,) [J], eq. 9."""
    return 0.5 * np.einsum("bi,bij,bj->b", qd, mass_matrix(chain, q), qd)


def inverse_dynamics(chain: Chain, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> np.ndarray:
    """tau (B, n) = M qdd + C qd + g (eq. 13)."""
    jac = link_jacobians(chain, q)
    M = mass_matrix_from(chain, jac)
    C = coriolis_matrix_from(mass_matrix_derivative(chain, jac), qd)
    return np.einsum("bij,bj->bi", M, qdd) + np.einsum("bij,bj->bi", C, qd) + gravity_vector_from(chain, jac)
