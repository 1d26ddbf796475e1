"""Symbolic recursive Newton-Euler in joint frames (Craig; Khalil's barycentric form).

The same recursion as app.dynamics.newton_euler, link by link in local
frames, written once for two uses:

* **program** (``Mode(let=Builder.let, trig=Builder.trig, eager=True)``):
  every vector is brought into each new frame at once and every nonzero
  component becomes a temporary -- the operation-minimal straight-line code
  (zeros vanish as they arise: sympy folds ``0*x`` and ``1*x``, the axis is
  exactly ``z = (0, 0, 1)``, ``cos/sin alpha`` are exact 0/+-1).
* **closed form** (``Mode()``): no temporaries, vectors stay angle-tagged
  within a parallel-axis group (app.symbolic.vectors), so expanding the
  result gives ``cos(q2 + q3)`` directly, as the Piogram method does.

Recursion (frame i, parent i-1; R = R_{i-1,i}, p_i its origin; z = e_z):

    w_i   = R^T w_{i-1} + qd_i z                                  (R)
    wd_i  = R^T wd_{i-1} + (R^T w_{i-1}) x qd_i z + qdd_i z        (R)
    vd_i  = R^T (vd_{i-1} + U_{i-1} p_i) [+ 2 w_i x qd_i z + qdd_i z (P)]
    U_i   = skew(wd_i) + skew(w_i)^2,        vd_0 = -g
    F_i   = m_i vd_i + U_i MS_i
    N_i   = J_i wd_i + w_i x (J_i w_i) + MS_i x vd_i
    f_i   = F_i + R_{i,i+1} f_{i+1}
    n_i   = N_i + R_{i,i+1} n_{i+1} + p_{i+1} x (R_{i,i+1} f_{i+1})
    tau_i = n_i . z (R) | f_i . z (P)   [+ Ia_i qdd_i with actuators]

with MS = m c and J the inertia about the frame origin (app.symbolic.params).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import sympy as sp

from app.symbolic.params import LinkParameters
from app.symbolic.trig import JointGeometry
from app.symbolic.vectors import GroupVector, Mat3, Trig, Vec3, cross, cross_local, mat_vec, plain_trig, rot_x, rot_x_t

Expr = sp.Expr


def _identity(expr: Expr) -> Expr:
    return expr


@dataclass(frozen=True)
class Mode:
    """How the recursion forms expressions: ``let`` names an intermediate, ``trig`` gives (cos, sin)."""

    let: Callable[[Expr], Expr] = _identity
    trig: Trig = plain_trig
    eager: bool = False

    def vec(self, v: Sequence[Expr]) -> Vec3:
        return tuple(self.let(x) for x in v)  # type: ignore[return-value]

    def settle(self, v: GroupVector, angle: Expr) -> GroupVector:
        """In program mode, bring ``v`` into the frame of ``angle`` now and name its components."""
        return GroupVector.local(self.vec(v.at(angle, self.trig)), angle) if self.eager else v


@dataclass(frozen=True)
class Motion:
    """Joint values the recursion sees (symbols, or 0 where a term is not wanted)."""

    q: tuple[Expr, ...]
    qd: tuple[Expr, ...]
    qdd: tuple[Expr, ...]
    gravity: Vec3  # base-frame gravitational acceleration g (vd_0 = -g)


def _skew_square_plus(mode: Mode, w: Vec3, wd: Vec3) -> Mat3:
    """U = skew(wd) + skew(w)^2 (Khalil), entries named."""
    let = mode.let
    wx2, wy2, wz2 = let(w[0] * w[0]), let(w[1] * w[1]), let(w[2] * w[2])
    wxy, wxz, wyz = let(w[0] * w[1]), let(w[0] * w[2]), let(w[1] * w[2])
    return (
        (let(-wy2 - wz2), let(wxy - wd[2]), let(wxz + wd[1])),
        (let(wxy + wd[2]), let(-wx2 - wz2), let(wyz - wd[0])),
        (let(wxz - wd[1]), let(wyz + wd[0]), let(-wx2 - wy2)),
    )


def _dynamics(mode: Mode, w: Vec3, wd: Vec3, U: Mat3, vd: GroupVector, par: LinkParameters, angle: Expr) -> tuple[GroupVector, GroupVector]:
    """F = m vd + U MS and N = J wd + w x (J w) + MS x vd (w, wd, U local; vd angle-tagged, see cross_local)."""
    F = vd.scaled(par.m) + GroupVector.local(mat_vec(U, par.MS), angle)
    Jw = mode.vec(mat_vec(par.J, w))
    Jwd, wJw = mat_vec(par.J, wd), cross(w, Jw)
    N = GroupVector.local(tuple(Jwd[k] + wJw[k] for k in range(3)), angle) + cross_local(par.MS, angle, vd, mode.trig)
    return mode.settle(F, angle), mode.settle(N, angle)


def _forward(
    mode: Mode, geo: Sequence[JointGeometry], motion: Motion, pars: Sequence[LinkParameters], tick: Callable[[str], None]
) -> list[tuple[GroupVector, GroupVector]]:
    """Outward pass: w, wd, vd (angle-tagged) link by link; returns each link's (F, N)."""
    w = wd = GroupVector()
    vd = GroupVector.local(tuple(-x for x in motion.gravity), sp.S.Zero)  # type: ignore[arg-type]
    prev_angle, U = sp.S.Zero, ((sp.S.Zero,) * 3,) * 3
    forces = []
    for i, jg in enumerate(geo):
        vd = vd + GroupVector.local(mode.vec(mat_vec(U, jg.origin)), prev_angle)
        if jg.new_group:
            w, wd, vd = (_enter(mode, v, prev_angle, jg) for v in (w, wd, vd))
        w_in = mode.settle(w, jg.angle)
        if jg.prismatic:
            w = w_in
            vd = vd + w_in.cross_z(2 * motion.qd[i]) + GroupVector.along_z(motion.qdd[i])
        else:
            w = w_in + GroupVector.along_z(motion.qd[i])
            wd = wd + w_in.cross_z(motion.qd[i]) + GroupVector.along_z(motion.qdd[i])
        w, wd, vd = (mode.settle(v, jg.angle) for v in (w, wd, vd))
        w_loc, wd_loc = (mode.vec(v.at(jg.angle, mode.trig)) for v in (w, wd))
        U = _skew_square_plus(mode, w_loc, wd_loc)
        forces.append(_dynamics(mode, w_loc, wd_loc, U, vd, pars[i], jg.angle))
        prev_angle = jg.angle
        tick(f"link {i + 1}: velocities, accelerations and inertial forces")
    return forces


