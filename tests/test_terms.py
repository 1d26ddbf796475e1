"""analyze / analyze_trajectory: every field, consistent between one state and a trajectory,
the Cartesian relations (eqs. 30-32), and behaviour at singular configurations."""

from __future__ import annotations

import json

import numpy as np
import pytest

import app
from app.report import csv_header, records, to_csv, to_json


@pytest.fixture(scope="module")
def ns() -> app.Robot:
    return app.load_robot("NS")


@pytest.fixture(scope="module")
def run(ns: app.Robot) -> app.TrajectoryTerms:
    return app.analyze_trajectory(ns, app.trajectory(ns, ns.pose("home"), ns.pose("goal")))


def test_trajectory_terms_equal_single_state_terms(ns: app.Robot, run: app.TrajectoryTerms) -> None:
    for k in (0, 16, 24, 30):
        one = app.analyze(ns, run.q[k], run.qd[k], run.qdd[k])
        step = run[k]
        for name in ("tau", "M", "c", "C", "g", "eig", "J", "xdd", "F", "qdd_fd", "T_tool"):
            assert np.allclose(getattr(one, name), getattr(step, name), rtol=1e-12, atol=1e-12), name
        assert one.K == pytest.approx(step.K) and one.P == pytest.approx(step.P)


def test_shapes(ns: app.Robot, run: app.TrajectoryTerms) -> None:
    n = ns.n
    assert len(run) == 31
    assert run.M.shape == (31, n, n) and run.C.shape == (31, n, n) and run.J.shape == (31, 6, n)
    assert run.tau.shape == run.c.shape == run.g.shape == run.eig.shape == (31, n)
    assert run.xdd.shape == run.F.shape == (31, 6) and run.K.shape == run.P.shape == (31,)


def test_cartesian_force_maps_back_to_joint_torques(run: app.TrajectoryTerms) -> None:
    """tau = J^T F (eq. 31) wherever J is regular."""
    regular = ~run.singular
    assert regular.any()
    assert np.allclose(np.einsum("bji,bj->bi", run.J, run.F)[regular], run.tau[regular], atol=1e-8)


def test_cartesian_acceleration_is_the_rate_of_the_tool_twist(ns: app.Robot) -> None:
    """xdd = J qdd + Jdot qd (eq. 32) against a time derivative of J qd along a fine trajectory."""
    traj = app.trajectory(ns, ns.pose("home"), ns.pose("goal"), steps=2000)
    terms = app.analyze_trajectory(ns, traj)
    twist = np.einsum("bij,bj->bi", terms.J, traj.qd)
    rate = np.gradient(twist, traj.t, axis=0)
    assert np.allclose(rate[5:-5], terms.xdd[5:-5], atol=1e-4 * np.abs(terms.xdd).max())


def test_forward_dynamics_recovers_the_trajectory_accelerations(run: app.TrajectoryTerms) -> None:
    assert np.allclose(run.qdd_fd, run.qdd, atol=1e-9)


def test_singular_configuration_gives_finite_least_squares_force(ns: app.Robot) -> None:
    """Euler wrist with q5 = 0: joints 4 and 6 are coaxial, J loses rank; F stays finite."""
    q = ns.pose("goal")
    q[4] = 0.0
    terms = app.analyze(ns, q, np.full(ns.n, 0.3), np.full(ns.n, 0.2))
    assert terms.singular and np.isfinite(terms.cond) and terms.cond > 1e10
    assert np.all(np.isfinite(terms.F))
    residual = terms.J.T @ terms.F - terms.tau
    U, s, Vt = np.linalg.svd(terms.J)
    null_dir = Vt[-1]
    assert np.allclose(residual, -(null_dir @ terms.tau) * null_dir, atol=1e-8), "residual is the unreachable component only"


def test_report_json_has_one_entry_per_sample(ns: app.Robot, run: app.TrajectoryTerms) -> None:
    doc = json.loads(to_json(ns, run))
    assert doc["robot"] == "NS" and doc["method"] == "newton_euler" and len(doc["steps"]) == 31
    for key in ("t", "q", "qd", "qdd", "tau", "M", "c", "g", "K", "P", "eig", "xdd", "F"):
        assert key in doc["steps"][0], key
    assert np.allclose(doc["steps"][24]["tau"], run.tau[24])
    assert records(run)[16]["M"] == run.M[16].tolist()


def test_report_csv_round_trips(ns: app.Robot, run: app.TrajectoryTerms) -> None:
    lines = to_csv(run).splitlines()
    header = lines[0].split(",")
    assert header == csv_header(ns.n) and len(lines) == 32
    row = dict(zip(header, lines[25].split(",")))
    assert float(row["tau2"]) == run.tau[24][1] and float(row["M34"]) == run.M[24][2, 3]
