"""The solids the web app draws: every library robot, and default geometry for shape-less robots.

Default geometry is checked in the world frame at random joint values: each
link's solids reach the next joint's housing, a prismatic joint's ram stays
in its sleeve at both limits, and the gripper reaches the tool frame.
"""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

import app
from app.geometry import shape_mesh
from app.kinematics import joint_frames, link_frames
from app.robots import robot_from_dict
from app.ui.meshes import LinkVisual, com_markers, link_color, robot_visuals
from factory import random_robot, random_robot_dict

FACE_BUDGET = 30_000
LIBRARY = app.robot_names()


def world(robot: app.Robot, visual: LinkVisual, q: np.ndarray) -> trimesh.Trimesh:
    """A copy of the visual's mesh in the base frame at joint values q."""
    mesh = visual.mesh.copy()
    mesh.apply_transform(link_frames(robot, q)[visual.link])
    return mesh


def named(visuals: list[LinkVisual], name: str) -> LinkVisual:
    return next(v for v in visuals if v.name == name)


def inside_hull(hull: trimesh.Trimesh, points: np.ndarray, tol: float) -> np.ndarray:
    """(N,) whether each point (N, 3) lies within ``tol`` of the convex mesh ``hull``."""
    normals, origins = hull.face_normals, hull.triangles[:, 0]
    return np.all(np.einsum("fk,nfk->nf", normals, points[:, None, :] - origins[None]) <= tol, axis=1)


def touches(a: list[trimesh.Trimesh], b: trimesh.Trimesh, tol: float) -> bool:
    """Whether surface samples of any mesh in ``a`` fall within ``tol`` of b's convex hull."""
    points = np.concatenate([m.vertices for m in a] + [trimesh.sample.sample_surface(m, 3000, seed=1)[0] for m in a])
    return bool(inside_hull(b.convex_hull, points, tol).any())


def shapeless_robots() -> list[app.Robot]:
    """Robots with mass properties only: both conventions, R and P joints, a massless link, the library's."""
    robots = []
    for seed, (convention, types) in enumerate([("modified", "RPRRPR"), ("standard", "PRPRRR"), ("modified", "PPP"), ("standard", "RRPP")]):
        data = random_robot_dict(np.random.default_rng(seed), len(types), convention, types)
        data["joints"][1]["link"] = {"mass": 0.0}
        robots.append(robot_from_dict(data, f"<shapeless {seed}>"))
    robots.append(random_robot(np.random.default_rng(7), 2, "standard", "RR"))
    return robots + [app.load_robot(n) for n in ("puma560", "stanford") if n in LIBRARY]


SHAPELESS = shapeless_robots()


@pytest.mark.parametrize("name", LIBRARY)
def test_every_library_robot_has_sound_visuals(name: str) -> None:
    robot = app.load_robot(name)
    visuals = robot_visuals(robot)
    assert {v.link for v in visuals} == set(range(robot.n + 1))
    assert len({v.name for v in visuals}) == len(visuals)
    assert sum(len(v.mesh.faces) for v in visuals) <= FACE_BUDGET
    for v in visuals:
        assert np.all(np.isfinite(v.mesh.vertices)), v.name
        assert v.mesh.is_watertight and v.mesh.volume > 0.0, v.name
        assert len(v.color) == 3 and all(isinstance(c, int) and 0 <= c <= 255 for c in v.color), v.name


@pytest.mark.parametrize("name", LIBRARY)
def test_shaped_links_are_drawn_as_exactly_their_shape(name: str) -> None:
    robot = app.load_robot(name)
    visuals = robot_visuals(robot)
    for i, joint in enumerate(robot.joints, start=1):
        if not joint.link.shape:
            continue
        mine = [v for v in visuals if v.link == i]
        assert len(mine) == len(joint.link.shape)
        assert sum(v.mesh.volume for v in mine) == pytest.approx(shape_mesh(joint.link.shape).volume, rel=1e-12)
        for v, prim in zip(mine, joint.link.shape):
            assert v.color == (prim.color if prim.color is not None else link_color(i))


@pytest.mark.parametrize("name", LIBRARY)
def test_the_base_carries_link_one(name: str) -> None:
    robot = app.load_robot(name)
    visuals = robot_visuals(robot)
    q = np.clip(np.zeros(robot.n), robot.lower, robot.upper)
    base = [world(robot, v, q) for v in visuals if v.link == 0]
    assert any(touches(base, world(robot, v, q), 1e-3) for v in visuals if v.link == 1)
    column = [v for v in visuals if v.name == "base/column"]
    if column and robot.joints[0].link.shape and not robot.joints[0].is_prismatic:
        assert column[0].mesh.bounds[1, 2] <= robot.chain.T_parent_joint[0][2, 3] + 1e-9


