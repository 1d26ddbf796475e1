"""Actuator (rotor) inertia: a separate torque term beside the rigid-body model.

A motor of rotor inertia Jm behind a gear of ratio G adds the reflected
inertia Ia = G^2 Jm to joint i's own diagonal entry of the mass matrix, so
tau_i gains Ia_i qdd_i (the Piogram paper's eqs. 19-20).  Kept out of the
textbook recursions on purpose.
"""

from __future__ import annotations

import numpy as np

from app.chain import Chain


def armature_torque(chain: Chain, qdd: np.ndarray) -> np.ndarray:
    """(B, n) torques Ia * qdd [N m | N] for qdd (B, n)."""
    return chain.armature[None, :] * qdd


def armature_matrix(chain: Chain) -> np.ndarray:
    """(n, n) diagonal reflected-inertia matrix diag(G^2 Jm) [kg m^2 | kg]."""
    return np.diag(chain.armature)
