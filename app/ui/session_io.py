"""Text and downloads of a session: robot description, agreement readout, run and URDF files."""

from __future__ import annotations

import html
from typing import Any

from app.dynamics.api import METHOD_TITLES
from app.report import to_csv, to_json
from app.robot import Robot
from app.ui.run import Run


def describe_robot(robot: Robot) -> str:
    """Markdown: title, classification, joints, mass and provenance."""
    c = robot.classification
    mass = sum(j.link.mass for j in robot.joints)
    lines = [f"**{html.escape(robot.title)}**", ""]
    tags = " · ".join(x for x in (c.code, c.family, c.status) if x)
    if tags:
        lines.append(tags + "  ")
    lines.append(f"{robot.n} joints `{robot.joint_types}` · {robot.convention} DH · {mass:.1f} kg")
    if robot.source:
        lines += ["", f"<small>{html.escape(robot.source[:300])}</small>"]
    return "\n".join(lines)


def format_agreement(agreement: dict[str, float]) -> str:
    """Largest relative difference of the chosen method from the other two."""
    parts = [f"{METHOD_TITLES[m].split(' (')[0]} {d:.1e}" for m, d in agreement.items()]
    ok = all(d < 1e-9 for d in agreement.values())
    mark = "✓" if ok else "⚠"
    return f"<small>{mark} agreement (max relative difference over τ, M, c, g, C, K, P, ẍ, F): {', '.join(parts)}</small>"


def download_run(session: Any, client: Any, fmt: str) -> None:
    """Send the current run as CSV or JSON to the browser that asked (nothing is written on the server)."""
    run = session.run
    if run is None:
        raise ValueError("nothing to download yet: the run is still being computed")
    if fmt == "csv":
        content = to_csv(run.terms)
    else:
        request = run.request
        content = to_json(run.robot, run.terms, {"profile": request.profile, "duration": request.duration})
    name = f"robodyn_{run.robot.name}_{run.request.method}.{fmt}"
    (client or session.target).send_file_download(name, content.encode("utf-8"), save_immediately=True)


def download_urdf(session: Any, client: Any) -> None:
    """Send the robot as URDF (see app.export) to the browser that asked."""
    from app.export import urdf_string

    robot = session.robot
    (client or session.target).send_file_download(f"{robot.name}.urdf", urdf_string(robot).encode("utf-8"), save_immediately=True)
