"""Lint the robot library itself: every file loads with its provenance, and the sixteen arms pass arms.md's checks.

The expected signatures and statuses below are copied from
shared/reference/arms.md (binding); the PUMA 560 values from
shared/reference/puma560.md; the Stanford values from Robotics Toolbox for
Python, models/DH/Stanford.py.  None of them is read from the robot files.
"""

from __future__ import annotations

import re

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import app
from app.kinematics import joint_frames
from app.library_doc import readme_path, render_readme
from app.robots import LIBRARY_ORDER, library_dir
from app.signature import sample_configurations, signature

# arms.md: code -> (joints 1-3, relation (1,2), relation (2,3), status)
ARMS_MD = {
    "SS": ("PPP", "^", "^", "sourced family"),
    "SC": ("PPR", "^", "|", "interpretation"),
    "SN": ("PPR", "^", "^", "interpretation"),
    "SR": ("RPP", "^", "^", "interpretation"),
    "CS": ("PRP", "|", "^", "interpretation"),
    "CC": ("RPR", "|", "|", "interpretation"),
    "CN": ("PRR", "|", "^", "interpretation"),
    "CR": ("PRR", "|", "|", "sourced family"),
    "NS": ("RRP", "^", "^", "sourced"),
    "NC": ("RRP", "^", "|", "interpretation"),
    "NN": ("RRR", "^", "^", "interpretation"),
    "NR": ("RRR", "^", "|", "sourced family"),
    "RS": ("RPP", "|", "^", "sourced"),
    "RC": ("RPR", "|", "^", "interpretation"),
    "RN": ("RRR", "|", "^", "interpretation"),
    "RR": ("RRP", "|", "|", "sourced family"),
}
FILES = sorted(p.stem for p in library_dir().glob("*.toml"))
SAMPLES = 400
SIGMA_MIN = 1e-3  # [m] smallest singular value of the wrist-centre Jacobian
unit_box = st.lists(st.floats(0.0, 1.0), min_size=6, max_size=6)


@pytest.fixture(scope="module", params=sorted(ARMS_MD))
def arm(request) -> app.Robot:
    return app.load_robot(request.param)


def in_limits(robot: app.Robot, fractions) -> np.ndarray:
    """(n,) joint values at ``fractions`` (0..1) of the way from each lower to each upper limit."""
    return robot.lower + np.asarray(fractions) * (robot.upper - robot.lower)


def wrist_centre_jacobian(robot: app.Robot, q: np.ndarray) -> np.ndarray:
    """(N, 3, 3) linear Jacobian of the wrist centre (frame 4's origin) w.r.t. joints 1-3, base frame."""
    frames = joint_frames(robot.chain, q)
    z, o = frames.z, frames.o
    p = o[:, 3]
    cols = [z[:, j] if robot.chain.prismatic[j] else np.cross(z[:, j], p - o[:, j]) for j in range(3)]
    return np.stack(cols, axis=2)


def axis_miss(robot: app.Robot, q: np.ndarray) -> np.ndarray:
    """(N,) largest distance [m] of the point nearest to the wrist axes 4-6 from any of them."""
    frames = joint_frames(robot.chain, q)
    misses = []
    for zk, ok in zip(frames.z, frames.o):
        P = [np.eye(3) - np.outer(zk[j], zk[j]) for j in (3, 4, 5)]
        c = np.linalg.lstsq(np.vstack(P), np.concatenate([P[k] @ ok[3 + k] for k in range(3)]), rcond=None)[0]
        misses.append(max(np.linalg.norm(P[k] @ (c - ok[3 + k])) for k in range(3)))
    return np.array(misses)


# ---- every file in robots/


def test_the_library_has_the_sixteen_arms_first() -> None:
    names = app.robot_names()
    assert names[:16] == list(LIBRARY_ORDER) and sorted(ARMS_MD) == sorted(LIBRARY_ORDER)
    assert {"puma560", "stanford"} <= set(names)


