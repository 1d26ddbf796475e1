"""Cartesian (end-effector) force from joint torques: tau = J^T F (toolbox paper eqs. 30-31).

F = (J^T)^+ tau by the singular value decomposition of J, which is the exact
solution where J (6 x 6) is regular and the least-squares, minimum-norm one
where it is singular or where n < 6.  Singular values below RCOND * s_max
are treated as zero, so F never contains NaN or inf.
"""

from __future__ import annotations

import numpy as np

RCOND = 1e-10
COND_CAP = 1e16


def cartesian_force(J: np.ndarray, tau: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """F (B, 6) [N; N m], cond(J) (B,) and a singular flag (B,) for J (B, 6, n), tau (B, n).

    cond = s_max / s_min of J's n (or 6) singular values, capped at 1e16 so
    it stays finite; singular = True where some s_i < RCOND * s_max (those
    directions are dropped from the solution).
    """
    U, s, Vt = np.linalg.svd(J, full_matrices=False)  # J = U diag(s) Vt
    s_max = s[:, :1]
    keep = s > RCOND * s_max
    s_inv = np.where(keep, 1.0 / np.where(keep, s, 1.0), 0.0)
    # J^T F = tau with J^T = V diag(s) U^T  ->  F = U diag(1/s) V^T tau
    F = np.einsum("bik,bk->bi", U, s_inv * np.einsum("bkj,bj->bk", Vt, tau))
    s_min = s[:, -1]
    cond = np.where(s_min > s[:, 0] / COND_CAP, s[:, 0] / np.maximum(s_min, 1e-300), COND_CAP)
    return F, cond, ~np.all(keep, axis=1)
