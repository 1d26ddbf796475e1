"""Plotly figures of a run, as plain figure dicts (pure functions, no GUI).

Figures are built as JSON-ready dicts rather than ``plotly.graph_objects``
(about 100x cheaper to build and a third of the payload: no template), so a
changed slider reaches the browser quickly.  Every time-series figure has a
current-step marker (a vertical line and one dot per trace) that
:func:`with_step` moves without rebuilding the data.  The x axis is the
trajectory step k = 0..N (t = k T / N in the hover text).
"""

from __future__ import annotations

import copy

import numpy as np

from app.dynamics.terms import TrajectoryTerms
from app.robot import Robot
from app.ui.palette import LINK_HEX

PALETTE = LINK_HEX
EIGEN_COLORS = ("#440154", "#414487", "#2a788e", "#22a884", "#7ad151", "#d2b21f", "#fd8d3c", "#b30000")  # ascending, not per joint
NEAR_SINGULAR = 1e3
LAYOUT = {
    "margin": {"l": 56, "r": 12, "t": 34, "b": 40},
    "font": {"size": 11, "family": "Inter, Arial, sans-serif"},
    "paper_bgcolor": "white",
    "plot_bgcolor": "white",
    "legend": {"orientation": "h", "y": -0.18, "font": {"size": 10}},
    "hovermode": "x unified",
}
AXIS = {"gridcolor": "#e5e5e5", "zerolinecolor": "#bbbbbb", "linecolor": "#999999", "showline": True}


def _round(values: np.ndarray) -> list:
    """Values as a list with 6 significant digits (smaller JSON, same picture; exact values are in the tables)."""
    return [float(f"{v:.6g}") for v in np.asarray(values, dtype=float)]


def joint_symbol(robot: Robot, i: int, torque: str = "τ", force: str = "f") -> str:
    """Symbol of joint i's generalized force: τ_i [N m] for revolute, f_i [N] for prismatic."""
    return f"{force if robot.joints[i].is_prismatic else torque}{i + 1}"


def _torque_unit(robot: Robot, i: int) -> str:
    return "N" if robot.joints[i].is_prismatic else "N m"


def _step_axis(terms: TrajectoryTerms) -> dict:
    n = len(terms) - 1
    return {**AXIS, "title": {"text": f"time step k (t = k · {terms.t[-1]:g} s / {n})"}, "range": [-0.5, n + 0.5]}


def series_figure(title: str, terms: TrajectoryTerms, Y: np.ndarray, names: list[str], y_title: str, step: int, log: bool = False,
                  right: tuple[np.ndarray, str] | None = None, colors: tuple[str, ...] = PALETTE) -> dict:
    """Lines of Y (N, m) against the step, one trace per column, with a marker at ``step``.

    right: (mask (m,), title) puts the masked columns on a second y axis on the right
    (prismatic joints' forces [N] beside revolute torques [N m]).
    """
    k = list(range(len(terms)))
    hover = [f"t = {t:.3f} s" for t in terms.t]
    data = [
        {"type": "scatter", "mode": "lines", "x": k, "y": _round(Y[:, j]), "name": names[j],
         "line": {"color": colors[j % len(colors)], "width": 2}}
        for j in range(Y.shape[1])
    ]
    data[0]["text"] = hover  # the unified hover shows t once, from the first trace
    data.append(_marker_trace("y"))
    if right is not None and np.any(right[0]) and not np.all(right[0]):
        for j in np.flatnonzero(right[0]):
            data[j]["yaxis"] = "y2"
        data.append(_marker_trace("y2"))
    fig = {
        "data": data,
        "layout": {**LAYOUT, "title": {"text": title, "x": 0.02, "font": {"size": 13}}, "xaxis": _step_axis(terms),
                   "yaxis": {**AXIS, "title": {"text": y_title}, **({"type": "log"} if log else {})}, "shapes": []},
    }
    if any(trace.get("yaxis") == "y2" for trace in data[:-1]):
        fig["layout"]["yaxis2"] = {**AXIS, "title": {"text": right[1]}, "overlaying": "y", "side": "right", "showgrid": False}
        fig["layout"]["margin"] = {**LAYOUT["margin"], "r": 56}
    return with_step(fig, step)


def _marker_trace(axis: str) -> dict:
    """Empty current-step dots for the traces drawn on y axis ``axis``; filled by :func:`with_step`."""
    return {"type": "scatter", "mode": "markers", "x": [], "y": [], "yaxis": axis, "showlegend": False, "hoverinfo": "skip",
            "meta": "step", "marker": {"size": 9, "color": [], "line": {"color": "black", "width": 1}}}


