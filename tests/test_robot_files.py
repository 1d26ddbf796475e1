"""The robot-file loader: malformed files fail with located messages; shapes give the right mass properties.

Each file in tests/bad_robots/ is a valid 3-joint robot with one defect and
says in its header what the error must name (``# expect-joint:``,
``# expect-field:``, ``# expect-text:``).  The shape tests compare the
trimesh-integrated mass properties with closed forms; a 48-sided polygon has
(48 / 2 pi) sin(2 pi / 48) = 0.99715 of the circle's area, hence the 0.3 %
tolerance on mass and on inertia per unit mass.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from app.robot_fields import RobotFileError
from app.robots import load_robot, robot_from_dict

BAD = Path(__file__).parent / "bad_robots"
BAD_FILES = sorted(BAD.glob("*.toml"))
MESH_TOL = 3e-3


def expectation(path: Path, key: str) -> str:
    """The value of the ``# expect-<key>:`` header line ("-" means: not applicable)."""
    match = re.search(rf"^# expect-{key}: (.*)$", path.read_text(), re.M)
    assert match, f"{path.name} lacks its '# expect-{key}:' header"
    return match.group(1).strip()


def test_there_are_enough_bad_files() -> None:
    assert len(BAD_FILES) >= 12


@pytest.mark.parametrize("path", BAD_FILES, ids=lambda p: p.stem)
def test_bad_file_error_names_file_joint_and_field(path: Path) -> None:
    with pytest.raises(RobotFileError) as info:
        load_robot(path)
    assert type(info.value) is RobotFileError
    message = str(info.value)
    assert "\n" not in message
    assert message.split(": ")[0].endswith(f"bad_robots/{path.name}"), message
    joint, field, text = (expectation(path, k) for k in ("joint", "field", "text"))
    if joint != "-":
        assert f"{joint}," in message or f"{joint} value" in message, message
    else:
        assert "joint " not in message, message
    if field != "-":
        assert f" {field}:" in message or f", {field}:" in message, message
    assert text in message, message


def test_message_format_example() -> None:
    """The format the docs promise: 'file: joint i, field: problem'."""
    with pytest.raises(RobotFileError, match=r"negative_mass\.toml: joint 3, link\.mass: must be >= 0, got -2$"):
        load_robot(BAD / "negative_mass.toml")


def test_unknown_robot_names_the_library() -> None:
    with pytest.raises(RobotFileError, match="unknown robot 'XX'; the library has: SS, SC"):
        load_robot("XX")


def one_link_robot(link: dict) -> dict:
    """A TOML-shaped single-joint robot whose link is ``link``."""
    joint = {"type": "R", "alpha": 0.0, "a": 0.0, "d": 0.0, "theta": 0.0, "limits": [-90.0, 90.0], "link": link}
    return {"name": "one", "title": "one link", "convention": "modified", "joints": [joint]}


def link_of(link: dict):
    return robot_from_dict(one_link_robot(link), "<test>").joints[0].link


def solid_cylinder(radius: float, length: float, density: float, inner: float = 0.0) -> tuple[float, np.ndarray]:
    """Mass [kg] and principal inertia about the COM (axial last) of a cylinder or tube on its axis."""
    m = density * np.pi * (radius**2 - inner**2) * length
    axial = m * (radius**2 + inner**2) / 2.0
    transverse = m * (3.0 * (radius**2 + inner**2) + length**2) / 12.0
    return m, np.array([transverse, transverse, axial])


