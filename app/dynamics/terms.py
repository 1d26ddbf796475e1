"""Every quantity the toolbox shows, for one state or a whole trajectory.

Per sample (toolbox paper eqs. 9-32): joint torques tau, the mass matrix M
and its eigenvalues, the Coriolis/centrifugal vector c and matrix C, the
gravity vector g, kinetic and potential energy K and P, the tool Jacobian J,
the Cartesian acceleration xdd = J qdd + Jdot qd (eq. 32), the Cartesian
force F with tau = J^T F (eq. 31) and forward-dynamics accelerations.  The
per-method work is batched over all samples (one call per backend, no loop
over time in Python for the textbook methods).
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np

from app.dynamics import actuators as act
from app.dynamics import lagrange_euler as le
from app.dynamics import newton_euler as ne
from app.dynamics import pinocchio_backend as pb
from app.dynamics.api import backend
from app.dynamics.cartesian import cartesian_force
from app.kinematics import as_batch, jacobian_at, jacobian_dot_at, joint_frames
from app.robot import Robot
from app.trajectory import Trajectory


@dataclass(frozen=True, eq=False)
class DynamicsTerms:
    """All dynamics terms at one state (shapes for n joints; [rad | m] units per joint type).

    q, qd, qdd (n,); tau (n,) [N m | N]; M (n, n); eig (n,) ascending
    eigenvalues of M; c (n,) = C qd; C (n, n); g (n,); K, P [J]; J (6, n)
    tool Jacobian rows [v; w] in the base frame; Jdqd (6,) = Jdot qd; xdd (6,)
    Cartesian acceleration [m/s^2; rad/s^2]; F (6,) Cartesian force/moment at
    the tool [N; N m], tau = J^T F (least squares, min norm, where J is
    singular); cond: condition number of J (finite); singular: J treated as
    rank deficient; qdd_fd (n,): forward dynamics of (q, qd, tau);
    T_tool (4, 4): tool pose in the base frame.
    """

    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    tau: np.ndarray
    M: np.ndarray
    eig: np.ndarray
    c: np.ndarray
    C: np.ndarray
    g: np.ndarray
    K: float | np.ndarray
    P: float | np.ndarray
    J: np.ndarray
    Jdqd: np.ndarray
    xdd: np.ndarray
    F: np.ndarray
    cond: float | np.ndarray
    singular: bool | np.ndarray
    qdd_fd: np.ndarray
    T_tool: np.ndarray
    method: str = "newton_euler"


@dataclass(frozen=True, eq=False)
class TrajectoryTerms(DynamicsTerms):
    """The same terms for N samples: every array gains a leading axis N; t (N,) [s]."""

    t: np.ndarray = None  # type: ignore[assignment]

    def __len__(self) -> int:
        return len(self.t)

    def __getitem__(self, k: int) -> DynamicsTerms:
        """The terms at sample k (0..N-1) as a DynamicsTerms."""
        values = {f.name: getattr(self, f.name) for f in fields(DynamicsTerms)}
        return DynamicsTerms(**{name: v if name == "method" else _item(v[k]) for name, v in values.items()})


def _item(x):
    return x.item() if isinstance(x, np.ndarray) and x.ndim == 0 else x


def _newton_euler_terms(robot: Robot, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> dict[str, np.ndarray]:
    """One batched RNE call of B (3n + 3) rows: tau, n mass-matrix columns, c, g, 2n Coriolis polarisations."""
    chain = robot.chain
    B, n = q.shape
    zero = np.zeros_like(q)
    h = ne.polarization_steps(qd)
    steps = np.einsum("b,jk->bjk", h, np.eye(n))
    rows_q = np.concatenate([q[:, None]] * (3 * n + 3), axis=1)
    rows_qd = np.concatenate([qd[:, None], np.zeros((B, n, n)), qd[:, None], zero[:, None], qd[:, None] + steps, qd[:, None] - steps], axis=1)
    rows_qdd = np.concatenate([qdd[:, None], np.broadcast_to(np.eye(n), (B, n, n)), zero[:, None], zero[:, None], np.zeros((B, 2 * n, n))], axis=1)
    grav = np.zeros((B, 3 * n + 3, 3))
    grav[:, 0] = grav[:, n + 2] = chain.gravity
    res = ne.rne(chain, rows_q.reshape(-1, n), rows_qd.reshape(-1, n), rows_qdd.reshape(-1, n), grav.reshape(-1, 3)).tau
    res = res.reshape(B, 3 * n + 3, n)
    M = res[:, 1 : n + 1].swapaxes(1, 2)
    cp, cm = res[:, n + 3 : 2 * n + 3].swapaxes(1, 2), res[:, 2 * n + 3 :].swapaxes(1, 2)
    return {
        "tau": res[:, 0],
        "M": (M + M.swapaxes(1, 2)) / 2.0,
        "c": res[:, n + 1],
        "g": res[:, n + 2],
        "C": ne.coriolis_matrix_from(cp, cm, h),
        "K": ne.kinetic_energy(chain, q, qd),
        "P": ne.potential_energy(chain, q),
    }


def _lagrange_euler_terms(robot: Robot, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> dict[str, np.ndarray]:
    """Link Jacobians once; M (eq. 10), analytic dM/dq -> Christoffel C, g (eq. 15), energies (eqs. 9, 11)."""
    chain = robot.chain
    jac = le.link_jacobians(chain, q)
    M = le.mass_matrix_from(chain, jac)
    C = le.coriolis_matrix_from(le.mass_matrix_derivative(chain, jac), qd)
    c = np.einsum("bij,bj->bi", C, qd)
    g = le.gravity_vector_from(chain, jac)
    return {
        "tau": np.einsum("bij,bj->bi", M, qdd) + c + g,
        "M": M,
        "c": c,
        "g": g,
        "C": C,
        "K": 0.5 * np.einsum("bi,bij,bj->b", qd, M, qd),
        "P": le.potential_energy_from(chain, jac),
    }


def _kinematic_terms(robot: Robot, q: np.ndarray, qd: np.ndarray, terms: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """Tool pose, and the Jacobian and Jdot qd unless the backend already gave them (Pinocchio does)."""
    chain = robot.chain
    frames = joint_frames(chain, q)
    out = {"T_tool": frames.T_tool}
    if "J" not in terms:
        p = frames.T_tool[:, :3, 3]
        out["J"] = jacobian_at(frames, chain.prismatic, p)
        out["Jdqd"] = np.einsum("bij,bj->bi", jacobian_dot_at(frames, chain.prismatic, p, qd), qd)
    return out


def _backend_terms(robot: Robot, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray, method: str) -> dict[str, np.ndarray]:
    backend(method)
    if method == "newton_euler":
        return _newton_euler_terms(robot, q, qd, qdd)
    if method == "lagrange_euler":
        return _lagrange_euler_terms(robot, q, qd, qdd)
    return pb.all_terms(robot.chain, q, qd, qdd)


def _compute(robot: Robot, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray, method: str, actuators: bool) -> dict:
    """Every term for B states as a dict of batched arrays."""
    terms = _backend_terms(robot, q, qd, qdd, method)
    if actuators:
        terms["tau"] = terms["tau"] + act.armature_torque(robot.chain, qdd)
        terms["M"] = terms["M"] + act.armature_matrix(robot.chain)[None]
    terms.update(_kinematic_terms(robot, q, qd, terms))
    terms["eig"] = np.linalg.eigvalsh(terms["M"])
    if method == "pinocchio" and not actuators:
        terms["qdd_fd"] = pb.forward_dynamics(robot.chain, q, qd, terms["tau"])
    else:
        rhs = terms["tau"] - terms["c"] - terms["g"]
        terms["qdd_fd"] = np.linalg.solve(terms["M"], rhs[..., None])[..., 0]
    terms["xdd"] = np.einsum("bij,bj->bi", terms["J"], qdd) + terms["Jdqd"]
    terms["F"], terms["cond"], terms["singular"] = cartesian_force(terms["J"], terms["tau"])
    terms.update(q=q, qd=qd, qdd=qdd, method=method)
    return terms


def analyze(robot: Robot, q, qd, qdd, method: str = "newton_euler", actuators: bool = False) -> DynamicsTerms:
    """Every dynamics term at one state q, qd, qdd (each (n,)) by ``method``."""
    (qb, _), (qdb, _), (qddb, _) = as_batch(q, robot.n), as_batch(qd, robot.n), as_batch(qdd, robot.n)
    if qb.shape[0] != 1 or qdb.shape != qb.shape or qddb.shape != qb.shape:
        raise ValueError(f"analyze takes one state of {robot.n} joint values each; use analyze_trajectory for batches")
    terms = _compute(robot, qb, qdb, qddb, method, actuators)
    return DynamicsTerms(**{k: v if k == "method" else _item(v[0]) for k, v in terms.items()})


def analyze_trajectory(robot: Robot, traj: Trajectory, method: str = "newton_euler", actuators: bool = False) -> TrajectoryTerms:
    """Every dynamics term at every sample of ``traj`` (vectorised over samples)."""
    terms = _compute(robot, traj.q, traj.qd, traj.qdd, method, actuators)
    return TrajectoryTerms(t=traj.t, **terms)
