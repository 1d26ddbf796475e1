"""Every library robot: the derived equations equal the numeric Newton-Euler (app.dynamics.newton_euler)."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from factory import random_state
from symbolic_helpers import derived

from app.dynamics.newton_euler import coriolis_vector, gravity_vector, mass_matrix, rne
from app.robots import load_robot, robot_names

NAMES = robot_names()
RTOL = 1e-9


def close(ours: np.ndarray, ref: np.ndarray) -> None:
    np.testing.assert_allclose(ours, ref, rtol=RTOL, atol=RTOL * max(float(np.max(np.abs(ref))), 1.0))


@pytest.mark.parametrize("name", NAMES)
def test_tau_matches_numeric_newton_euler(name: str) -> None:
    robot = load_robot(name)
    q, qd, qdd = random_state(np.random.default_rng(len(name)), robot, batch=25)
    d = derived(name)
    close(d.function()(q, qd, qdd), rne(robot.chain, q, qd, qdd, robot.chain.gravity).tau)


@pytest.mark.parametrize("name", NAMES)
def test_M_c_g_match_numeric(name: str) -> None:
    robot, chain = load_robot(name), load_robot(name).chain
    q, qd, _ = random_state(np.random.default_rng(7), robot, batch=10)
    f = derived(name).functions()
    close(f["M"](q), mass_matrix(chain, q))
    close(f["c"](q, qd), coriolis_vector(chain, q, qd))
    close(f["g"](q), gravity_vector(chain, q))


@pytest.mark.parametrize("name", NAMES)
def test_symbolic_parameters_with_file_values_equal_numeric(name: str) -> None:
    robot = load_robot(name)
    q, qd, qdd = random_state(np.random.default_rng(3), robot, batch=10)
    sym, num = derived(name, parameters="symbolic"), derived(name)
    assert sym.parameter_symbols and not num.parameter_symbols
    close(sym.function()(q, qd, qdd), num.function()(q, qd, qdd))
    for key in ("M", "c", "g"):
        args = (q, qd)[: 2 if key == "c" else 1]
        close(sym.functions()[key](*args), num.functions()[key](*args))


@pytest.mark.parametrize("name", [n for n in NAMES if np.any(load_robot(n).chain.armature > 0)])
def test_actuator_inertia(name: str) -> None:
    """actuators=True adds Ia_i qdd_i with Ia = G^2 Jm from the file (eqs. 19-20)."""
    robot = load_robot(name)
    chain = robot.chain
    q, qd, qdd = random_state(np.random.default_rng(5), robot, batch=5)
    d = derived(name, actuators=True)
    close(d.function()(q, qd, qdd), rne(chain, q, qd, qdd, chain.gravity).tau + chain.armature * qdd)
    close(d.mass_matrix_function()(q), mass_matrix(chain, q) + np.diag(chain.armature))


@pytest.mark.parametrize("name", NAMES)
def test_exact_zeros_and_unit_factors(name: str) -> None:
    """No rounding residue survives into the programs (cos 90 deg = 6e-17 and the like): every float > 1e-10."""
    for program in derived(name).programs.values():
        exprs = [e for _, e in program.assignments] + [sp.sympify(o) for o in program.outputs]
        for expr in exprs:
            assert all(abs(float(f)) > 1e-10 for f in expr.atoms(sp.Float)), (name, expr)