@given(
    radius=st.floats(0.02, 0.2),
    length=st.floats(0.05, 1.0),
    inner_fraction=st.sampled_from([0.0, 0.5, 0.8]),
    axis=st.tuples(st.floats(-1, 1), st.floats(-1, 1), st.floats(-1, 1)).filter(lambda v: np.linalg.norm(v) > 0.2),
    start=st.tuples(st.floats(-0.5, 0.5), st.floats(-0.5, 0.5), st.floats(-0.5, 0.5)),
)
def test_cylinder_shape_matches_closed_form(radius, length, inner_fraction, axis, start) -> None:
    u = np.array(axis) / np.linalg.norm(axis)
    p0 = np.array(start)
    p1 = p0 + length * u
    inner = inner_fraction * radius
    cyl = {"kind": "cylinder", "radius": radius, "from": p0.tolist(), "to": p1.tolist(), "density": 2700.0}
    if inner:
        cyl["inner_radius"] = inner
    link = link_of({"shape": cyl})
    m, principal = solid_cylinder(radius, length, 2700.0, inner)
    assert link.mass == pytest.approx(m, rel=MESH_TOL)
    assert np.allclose(link.com, (p0 + p1) / 2.0, atol=1e-9)
    # inertia per unit mass in the body's axes: transverse about the COM, axial along u
    axial = u @ link.inertia @ u / link.mass
    transverse = (np.trace(link.inertia) / link.mass - axial) / 2.0
    assert axial == pytest.approx(principal[2] / m, rel=MESH_TOL)
    assert transverse == pytest.approx(principal[0] / m, rel=MESH_TOL)
    assert np.allclose(link.inertia @ u, axial * link.mass * u, atol=1e-9 * max(1.0, np.trace(link.inertia)))


def test_box_shape_is_exact_and_compounds_by_parallel_axis() -> None:
    a = {"kind": "box", "size": [0.4, 0.1, 0.2], "center": [0.2, 0.0, 0.0], "density": 2700.0}
    b = {"kind": "box", "size": [0.1, 0.1, 0.1], "center": [0.45, 0.0, 0.0], "density": 7850.0}
    link = link_of({"shape": [a, b]})
    ma, mb = 2700.0 * 0.4 * 0.1 * 0.2, 7850.0 * 0.1**3
    com = (ma * 0.2 + mb * 0.45) / (ma + mb)
    Ia = ma / 12.0 * np.array([0.1**2 + 0.2**2, 0.4**2 + 0.2**2, 0.4**2 + 0.1**2])
    Ib = mb / 12.0 * np.array([0.02, 0.02, 0.02])
    shift = np.array([0.0, 1.0, 1.0]) * (ma * (0.2 - com) ** 2 + mb * (0.45 - com) ** 2)
    assert link.mass == pytest.approx(ma + mb, rel=1e-12)
    assert np.allclose(link.com, [com, 0.0, 0.0], atol=1e-12)
    assert np.allclose(link.inertia, np.diag(Ia + Ib + shift), atol=1e-12)


def test_mass_given_with_shape_scales_the_inertia() -> None:
    cyl = {"kind": "cylinder", "radius": 0.05, "from": [0.0, 0.0, 0.0], "to": [0.3, 0.0, 0.0], "density": 2700.0}
    free = link_of({"shape": cyl})
    fixed = link_of({"shape": cyl, "mass": 3.0 * free.mass})
    assert fixed.mass == pytest.approx(3.0 * free.mass)
    assert np.allclose(fixed.inertia, 3.0 * free.inertia, rtol=1e-12, atol=0.0)
    assert np.allclose(fixed.com, free.com)
    assert fixed.mass_from_shape and free.mass_from_shape


def test_given_com_and_inertia_override_the_shape() -> None:
    sphere = {"kind": "sphere", "radius": 0.05, "density": 2700.0}
    inertia = {"xx": 0.01, "yy": 0.02, "zz": 0.025, "xy": 0.0, "xz": 0.0, "yz": 0.0}
    link = link_of({"shape": sphere, "mass": 2.0, "com": [0.1, 0.0, 0.0], "inertia": inertia})
    assert link.mass == 2.0 and np.allclose(link.com, [0.1, 0, 0]) and np.allclose(np.diag(link.inertia), [0.01, 0.02, 0.025])
    assert not link.mass_from_shape


def test_massless_and_point_mass_links_are_valid() -> None:
    assert link_of({"mass": 0.0}).mass == 0.0
    zero = {"xx": 0.0, "yy": 0.0, "zz": 0.0, "xy": 0.0, "xz": 0.0, "yz": 0.0}
    point = link_of({"mass": 1.5, "com": [0.0, 0.0, 0.2], "inertia": zero})
    assert point.mass == 1.5 and not point.inertia.any()
