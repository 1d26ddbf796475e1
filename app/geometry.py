"""Link solids as trimesh meshes, and the mass properties of those solids.

A robot file may describe a link's body as a list of primitives (boxes,
cylinders or tubes, spheres) in the link frame.  The same meshes are drawn
by the app and integrated here for mass, centre of mass and inertia, so the
picture and the dynamics agree.  Primitives are treated as separate solids
(their overlaps count twice), which is how the files are written.
"""

from __future__ import annotations

import numpy as np
import trimesh

from app.robot import Primitive

SECTIONS = 48


def _cylinder_transform(p0: np.ndarray, p1: np.ndarray) -> np.ndarray:
    """(4, 4) transform taking trimesh's z-aligned, origin-centred cylinder to span p0 -> p1."""
    axis = p1 - p0
    T = trimesh.geometry.align_vectors([0.0, 0.0, 1.0], axis / np.linalg.norm(axis))
    T[:3, 3] = (p0 + p1) / 2.0
    return T


def primitive_mesh(prim: Primitive) -> trimesh.Trimesh:
    """Watertight mesh of one primitive, vertices in the link frame [m]."""
    if prim.kind == "box":
        mesh = trimesh.creation.box(extents=prim.size)
        mesh.apply_translation(prim.center)
    elif prim.kind == "sphere":
        mesh = trimesh.creation.icosphere(subdivisions=3, radius=prim.radius)
        mesh.apply_translation(prim.center)
    else:
        p0, p1 = np.asarray(prim.p0, float), np.asarray(prim.p1, float)
        height = float(np.linalg.norm(p1 - p0))
        if prim.inner_radius > 0.0:
            mesh = trimesh.creation.annulus(r_min=prim.inner_radius, r_max=prim.radius, height=height, sections=SECTIONS)
        else:
            mesh = trimesh.creation.cylinder(radius=prim.radius, height=height, sections=SECTIONS)
        mesh.apply_transform(_cylinder_transform(p0, p1))
    return mesh


def shape_mass_properties(shape: tuple[Primitive, ...]) -> tuple[float, np.ndarray, np.ndarray]:
    """Mass [kg], COM (3,) [m] and inertia about the COM (3, 3) [kg m^2] of a set of solids.

    Each primitive's density [kg/m^3] times its meshed volume; inertias are
    combined about the common COM by the parallel-axis theorem
    I = sum_k (I_k + m_k (|r_k|^2 E - r_k r_k^T)), r_k = c_k - c.
    """
    parts = []
    for prim in shape:
        props = primitive_mesh(prim).mass_properties
        m = prim.density * props["volume"]
        parts.append((m, np.asarray(props["center_mass"]), prim.density * np.asarray(props["inertia"])))
    mass = sum(m for m, _, _ in parts)
    if mass <= 0.0:
        return 0.0, np.zeros(3), np.zeros((3, 3))
    com = sum(m * c for m, c, _ in parts) / mass
    inertia = np.zeros((3, 3))
    for m, c, I in parts:
        r = c - com
        inertia += I + m * (r @ r * np.eye(3) - np.outer(r, r))
    return float(mass), com, (inertia + inertia.T) / 2.0


def shape_mesh(shape: tuple[Primitive, ...]) -> trimesh.Trimesh | None:
    """All primitives of a link as one mesh (link frame), or None for no shape."""
    if not shape:
        return None
    return trimesh.util.concatenate([primitive_mesh(p) for p in shape])
