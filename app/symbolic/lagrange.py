"""Symbolic Lagrange-Euler: the independent cross-check of the Newton-Euler derivation.

From the same chain and parameters (app.symbolic.trig, app.symbolic.params)
but by energies and differentiation instead of force balances:

    o_i, R_i                   forward kinematics (base frame), angle sums inside groups
    v_i = sum_j (d o_i / d q_j) qd_j       (differentiated, not propagated)
    w_i = sum_{j <= i, R} qd_j z_j
    K   = sum_i m_i |v_i|^2 / 2 + v_i . (w_i x R_i MS_i) + (R_i^T w_i)^T J_i (R_i^T w_i) / 2
    V   = -sum_i g . (m_i o_i + R_i MS_i)
    M_jk = d^2 K / d qd_j d qd_k  [+ Ia_j on the diagonal]
    c_i  = sum_jk (d M_ij / d q_k - (d M_jk / d q_i) / 2) qd_j qd_k
    g_i  = d V / d q_i

It grows fast with the number of joints (a 3-joint arm takes about a second);
it is meant for tests and for teaching, not for six joints.
"""

from __future__ import annotations

import sympy as sp

from app.robot import Robot
from app.symbolic.closed import ClosedForms
from app.symbolic.derive import Model, checked_joints, model_of
from app.symbolic.params import GRAVITY

Expr = sp.Expr


def _frames(model: Model) -> tuple[list[sp.Matrix], list[sp.Matrix]]:
    """R_i (3x3) and o_i (3x1) of every joint frame in the base frame, angle sums within groups."""
    R_group, o_prev, R_prev = sp.eye(3), sp.zeros(3, 1), sp.eye(3)
    rotations, origins = [], []
    for jg in model.geo:
        origin = R_prev * sp.Matrix(jg.origin)
        if jg.new_group:
            R_group = R_prev * sp.Matrix([[1, 0, 0], [0, jg.ca, -jg.sa], [0, jg.sa, jg.ca]])
        c, s = sp.cos(jg.angle), sp.sin(jg.angle)
        R = R_group * sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])
        o = o_prev + origin
        rotations.append(R)
        origins.append(o)
        R_prev, o_prev = R, o
    return rotations, origins


def _energies(model: Model) -> tuple[Expr, Expr]:
    """Kinetic and potential energy of the chain."""
    rotations, origins = _frames(model)
    K, V = sp.S.Zero, sp.S.Zero
    w = sp.zeros(3, 1)
    g = sp.Matrix(model.gravity)
    for i, (R, o, par) in enumerate(zip(rotations, origins, model.pars)):
        if not model.geo[i].prismatic:
            w = w + model.qd[i] * R[:, 2]
        v = sum((o.diff(q) * qd for q, qd in zip(model.q, model.qd)), sp.zeros(3, 1))
        MS, J = sp.Matrix(par.MS), sp.Matrix(par.J)
        wl = R.T * w
        K += par.m * (v.T * v)[0] / 2 + (v.T * w.cross(R * MS))[0] + (wl.T * J * wl)[0] / 2
        V -= (g.T * (par.m * o + R * MS))[0]
    return sp.expand(K), V


def lagrange_euler(robot: Robot, joints: int | None = None, parameters: str = "numeric", *, actuators: bool = False) -> ClosedForms:
    """M, c, g (and tau = M qdd + c + g) of the first ``joints`` joints by Lagrange-Euler.

    Same symbols and parameterization as app.symbolic.derive; every entry is
    expanded (no trigonometric simplification).
    """
    k = checked_joints(robot, joints, parameters)
    model = model_of(robot, k, parameters == "symbolic", actuators)
    K, V = _energies(model)
    M = sp.Matrix(k, k, lambda r, s: sp.expand(K.diff(model.qd[r]).diff(model.qd[s])))
    if model.armature is not None:
        M += sp.diag(*model.armature)
    c = [
        sp.expand(sum(((M[i, j].diff(model.q[l]) - M[j, l].diff(model.q[i]) / 2) * model.qd[j] * model.qd[l] for j in range(k) for l in range(k)), sp.S.Zero))
        for i in range(k)
    ]
    put = {GRAVITY: model.gravity_value}
    g = [sp.expand(V.diff(q)).xreplace(put) for q in model.q]
    tau = [sp.expand((M[i, :] * sp.Matrix(model.qdd))[0] + c[i] + g[i]) for i in range(k)]
    return ClosedForms(tau=tuple(tau), M=sp.ImmutableMatrix(M), c=tuple(c), g=tuple(g))
