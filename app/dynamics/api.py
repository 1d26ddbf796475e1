"""Public dynamics functions with a ``method`` switch.

Every function accepts one state, (n,) arrays, or a batch, (N, n) arrays, and
returns results with the same leading axis.  ``method`` picks the
formulation: "newton_euler" (toolbox paper eqs. 16-28), "lagrange_euler"
(eqs. 9-15) or "pinocchio" (the reference library).  ``actuators=True`` adds
the reflected rotor inertia G^2 Jm of the robot file's motors (a separate
term, see :mod:`app.dynamics.actuators`).
"""

from __future__ import annotations

from types import ModuleType

import numpy as np

from app.dynamics import actuators as act
from app.dynamics import lagrange_euler, newton_euler, pinocchio_backend
from app.kinematics import as_batch
from app.robot import Robot

METHODS: dict[str, ModuleType] = {
    "newton_euler": newton_euler,
    "lagrange_euler": lagrange_euler,
    "pinocchio": pinocchio_backend,
}
METHOD_TITLES = {"newton_euler": "Newton-Euler", "lagrange_euler": "Lagrange-Euler", "pinocchio": "Pinocchio (reference)"}


def backend(method: str) -> ModuleType:
    """The module implementing ``method``; ValueError naming the choices otherwise."""
    try:
        return METHODS[method]
    except (KeyError, TypeError):
        raise ValueError(f"unknown method {method!r}; use one of {', '.join(METHODS)}") from None


def _batched(robot: Robot, *arrays: np.ndarray) -> tuple[list[np.ndarray], bool]:
    out, single = [], False
    for k, x in enumerate(arrays):
        xb, s = as_batch(x, robot.n)
        if k and xb.shape != out[0].shape:
            raise ValueError(f"joint arrays must share one shape, got {out[0].shape} and {xb.shape}")
        out.append(xb)
        single = s if k == 0 else single
    return out, single


def _result(x: np.ndarray, single: bool) -> np.ndarray:
    return x[0] if single else x


def inverse_dynamics(robot: Robot, q, qd, qdd, method: str = "newton_euler", actuators: bool = False) -> np.ndarray:
    """Joint torques/forces tau = M(q) qdd + c(q, qd) + g(q) [N m | N], shape like q."""
    (qb, qdb, qddb), single = _batched(robot, q, qd, qdd)
    tau = backend(method).inverse_dynamics(robot.chain, qb, qdb, qddb)
    if actuators:
        tau = tau + act.armature_torque(robot.chain, qddb)
    return _result(tau, single)


def mass_matrix(robot: Robot, q, method: str = "newton_euler", actuators: bool = False) -> np.ndarray:
    """M(q) (n, n) or (N, n, n), symmetric positive definite [kg m^2 | kg]."""
    (qb,), single = _batched(robot, q)
    M = backend(method).mass_matrix(robot.chain, qb)
    if actuators:
        M = M + act.armature_matrix(robot.chain)[None]
    return _result(M, single)


def coriolis_vector(robot: Robot, q, qd, method: str = "newton_euler") -> np.ndarray:
    """c(q, qd): centrifugal and Coriolis torques/forces, shape like q."""
    (qb, qdb), single = _batched(robot, q, qd)
    return _result(backend(method).coriolis_vector(robot.chain, qb, qdb), single)


def coriolis_matrix(robot: Robot, q, qd, method: str = "newton_euler") -> np.ndarray:
    """C(q, qd) (n, n) or (N, n, n) with C qd = c and Mdot - 2C skew-symmetric (Christoffel form)."""
    (qb, qdb), single = _batched(robot, q, qd)
    return _result(backend(method).coriolis_matrix(robot.chain, qb, qdb), single)


def gravity_vector(robot: Robot, q, method: str = "newton_euler") -> np.ndarray:
    """g(q): gravity torques/forces, shape like q."""
    (qb,), single = _batched(robot, q)
    return _result(backend(method).gravity_vector(robot.chain, qb), single)


def kinetic_energy(robot: Robot, q, qd, method: str = "newton_euler") -> np.ndarray | float:
    """K = qd^T M qd / 2 [J]: a float, or (N,) for a batch."""
    (qb, qdb), single = _batched(robot, q, qd)
    K = backend(method).kinetic_energy(robot.chain, qb, qdb)
    return float(K[0]) if single else K


def potential_energy(robot: Robot, q, method: str = "newton_euler") -> np.ndarray | float:
    """P = -sum m_i g . p_ci [J] (zero with all COMs at the base origin): a float, or (N,)."""
    (qb,), single = _batched(robot, q)
    P = backend(method).potential_energy(robot.chain, qb)
    return float(P[0]) if single else P


def forward_dynamics(robot: Robot, q, qd, tau, method: str = "newton_euler", actuators: bool = False) -> np.ndarray:
    """Joint accelerations qdd solving M(q) qdd = tau - c(q, qd) - g(q), shape like q.

    Pinocchio uses its articulated-body algorithm (without actuators); the
    textbook methods solve with their own M, c and g.
    """
    (qb, qdb, taub), single = _batched(robot, q, qd, tau)
    chain = robot.chain
    if method == "pinocchio" and not actuators:
        return _result(pinocchio_backend.forward_dynamics(chain, qb, qdb, taub), single)
    M = mass_matrix(robot, qb, method, actuators)
    rhs = taub - coriolis_vector(robot, qb, qdb, method) - gravity_vector(robot, qb, method)
    return _result(np.linalg.solve(M, rhs[..., None])[..., 0], single)