def with_step(fig: dict, step: int) -> dict:
    """A copy of a series figure with its current-step line and dots moved to ``step``."""
    out = copy.copy(fig)
    out["data"] = list(fig["data"])
    for index, trace in enumerate(fig["data"]):
        if trace.get("meta") != "step":
            continue
        lines = [t for t in fig["data"] if t.get("meta") != "step" and t.get("yaxis", "y") == trace["yaxis"]]
        marker = {**trace, "x": [step] * len(lines), "y": [t["y"][step] for t in lines]}
        marker["marker"] = {**trace["marker"], "color": [t["line"]["color"] for t in lines]}
        out["data"][index] = marker
    layout = dict(fig["layout"])
    kept = [s for s in layout.get("shapes", []) if s.get("name") != "step"]
    layout["shapes"] = kept + [{"type": "line", "name": "step", "x0": step, "x1": step, "y0": 0, "y1": 1, "yref": "paper",
                                "line": {"color": "#444", "width": 1, "dash": "dot"}}]
    out["layout"] = layout
    return out


def torque_figure(robot: Robot, terms: TrajectoryTerms, step: int) -> dict:
    """Joint torques/forces tau (toolbox paper Figure 2)."""
    names = [f"{joint_symbol(robot, i)} [{_torque_unit(robot, i)}]" for i in range(robot.n)]
    P = robot.chain.prismatic
    return series_figure("Joint torques / forces τ", terms, terms.tau, names, "τ [N m]" if not P.all() else "f [N]", step, right=(P, "f [N] (prismatic)"))


def vector_figure(robot: Robot, terms: TrajectoryTerms, field: str, step: int) -> dict:
    """The Coriolis/centrifugal vector c or the gravity vector g against the step."""
    titles = {"c": ("Coriolis / centrifugal vector c(q, q̇)", "c"), "g": ("Gravity vector g(q)", "g")}
    title, sym = titles[field]
    names = [f"{sym}{i + 1} [{_torque_unit(robot, i)}]" for i in range(robot.n)]
    P = robot.chain.prismatic
    return series_figure(title, terms, getattr(terms, field), names, f"{sym} [N m]" if not P.all() else f"{sym} [N]", step, right=(P, f"{sym} [N] (prismatic)"))


def acceleration_figure(robot: Robot, terms: TrajectoryTerms, step: int) -> dict:
    """Joint accelerations qdd [rad/s^2 | m/s^2]."""
    names = [f"q̈{i + 1} [{'m/s²' if j.is_prismatic else 'rad/s²'}]" for i, j in enumerate(robot.joints)]
    P = robot.chain.prismatic
    return series_figure("Joint accelerations q̈", terms, terms.qdd, names, "q̈ [rad/s²]" if not P.all() else "q̈ [m/s²]", step, right=(P, "q̈ [m/s²] (prismatic)"))


def mass_row_figure(robot: Robot, terms: TrajectoryTerms, row: int, step: int) -> dict:
    """Row ``row`` (0-based) of the mass matrix against the step (the paper's "M.M." menu)."""
    names = [f"M{row + 1}{j + 1}" for j in range(robot.n)]
    return series_figure(f"Mass matrix, row {row + 1}: M{row + 1}j(q)", terms, terms.M[:, row, :], names, "M [kg m²] · [kg m] · [kg]", step)


def eigen_figure(robot: Robot, terms: TrajectoryTerms, step: int) -> dict:
    """Eigenvalues of M, ascending, on a log axis (toolbox paper Figure 5): all > 0."""
    names = [f"eig{i + 1}" for i in range(robot.n)]
    return series_figure("Eigenvalues of the mass matrix (all > 0: M is positive definite)", terms, terms.eig, names, "λ(M), log scale", step,
                         log=True, colors=EIGEN_COLORS)


def energy_figure(terms: TrajectoryTerms, step: int) -> dict:
    """K, P, K + P and the actuator work W = ∫ q̇ᵀτ dt (trapezoid rule): E - E0 follows W."""
    power = np.einsum("bi,bi->b", terms.qd, terms.tau)
    work = np.concatenate([[0.0], np.cumsum(np.diff(terms.t) * (power[1:] + power[:-1]) / 2)])
    E = terms.K + terms.P
    Y = np.stack([terms.K, terms.P, E, E[0] + work], axis=1)
    names = ["K kinetic [J]", "P potential [J]", "E = K + P [J]", "E₀ + ∫q̇ᵀτ dt [J]"]
    return series_figure("Kinetic and potential energy", terms, Y, names, "energy [J]", step)


