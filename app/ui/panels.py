"""The dockable dynamics panels: one tab per group of quantities, and the numeric values.

Tab labels follow the toolbox paper's buttons (Torque, M.M., C.C., J.A.,
C.A., C.F., Num. Val.).  A new run rebuilds every figure; a new step only
moves the current-step markers and refreshes the per-step tables.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from app.ui import plots, tables
from app.ui.run import Run

TABS = (
    ("Torque", "torque", ("torque",)),
    ("M.M.", "mass", ("mass_row", "mass_heatmap")),
    ("Eig", "eig", ("eig",)),
    ("C.C.", "coriolis", ("coriolis",)),
    ("Gravity", "gravity", ("gravity",)),
    ("J.A.", "joint_acceleration", ("qdd",)),
    ("C.A.", "cartesian_acceleration", ("xdd",)),
    ("C.F.", "cartesian_force", ("force",)),
    ("Energy", "energy", ("energy",)),
)
PLOTLY_CONFIG = {"displaylogo": False, "responsive": True, "modeBarButtonsToRemove": ["select2d", "lasso2d"]}


class PlotlyJSON:
    """A plotly figure given as a dict; viser only needs ``to_json()`` (skips graph_objects validation cost)."""

    def __init__(self, figure: dict) -> None:
        self.figure = figure

    def to_json(self) -> str:
        return json.dumps(self.figure, separators=(",", ":"))


@dataclass
class DynamicsPanel:
    """Handles of the dynamics panel and the figures of the current run."""

    panel: Any
    values: Any
    plots: dict[str, Any]
    mass_row: Any
    mass_table: Any
    numbers: Any
    equations_tab: Any
    base: dict[str, dict] = field(default_factory=dict)

    def show_run(self, run: Run, step: int, first_done: Callable[[], None]) -> None:
        """Every figure and table for a new run: the numbers and the torque plot first, then
        ``first_done()`` (the session sends them off), then the other plots."""
        robot, terms = run.robot, run.terms
        row = self.row_index()
        self.numbers.content = tables.numeric_values(robot, terms, step, run.id)
        for kind in ("torque",) + tuple(k for k in self.plots if k != "torque"):
            figure = plots.build_figure(kind, robot, terms, step, mass_row=row)
            figure["layout"]["meta"] = {"run": run.id}
            self.base[kind] = figure
            self.plots[kind].figure = PlotlyJSON(figure)
            if kind == "torque":
                first_done()
        self.mass_table.content = tables.mass_matrix_values(terms, step)

    def show_step(self, run: Run, step: int) -> None:
        """Move the markers to ``step``; refresh the heatmap and the numeric tables."""
        self.numbers.content = tables.numeric_values(run.robot, run.terms, step, run.id)
        for kind, handle in self.plots.items():
            if kind == "mass_heatmap":
                figure = plots.mass_heatmap_figure(run.robot, run.terms, step)
                figure["layout"]["meta"] = {"run": run.id}
            elif kind in self.base:
                figure = plots.with_step(self.base[kind], step)
            else:
                continue
            handle.figure = PlotlyJSON(figure)
        self.mass_table.content = tables.mass_matrix_values(run.terms, step)

    def show_mass_row(self, run: Run, step: int) -> None:
        """Rebuild the mass-matrix row plot after the row menu changed."""
        figure = plots.mass_row_figure(run.robot, run.terms, self.row_index(), step)
        figure["layout"]["meta"] = {"run": run.id}
        self.base["mass_row"] = figure
        self.plots["mass_row"].figure = PlotlyJSON(figure)

    def row_index(self) -> int:
        return int(str(self.mass_row.value).split()[-1]) - 1

    def set_rows(self, n: int) -> None:
        """Row menu options for an n-joint robot."""
        self.mass_row.options = [f"row {i + 1}" for i in range(n)]
        self.mass_row.value = "row 1"


def _empty() -> PlotlyJSON:
    return PlotlyJSON({"data": [], "layout": {"margin": {"l": 20, "r": 10, "t": 20, "b": 20}}})


def build_dynamics_panel(gui: Any, n: int, width: int = 600) -> DynamicsPanel:
    """A right-docked panel with the plot tabs and the equations tab, and the numeric values docked below it
    (always in view, like the paper's Num. Val. window beside its plots)."""
    panel = gui.add_panel()
    handles: dict[str, Any] = {}
    mass_row = mass_table = None
    for label, _key, kinds in TABS:
        with panel.add_tab(label):
            for kind in kinds:
                if kind == "mass_row":
                    mass_row = gui.add_dropdown("M.M. row", options=[f"row {i + 1}" for i in range(n)], initial_value="row 1",
                                                hint="the paper's M.M. menu: plot one row of M against the step")
                handles[kind] = gui.add_plotly(_empty(), config=PLOTLY_CONFIG, aspect=0.9 if kind == "mass_heatmap" else 0.75)
            if kinds == ("mass_row", "mass_heatmap"):
                mass_table = gui.add_html("")
    equations_tab = panel.add_tab("Equations")
    panel.dock_right()
    panel.set_width(width)
    values = gui.add_panel()
    with values.add_tab("Num. Val."):
        numbers = gui.add_html("")
    values.dock_below(panel)
    return DynamicsPanel(panel=panel, values=values, plots=handles, mass_row=mass_row, mass_table=mass_table, numbers=numbers,
                         equations_tab=equations_tab)
