"""The command line: report formats, and one clear line (no traceback) for every kind of bad input."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import app

ROOT = Path(__file__).resolve().parent.parent


def robodyn(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "app", *args], capture_output=True, text=True, cwd=ROOT, timeout=300)


def test_report_ns_json_is_the_papers_worked_example() -> None:
    """31 samples from home to the paper's pose theta = (150, 45, -, 85, 25, 120) deg."""
    out = robodyn("report", "NS", "--format", "json")
    assert out.returncode == 0, out.stderr
    doc = json.loads(out.stdout)
    assert doc["robot"] == "NS" and len(doc["steps"]) == 31
    last = np.array(doc["steps"][-1]["q"])
    assert np.allclose(np.rad2deg(last[[0, 1, 3, 4, 5]]), [150, 45, 85, 25, 120])
    robot = app.load_robot("NS")
    step = doc["steps"][24]
    expected = app.inverse_dynamics(robot, step["q"], step["qd"], step["qdd"], method="pinocchio")
    assert np.allclose(step["tau"], expected, rtol=1e-9, atol=1e-9)


@pytest.mark.parametrize("fmt", ["table", "csv"])
def test_report_other_formats(fmt: str) -> None:
    out = robodyn("report", "NS", "--format", fmt, "--steps", "5", "--method", "lagrange_euler")
    assert out.returncode == 0, out.stderr
    assert ("step  24" not in out.stdout) and len(out.stdout.splitlines()) > 6


@pytest.mark.parametrize(
    "args, message",
    [
        (["report", "XYZ"], "unknown robot 'XYZ'"),
        (["report", "NS", "--q1", "1,2,3"], "--q1: must have 6 values, got 3"),
        (["report", "NS", "--q0", "0,0,abc,0,0,0"], "--q0: 'abc' is not a number"),
        (["report", "NS", "--q1", "0,45,5,0,0,0"], "--q1: joint 3 value 5 m is outside its limits"),
        (["report", "NS", "--q1", "400,45,0.5,0,0,0"], "--q1: joint 1 value 400 deg is outside its limits"),
        (["report", "NS", "--steps", "0"], "steps must be a positive integer"),
        (["report", "tests/bad_robots/does_not_exist.toml"], "no such robot file"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(args: list[str], message: str) -> None:
    out = robodyn(*args)
    assert out.returncode == 2
    assert message in out.stderr
    assert "Traceback" not in out.stderr and len(out.stderr.strip().splitlines()) == 1


ONE_JOINT = """
name = "bad"
title = "a one-joint robot with a negative mass"
convention = "modified"
[[joints]]
type = "R"
alpha = 0.0
a = 0.0
d = 0.0
theta = 0.0
limits = [-90.0, 90.0]
[joints.link]
mass = -3.0
com = [0.0, 0.0, 0.0]
inertia = { xx = 0.1, yy = 0.1, zz = 0.1, xy = 0.0, xz = 0.0, yz = 0.0 }
"""


def test_bad_robot_file_is_reported_with_file_joint_and_field(tmp_path: Path) -> None:
    bad = tmp_path / "bad.toml"
    bad.write_text(ONE_JOINT)
    out = robodyn("report", str(bad))
    assert out.returncode == 2 and "Traceback" not in out.stderr
    assert "bad.toml: joint 1, link.mass: must be >= 0, got -3" in out.stderr
