"""Vectors of a parallel-axis group, kept as angle-tagged planar parts (see app.symbolic.trig).

A :class:`GroupVector` is the physical vector

    v = sum_a Rot_z(a) (x_a, y_a, 0) + (0, 0, z)     in the group's base frame G,

one planar part per angle tag ``a`` (the angle of the frame whose axes the
part was computed in) and one common z part, which every frame of the group
shares.  Reading its components in the group frame of angle u is
``v.at(u)``: each part turns by the single angle sum ``u - a``, so the
closed forms contain ``cos(q2 + q3)`` instead of ``cos q2 cos q3 - sin q2
sin q3``.  Cross products with the common axis act part by part and never
need a rotation.  ``trig(angle) -> (cos, sin)`` lets the caller share the
trigonometric calls (the program builder binds each to one temporary).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import sympy as sp

Expr = sp.Expr
Vec3 = tuple[Expr, Expr, Expr]
Mat3 = tuple[Vec3, Vec3, Vec3]  # rows
Trig = Callable[[Expr], tuple[Expr, Expr]]


def plain_trig(angle: Expr) -> tuple[Expr, Expr]:
    """(cos, sin) of ``angle`` as sympy expressions."""
    return sp.cos(angle), sp.sin(angle)


@dataclass(frozen=True)
class GroupVector:
    """sum over tags a of Rot_z(a) (x_a, y_a, 0), plus (0, 0, z); components in the group base frame."""

    parts: dict[Expr, tuple[Expr, Expr]] = field(default_factory=dict)
    z: Expr = sp.S.Zero

    @staticmethod
    def local(v: Vec3, angle: Expr) -> GroupVector:
        """The vector whose components in the group frame of angle ``angle`` are ``v``."""
        parts = {} if v[0] == 0 and v[1] == 0 else {angle: (v[0], v[1])}
        return GroupVector(parts, v[2])

    @staticmethod
    def along_z(s: Expr) -> GroupVector:
        """s * z (the common axis)."""
        return GroupVector({}, s)

    def __add__(self, other: GroupVector) -> GroupVector:
        parts = dict(self.parts)
        for angle, (x, y) in other.parts.items():
            if angle in parts:
                px, py = parts[angle]
                parts[angle] = (px + x, py + y)
            else:
                parts[angle] = (x, y)
        return GroupVector(parts, self.z + other.z)

    def cross_z(self, s: Expr) -> GroupVector:
        """self x (s z): (x, y, z) x (0, 0, s) = (s y, -s x, 0), part by part (rotation-invariant)."""
        parts = {a: (s * y, -s * x) for a, (x, y) in self.parts.items() if s != 0}
        return GroupVector(parts, sp.S.Zero)

    def scaled(self, s: Expr) -> GroupVector:
        """s * self."""
        if s == 0:
            return GroupVector()
        return GroupVector({a: (s * x, s * y) for a, (x, y) in self.parts.items()}, s * self.z)

    def at(self, angle: Expr, trig: Trig = plain_trig) -> Vec3:
        """Components in the group frame of angle ``angle``: sum_a Rot_z(angle - a)^T (x_a, y_a)."""
        x, y = sp.S.Zero, sp.S.Zero
        for a, (px, py) in self.parts.items():
            c, s = trig(angle - a)
            x += c * px + s * py
            y += c * py - s * px
        return (x, y, self.z)


def cross_local(p: Vec3, angle: Expr, v: GroupVector, trig: Trig = plain_trig) -> GroupVector:
    """p x v for p given in the group frame of ``angle``, formed part by part in each part's own frame.

    A part of angle a gets (Rot_z(a - angle)^T p) x (x_a, y_a, 0), tagged a, so
    no product of two rotations appears; the common z part gives p x (0, 0, z).
    """
    out = GroupVector.local((p[1] * v.z, -p[0] * v.z, sp.S.Zero), angle)
    for a, (x, y) in v.parts.items():
        pa = GroupVector.local(p, angle).at(a, trig)
        out = out + GroupVector.local(cross(pa, (x, y, sp.S.Zero)), a)
    return out


def rot_x_t(v: Vec3, ca: Expr, sa: Expr) -> Vec3:
    """Rot_x(alpha)^T v, with ca, sa = cos, sin alpha (exact 0/+-1 for multiples of 90 deg)."""
    return (v[0], ca * v[1] + sa * v[2], -sa * v[1] + ca * v[2])


def rot_x(v: Vec3, ca: Expr, sa: Expr) -> Vec3:
    """Rot_x(alpha) v."""
    return (v[0], ca * v[1] - sa * v[2], sa * v[1] + ca * v[2])


def cross(a: Vec3, b: Vec3) -> Vec3:
    """a x b for 3-tuples of expressions."""
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def mat_vec(A: Mat3, v: Vec3) -> Vec3:
    """A v for a 3x3 matrix given as rows."""
    return tuple(row[0] * v[0] + row[1] * v[1] + row[2] * v[2] for row in A)  # type: ignore[return-value]