@pytest.mark.parametrize("name", FILES)
def test_every_file_loads_with_provenance(name: str) -> None:
    robot = app.load_robot(name)
    assert robot.name == name
    assert robot.title.strip() and robot.source.strip() and robot.description.strip()
    c = robot.classification
    assert c.family and c.status, f"{name}: classification needs a family and a status"
    assert c.code or c.status == "reference", f"{name}: a library arm needs its two-letter code"
    for j in robot.joints:
        assert j.link.mass >= 0.0 and np.all(np.linalg.eigvalsh(j.link.inertia) >= -1e-12)
    for q in robot.poses.values():
        assert np.all(q >= robot.lower - 1e-9) and np.all(q <= robot.upper + 1e-9)


@pytest.mark.parametrize("name", [*ARMS_MD, "puma560", "stanford"])
def test_library_robots_have_six_joints_and_home_and_goal(name: str) -> None:
    robot = app.load_robot(name)
    assert robot.n == 6
    assert {"home", "goal"} <= set(robot.poses)


# ---- the sixteen arms: arms.md's checks


def test_code_status_and_signature_follow_arms_md(arm: app.Robot) -> None:
    types, r12, r23, status = ARMS_MD[arm.name]
    assert arm.classification.code == arm.name == arm.path.rsplit("/", 1)[-1].removesuffix(".toml")
    assert arm.classification.status == status
    assert arm.convention == "modified"
    assert signature(arm, samples=16, seed=1) == f"{types} {r12} {r23}"
    assert arm.joint_types == types + "RRR"
    source = arm.source
    assert "Huang and Milenkovic" in source and "Toz" in source and "Kucuk" in source
    if status == "interpretation":
        assert "interpretation" in source and "arms.md" in source


def test_no_two_arms_share_a_signature() -> None:
    signatures = {code: signature(app.load_robot(code)) for code in ARMS_MD}
    assert len(set(signatures.values())) == 16, signatures


def test_axis_relations_hold_at_random_configurations(arm: app.Robot) -> None:
    _, r12, r23, _ = ARMS_MD[arm.name]
    z = joint_frames(arm.chain, sample_configurations(arm, SAMPLES, seed=2)).z
    for (i, j), rel in (((0, 1), r12), ((1, 2), r23)):
        c = np.abs(np.einsum("nk,nk->n", z[:, i], z[:, j]))
        assert np.allclose(c, 1.0 if rel == "|" else 0.0, atol=1e-9), (arm.name, i + 1, j + 1)
    if arm.name == "SS":  # arms.md: joint 3 perpendicular to joint 1 as well
        assert np.allclose(np.einsum("nk,nk->n", z[:, 0], z[:, 2]), 0.0, atol=1e-9)


def test_euler_wrist_axes_meet_in_one_point(arm: app.Robot) -> None:
    assert arm.joint_types[3:] == "RRR"
    assert np.max(axis_miss(arm, sample_configurations(arm, 100, seed=3))) < 1e-9


def test_wrist_centre_has_rank_3_within_limits(arm: app.Robot) -> None:
    J = wrist_centre_jacobian(arm, sample_configurations(arm, SAMPLES, seed=4))
    sigma = np.linalg.svd(J, compute_uv=False)[:, -1]
    assert sigma.min() > SIGMA_MIN, f"{arm.name}: sigma_min {sigma.min():.2e} at sample {sigma.argmin()}"


@given(fractions=unit_box, code=st.sampled_from(sorted(ARMS_MD)))
def test_wrist_and_rank_at_any_in_limit_configuration(fractions, code: str) -> None:
    robot = app.load_robot(code)
    q = in_limits(robot, fractions)[None]
    assert axis_miss(robot, q)[0] < 1e-9
    assert np.linalg.svd(wrist_centre_jacobian(robot, q), compute_uv=False)[0, -1] > SIGMA_MIN


def test_masses_are_realistic(arm: app.Robot) -> None:
    masses = np.array([j.link.mass for j in arm.joints])
    assert 20.0 <= masses.sum() <= 60.0, masses.sum()
    assert np.all(masses > 0.2) and np.all(masses < 25.0), masses
    for j in arm.joints:
        assert j.link.shape and j.link.mass_from_shape, "library arms draw and weigh their links from shapes"


def test_home_and_goal_differ_and_keep_the_tool_above_the_floor(arm: app.Robot) -> None:
    home, goal = arm.pose("home"), arm.pose("goal")
    assert np.max(np.abs(goal - home)) > 0.1
    for q in (home, goal):
        assert app.tool_pose(arm, q)[2, 3] > 0.05


