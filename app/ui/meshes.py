"""The solid 3D geometry the web app draws for a robot, as trimesh meshes.

Every visual is attached to one frame: link 0 is the fixed base (the world
frame), link i = 1..n moves with link frame i of the robot file's convention
(``app.kinematics.link_frames(robot, q)[i]``); vertices are in metres in that
frame, so animating the robot only moves frames, never vertices.

Links with a ``shape`` are drawn as exactly their primitives (the solids their
mass properties come from).  Links without one get a default solid built
from the DH geometry, in joint frames (``robot.chain``), then mapped to the
file's link frame by ``inv(T_joint_link[i])``:

- revolute joint i: a cylindrical housing around its axis (z of joint frame i);
- prismatic joint i: a ram (link i) reaching back along -z from the joint
  frame's origin by the stroke plus a margin, and a sleeve (link i-1, or the
  base for i = 1) around the ram's path over the whole stroke;
- a body from joint frame i to the next joint (Craig's path: a beam along x_i
  by a_i, then a rod along the next axis by d_{i+1}); for a prismatic next
  joint the rod stops at the nearest point of that joint's sleeve;
- the last link carries a two-finger gripper whose fingertips reach the tool
  frame (moved forward if the tool frame lies inside the last housings), on a
  body from the last joint frame's origin to the gripper's back.

The base is a pedestal plate whose top is the z = 0 plane of the base frame,
a column along the same DH path up to joint 1 (up to link 1's own shape, or
none if that shape reaches down to the plate) and, for a prismatic joint 1,
its guide sleeve.
Sizes scale with the robot's reach.  The meshes are sent to every browser:
the default solids of a 6-axis arm stay under a few thousand faces.
"""

from __future__ import annotations

import dataclasses

from dataclasses import dataclass

import numpy as np
import trimesh

from app.chain import Chain
from app.geometry import primitive_mesh, shape_mesh
from app.kinematics import link_frames
from app.robot import Primitive, Robot
from app.transforms import trans
from app.ui.palette import BASE_RGB, LINK_RGB

__all__ = ["LinkVisual", "com_markers", "link_color", "robot_visuals"]

BASE_COLOR = BASE_RGB
TOOL_COLOR = (92, 96, 104)
RADIUS_PER_REACH = 0.045
MIN_REACH = 0.2  # [m]: robots smaller than this are drawn as if this large
TAPER = 0.45  # the last link's radius is (1 - TAPER) of the first's
EPS = 1e-9  # [m]: segments shorter than this are skipped


@dataclass(frozen=True, eq=False)
class LinkVisual:
    """One coloured solid of a robot.

    link: 0 = fixed base (world frame), i = 1..n moves with link i; mesh:
    vertices [m] in that link's frame of the file's convention
    (``link_frames(robot, q)[link]``); color: RGB 0..255; name: unique in the
    robot, e.g. "base", "link3", "link3/sleeve".
    """

    link: int
    mesh: trimesh.Trimesh
    color: tuple[int, int, int]
    name: str


def link_color(i: int) -> tuple[int, int, int]:
    """RGB colour of link i: dark grey for the base (i = 0), then the plots' colour of joint i, cycled."""
    return BASE_COLOR if i == 0 else LINK_RGB[(i - 1) % len(LINK_RGB)]


def com_markers(robot: Robot) -> list[tuple[int, np.ndarray]]:
    """(link index 1..n, COM (3,) [m] in that link's file frame) for every link with mass > 0."""
    return [(i + 1, np.asarray(j.link.com, dtype=float).copy()) for i, j in enumerate(robot.joints) if j.link.mass > 0.0]


def robot_visuals(robot: Robot, per_link_colors: bool = False) -> list[LinkVisual]:
    """All solids of ``robot``: the base first, then links 1..n (see the module docstring).

    per_link_colors: every solid of link i in :func:`link_color` (i), the
    colour of joint i's traces in the plots, instead of the file's colours.
    """
    visuals = _visuals(robot)
    if per_link_colors:
        visuals = [dataclasses.replace(v, color=link_color(v.link)) for v in visuals]
    return visuals


def _visuals(robot: Robot) -> list[LinkVisual]:
    layout = _Layout.of(robot)
    visuals = _base_visuals(robot, layout)
    for k, joint in enumerate(robot.joints):
        if joint.link.shape:
            visuals += _shape_visuals(k + 1, joint.link.shape)
            continue
        to_file = np.linalg.inv(robot.chain.T_joint_link[k])
        for name, mesh, color in _default_parts(layout, k):
            mesh.apply_transform(to_file)
            visuals.append(LinkVisual(k + 1, mesh, color, name))
    return visuals