def _two_panel(title: str, terms: TrajectoryTerms, Y: np.ndarray, names: list[str], y_titles: tuple[str, str], step: int) -> dict:
    """Linear (first 3 columns) and angular (last 3) parts of a 6-vector in two stacked axes."""
    fig = series_figure(title, terms, Y, names, y_titles[0], step)
    for trace in fig["data"][3:6]:
        trace["yaxis"] = "y2"
    fig["data"].append(_marker_trace("y2"))
    layout = fig["layout"]
    layout["yaxis"] = {**layout["yaxis"], "domain": [0.55, 1.0]}
    layout["yaxis2"] = {**AXIS, "domain": [0.0, 0.45], "title": {"text": y_titles[1]}, "anchor": "x"}
    layout["xaxis"] = {**layout["xaxis"], "anchor": "y2"}
    return with_step(fig, step)


def cartesian_acceleration_figure(terms: TrajectoryTerms, step: int) -> dict:
    """Tool acceleration xdd = J qdd + Jdot qd (toolbox paper eq. 32), base frame."""
    names = ["ẍ [m/s²]", "ÿ [m/s²]", "z̈ [m/s²]", "ω̇x [rad/s²]", "ω̇y [rad/s²]", "ω̇z [rad/s²]"]
    return _two_panel("Cartesian (tool) acceleration ẍ = J q̈ + J̇ q̇", terms, terms.xdd, names, ("linear [m/s²]", "angular [rad/s²]"), step)


def cartesian_force_figure(terms: TrajectoryTerms, step: int) -> dict:
    """Tool force/moment F with tau = J^T F (eqs. 30-31); shaded where J is near-singular."""
    names = ["Fx [N]", "Fy [N]", "Fz [N]", "Mx [N m]", "My [N m]", "Mz [N m]"]
    fig = _two_panel("Cartesian force at the tool, τ = Jᵀ F", terms, terms.F, names, ("force [N]", "moment [N m]"), step)
    bad = np.flatnonzero(terms.cond > NEAR_SINGULAR)
    shades = [{"type": "rect", "name": "singular", "x0": k - 0.5, "x1": k + 0.5, "y0": 0, "y1": 1, "yref": "paper",
               "fillcolor": "#ff9800", "opacity": 0.25, "line": {"width": 0}} for k in bad]
    fig["layout"]["shapes"] = shades + fig["layout"]["shapes"]
    if len(bad):
        fig["layout"]["title"]["text"] += f"  ⚠ near-singular J at {len(bad)} step(s) (cond > {NEAR_SINGULAR:g})"
    return fig


def mass_heatmap_figure(robot: Robot, terms: TrajectoryTerms, step: int) -> dict:
    """Heatmap of M at one step, annotated with its values (toolbox paper Figure 4)."""
    M = terms.M[step]
    labels = [str(i + 1) for i in range(robot.n)]
    scale = float(np.max(np.abs(M))) or 1.0
    M = np.where(np.abs(M) < 1e-10 * scale, 0.0, M)  # rounding noise prints as 0, as in the tables
    return {
        "data": [{"type": "heatmap", "z": [_round(r) for r in M], "x": labels, "y": labels, "colorscale": "RdBu", "reversescale": True,
                  "zmin": -scale, "zmax": scale, "texttemplate": "%{z:.3g}", "textfont": {"size": 10},
                  "hovertemplate": "M%{y}%{x} = %{z:.6g}<extra></extra>"}],
        "layout": {**LAYOUT, "title": {"text": f"Mass matrix M(q) at step {step} (symmetric)", "x": 0.02, "font": {"size": 13}},
                   "xaxis": {"title": {"text": "column j"}}, "yaxis": {"title": {"text": "row i"}, "autorange": "reversed"}},
    }


def figure_kinds() -> dict[str, str]:
    """Plot identifiers and the tab titles they appear under."""
    return {
        "torque": "Torques τ", "mass_row": "Mass matrix row", "mass_heatmap": "Mass matrix M", "eig": "Eigenvalues of M",
        "coriolis": "Coriolis/centrifugal c", "gravity": "Gravity g", "qdd": "Joint accelerations q̈",
        "xdd": "Cartesian acceleration ẍ", "force": "Cartesian force F", "energy": "Energy K, P",
    }


def build_figure(kind: str, robot: Robot, terms: TrajectoryTerms, step: int, mass_row: int = 0) -> dict:
    """The figure of identifier ``kind`` (see :func:`figure_kinds`) at ``step``."""
    builders = {
        "torque": lambda: torque_figure(robot, terms, step),
        "mass_row": lambda: mass_row_figure(robot, terms, mass_row, step),
        "mass_heatmap": lambda: mass_heatmap_figure(robot, terms, step),
        "eig": lambda: eigen_figure(robot, terms, step),
        "coriolis": lambda: vector_figure(robot, terms, "c", step),
        "gravity": lambda: vector_figure(robot, terms, "g", step),
        "qdd": lambda: acceleration_figure(robot, terms, step),
        "xdd": lambda: cartesian_acceleration_figure(terms, step),
        "force": lambda: cartesian_force_figure(terms, step),
        "energy": lambda: energy_figure(terms, step),
    }
    return builders[kind]()
