"""Golden values for the PUMA 560 from an independent implementation.

Robotics Toolbox for Python 1.5.0 (Corke), friction off, evaluated at its
nominal pose qn = (0, 45, 180, 0, 45, 0) deg with fixed qd, qdd: see
tests/golden/puma560_rtb.json for provenance.  Its gravity load at qn,
(0, 31.6399, 6.0351, 0, 0.0283, 0) N m, is also the value printed in the
toolbox's documentation.  RTB folds the rotor inertia G^2 Jm into M and rne,
so those compare with ``actuators=True``; without it M differs by exactly
diag(G^2 Jm).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import app

GOLDEN = json.loads((Path(__file__).parent / "golden" / "puma560_rtb.json").read_text())
METHODS = ("newton_euler", "lagrange_euler", "pinocchio")


@pytest.fixture(scope="module")
def puma() -> app.Robot:
    return app.load_robot("puma560")


@pytest.fixture(scope="module")
def state() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    return np.deg2rad(GOLDEN["qn_deg"]), np.array(GOLDEN["qd"]), np.array(GOLDEN["qdd"])


@pytest.mark.parametrize("method", METHODS)
def test_gravity_load_at_qn(puma: app.Robot, state, method: str) -> None:
    assert np.allclose(app.gravity_vector(puma, state[0], method=method), GOLDEN["gravload_qn"], atol=1e-10)
    assert np.allclose(app.gravity_vector(puma, state[0], method=method), [0, 31.6399, 6.0351, 0, 0.0283, 0], atol=5e-5)


@pytest.mark.parametrize("method", METHODS)
def test_mass_matrix_at_qn(puma: app.Robot, state, method: str) -> None:
    M = app.mass_matrix(puma, state[0], method=method, actuators=True)
    assert np.allclose(M, GOLDEN["inertia_qn"], rtol=1e-10, atol=1e-12)
    armature = np.array(GOLDEN["G"]) ** 2 * np.array(GOLDEN["Jm"])
    assert np.allclose(app.mass_matrix(puma, state[0], method=method), np.array(GOLDEN["inertia_qn"]) - np.diag(armature), atol=1e-12)


@pytest.mark.parametrize("method", METHODS)
def test_inverse_dynamics_and_coriolis_at_qn(puma: app.Robot, state, method: str) -> None:
    q, qd, qdd = state
    assert np.allclose(app.inverse_dynamics(puma, q, qd, qdd, method=method, actuators=True), GOLDEN["rne_qn_qd_qdd"], rtol=1e-10, atol=1e-12)
    assert np.allclose(app.coriolis_matrix(puma, q, qd, method=method), GOLDEN["coriolis_qn_qd"], rtol=1e-10, atol=1e-12)


def test_kinematics_at_qn(puma: app.Robot, state) -> None:
    assert np.allclose(app.tool_pose(puma, state[0]), GOLDEN["fkine_qn"], atol=1e-12)
    assert np.allclose(app.jacobian(puma, state[0]), GOLDEN["jacob0_qn"], atol=1e-12)
