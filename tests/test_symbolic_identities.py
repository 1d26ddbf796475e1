"""Identities of the symbolic derivation: tau = M qdd + c + g exactly, Newton-Euler == Lagrange-Euler, truncation, size."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import sympy as sp
from factory import random_robot, random_state
from symbolic_helpers import assert_identical, derived

from app.dynamics.newton_euler import rne
from app.robots import load_robot, robot_names
from app.symbolic import derive
from app.symbolic.lagrange import lagrange_euler

PAPER = ("pendulum2", "stanford3", "puma3")


@pytest.mark.parametrize("parameters", ["numeric", "symbolic"])
@pytest.mark.parametrize("name", PAPER)
def test_tau_is_M_qdd_plus_c_plus_g_exactly(name: str, parameters: str) -> None:
    """Expanded closed forms: tau_i - (M qdd + c + g)_i expands to exactly 0 (no identities needed)."""
    d = derived(name, parameters=parameters, actuators=True)
    assert d.expanded
    rhs = d.M * sp.Matrix(d.qdd) + sp.Matrix(d.c) + sp.Matrix(d.g)
    for i in range(d.joints):
        assert sp.expand(d.tau[i] - rhs[i]) == 0


def test_tau_is_M_qdd_plus_c_plus_g_for_a_random_arm() -> None:
    robot = random_robot(np.random.default_rng(11), 3)
    d = derive(robot, parameters="symbolic")
    rhs = d.M * sp.Matrix(d.qdd) + sp.Matrix(d.c) + sp.Matrix(d.g)
    assert all(sp.expand(d.tau[i] - rhs[i]) == 0 for i in range(3))


def _agree(robot, parameters: str, actuators: bool) -> None:
    ne = derive(robot, parameters=parameters, actuators=actuators)
    le = lagrange_euler(robot, parameters=parameters, actuators=actuators)
    for i in range(ne.joints):
        for j in range(ne.joints):
            assert_identical(ne.M[i, j], le.M[i, j], ne.q)
        assert_identical(ne.c[i], le.c[i], ne.q)
        assert_identical(ne.g[i], le.g[i], ne.q)


@pytest.mark.parametrize("name", PAPER)
def test_newton_euler_equals_lagrange_euler_symbolic(name: str) -> None:
    """M, c and g separately, symbolic parameters and actuator inertia, identical up to trig identities."""
    _agree(load_robot(name), "symbolic", True)


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_newton_euler_equals_lagrange_euler_random(seed: int) -> None:
    """Random 2-joint arms, both DH conventions, R and P joints, arbitrary angles (numeric parameters), exactly."""
    _agree(random_robot(np.random.default_rng(seed), 2), "numeric", False)


def test_newton_euler_equals_lagrange_euler_random_3dof_numerically() -> None:
    """A random 3-joint arm with symbolic parameters: the two closed forms evaluated at random states and values."""
    rng = np.random.default_rng(4)
    robot = random_robot(rng, 3)
    ne, le = derive(robot, parameters="symbolic"), lagrange_euler(robot, parameters="symbolic")
    for _ in range(3):
        q, qd, qdd = random_state(rng, robot)
        env = {**dict(zip(ne.q, q)), **dict(zip(ne.qd, qd)), **dict(zip(ne.qdd, qdd))}
        env.update({s: rng.uniform(-1, 1) for s in ne.parameter_symbols})
        for a, b in [(ne.M, le.M), (sp.Matrix(ne.c), sp.Matrix(le.c)), (sp.Matrix(ne.g), sp.Matrix(le.g))]:
            np.testing.assert_allclose(np.array(a.xreplace(env), dtype=float), np.array(b.xreplace(env), dtype=float), rtol=1e-10, atol=1e-10)


@pytest.mark.parametrize("name,k", [("puma560", 3), ("NS", 3), ("stanford", 4)])
def test_first_k_joints_are_the_arm_without_its_last_links(name: str, k: int) -> None:
    """joints=k equals the numeric Newton-Euler of the chain with links k+1.. massless (their effect removed)."""
    assert name in robot_names(), f"{name} must be in the library"
    robot = load_robot(name)
    chain = robot.chain
    light = dataclasses.replace(chain, mass=np.where(np.arange(robot.n) < k, chain.mass, 0.0), inertia=chain.inertia * (np.arange(robot.n) < k)[:, None, None])
    q, qd, qdd = random_state(np.random.default_rng(2), robot, batch=8)
    ref = rne(light, q, qd, qdd, chain.gravity).tau[:, :k]
    ours = derived(name, joints=k).function()(q[:, :k], qd[:, :k], qdd[:, :k])
    np.testing.assert_allclose(ours, ref, rtol=1e-9, atol=1e-9 * np.max(np.abs(ref)))


def test_puma560_symbolic_inverse_dynamics_within_the_sympybotics_anchor() -> None:
    """Operation counts (deterministic) of the 6-DOF PUMA 560, symbolic inertial parameters: <= 515 mult, <= 472 add."""
    assert "puma560" in robot_names()
    ops = derived("puma560", parameters="symbolic").ops
    assert ops.multiplications <= 515 and ops.additions <= 472
    assert ops.trig <= 12


def test_parallel_axes_come_out_as_angle_sums() -> None:
    """PUMA joints 2, 3 are parallel: the gravity terms hold sin(q2 + q3) and no trig products."""
    d = derived("puma3", parameters="symbolic")
    q2, q3 = d.q[1], d.q[2]
    assert d.g[2].has(sp.sin(q2 + q3)) or d.g[2].has(sp.cos(q2 + q3))
    for gi in d.g:
        for term in sp.Add.make_args(sp.expand(gi)):
            trig = [f for f in sp.Mul.make_args(term) if f.has(sp.sin, sp.cos)]
            assert len(trig) <= 1, term
    pendulum = derived("pendulum2")
    assert pendulum.g[1].has(sp.sin(pendulum.q[0] + pendulum.q[1]))


def test_bad_arguments() -> None:
    robot = load_robot("pendulum2")
    for joints in (0, 3, -1, 1.5, True):
        with pytest.raises(ValueError, match="joints"):
            derive(robot, joints=joints)
    with pytest.raises(ValueError, match="parameters"):
        derive(robot, parameters="exact")