@pytest.mark.parametrize("robot", SHAPELESS, ids=lambda r: r.path or r.name)
def test_shapeless_robots_get_sound_default_solids(robot: app.Robot) -> None:
    visuals = robot_visuals(robot)
    assert {v.link for v in visuals} == set(range(robot.n + 1))
    assert sum(len(v.mesh.faces) for v in visuals) <= FACE_BUDGET
    for v in visuals:
        assert np.all(np.isfinite(v.mesh.vertices)) and v.mesh.is_watertight and v.mesh.volume > 0.0, v.name
    for i, joint in enumerate(robot.joints, start=1):
        part = "ram" if joint.is_prismatic else "housing"
        assert any(v.name == f"link{i}/{part}" for v in visuals)


@pytest.mark.parametrize("robot", SHAPELESS, ids=lambda r: r.path or r.name)
def test_rams_stay_in_their_sleeves_at_both_limits(robot: app.Robot) -> None:
    visuals = robot_visuals(robot)
    rng = np.random.default_rng(3)
    for k in np.flatnonzero(robot.chain.prismatic):
        sleeve = named(visuals, "base/guide" if k == 0 else f"link{k}/sleeve")
        ram = named(visuals, f"link{k + 1}/ram")
        for limit in (robot.lower[k], robot.upper[k]):
            q = rng.uniform(robot.lower, robot.upper)
            q[k] = limit
            frame = joint_frames(robot.chain, q[None]).T[0, k]
            along = [(world(robot, v, q).vertices - frame[:3, 3]) @ frame[:3, 2] for v in (ram, sleeve)]
            overlap = min(along[0].max(), along[1].max()) - max(along[0].min(), along[1].min())
            assert overlap > 1e-3 * np.ptp(along[1]), (robot.name, k + 1, limit)
            assert touches([world(robot, ram, q)], world(robot, sleeve, q), 1e-9)


@pytest.mark.parametrize("robot", SHAPELESS, ids=lambda r: r.path or r.name)
def test_consecutive_links_touch(robot: app.Robot) -> None:
    visuals = robot_visuals(robot)
    rng = np.random.default_rng(5)
    for _ in range(3):
        q = rng.uniform(robot.lower, robot.upper)
        for k in range(robot.n):
            target = f"link{k + 1}/housing"
            if robot.chain.prismatic[k]:
                target = "base/guide" if k == 0 else f"link{k}/sleeve"
            previous = [world(robot, v, q) for v in visuals if v.link == k and v.name != target]
            assert touches(previous, world(robot, named(visuals, target), q), 1e-6), (robot.name, k, target)


@pytest.mark.parametrize("robot", SHAPELESS, ids=lambda r: r.path or r.name)
def test_the_gripper_reaches_the_tool_frame(robot: app.Robot) -> None:
    gripper = named(robot_visuals(robot), f"link{robot.n}/gripper")
    q = np.clip(np.zeros(robot.n), robot.lower, robot.upper)
    T_world_tool = app.tool_pose(robot, q)
    points = world(robot, gripper, q).vertices @ T_world_tool[:3, :3] - T_world_tool[:3, 3] @ T_world_tool[:3, :3]
    assert points[:, 2].max() >= -1e-9
    np.testing.assert_allclose(points[:, :2].min(axis=0), -points[:, :2].max(axis=0), atol=1e-9)


def test_base_column_reaches_joint_one() -> None:
    robot = next(r for r in SHAPELESS if r.name == "puma560") if "puma560" in LIBRARY else SHAPELESS[0]
    visuals = robot_visuals(robot)
    column = named(visuals, "base/column").mesh
    assert column.bounds[0, 2] <= 1e-9
    assert column.bounds[1, 2] == pytest.approx(robot.chain.T_parent_joint[0][2, 3])


def test_sizes_scale_with_the_robot() -> None:
    data = random_robot_dict(np.random.default_rng(11), 3, "modified", "RRR")
    small = robot_from_dict(data)
    for row in data["joints"]:
        row["a"], row["d"] = 4.0 * row["a"], 4.0 * row["d"]
    data["tool"]["xyz"] = [4.0 * v for v in data["tool"]["xyz"]]
    large = robot_from_dict(data)
    extent = [np.ptp(named(robot_visuals(r), "link1/housing").mesh.vertices, axis=0).max() for r in (small, large)]
    assert extent[1] > extent[0] and extent[1] <= 4.0 * extent[0] + 1e-9


def test_link_colors_are_distinct_and_the_base_is_dark_grey() -> None:
    colors = [link_color(i) for i in range(1, 9)]
    assert len(set(colors)) == 8
    base = np.array(link_color(0))
    assert base.max() < 90 and np.ptp(base) < 15


def test_com_markers_are_the_link_coms_in_the_file_frames() -> None:
    robot = SHAPELESS[1]
    markers = com_markers(robot)
    assert [i for i, _ in markers] == [i + 1 for i, j in enumerate(robot.joints) if j.link.mass > 0.0]
    q = np.random.default_rng(2).uniform(robot.lower, robot.upper)
    T = link_frames(robot, q)
    expected = joint_frames(robot.chain, q[None]).o[0] + np.einsum("nij,nj->ni", joint_frames(robot.chain, q[None]).R[0], robot.chain.com)
    for i, p in markers:
        np.testing.assert_allclose(T[i, :3, :3] @ p + T[i, :3, 3], expected[i - 1], atol=1e-12)