@dataclass(frozen=True)
class _Ram:
    """The sliding part of a prismatic link along its axis, in its joint frame.

    z0 < z1 [m]: its extent along z; radius [m]: what a sleeve must clear.
    """

    z0: float
    z1: float
    radius: float


@dataclass(frozen=True, eq=False)
class _Layout:
    """What the default solids are sized from: the chain, joint limits, link radii and rams.

    chain: the robot's joint-frame chain; lower, upper (n,) joint limits
    [rad | m]; radii (n,) body radius [m] of each link, RADIUS_PER_REACH of
    the reach, tapering towards the tool; rams: joint index (0-based) ->
    ram of each prismatic joint.
    """

    chain: Chain
    lower: np.ndarray
    upper: np.ndarray
    radii: np.ndarray
    rams: dict[int, _Ram]

    @staticmethod
    def of(robot: Robot) -> "_Layout":
        """Layout of ``robot``; reach = sum |a_i| + sum |d_i| (max |d_i + q_i| over a stroke) + |tool offset|."""
        chain = robot.chain
        extent = np.abs(chain.d)
        for k in np.flatnonzero(chain.prismatic):
            extent[k] = max(abs(chain.d[k] + q) for q in (0.0, robot.lower[k], robot.upper[k]))
        reach = np.sum(np.abs(chain.a)) + np.sum(extent) + np.linalg.norm(chain.T_last_tool[:3, 3])
        taper = 1.0 - TAPER * np.arange(chain.n) / max(chain.n - 1, 1)
        radii = RADIUS_PER_REACH * max(float(reach), MIN_REACH) * taper
        rams = {int(k): _ram(robot, int(k), radii[k]) for k in np.flatnonzero(chain.prismatic)}
        return _Layout(chain=chain, lower=robot.lower, upper=robot.upper, radii=radii, rams=rams)

    def wrist_clearance(self) -> float:
        """Radius [m] of the housings around the last joint's origin: 1.3 r_j over the revolute joints j there.

        Those are the last joint and the joints before it whose origins
        coincide with its origin at q = 0 (an Euler wrist's three joints).
        """
        T = np.eye(4)
        origins = []
        for T_parent in self.chain.T_parent_joint:
            T = T @ T_parent
            origins.append(T[:3, 3])
        near = np.linalg.norm(np.array(origins) - origins[-1], axis=1) < EPS
        rev = near & ~self.chain.prismatic
        return max((self.housing(int(j))[0] for j in np.flatnonzero(rev)), default=float(self.radii[-1]))

    @property
    def column_radius(self) -> float:
        """Radius [m] of the base column: a little more than link 1's."""
        return 1.15 * float(self.radii[0])

    def housing(self, k: int) -> tuple[float, float]:
        """Radius and half-length [m] of revolute joint k's housing (0-based), sized to take the previous link's body."""
        r = max(self.column_radius if k == 0 else float(self.radii[k - 1]), float(self.radii[k]))
        return 1.3 * r, 1.15 * r

    def sleeve_span(self, k: int) -> tuple[float, float]:
        """(s0, s1) [m] along prismatic joint k's axis from its q = 0 origin: where its ram is at the lower limit.

        The ram spans [q + z0, q + z1], so the sleeve holds it over the whole
        stroke when z1 - z0 exceeds the stroke (the default ram: by a margin).
        """
        ram, lo = self.rams[k], float(self.lower[k])
        return lo + ram.z0, lo + ram.z1


def _ram(robot: Robot, k: int, r: float) -> _Ram:
    """Ram of prismatic joint k (0-based): the default (stroke + 2 r long, radius 0.7 r) or the link's own.

    A shaped link's ram is its cylinders coaxial with the joint axis; it ends
    where the link's other solids begin (nearest the origin from behind).
    """
    joint = robot.joints[k]
    stroke = joint.limits[1] - joint.limits[0]
    default = _Ram(-(stroke + 2.0 * r), 0.0, 0.7 * r)
    T = robot.chain.T_joint_link[k]
    coaxial, others = [], []
    for prim in joint.link.shape:
        if prim.kind == "cylinder":
            ends = (T[:3, :3] @ np.array([prim.p0, prim.p1]).T).T + T[:3, 3]
            if np.all(np.hypot(ends[:, 0], ends[:, 1]) < 1e-6):
                coaxial.append((ends[:, 2].min(), ends[:, 2].max(), prim.radius))
                continue
        mesh = primitive_mesh(prim)
        others.append(float((mesh.vertices @ T[:3, :3].T + T[:3, 3])[:, 2].min()))
    if not coaxial:
        return default
    z0, z1 = min(c[0] for c in coaxial), max(c[1] for c in coaxial)
    front = min([z for z in others if z > z0], default=z1)
    return _Ram(z0, min(z1, front), max(c[2] for c in coaxial))


