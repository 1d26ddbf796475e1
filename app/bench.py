"""``robodyn bench``: the performance table.

The timed unit is the toolbox's own workload: ``analyze_trajectory`` over a
31-sample (30-step) trajectory with every quantity (tau, M, eig(M), c, C, g,
K, P, J, Jdot qd, xdd, F, forward dynamics).  The baseline is the same work
done per sample with Robotics Toolbox for Python 1.5.0 (inertia, coriolis,
gravload, rne, jacob0): 107.8 ms median for the PUMA 560 on the project's
2-core reference machine (measured in a separate virtual environment; RTB
is not a dependency).  If ``roboticstoolbox`` happens to be importable it is
measured live instead.
"""

from __future__ import annotations

import os
import platform
import time
from collections.abc import Callable

import numpy as np

from app.dynamics.api import METHODS, METHOD_TITLES
from app.dynamics.terms import analyze_trajectory
from app.robots import load_robot
from app.trajectory import trajectory

RTB_BASELINE_MS = 107.8


def timed(fn: Callable[[], object], repeat: int) -> tuple[float, float]:
    """Median and 95th-percentile wall time [ms] of ``fn`` over ``repeat`` runs (after 3 warm-ups)."""
    for _ in range(3):
        fn()
    samples = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        samples.append(time.perf_counter() - t0)
    return float(np.median(samples) * 1e3), float(np.percentile(samples, 95) * 1e3)


def machine() -> str:
    """One line: CPU model, cores, Python and numpy versions."""
    model = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            model = next(line.split(":", 1)[1].strip() for line in f if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    return f"{model}, {os.cpu_count()} cores, Python {platform.python_version()}, numpy {np.__version__}"


def rtb_live(robot_name: str, repeat: int) -> float | None:
    """Median ms of the RTB workload if roboticstoolbox is importable and models this robot, else None."""
    try:
        import roboticstoolbox as rtb  # noqa: PLC0415 - optional, never a dependency
    except ImportError:
        return None
    if robot_name.lower() != "puma560":
        return None
    model = rtb.models.DH.Puma560()
    robot = load_robot("puma560")
    traj = trajectory(robot, robot.pose("home"), robot.pose("goal"))

    def work() -> None:
        for q, qd, qdd in zip(traj.q, traj.qd, traj.qdd):
            model.inertia(q), model.coriolis(q, qd), model.gravload(q), model.rne(q, qd, qdd), model.jacob0(q)

    return timed(work, max(3, repeat // 20))[0]


def run_bench(robot_name: str = "puma560", repeat: int = 200, symbolic: bool = False) -> str:
    """The markdown performance table for ``robot_name`` (and the symbolic table if asked)."""
    robot = load_robot(robot_name)
    traj = trajectory(robot, robot.pose("home"), robot.pose("goal"))
    live = rtb_live(robot_name, repeat)
    baseline = live if live is not None else RTB_BASELINE_MS
    source = "measured now" if live is not None else "RTB 1.5.0, measured on the reference machine"
    lines = [
        f"analyze_trajectory, {robot.name}, {len(traj.t)} samples, every quantity; {machine()}",
        "",
        f"| method | median [ms] | p95 [ms] | speed-up vs RTB ({baseline:.1f} ms, {source}) |",
        "|---|---|---|---|",
    ]
    for method in METHODS:
        median, p95 = timed(lambda: analyze_trajectory(robot, traj, method=method), repeat)
        lines.append(f"| {METHOD_TITLES[method]} | {median:.2f} | {p95:.2f} | {baseline / median:.0f}x |")
    if symbolic:
        from app.symbolic.bench import bench_rows, format_table

        lines += ["", format_table(bench_rows())]
    return "\n".join(lines)