def test_ns_goal_is_the_papers_example() -> None:
    goal = app.load_robot("NS").pose("goal")
    assert np.allclose(np.rad2deg(goal[[0, 1, 3, 4, 5]]), [150, 45, 85, 25, 120])


# ---- reference robots: golden values from their sources

PUMA = {  # puma560.md: d, a, alpha, m, r, (Ixx, Iyy, Izz), Jm, G, B, (Tc+, Tc-), limits
    1: (0.67183, 0, 90, 0, (0, 0, 0), (0, 0.35, 0), 200e-6, -62.6111, 1.48e-3, (0.395, -0.435), (-160, 160)),
    2: (0, 0.4318, 0, 17.4, (-0.3638, 0.006, 0.2275), (0.13, 0.524, 0.539), 200e-6, 107.815, 0.817e-3, (0.126, -0.071), (-45, 225)),
    3: (0.15005, 0.0203, -90, 4.8, (-0.0203, -0.0141, 0.070), (0.066, 0.086, 0.0125), 200e-6, -53.7063, 1.38e-3, (0.132, -0.105), (-225, 45)),
    4: (0.4318, 0, 90, 0.82, (0, 0.019, 0), (1.8e-3, 1.3e-3, 1.8e-3), 33e-6, 76.0364, 71.2e-6, (11.2e-3, -16.9e-3), (-110, 170)),
    5: (0, 0, -90, 0.34, (0, 0, 0), (0.3e-3, 0.4e-3, 0.3e-3), 33e-6, 71.923, 82.6e-6, (9.26e-3, -14.5e-3), (-100, 100)),
    6: (0, 0, 0, 0.09, (0, 0, 0.032), (0.15e-3, 0.15e-3, 0.04e-3), 33e-6, 76.686, 36.7e-6, (3.96e-3, -10.5e-3), (-266, 266)),
}


def test_puma560_is_exactly_the_reference_table() -> None:
    puma = app.load_robot("puma560")
    assert puma.convention == "standard" and puma.joint_types == "RRRRRR"
    assert np.array_equal(puma.gravity, [0.0, 0.0, -9.81])
    assert puma.classification.status == "reference" and "Corke" in puma.source and "Armstrong" in puma.source
    for i, j in enumerate(puma.joints, start=1):
        d, a, alpha, m, r, I, Jm, G, B, Tc, lim = PUMA[i]
        assert (j.d, j.a, j.theta) == (d, a, 0.0) and j.alpha == pytest.approx(np.deg2rad(alpha), abs=1e-15)
        assert j.link.mass == m and np.array_equal(j.link.com, r) and np.array_equal(j.link.inertia, np.diag(I))
        assert (j.motor.inertia, j.motor.gear_ratio) == (Jm, G)
        assert (j.friction.side, j.friction.viscous, j.friction.coulomb) == ("motor", B, Tc)
        assert np.allclose(np.rad2deg(j.limits), lim, atol=1e-12)
    poses = {"qz": (0, 0, 0, 0, 0, 0), "qr": (0, 90, -90, 0, 0, 0), "qs": (0, 0, -90, 0, 0, 0), "qn": (0, 45, -180, 0, 45, 0)}
    for name, deg in poses.items():
        assert np.allclose(np.rad2deg(puma.pose(name)), deg)


STANFORD = {  # Stanford.py: type, d, a, alpha, theta, m, r, (Ixx, Iyy, Izz), Jm, limits
    1: ("R", 0.412, 0, -90, 0, 9.29, (0, 0.0175, -0.1105), (0.276, 0.255, 0.071), 0.953, (-170, 170)),
    2: ("R", 0.154, 0, 90, 0, 5.01, (0, -1.054, 0), (0.108, 0.018, 0.100), 2.193, (-170, 170)),
    3: ("P", 0, 0.0203, 0, -90, 4.25, (0, 0, -6.447), (2.51, 2.51, 0.006), 0.782, (12 * 0.0254, 50 * 0.0254)),
    4: ("R", 0, 0, -90, 0, 1.08, (0, 0.092, -0.054), (0.002, 0.001, 0.001), 0.106, (-170, 170)),
    5: ("R", 0, 0, 90, 0, 0.63, (0, 0.566, 0.003), (0.003, 0.0004, 0), 0.097, (-90, 90)),
    6: ("R", 0, 0, 0, 0, 0.51, (0, 0, 1.554), (0.013, 0.013, 0.0003), 0.020, (-170, 170)),
}