def _shape_visuals(i: int, shape: tuple[Primitive, ...]) -> list[LinkVisual]:
    """Link i's own primitives, each in its colour (or the link's)."""
    return [
        LinkVisual(i, primitive_mesh(p), p.color if p.color is not None else link_color(i), f"link{i}/{p.kind}{k + 1}")
        for k, p in enumerate(shape)
    ]


Part = tuple[str, trimesh.Trimesh, tuple[int, int, int]]


def _default_parts(layout: _Layout, k: int) -> list[Part]:
    """Default solids of link k + 1 in joint frame k: housing or ram, body, sleeve of the next joint, gripper."""
    chain, i, r, color = layout.chain, k + 1, layout.radii[k], link_color(k + 1)
    parts: list[Part] = []
    if chain.prismatic[k]:
        ram = layout.rams[k]
        parts.append((f"link{i}/ram", _rod(np.array([0.0, 0.0, ram.z0]), np.array([0.0, 0.0, ram.z1]), ram.radius), color))
    else:
        parts.append((f"link{i}/housing", _housing(*layout.housing(k)), color))
    if k + 1 < chain.n:
        body = _body(*_approach(layout, k + 1), r)
        if chain.prismatic[k + 1]:
            parts.append((f"link{i}/sleeve", _sleeve(layout, k + 1), color))
    else:
        gripper, back = _gripper(chain.T_last_tool, r, layout.wrist_clearance())
        body = _body(np.array([back[0], back[1], 0.0]), back, r)
        parts.append((f"link{i}/gripper", gripper, TOOL_COLOR))
    if body is not None:
        parts.append((f"link{i}", body, color))
    return parts


def _base_visuals(robot: Robot, layout: _Layout) -> list[LinkVisual]:
    """Pedestal plate (top at z = 0), column to joint 1 (or to link 1's own shape), guide of a prismatic joint 1."""
    r = layout.column_radius
    p1, p2 = _approach(layout, 0)
    plate_radius = max(3.0 * r, float(np.hypot(p2[0], p2[1])) + 2.0 * r)
    plate = primitive_mesh(Primitive("cylinder", 0.0, radius=plate_radius, p0=(0.0, 0.0, -0.6 * r), p1=(0.0, 0.0, 0.0)))
    visuals = [LinkVisual(0, plate, BASE_COLOR, "base")]
    end = _column_end(robot, p1, p2, r)
    column = None if end is None else _body(p1, end, r)
    if column is not None:
        visuals.append(LinkVisual(0, column, BASE_COLOR, "base/column"))
    if layout.chain.prismatic[0]:
        visuals.append(LinkVisual(0, _sleeve(layout, 0), BASE_COLOR, "base/guide"))
    return visuals


def _column_end(robot: Robot, p1: np.ndarray, p2: np.ndarray, r: float) -> np.ndarray | None:
    """End (3,) [m] of the base column p1 -> p2 (base frame), given link 1's own shape at q = 0 (clipped).

    None if that shape comes down to the plate (it has its own column); for
    a vertical column under a revolute joint 1, the column stops 0.5 r [m]
    inside the lowest part of the shape within 2 r of its axis, so it does
    not run through link 1's solids; otherwise p2.
    """
    shape = robot.joints[0].link.shape
    if not shape:
        return p2
    T = link_frames(robot, np.clip(np.zeros(robot.n), robot.lower, robot.upper))[1]
    v = shape_mesh(shape).vertices @ T[:3, :3].T + T[:3, 3]
    if v[:, 2].min() <= 0.05 * r:
        return None
    over = v[np.hypot(v[:, 0], v[:, 1]) <= 2.0 * r, 2]
    vertical = np.linalg.norm(p1) <= EPS and np.linalg.norm(p2[:2]) <= EPS and p2[2] > 0.0
    if robot.chain.prismatic[0] or not vertical or over.size == 0:
        return p2
    return np.array([0.0, 0.0, min(float(p2[2]), float(over.min()) + 0.5 * r)])


