"""Exact geometry of the joint frames and the angle-sum bookkeeping of parallel axes.

The chain's numbers come from floating-point conversions (``cos(pi/2)`` is
6e-17, a rotated zero is 1e-17).  Here they become exact where they should
be: an angle within 1e-9 rad of a multiple of 90 deg is that multiple (so
``cos alpha`` and ``sin alpha`` are the integers 0 and +-1 and a theta offset
is ``k pi/2``, which sympy folds into ``cos(q + pi/2) = -sin q``), a value
below ``1e-12`` times its scale is exactly 0, an integral value an Integer.

Parallel axes (the Piogram paper's ``sin(theta1 + theta2)`` built directly):
joint frame i is Rot_x(alpha_{i-1}) Trans_x(a_{i-1}) Rot_z(theta_i) Trans_z(d_i)
of frame i-1.  When alpha_{i-1} = 0 the two z axes are parallel and frame i
is frame i-1 turned about their common z.  A maximal run of such frames is a
*group*; each member's orientation is ``Rot_z(u_i)`` of the group's base
frame G, where the angle sum u_i = sum of (theta_j + q_j) over the group's
members up to i.  Vectors of a group are rotated between its frames by
``Rot_z(u_i - u_j)`` -- one angle sum, never a product of rotations.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sympy as sp

from app.chain import Chain

Expr = sp.Expr
ANGLE_TOL = 1e-9
ZERO_TOL = 1e-12


def exact(x: float, scale: float = 1.0) -> Expr:
    """``x`` as a sympy number: 0 below ``ZERO_TOL * scale``, Integer if integral, else Float."""
    x = float(x)
    if abs(x) <= ZERO_TOL * max(scale, 1.0):
        return sp.S.Zero
    if x == round(x) and abs(x) < 1e6:
        return sp.Integer(int(round(x)))
    return sp.Float(x)


def exact_angle(angle: float) -> Expr:
    """Angle [rad]: ``k*pi/2`` when within ANGLE_TOL of a multiple of 90 deg, else a Float."""
    quarter = round(float(angle) / (np.pi / 2))
    if abs(float(angle) - quarter * np.pi / 2) <= ANGLE_TOL:
        return sp.Rational(int(quarter), 2) * sp.pi
    return sp.Float(float(angle))


@dataclass(frozen=True)
class JointGeometry:
    """Joint frame i in frame i-1, exactly (Craig's form, see app.chain).

    ca, sa: cos/sin of alpha_{i-1}; a: a_{i-1} [m]; d: d_i [m] including a
    prismatic joint's variable; angle: u_i, the frame's angle about the group
    axis from the group's base frame (an angle sum of theta offsets and joint
    angles); new_group: alpha_{i-1} != 0 (or i is the first joint), i.e.
    frame i starts a new group whose base frame is Rot_x(alpha_{i-1}) of
    frame i-1.
    """

    prismatic: bool
    ca: Expr
    sa: Expr
    a: Expr
    d: Expr
    angle: Expr
    new_group: bool

    @property
    def origin(self) -> tuple[Expr, Expr, Expr]:
        """Origin of frame i in frame i-1: (a, -sin(alpha) d, cos(alpha) d) [m]."""
        return (self.a, -self.sa * self.d, self.ca * self.d)


def joint_geometry(chain: Chain, q: tuple[Expr, ...]) -> tuple[JointGeometry, ...]:
    """Exact frame geometry of the first ``len(q)`` joints of ``chain`` for joint variables ``q``."""
    scale = float(max(np.max(np.abs(chain.a)), np.max(np.abs(chain.d)), 1.0))
    out: list[JointGeometry] = []
    for i, qi in enumerate(q):
        alpha = exact_angle(chain.alpha[i])
        prismatic = bool(chain.prismatic[i])
        new_group = i == 0 or alpha != 0
        base = sp.S.Zero if new_group else out[-1].angle
        theta = exact_angle(chain.theta[i])
        d = exact(chain.d[i], scale)
        angle = base + theta + (sp.S.Zero if prismatic else qi)
        out.append(
            JointGeometry(
                prismatic=prismatic,
                ca=sp.cos(alpha),
                sa=sp.sin(alpha),
                a=exact(chain.a[i], scale),
                d=d + qi if prismatic else d,
                angle=angle,
                new_group=new_group,
            )
        )
    return tuple(out)