def test_stanford_is_the_toolbox_model() -> None:
    arm = app.load_robot("stanford")
    assert arm.convention == "standard" and arm.classification.status == "reference"
    for i, j in enumerate(arm.joints, start=1):
        t, d, a, alpha, theta, m, r, I, Jm, lim = STANFORD[i]
        assert (j.type, j.d, j.a, j.link.mass) == (t, d, a, m)
        assert (j.alpha, j.theta) == pytest.approx((np.deg2rad(alpha), np.deg2rad(theta)), abs=1e-15)
        assert np.array_equal(j.link.com, r) and np.array_equal(j.link.inertia, np.diag(I))
        assert (j.motor.inertia, j.motor.gear_ratio) == (Jm, 1.0)
        scale = 1.0 if t == "P" else np.pi / 180.0
        assert np.allclose(j.limits, np.array(lim) * scale, atol=1e-12)


# ---- the generated README


def test_readme_is_current() -> None:
    path = readme_path()
    assert path.is_file(), "robots/README.md is missing: run `python -m app.library_doc`"
    assert path.read_text(encoding="utf-8") == render_readme(), (
        "robots/README.md is stale: regenerate it with `python -m app.library_doc` (or `robodyn robots --write-readme`)"
    )


def test_readme_documents_every_key() -> None:
    from app.robots import INERTIA_KEYS, JOINT_KEYS, LINK_KEYS, SHAPE_KEYS, TOP_KEYS

    text = render_readme()
    keys = TOP_KEYS | JOINT_KEYS | LINK_KEYS | set(INERTIA_KEYS) | set().union(*SHAPE_KEYS.values())
    quoted = set(re.findall(r"[A-Za-z_]+", " ".join(re.findall(r"`([^`]*)`", text))))
    missing = sorted(keys - quoted)
    assert not missing, f"README format section does not mention {missing}"
    for name in app.robot_names():
        assert f"| `{name}` |" in text


def test_signature_docstring_example_runs() -> None:
    import doctest

    import app.signature

    assert doctest.testmod(app.signature).failed == 0


def test_reach_is_the_distance_from_the_joint_1_axis() -> None:
    from app.library_doc import reach
    from app.robots import robot_from_dict

    joint = {"type": "R", "alpha": 0.0, "a": 0.0, "d": 0.3, "theta": 0.0, "limits": [-90.0, 90.0], "link": {"mass": 0.0}}
    arm = robot_from_dict({"name": "r", "title": "r", "convention": "modified", "joints": [joint], "tool": {"xyz": [0.5, 0.0, 0.2]}})
    assert reach(arm, samples=50) == pytest.approx(0.5, abs=1e-12)


def _inside(point: np.ndarray, sleeves) -> bool:
    """Whether ``point`` (3,) lies on the axis segment of one of the ``sleeves`` (cylinder primitives)."""
    for s in sleeves:
        p0, p1 = np.array(s.p0), np.array(s.p1)
        u = p1 - p0
        t = (point - p0) @ u / (u @ u)
        if 0.0 <= t <= 1.0 and np.linalg.norm(p0 + t * u - point) < 1e-9:
            return True
    return False


def test_rams_stay_in_their_sleeves_over_the_stroke(arm: app.Robot) -> None:
    """A prismatic link's ram (a tube along -z_i) keeps its tail inside the sleeve on link i-1 at both limits."""
    for k, joint in enumerate(arm.joints):
        if not joint.is_prismatic or k == 0:
            continue
        rams = [p for p in joint.link.shape if p.kind == "cylinder" and p.p0[:2] == p.p1[:2] == (0.0, 0.0)]
        ram = max(rams, key=lambda p: abs(p.p1[2] - p.p0[2]))
        sleeves = [p for p in arm.joints[k - 1].link.shape if p.kind == "cylinder" and p.inner_radius >= ram.radius]
        tail = np.array([0.0, 0.0, min(ram.p0[2], ram.p1[2]), 1.0])
        for q in joint.limits:
            slide = np.eye(4)
            slide[2, 3] = q
            assert _inside((arm.chain.T_parent_joint[k] @ slide @ tail)[:3], sleeves), (arm.name, k + 1, q)