def _approach(layout: _Layout, k: int) -> tuple[np.ndarray, np.ndarray]:
    """Corner P1 and end P2 (3,) [m] of the path 0 -> P1 -> P2 from the previous frame to joint k (0-based).

    Frame: joint frame k - 1, or the base frame for k = 0.  P1 = (a_{k-1}, 0, 0)
    (along x), P2 = the joint's origin at q = 0 (along its axis z_k); for a
    prismatic joint, the point of its sleeve nearest to P1.
    """
    chain = layout.chain
    T = chain.T_parent_joint[k]
    p1 = np.array([chain.a[k], 0.0, 0.0])
    if not chain.prismatic[k]:
        return p1, T[:3, 3].copy()
    s0, s1 = layout.sleeve_span(k)
    return p1, T[:3, 3] + np.clip(-chain.d[k], s0, s1) * T[:3, 2]


def _housing(radius: float, half_length: float) -> trimesh.Trimesh:
    """Cylinder around z centred on the origin [m]."""
    return _rod(np.array([0.0, 0.0, -half_length]), np.array([0.0, 0.0, half_length]), radius)


def _sleeve(layout: _Layout, k: int) -> trimesh.Trimesh:
    """Tube around prismatic joint k's ram over its whole stroke, in the previous frame (joint frame k - 1 or base)."""
    T, r, inner = layout.chain.T_parent_joint[k], layout.radii[k], 1.1 * layout.rams[k].radius
    s0, s1 = layout.sleeve_span(k)
    p0, p1 = T[:3, 3] + s0 * T[:3, 2], T[:3, 3] + s1 * T[:3, 2]
    tube = Primitive("cylinder", 0.0, radius=max(inner + 0.35 * r, 1.15 * r), inner_radius=inner, p0=tuple(p0), p1=tuple(p1))
    return primitive_mesh(tube)


def _body(p1: np.ndarray, p2: np.ndarray, r: float) -> trimesh.Trimesh | None:
    """Beam (square section 2r) from the origin to p1, rod (radius r) from p1 to p2; None if both are zero-length.

    The beam's section is aligned with the frame's z axis and runs r past p1
    when the rod follows, to fill the corner.
    """
    rod = _rod(p1, p2, r) if np.linalg.norm(p2 - p1) > EPS else None
    length = float(np.linalg.norm(p1))
    if length <= EPS:
        return rod
    run = length + (r if rod is not None else 0.0)
    T = np.eye(4)
    T[:3, :3] = _frame(p1 / length, np.array([0.0, 0.0, 1.0]))
    T[:3, 3] = T[:3, 0] * run / 2.0
    beam = trimesh.creation.box(extents=(run, 2.0 * r, 2.0 * r), transform=T)
    return beam if rod is None else trimesh.util.concatenate([beam, rod])


def _rod(p0: np.ndarray, p1: np.ndarray, r: float) -> trimesh.Trimesh:
    """Solid cylinder of radius r [m] from p0 to p1 (3,) [m]."""
    return primitive_mesh(Primitive("cylinder", 0.0, radius=r, p0=tuple(p0), p1=tuple(p1)))


def _gripper(T_last_tool: np.ndarray, r: float, clear: float) -> tuple[trimesh.Trimesh, np.ndarray]:
    """Two-finger gripper with fingertips at the tool frame, and its back point (3,) [m], in the last joint frame.

    Fingers of length 2.2 r along the tool's z, apart along its y, on a palm
    0.5 r thick.  If the back lies less than ``clear`` [m] in front of the
    last joint's origin and within ``clear`` of the tool's z line through it
    (the gripper would sit in the housings there), it moves forward along the
    tool's z until it clears.
    """
    finger, palm = 2.2 * r, 0.5 * r
    T = T_last_tool.copy()
    z = T[:3, 2]
    back = T[:3, 3] - (finger + palm) * z
    along = float(back @ z)
    if along < clear and np.linalg.norm(back - along * z) < clear:
        T[:3, 3] += (clear - along) * z
        back = T[:3, 3] - (finger + palm) * z
    boxes = [trimesh.creation.box(extents=(1.2 * r, 2.6 * r, palm), transform=trans(0.0, 0.0, -finger - palm / 2.0))]
    boxes += [trimesh.creation.box(extents=(0.9 * r, 0.45 * r, finger), transform=trans(0.0, y, -finger / 2.0)) for y in (-r, r)]
    mesh = trimesh.util.concatenate(boxes)
    mesh.apply_transform(T)
    return mesh, back


def _frame(u: np.ndarray, up: np.ndarray) -> np.ndarray:
    """(3, 3) rotation whose x column is the unit vector u and whose z column is as close to ``up`` as possible."""
    w = up - (up @ u) * u
    if np.linalg.norm(w) < 1e-6:
        w = np.eye(3)[int(np.argmin(np.abs(u)))]
        w = w - (w @ u) * u
    w = w / np.linalg.norm(w)
    return np.column_stack([u, np.cross(w, u), w])