def _enter(mode: Mode, v: GroupVector, prev_angle: Expr, jg: JointGeometry) -> GroupVector:
    """A vector of frame i-1's group in the base frame of frame i's new group: Rot_x(alpha_{i-1})^T v."""
    return GroupVector.local(mode.vec(rot_x_t(v.at(prev_angle, mode.trig), jg.ca, jg.sa)), sp.S.Zero)


def _backward(mode: Mode, geo: Sequence[JointGeometry], forces: list[tuple[GroupVector, GroupVector]], tick: Callable[[str], None]) -> list[Expr]:
    """Inward pass: f_i, n_i (angle-tagged) and the joint torques/forces tau_i."""
    tau: list[Expr] = [sp.S.Zero] * len(geo)
    f = n = None
    for i in reversed(range(len(geo))):
        angle, (F, N) = geo[i].angle, forces[i]
        if f is None or n is None:
            f, n = F, N
        else:
            child = geo[i + 1]
            if child.new_group:
                f_c = GroupVector.local(mode.vec(rot_x(f.at(sp.S.Zero, mode.trig), child.ca, child.sa)), angle)
                n_c = GroupVector.local(mode.vec(rot_x(n.at(sp.S.Zero, mode.trig), child.ca, child.sa)), angle)
            else:
                f_c, n_c = mode.settle(f, angle), mode.settle(n, angle)
            f = mode.settle(F + f_c, angle)
            n = mode.settle(N + n_c + cross_local(child.origin, angle, f_c, mode.trig), angle)
        tau[i] = f.z if geo[i].prismatic else n.z
        tick(f"link {i + 1}: joint force and moment")
    return tau


def newton_euler(
    mode: Mode,
    geo: Sequence[JointGeometry],
    motion: Motion,
    pars: Sequence[LinkParameters],
    armature: Sequence[Expr] | None = None,
    tick: Callable[[str], None] = lambda _: None,
) -> list[Expr]:
    """tau (n,) of the chain ``geo`` with link parameters ``pars``; ``armature`` adds Ia_i qdd_i (eqs. 19-20)."""
    tau = _backward(mode, geo, _forward(mode, geo, motion, pars, tick), tick)
    if armature is not None:
        tau = [t + ia * qdd for t, ia, qdd in zip(tau, armature, motion.qdd)]
    return tau
