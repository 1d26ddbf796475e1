"""Numeric tables of a run at one step, as HTML (pure functions, no GUI).

Numbers show 5 significant digits; values below 1e-10 of their quantity's
largest entry print as 0, so the three methods, which agree to ~1e-15,
print identical tables.
"""

from __future__ import annotations

import html

import numpy as np

from app.dynamics.api import METHOD_TITLES
from app.dynamics.terms import TrajectoryTerms
from app.robot import Robot

STYLE = (
    "<style>.rd-table{border-collapse:collapse;font:10.5px/1.3 ui-monospace,Menlo,Consolas,monospace;width:100%}"
    ".rd-table th,.rd-table td{padding:1px 3px;text-align:right;border-bottom:1px solid #eee;white-space:nowrap}"
    ".rd-table th{background:#f4f6f8;font-weight:600}.rd-table td.l,.rd-table th.l{text-align:left}"
    ".rd-table td.d{font-weight:700;background:#eef4ff}.rd-cap{font:600 12px sans-serif;margin:6px 0 2px}"
    ".rd-warn{color:#b45309;font:12px sans-serif}</style>"
)


def fmt(value: float, scale: float) -> str:
    """5 significant digits; exact 0 for |value| < 1e-10 scale (rounding noise)."""
    if not np.isfinite(value):
        return html.escape(str(value))
    if abs(value) < 1e-10 * max(scale, 1e-300):
        return "0"
    return f"{value:.5g}"


def _scale(x: np.ndarray) -> float:
    return float(np.max(np.abs(x))) if np.size(x) else 1.0


def _row(cells: list[str], header: bool = False, first_left: bool = True) -> str:
    tag = "th" if header else "td"
    parts = [f'<{tag} class="l">{cells[0]}</{tag}>' if first_left else f"<{tag}>{cells[0]}</{tag}>"]
    parts += [f"<{tag}>{c}</{tag}>" for c in cells[1:]]
    return "<tr>" + "".join(parts) + "</tr>"


def joint_table(robot: Robot, terms: TrajectoryTerms, k: int) -> str:
    """Per joint at step k: q, qd, qdd (deg or m based), tau, c, g, and eig(M) by index."""
    deg = np.where(robot.chain.prismatic, 1.0, 180.0 / np.pi)
    cols = {
        "q": terms.q[k] * deg, "q̇": terms.qd[k] * deg, "q̈": terms.qdd[k] * deg,
        "τ": terms.tau[k], "c": terms.c[k], "g": terms.g[k], "λ(M)": terms.eig[k],
    }
    scales = {name: _scale(getattr(terms, key)) for name, key in zip(cols, ("q", "qd", "qdd", "tau", "c", "g", "eig"))}
    scales.update({"q": _scale(terms.q * deg), "q̇": _scale(terms.qd * deg), "q̈": _scale(terms.qdd * deg)})
    head = ["joint", "q [°|m]", "q̇ [°/s|m/s]", "q̈ [°/s²|m/s²]", "τ [N m|N]", "c [N m|N]", "g [N m|N]", "λ(M)"]
    rows = [_row(head, header=True)]
    for i, joint in enumerate(robot.joints):
        rows.append(_row([f"{i + 1} {joint.type}"] + [fmt(v[i], scales[name]) for name, v in cols.items()]))
    return '<table class="rd-table" data-table="joints">' + "".join(rows) + "</table>"


def cartesian_table(terms: TrajectoryTerms, k: int) -> str:
    """Tool acceleration xdd and force F at step k, base frame."""
    labels = ["x", "y", "z", "ωx / Mx", "ωy / My", "ωz / Mz"]
    xs, fs = _scale(terms.xdd), _scale(terms.F)
    rows = [_row(["axis", "ẍ [m/s² | rad/s²]", "F [N | N m]"], header=True)]
    rows += [_row([labels[j], fmt(terms.xdd[k, j], xs), fmt(terms.F[k, j], fs)]) for j in range(6)]
    return '<table class="rd-table" data-table="cartesian">' + "".join(rows) + "</table>"


def matrix_table(M: np.ndarray, name: str = "M") -> str:
    """An n x n matrix with a bold diagonal, so its symmetry is easy to see."""
    n = M.shape[0]
    scale = _scale(M)
    rows = [_row([name] + [str(j + 1) for j in range(n)], header=True)]
    for i in range(n):
        cells = "".join(f'<td{" class=d" if i == j else ""}>{fmt(M[i, j], scale)}</td>' for j in range(n))
        rows.append(f'<tr><th class="l">{i + 1}</th>{cells}</tr>')
    return f'<table class="rd-table" data-table="{html.escape(name)}">' + "".join(rows) + "</table>"


def scalars_line(terms: TrajectoryTerms, k: int) -> str:
    """K, P, E, cond(J) at step k; a warning where J is (near-)singular."""
    K, P = float(terms.K[k]), float(terms.P[k])
    es = max(_scale(terms.K), _scale(terms.P))
    text = (f"K = {fmt(K, es)} J &nbsp; P = {fmt(P, es)} J &nbsp; E = K + P = {fmt(K + P, es)} J &nbsp; "
            f"cond(J) = {terms.cond[k]:.4g}")
    if terms.singular[k]:
        text += '<div class="rd-warn">J is singular here: F is the least-squares (minimum-norm) solution of τ = Jᵀ F.</div>'
    elif terms.cond[k] > 1e3:
        text += '<div class="rd-warn">J is near-singular here: small torques need large Cartesian forces.</div>'
    return f'<div class="rd-cap" data-scalars="1">{text}</div>'


def numeric_values(robot: Robot, terms: TrajectoryTerms, k: int, run_id: int) -> str:
    """The "Num. Val." panel: every quantity at step k, with the run and step for reference."""
    header = (f'<div class="rd-cap" data-run="{run_id}" data-step="{k}">{html.escape(robot.name)} · {html.escape(METHOD_TITLES.get(terms.method, terms.method))} · '
              f"step {k}/{len(terms) - 1} · t = {terms.t[k]:.3f} s</div>")
    return (STYLE + header + joint_table(robot, terms, k) + scalars_line(terms, k)
            + '<div class="rd-cap">Cartesian (tool, base frame)</div>' + cartesian_table(terms, k)
            + '<div class="rd-cap">Mass matrix M(q)</div>' + matrix_table(terms.M[k]))


def mass_matrix_values(terms: TrajectoryTerms, k: int) -> str:
    """M at step k as a table, with its largest asymmetry |M - Mᵀ| (zero: M is symmetric)."""
    M = terms.M[k]
    asym = float(np.max(np.abs(M - M.T)))
    return (STYLE + f'<div class="rd-cap">M(q) at step {k} — max |M − Mᵀ| = {asym:.1e}, min eigenvalue {terms.eig[k, 0]:.4g} &gt; 0</div>'
            + matrix_table(M))
