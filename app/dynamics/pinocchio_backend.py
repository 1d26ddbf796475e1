"""The same quantities from Pinocchio, for reference and speed.

Convention traps handled here and nowhere else: Pinocchio's spatial motions
are [linear; angular]; its C++ crba fills only the upper triangle of M; the
joint-frame chain maps one-to-one on revolute-z / prismatic-z joints whose
placement is Craig's fixed part Rx(alpha) Tx(a) Rz(theta) Tz(d).
"""

from __future__ import annotations

import threading
import weakref
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from app.chain import Chain

TOOL = "tool"


@dataclass(frozen=True, eq=False)
class PinocchioModel:
    """A pinocchio Model built from a Chain, a Data for the calling thread, and the tool frame id."""

    model: pin.Model
    data: pin.Data
    tool: int


def build_model(chain: Chain) -> tuple[pin.Model, int]:
    """pinocchio.Model of ``chain`` (joint i is RZ or PZ placed at T_parent_joint[i]) and its tool frame id."""
    model = pin.Model()
    model.name = "robodyn"
    parent = 0
    for i in range(chain.n):
        joint = pin.JointModelPZ() if chain.prismatic[i] else pin.JointModelRZ()
        parent = model.addJoint(parent, joint, pin.SE3(chain.T_parent_joint[i]), f"joint{i + 1}")
        inertia = pin.Inertia(float(chain.mass[i]), chain.com[i].copy(), chain.inertia[i].copy())
        model.appendBodyToJoint(parent, inertia, pin.SE3.Identity())
    frame = pin.Frame(TOOL, parent, 0, pin.SE3(chain.T_last_tool), pin.FrameType.OP_FRAME)
    tool = model.addFrame(frame)
    model.gravity = pin.Motion(np.concatenate([chain.gravity, np.zeros(3)]))
    return model, tool


_MODELS: "weakref.WeakKeyDictionary[Chain, tuple[pin.Model, int]]" = weakref.WeakKeyDictionary()
_LOCK = threading.Lock()
_THREAD = threading.local()


def model_of(chain: Chain) -> PinocchioModel:
    """The Pinocchio model of ``chain`` (built once, shared read-only) with this thread's own Data.

    pinocchio.Data is scratch space written by every algorithm, so two web
    sessions computing the same robot at once must not share one.
    """
    with _LOCK:
        if chain not in _MODELS:
            _MODELS[chain] = build_model(chain)
        model, tool = _MODELS[chain]
    datas = getattr(_THREAD, "datas", None)
    if datas is None:
        datas = _THREAD.datas = weakref.WeakKeyDictionary()
    if chain not in datas:
        datas[chain] = model.createData()
    return PinocchioModel(model=model, data=datas[chain], tool=tool)


def _symmetric_upper(M: np.ndarray) -> np.ndarray:
    """Full symmetric matrix from crba's upper triangle."""
    return np.triu(M) + np.triu(M, 1).T


def inverse_dynamics(chain: Chain, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> np.ndarray:
    pm = model_of(chain)
    return np.array([pin.rnea(pm.model, pm.data, *s) for s in zip(q, qd, qdd)]).reshape(q.shape)


def mass_matrix(chain: Chain, q: np.ndarray) -> np.ndarray:
    pm = model_of(chain)
    return np.array([_symmetric_upper(pin.crba(pm.model, pm.data, qi)) for qi in q]).reshape(q.shape + (chain.n,))


def gravity_vector(chain: Chain, q: np.ndarray) -> np.ndarray:
    pm = model_of(chain)
    return np.array([pin.computeGeneralizedGravity(pm.model, pm.data, qi) for qi in q]).reshape(q.shape)


def coriolis_vector(chain: Chain, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
    pm = model_of(chain)
    out = [pin.nonLinearEffects(pm.model, pm.data, a, b) - pin.computeGeneralizedGravity(pm.model, pm.data, a) for a, b in zip(q, qd)]
    return np.array(out).reshape(q.shape)


def coriolis_matrix(chain: Chain, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
    pm = model_of(chain)
    return np.array([pin.computeCoriolisMatrix(pm.model, pm.data, a, b).copy() for a, b in zip(q, qd)]).reshape(q.shape + (chain.n,))


def kinetic_energy(chain: Chain, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
    pm = model_of(chain)
    return np.array([pin.computeKineticEnergy(pm.model, pm.data, a, b) for a, b in zip(q, qd)])


def potential_energy(chain: Chain, q: np.ndarray) -> np.ndarray:
    pm = model_of(chain)
    return np.array([pin.computePotentialEnergy(pm.model, pm.data, a) for a in q])


def forward_dynamics(chain: Chain, q: np.ndarray, qd: np.ndarray, tau: np.ndarray) -> np.ndarray:
    pm = model_of(chain)
    return np.array([pin.aba(pm.model, pm.data, *s).copy() for s in zip(q, qd, tau)]).reshape(q.shape)


def tool_kinematics(chain: Chain, q: np.ndarray, qd: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Tool Jacobian (B, 6, n) and Jdot qd (B, 6), rows [v; omega], base axes (LOCAL_WORLD_ALIGNED)."""
    pm = model_of(chain)
    frame = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
    zero = np.zeros(chain.n)
    J, Jdqd = [], []
    for a, b in zip(q, qd):
        pin.forwardKinematics(pm.model, pm.data, a, b, zero)
        pin.updateFramePlacements(pm.model, pm.data)
        J.append(pin.computeFrameJacobian(pm.model, pm.data, a, pm.tool, frame))
        Jdqd.append(pin.getFrameClassicalAcceleration(pm.model, pm.data, pm.tool, frame).vector)
    return np.array(J).reshape(q.shape[:1] + (6, chain.n)), np.array(Jdqd).reshape(q.shape[:1] + (6,))


def all_terms(chain: Chain, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> dict[str, np.ndarray]:
    """Every per-sample quantity in one pass over B states: tau, M, c, C, g, K, P, J, Jdqd."""
    pm = model_of(chain)
    model, data = pm.model, pm.data
    frame = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
    zero = np.zeros(chain.n)
    out: dict[str, list] = {k: [] for k in ("tau", "M", "c", "C", "g", "K", "P", "J", "Jdqd")}
    for a, b, acc in zip(q, qd, qdd):
        out["tau"].append(pin.rnea(model, data, a, b, acc).copy())
        out["M"].append(_symmetric_upper(pin.crba(model, data, a)))
        g = pin.computeGeneralizedGravity(model, data, a).copy()
        out["g"].append(g)
        out["c"].append(pin.nonLinearEffects(model, data, a, b) - g)
        out["C"].append(pin.computeCoriolisMatrix(model, data, a, b).copy())
        out["K"].append(pin.computeKineticEnergy(model, data, a, b))
        out["P"].append(pin.computePotentialEnergy(model, data, a))
        pin.forwardKinematics(model, data, a, b, zero)
        pin.updateFramePlacements(model, data)
        out["J"].append(pin.computeFrameJacobian(model, data, a, pm.tool, frame))
        out["Jdqd"].append(pin.getFrameClassicalAcceleration(model, data, pm.tool, frame).vector)
    B, n = q.shape
    shapes = {"tau": (B, n), "M": (B, n, n), "c": (B, n), "C": (B, n, n), "g": (B, n), "K": (B,), "P": (B,), "J": (B, 6, n), "Jdqd": (B, 6)}
    return {k: np.array(v).reshape(shapes[k]) for k, v in out.items()}
