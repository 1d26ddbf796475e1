"""``derive(robot)``: closed-form equations of motion tau = M(q) qdd + c(q, qd) + g(q).

One symbolic Newton-Euler recursion (app.symbolic.newton_euler) gives

* four straight-line programs (tau, M, c, g) with common subexpressions
  shared -- the operation counts, the numeric functions and the generated
  Python/C come from these (M: one recursion per column, qdd = e_j, qd = g = 0);
* the closed forms tau, M, c, g (app.symbolic.closed): for up to
  ``EXPAND_JOINTS`` joints expanded, sorted sums of monomials from the
  angle-summed recursion; beyond, the programs substituted back on first
  access (shared expression trees: expanding six joints takes 6-20 s and
  gives ~10^3 terms per joint).

Parameters: ``"numeric"`` puts the robot file's values in as numbers (zeros
vanish); ``"symbolic"`` keeps the barycentric symbols of app.symbolic.params
(m_i, MX_i, MY_i, MZ_i, XX_i .. ZZ_i about the joint-frame origin, Ia_i with
actuators, g the gravity magnitude along the file's gravity direction).  DH
lengths and angles are always the file's numbers, made exact where they are
0, +-1 or multiples of 90 deg.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Protocol

import numpy as np
import sympy as sp

from app.robot import Robot
from app.symbolic.closed import closed_forms
from app.symbolic.codegen import Signature
from app.symbolic.derivation import Derivation
from app.symbolic.newton_euler import Mode, Motion, newton_euler
from app.symbolic.ops import program_ops
from app.symbolic.params import GRAVITY, LinkParameters, actuator_symbol, gravity_direction, numeric_link, numeric_values, symbolic_link
from app.symbolic.program import Builder, Program, finish
from app.symbolic.trig import JointGeometry, exact, joint_geometry

EXPAND_JOINTS = 3
PARAMETER_MODES = ("numeric", "symbolic")


class DerivationCancelled(Exception):
    """Raised by :func:`derive` when its ``cancel`` event is set."""


class CancelEvent(Protocol):
    def is_set(self) -> bool: ...


class _Steps:
    """Counts recursion steps, reports ``progress(fraction, message)`` and polls ``cancel`` at each."""

    def __init__(self, total: int, progress: Callable[[float, str], None] | None, cancel: CancelEvent | None) -> None:
        self.total, self.done = max(total, 1), 0
        self.progress, self.cancel = progress, cancel
        self.stage = ""

    def __call__(self, message: str) -> None:
        if self.cancel is not None and self.cancel.is_set():
            raise DerivationCancelled(f"derivation cancelled at {self.stage}: {message}")
        self.done += 1
        if self.progress is not None:
            self.progress(min(self.done / self.total, 1.0), f"{self.stage}: {message}")


@dataclass(frozen=True)
class Model:
    """Everything the recursions need: geometry, parameters, symbols and the gravity vector."""

    geo: tuple[JointGeometry, ...]
    pars: tuple[LinkParameters, ...]
    q: tuple[sp.Symbol, ...]
    qd: tuple[sp.Symbol, ...]
    qdd: tuple[sp.Symbol, ...]
    gravity: tuple[sp.Expr, sp.Expr, sp.Expr]
    gravity_value: sp.Expr
    armature: tuple[sp.Expr, ...] | None


def joint_symbols(k: int) -> tuple[tuple[sp.Symbol, ...], tuple[sp.Symbol, ...], tuple[sp.Symbol, ...]]:
    """q_i, qdot_i, qddot_i for i = 1..k (real)."""
    q, qd, qdd = (tuple(sp.Symbol(f"{stem}_{i + 1}", real=True) for i in range(k)) for stem in ("q", "qdot", "qddot"))
    return q, qd, qdd


def model_of(robot: Robot, k: int, symbolic: bool, actuators: bool) -> Model:
    """The first ``k`` joints of ``robot`` as the recursions see them (numeric or symbolic parameters)."""
    chain = robot.chain
    q, qd, qdd = joint_symbols(k)
    pars = tuple(symbolic_link(i + 1) if symbolic else numeric_link(chain, i) for i in range(k))
    g_value = GRAVITY if symbolic else exact(float(np.linalg.norm(chain.gravity)))
    armature = None
    if actuators:
        armature = tuple(actuator_symbol(i + 1) if symbolic else exact(chain.armature[i]) for i in range(k))
    direction = gravity_direction(chain)
    return Model(joint_geometry(chain, q), pars, q, qd, qdd, tuple(GRAVITY * x for x in direction), g_value, armature)  # type: ignore[arg-type]


def _program(model: Model, motions: Sequence[Motion], pick: Callable[[list[list[sp.Expr]]], list[sp.Expr]], armature: bool, steps: _Steps) -> Program:
    """One builder over several recursions (shared temporaries); ``pick`` chooses the outputs."""
    builder = Builder()
    mode = Mode(builder.let, builder.trig, eager=True)
    put = {GRAVITY: model.gravity_value}
    results = []
    for motion in motions:
        grav = tuple(sp.sympify(x).xreplace(put) for x in motion.gravity)
        motion = Motion(motion.q, motion.qd, motion.qdd, grav)  # type: ignore[arg-type]
        results.append(newton_euler(mode, model.geo, motion, model.pars, model.armature if armature else None, steps))
    return finish(builder, pick(results))


def _programs(model: Model, steps: _Steps) -> dict[str, Program]:
    n = len(model.q)
    zero, still = (sp.S.Zero,) * n, (sp.S.Zero,) * 3
    unit = [tuple(sp.S.One if i == j else sp.S.Zero for i in range(n)) for j in range(n)]
    full = Motion(model.q, model.qd, model.qdd, model.gravity)
    steps.stage = "inverse dynamics tau"
    out = {"tau": _program(model, [full], lambda r: r[0], True, steps)}
    steps.stage = "mass matrix M"
    columns = [Motion(model.q, zero, unit[j], still) for j in range(n)]
    out["M"] = _program(model, columns, lambda r: [r[max(i, j)][min(i, j)] for i in range(n) for j in range(n)], True, steps)
    steps.stage = "Coriolis and centrifugal c"
    out["c"] = _program(model, [Motion(model.q, model.qd, zero, still)], lambda r: r[0], False, steps)
    steps.stage = "gravity g"
    out["g"] = _program(model, [Motion(model.q, zero, zero, model.gravity)], lambda r: r[0], False, steps)
    return out


def _signatures(model: Model, params: tuple[sp.Symbol, ...]) -> dict[str, Signature]:
    n = len(model.q)
    extra = (("p", params),) if params else ()
    return {
        "tau": Signature("robodyn_tau", (("q", model.q), ("qd", model.qd), ("qdd", model.qdd)) + extra, "tau", (n,)),
        "M": Signature("robodyn_M", (("q", model.q),) + extra, "M", (n, n)),
        "c": Signature("robodyn_c", (("q", model.q), ("qd", model.qd)) + extra, "c", (n,)),
        "g": Signature("robodyn_g", (("q", model.q),) + extra, "g", (n,)),
    }


def checked_joints(robot: Robot, joints: int | None, parameters: str) -> int:
    """The number of joints to derive, or ValueError for a bad ``joints`` / ``parameters``."""
    k = robot.n if joints is None else joints
    if isinstance(k, bool) or not isinstance(k, (int, np.integer)) or not 1 <= k <= robot.n:
        raise ValueError(f"joints must be an integer from 1 to {robot.n} for robot {robot.name!r}, got {joints!r}")
    if parameters not in PARAMETER_MODES:
        raise ValueError(f"parameters must be 'numeric' or 'symbolic', got {parameters!r}")
    return int(k)


def derive(
    robot: Robot | str,
    joints: int | None = None,
    parameters: str = "numeric",
    *,
    actuators: bool = False,
    progress: Callable[[float, str], None] | None = None,
    cancel: CancelEvent | None = None,
) -> Derivation:
    """Derive tau = M qdd + c + g of ``robot``'s first ``joints`` joints (default all).

    robot: a Robot or a library name / .toml path; parameters: "numeric" or
    "symbolic" (see the module docstring); actuators: add Ia_i qdd_i (the
    Piogram paper's eqs. 19-20; numeric: the file's G^2 Jm).  ``progress``
    gets (fraction in [0, 1], message) after every recursion step; ``cancel``
    (e.g. a threading.Event) is polled at the same points and raises
    DerivationCancelled once set.  Raises ValueError for a bad ``joints`` or
    ``parameters`` (and RobotFileError for an unknown robot name).
    """
    if isinstance(robot, str):
        from app.robots import load_robot

        robot = load_robot(robot)
    start = time.perf_counter()
    k = checked_joints(robot, joints, parameters)
    symbolic = parameters == "symbolic"
    model = model_of(robot, k, symbolic, actuators)
    expand = k <= EXPAND_JOINTS
    steps = _Steps(2 * k * (3 + k + int(expand)), progress, cancel)
    programs = _programs(model, steps)
    steps.stage = "closed forms"
    full = Motion(model.q, model.qd, model.qdd, model.gravity)
    forms = closed_forms(model.geo, full, model.pars, model.armature, model.gravity_value, steps) if expand else None
    ops = {key: program_ops(p) for key, p in programs.items()}
    values = numeric_values(robot.chain, k, actuators) if symbolic else {}
    params = tuple(values)
    return Derivation(
        robot_name=robot.name,
        joints=k,
        parameters=parameters,
        actuators=actuators,
        q=model.q,
        qd=model.qd,
        qdd=model.qdd,
        expanded=expand,
        programs=programs,
        ops=ops["tau"],
        term_ops=ops,
        seconds=time.perf_counter() - start,
        parameter_symbols=params,
        parameter_values=tuple(values[s] for s in params),
        _sigs=_signatures(model, params),
        _forms=forms,
    )
