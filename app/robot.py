"""The robot as data: frozen records for joints, links, motors and friction.

Everything here is in SI units (rad, m, kg, kg m^2) and in the frame
convention the robot file states.  Degrees exist only in the file loader and
at the user-facing edges.  The numeric algorithms do not read these records
directly; they use :class:`app.chain.Chain`, the one place where both DH
conventions are brought to a common form.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING, Literal

import numpy as np

if TYPE_CHECKING:
    from app.chain import Chain

JointType = Literal["R", "P"]
Convention = Literal["modified", "standard"]

DEFAULT_GRAVITY = (0.0, 0.0, -9.81)


@dataclass(frozen=True)
class Primitive:
    """One solid primitive of a link body, placed in the link frame.

    kind: "box" (size = (lx, ly, lz) [m]), "cylinder" (radius [m], from the
    point ``p0`` to ``p1`` [m]) or "sphere" (radius [m]); ``center`` [m] is the
    box or sphere centre; ``density`` [kg/m^3]; ``inner_radius`` [m] makes a
    cylinder a tube.  Frame: the link frame of the robot file's convention.
    """

    kind: Literal["box", "cylinder", "sphere"]
    density: float
    size: tuple[float, float, float] = (0.0, 0.0, 0.0)
    center: tuple[float, float, float] = (0.0, 0.0, 0.0)
    radius: float = 0.0
    inner_radius: float = 0.0
    p0: tuple[float, float, float] = (0.0, 0.0, 0.0)
    p1: tuple[float, float, float] = (0.0, 0.0, 0.0)
    color: tuple[int, int, int] | None = None


@dataclass(frozen=True, eq=False)
class Link:
    """Mass properties of the body a joint moves.

    mass [kg]; com (3,) [m] in the link frame; inertia (3, 3) [kg m^2] about
    the centre of mass, link-frame axes.  ``shape`` is the solid the app draws
    (and, where the file gave no mass properties, the source of them).
    """

    mass: float
    com: np.ndarray
    inertia: np.ndarray
    shape: tuple[Primitive, ...] = ()
    mass_from_shape: bool = False


@dataclass(frozen=True)
class Motor:
    """Drive of a joint, motor side: rotor inertia Jm [kg m^2], gear ratio G.

    The joint-side armature (reflected rotor inertia) is G^2 Jm.
    """

    inertia: float
    gear_ratio: float

    @property
    def armature(self) -> float:
        """Reflected rotor inertia G^2 Jm [kg m^2 or kg] on the joint side."""
        return self.gear_ratio**2 * self.inertia


@dataclass(frozen=True)
class Friction:
    """Friction parameters, as the robot file gives them (for the friction issue).

    viscous B [N m s/rad]; coulomb (Tc+, Tc-) [N m]; side "motor" or "joint"
    says where they act (motor-side values reflect through the gear ratio).
    """

    viscous: float = 0.0
    coulomb: tuple[float, float] = (0.0, 0.0)
    side: Literal["motor", "joint"] = "joint"


@dataclass(frozen=True)
class Joint:
    """One DH row and the link it moves.

    type: "R" revolute or "P" prismatic.  alpha [rad], a [m], d [m], theta
    [rad] are the DH parameters in the robot's convention; the joint variable
    q adds to theta (R) or d (P).  limits (lo, hi) [rad | m].
    """

    type: JointType
    alpha: float
    a: float
    d: float
    theta: float
    limits: tuple[float, float]
    link: Link
    motor: Motor | None = None
    friction: Friction | None = None
    name: str = ""

    @property
    def is_prismatic(self) -> bool:
        return self.type == "P"

    @property
    def unit(self) -> str:
        """Display unit of the joint value: "deg" (R) or "m" (P)."""
        return "m" if self.is_prismatic else "deg"


@dataclass(frozen=True)
class Classification:
    """Place of a robot in the two-letter-code library (``arms.md``)."""

    code: str = ""
    family: str = ""
    status: str = ""
    note: str = ""


@dataclass(frozen=True, eq=False)
class Robot:
    """A serial robot: DH rows, mass properties, poses and provenance.

    gravity (3,) [m/s^2] in the base frame; T_flange_tool (4, 4): the tool
    frame in the last link frame; poses: name -> (n,) joint values [rad | m].
    """

    name: str
    title: str
    convention: Convention
    joints: tuple[Joint, ...]
    gravity: np.ndarray = field(default_factory=lambda: np.array(DEFAULT_GRAVITY))
    T_flange_tool: np.ndarray = field(default_factory=lambda: np.eye(4))
    poses: dict[str, np.ndarray] = field(default_factory=dict)
    classification: Classification = field(default_factory=Classification)
    source: str = ""
    description: str = ""
    path: str = ""

    @property
    def n(self) -> int:
        """Number of joints (degrees of freedom)."""
        return len(self.joints)

    @property
    def joint_types(self) -> str:
        """Joint types as a string, e.g. "RRPRRR"."""
        return "".join(j.type for j in self.joints)

    @property
    def lower(self) -> np.ndarray:
        """(n,) lower joint limits [rad | m]."""
        return np.array([j.limits[0] for j in self.joints])

    @property
    def upper(self) -> np.ndarray:
        """(n,) upper joint limits [rad | m]."""
        return np.array([j.limits[1] for j in self.joints])

    @cached_property
    def chain(self) -> "Chain":
        """The canonical (modified-DH, joint-frame) form used by the algorithms."""
        from app.chain import chain_of

        return chain_of(self)

    def pose(self, name: str) -> np.ndarray:
        """Named pose (n,) [rad | m]; "zero" is always available."""
        if name in self.poses:
            return self.poses[name].copy()
        if name == "zero":
            return np.zeros(self.n)
        raise KeyError(f"robot {self.name!r} has no pose {name!r} (has: {', '.join(self.poses) or 'none'})")
