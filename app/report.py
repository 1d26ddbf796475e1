"""A whole run (robot, trajectory, every dynamics term) as JSON, CSV or a text table.

Shared by ``robodyn report`` and the app's download button.  Values are SI
(rad, m, N m, N, J); ``units`` in the JSON says so field by field.
"""

from __future__ import annotations

import csv
import io
import json

import numpy as np

from app.dynamics.terms import TrajectoryTerms
from app.robot import Robot

VECTOR_FIELDS = ("q", "qd", "qdd", "tau", "c", "g", "eig", "xdd", "F", "qdd_fd")
MATRIX_FIELDS = ("M", "C", "J")
SCALAR_FIELDS = ("K", "P", "cond")
UNITS = {
    "t": "s",
    "q": "rad | m (per joint type)",
    "qd": "rad/s | m/s",
    "qdd": "rad/s^2 | m/s^2",
    "tau": "N m | N",
    "c": "N m | N",
    "g": "N m | N",
    "M": "kg m^2 | kg m | kg",
    "C": "kg m^2/s | kg/s",
    "eig": "eigenvalues of M, ascending",
    "K": "J",
    "P": "J",
    "xdd": "tool [m/s^2 x3; rad/s^2 x3], base frame",
    "F": "tool [N x3; N m x3], base frame, tau = J^T F",
    "J": "tool geometric Jacobian, rows [v; w], base frame",
    "cond": "condition number of J",
    "qdd_fd": "forward dynamics of (q, qd, tau)",
}


def records(terms: TrajectoryTerms) -> list[dict]:
    """One plain-Python dict per sample: k, t and every field of :data:`UNITS`."""
    out = []
    for k in range(len(terms)):
        row: dict = {"k": k, "t": float(terms.t[k])}
        for name in VECTOR_FIELDS + MATRIX_FIELDS:
            row[name] = np.asarray(getattr(terms, name)[k]).tolist()
        for name in SCALAR_FIELDS:
            row[name] = float(getattr(terms, name)[k])
        row["singular"] = bool(terms.singular[k])
        out.append(row)
    return out


def to_json(robot: Robot, terms: TrajectoryTerms, extra: dict | None = None) -> str:
    """``{"robot", "method", "joint_types", "units", "steps": [...]}`` as JSON text."""
    doc = {
        "robot": robot.name,
        "title": robot.title,
        "method": terms.method,
        "joint_types": robot.joint_types,
        "units": UNITS,
        **(extra or {}),
        "steps": records(terms),
    }
    return json.dumps(doc, indent=1)


def csv_header(n: int) -> list[str]:
    """Column names: k, t, q1..qn, ..., M11..Mnn, ..., K, P, cond, singular."""
    cols = ["k", "t"]
    for name in VECTOR_FIELDS:
        width = 6 if name in ("xdd", "F") else n
        cols += [f"{name}{i + 1}" for i in range(width)]
    cols += [f"M{i + 1}{j + 1}" for i in range(n) for j in range(n)]
    return cols + list(SCALAR_FIELDS) + ["singular"]


def to_csv(terms: TrajectoryTerms) -> str:
    """One row per sample, columns of :func:`csv_header` (C and J are in the JSON only)."""
    n = terms.q.shape[1]
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(csv_header(n))
    for k in range(len(terms)):
        row = [k, repr(float(terms.t[k]))]
        for name in VECTOR_FIELDS:
            row += [repr(float(v)) for v in getattr(terms, name)[k]]
        row += [repr(float(v)) for v in terms.M[k].ravel()]
        row += [repr(float(getattr(terms, name)[k])) for name in SCALAR_FIELDS]
        writer.writerow(row + [int(terms.singular[k])])
    return buf.getvalue()


def _line(label: str, values: np.ndarray, width: int = 12) -> str:
    return f"  {label:<14}" + "".join(f"{v:>{width}.5g}" for v in values)


def to_table(robot: Robot, terms: TrajectoryTerms) -> str:
    """Human-readable text: for each sample the joint vectors, M, energies and Cartesian terms."""
    to_user = np.where(robot.chain.prismatic, 1.0, 180.0 / np.pi)
    units = "/".join(j.unit for j in robot.joints)
    lines = [f"{robot.name}: {robot.title} -- method {terms.method}, {len(terms) - 1} steps over {terms.t[-1]:g} s"]
    for k in range(len(terms)):
        lines.append(f"step {k:>3}  t = {terms.t[k]:.4f} s   K = {terms.K[k]:.6g} J   P = {terms.P[k]:.6g} J   cond(J) = {terms.cond[k]:.4g}{'  SINGULAR' if terms.singular[k] else ''}")
        lines.append(_line(f"q [{units}]"[:14], terms.q[k] * to_user))
        lines.append(_line("qd", terms.qd[k] * to_user))
        lines.append(_line("qdd", terms.qdd[k] * to_user))
        for name in ("tau", "c", "g", "eig"):
            lines.append(_line(name if name != "eig" else "eig(M)", getattr(terms, name)[k]))
        for i, row in enumerate(terms.M[k]):
            lines.append(_line(f"M row {i + 1}", row))
        lines.append(_line("xdd (v, w)", terms.xdd[k]))
        lines.append(_line("F (f, m)", terms.F[k]))
    return "\n".join(lines) + "\n"
