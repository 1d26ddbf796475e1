"""URDF export: the document parses, and Pinocchio's model of it is the app's robot.

Every library robot and random robots (both conventions, R and P joints, a
massless link) go through ``pinocchio.buildModelFromXML``; its inverse
dynamics, mass matrix, gravity torques and tool placement must equal the
app's to 1e-9.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pinocchio as pin
import pytest
from hypothesis import given
from hypothesis import strategies as st

import app
from app.export import matrix_from_rpy, rpy_from_matrix, urdf_string, write_urdf
from app.robots import robot_from_dict
from factory import random_robot, random_robot_dict, random_state

seeds = st.integers(0, 2**32 - 1)


def pinocchio_model(robot: app.Robot) -> tuple[pin.Model, pin.Data]:
    model = pin.buildModelFromXML(urdf_string(robot))
    model.gravity = pin.Motion(np.concatenate([robot.gravity, np.zeros(3)]))
    return model, model.createData()


def assert_same_dynamics(robot: app.Robot, rng: np.random.Generator, states: int = 4) -> None:
    model, data = pinocchio_model(robot)
    assert model.nq == robot.n
    tool = model.getFrameId("tool")
    for _ in range(states):
        q, qd, qdd = random_state(rng, robot)
        np.testing.assert_allclose(pin.rnea(model, data, q, qd, qdd), app.inverse_dynamics(robot, q, qd, qdd, method="pinocchio"), atol=1e-9)
        M = pin.crba(model, data, q)
        np.testing.assert_allclose(np.triu(M) + np.triu(M, 1).T, app.mass_matrix(robot, q), atol=1e-9)
        np.testing.assert_allclose(pin.computeGeneralizedGravity(model, data, q), app.gravity_vector(robot, q), atol=1e-9)
        pin.framesForwardKinematics(model, data, q)
        np.testing.assert_allclose(data.oMf[tool].homogeneous, app.tool_pose(robot, q), atol=1e-9)


def random_rotation(rng: np.random.Generator) -> np.ndarray:
    w, x, y, z = (v := rng.normal(size=4)) / np.linalg.norm(v)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


@given(seed=seeds)
def test_rpy_round_trips_random_rotations(seed: int) -> None:
    R = random_rotation(np.random.default_rng(seed))
    rpy = rpy_from_matrix(R)
    np.testing.assert_allclose(matrix_from_rpy(rpy), R, atol=1e-13)
    np.testing.assert_allclose(pin.rpy.rpyToMatrix(*rpy), R, atol=1e-13)


@pytest.mark.parametrize("pitch", [np.pi / 2, -np.pi / 2, np.pi / 2 - 1e-9, -np.pi / 2 + 1e-13, np.pi / 2 - 1e-5])
@pytest.mark.parametrize("roll, yaw", [(0.3, -1.2), (-2.5, 2.9), (0.0, 0.0)])
def test_rpy_round_trips_at_and_near_gimbal_lock(roll: float, pitch: float, yaw: float) -> None:
    R = matrix_from_rpy(np.array([roll, pitch, yaw]))
    np.testing.assert_allclose(matrix_from_rpy(rpy_from_matrix(R)), R, atol=1e-13)


def test_rpy_of_the_identity_and_of_single_axes() -> None:
    np.testing.assert_allclose(rpy_from_matrix(np.eye(3)), 0.0, atol=0)
    for axis in range(3):
        rpy = np.zeros(3)
        rpy[axis] = 0.7
        np.testing.assert_allclose(rpy_from_matrix(matrix_from_rpy(rpy)), rpy, atol=1e-15)


@pytest.mark.parametrize("name", app.robot_names())
def test_library_robots_export_to_the_same_model(name: str) -> None:
    robot = app.load_robot(name)
    root = ET.fromstring(urdf_string(robot))
    links = [link.get("name") for link in root.iter("link")]
    assert links == ["base_link", *(f"link{i}" for i in range(1, robot.n + 1)), "tool"]
    joints = root.findall("joint")
    assert [j.get("type") for j in joints] == [("prismatic" if t == "P" else "revolute") for t in robot.joint_types] + ["fixed"]
    assert all(j.find("axis").get("xyz") == "0 0 1" for j in joints[:-1])
    for i, joint in enumerate(robot.joints, start=1):
        link = root.find(f"link[@name='link{i}']")
        assert len(link.findall("visual")) == len(link.findall("collision")) == len(joint.link.shape)
    assert_same_dynamics(robot, np.random.default_rng(0))


@given(seed=seeds, convention=st.sampled_from(["modified", "standard"]), n=st.integers(1, 7))
def test_random_robots_export_to_the_same_model(seed: int, convention: str, n: int) -> None:
    rng = np.random.default_rng(seed)
    assert_same_dynamics(random_robot(rng, n, convention), rng, states=2)


@pytest.mark.parametrize("convention", ["modified", "standard"])
def test_massless_links_and_point_masses_export(convention: str) -> None:
    rng = np.random.default_rng(4)
    data = random_robot_dict(rng, 4, convention, "RPRP")
    data["joints"][0]["link"] = {"mass": 0.0}
    zero = {"xx": 0.0, "yy": 0.0, "zz": 0.0, "xy": 0.0, "xz": 0.0, "yz": 0.0}
    data["joints"][2]["link"] = {"mass": 2.0, "com": [0.1, 0.0, 0.2], "inertia": zero}
    robot = robot_from_dict(data)
    mass = ET.fromstring(urdf_string(robot)).find("link[@name='link1']/inertial/mass")
    assert float(mass.get("value")) == 0.0
    assert_same_dynamics(robot, rng)


def shaped_robot(convention: str) -> app.Robot:
    """A random robot whose links are boxes, cylinders, tubes and spheres off their link-frame origins."""
    data = random_robot_dict(np.random.default_rng(9), 3, convention, "RPR")
    shapes = [
        [{"kind": "box", "size": [0.1, 0.2, 0.3], "center": [0.1, -0.05, 0.2], "density": 2700},
         {"kind": "cylinder", "radius": 0.04, "from": [0.0, 0.1, 0.0], "to": [0.3, -0.1, 0.2], "density": 2700}],
        [{"kind": "cylinder", "radius": 0.05, "inner_radius": 0.03, "from": [0.0, 0.0, -0.5], "to": [0.0, 0.0, 0.0], "density": 7850}],
        [{"kind": "sphere", "radius": 0.06, "center": [0.05, 0.02, -0.1], "density": 1000, "color": [10, 20, 30]}],
    ]
    for row, shape in zip(data["joints"], shapes):
        row["link"] = {"shape": shape}
    return robot_from_dict(data)


@pytest.mark.parametrize("convention", ["modified", "standard"])
def test_shape_primitives_become_visuals_in_the_joint_frame(convention: str) -> None:
    robot = shaped_robot(convention)
    assert_same_dynamics(robot, np.random.default_rng(1))
    root = ET.fromstring(urdf_string(robot))
    chain = robot.chain
    for k, joint in enumerate(robot.joints):
        visuals = root.findall(f"link[@name='link{k + 1}']/visual")
        for prim, visual in zip(joint.link.shape, visuals):
            origin = visual.find("origin")
            T = np.eye(4)
            T[:3, :3] = matrix_from_rpy(np.array([float(v) for v in origin.get("rpy").split()]))
            T[:3, 3] = [float(v) for v in origin.get("xyz").split()]
            geometry = visual.find("geometry")[0]
            assert geometry.tag == prim.kind
            if prim.kind == "cylinder":
                half = float(geometry.get("length")) / 2.0
                ends = [T @ np.array([0.0, 0.0, s * half, 1.0]) for s in (-1.0, 1.0)]
                expected = [chain.T_joint_link[k] @ np.array([*p, 1.0]) for p in (prim.p0, prim.p1)]
                np.testing.assert_allclose(ends, expected, atol=1e-12)
                assert float(geometry.get("radius")) == prim.radius
            else:
                np.testing.assert_allclose(T[:3, 3], (chain.T_joint_link[k] @ np.array([*prim.center, 1.0]))[:3], atol=1e-12)


def test_header_comment_names_the_robot_and_its_gravity() -> None:
    data = random_robot_dict(np.random.default_rng(1), 2, "modified", "RR")
    data["title"] = "a -- tricky -- title-"
    robot = robot_from_dict(data, "robots/x.toml")
    text = urdf_string(robot)
    ET.fromstring(text)
    comment = text.split("<!--", 1)[1].split("-->", 1)[0]
    assert "generated by robodyn" in comment and "tricky" in comment and "--" not in comment
    assert "gravity is [" + " ".join(repr(float(g)) for g in robot.gravity) + "]" in comment


def test_write_urdf_writes_the_file_and_creates_folders(tmp_path) -> None:
    robot = app.load_robot(app.robot_names()[0])
    path = write_urdf(robot, tmp_path / "out" / "deep" / "robot.urdf")
    assert path == tmp_path / "out" / "deep" / "robot.urdf"
    assert path.read_text(encoding="utf-8") == urdf_string(robot)
    write_urdf(robot, str(path))
    assert path.read_text(encoding="utf-8") == urdf_string(robot)


def test_write_urdf_refuses_bad_paths(tmp_path) -> None:
    robot = app.load_robot(app.robot_names()[0])
    with pytest.raises(ValueError, match="is a directory"):
        write_urdf(robot, tmp_path)
    blocker = tmp_path / "file.txt"
    blocker.write_text("x")
    with pytest.raises(ValueError, match="a file is in the way"):
        write_urdf(robot, blocker / "robot.urdf")
    with pytest.raises(ValueError, match="empty"):
        write_urdf(robot, "")
    assert blocker.read_text() == "x"
