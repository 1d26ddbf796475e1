"""Inertial parameters of the symbolic model: the barycentric (Khalil) parameterization.

For link i, in joint frame i (app.chain), the recursion uses

    m_i                         mass [kg]
    MX_i, MY_i, MZ_i = m_i c_i  first moments of mass [kg m], c_i the COM
    XX_i, XY_i, XZ_i,           inertia about the *origin of joint frame i*
    YY_i, YZ_i, ZZ_i            [kg m^2]: J_i = I_ci + m_i (|c_i|^2 E - c_i c_i^T)
    Ia_i                        actuator (armature) inertia G^2 Jm (eqs. 19-20)
    g                           gravity magnitude [m/s^2] along the robot's gravity direction

These enter the equations linearly (the form used for identification and the
one with the fewest operations: SymPyBotics, Khalil & Kleinfinger).  With
``parameters="numeric"`` the same quantities are numbers computed from the
robot file; :func:`link_frame_substitution` maps the symbols back to the
file's own mass, COM and inertia-about-COM entries (m_i, cx_i.., Ixx_i..) for
teaching and for comparing with printed equations.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sympy as sp

from app.chain import Chain
from app.robot import Robot
from app.symbolic.trig import exact, exact_angle
from app.symbolic.vectors import Mat3, Vec3

Expr = sp.Expr
INERTIA_NAMES = ("XX", "XY", "XZ", "YY", "YZ", "ZZ")
GRAVITY = sp.Symbol("g", positive=True)


@dataclass(frozen=True)
class LinkParameters:
    """One link's parameters as the recursion uses them: m, MS = m c (3,), J about the frame origin (3x3 rows)."""

    m: Expr
    MS: Vec3
    J: Mat3

    @property
    def symbols(self) -> tuple[sp.Symbol, ...]:
        """The free symbols, in the order m, MX, MY, MZ, XX, XY, XZ, YY, YZ, ZZ (symbolic mode)."""
        J = self.J
        return (self.m, *self.MS, J[0][0], J[0][1], J[0][2], J[1][1], J[1][2], J[2][2])  # type: ignore[return-value]


def symbolic_link(i: int) -> LinkParameters:
    """Barycentric symbols of link ``i`` (1-based): m_i, MX_i.., XX_i.."""
    XX, XY, XZ, YY, YZ, ZZ = sp.symbols(" ".join(f"{n}_{i}" for n in INERTIA_NAMES), real=True)
    MS = sp.symbols(f"MX_{i} MY_{i} MZ_{i}", real=True)
    return LinkParameters(sp.Symbol(f"m_{i}", nonnegative=True), MS, ((XX, XY, XZ), (XY, YY, YZ), (XZ, YZ, ZZ)))


def numeric_link(chain: Chain, i: int) -> LinkParameters:
    """Barycentric values of link ``i`` (0-based) from the chain, exact zeros kept exact."""
    m, c, I = float(chain.mass[i]), chain.com[i], chain.inertia[i]
    J = I + m * (np.dot(c, c) * np.eye(3) - np.outer(c, c))
    scale_j = float(max(np.max(np.abs(J)), 1e-300))
    J_ = tuple(tuple(exact(J[r, k], scale_j) for k in range(3)) for r in range(3))
    MS = tuple(exact(m * c[k], max(m * np.max(np.abs(c)), 1e-300)) for k in range(3))
    return LinkParameters(exact(m), MS, J_)  # type: ignore[arg-type]


def actuator_symbol(i: int) -> sp.Symbol:
    """Ia_i (1-based): the reflected rotor inertia G^2 Jm of joint i."""
    return sp.Symbol(f"Ia_{i}", nonnegative=True)


def gravity_direction(chain: Chain) -> Vec3:
    """Unit gravity direction in the base frame, exact where the file's components are 0 or +-1 (zero if no gravity)."""
    g = np.asarray(chain.gravity, dtype=float)
    norm = float(np.linalg.norm(g))
    if norm == 0.0:
        return (sp.S.Zero, sp.S.Zero, sp.S.Zero)
    return tuple(exact(x / norm) for x in g)  # type: ignore[return-value]


def numeric_values(chain: Chain, k: int, actuators: bool) -> dict[sp.Symbol, float]:
    """Values from the robot file for every symbol of the symbolic model of the first ``k`` joints."""
    values: dict[sp.Symbol, float] = {GRAVITY: float(np.linalg.norm(chain.gravity))}
    for i in range(k):
        for sym, val in zip(symbolic_link(i + 1).symbols, numeric_link(chain, i).symbols):
            values[sym] = float(val)
        if actuators:
            values[actuator_symbol(i + 1)] = float(chain.armature[i])
    return values


def link_frame_symbols(i: int) -> tuple[sp.Symbol, Vec3, Mat3]:
    """The file's own parameters of link ``i`` (1-based): m_i, (cx_i, cy_i, cz_i), inertia about the COM (Ixx_i..)."""
    c = sp.symbols(f"cx_{i} cy_{i} cz_{i}", real=True)
    xx, xy, xz, yy, yz, zz = sp.symbols(" ".join(f"I{n.lower()}_{i}" for n in INERTIA_NAMES), real=True)
    return sp.Symbol(f"m_{i}", nonnegative=True), c, ((xx, xy, xz), (xy, yy, yz), (xz, yz, zz))


def link_frame_substitution(robot: Robot, k: int | None = None) -> dict[sp.Symbol, Expr]:
    """Barycentric symbol -> expression in the file's link-frame parameters (link_frame_symbols).

    The file gives c and I_c in its link frame L; joint frame i differs by
    T_joint_link = Trans_x(a_i) Rot_x(alpha_i) for a standard (distal) file,
    the identity for a modified one.  Then c_J = R c + t, I_J = R I_c R^T and
    MS = m c_J, J = I_J + m (|c_J|^2 E - c_J c_J^T), with the rotation exact.
    """
    out: dict[sp.Symbol, Expr] = {}
    k = robot.n if k is None else k
    for i in range(k):
        m, c, Ic = link_frame_symbols(i + 1)
        R, t = _joint_link(robot, i)
        cJ = R * sp.Matrix(c) + t
        IJ = R * sp.Matrix(Ic) * R.T
        J = IJ + m * ((cJ.T * cJ)[0] * sp.eye(3) - cJ * cJ.T)
        for sym, val in zip(symbolic_link(i + 1).symbols, (m, *(m * cJ), J[0, 0], J[0, 1], J[0, 2], J[1, 1], J[1, 2], J[2, 2])):
            out[sym] = sp.expand(val)
    return out


def _joint_link(robot: Robot, i: int) -> tuple[sp.Matrix, sp.Matrix]:
    """Exact rotation and translation of the file's link frame i in joint frame i."""
    if robot.convention != "standard":
        return sp.eye(3), sp.zeros(3, 1)
    joint = robot.joints[i]
    alpha = exact_angle(joint.alpha)
    ca, sa = sp.cos(alpha), sp.sin(alpha)
    return sp.Matrix([[1, 0, 0], [0, ca, -sa], [0, sa, ca]]), sp.Matrix([exact(joint.a), 0, 0])
