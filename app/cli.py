"""The ``robodyn`` command: serve, report, derive, export, screenshot, bench, robots.

Bad input of any kind (unknown robot, malformed file, wrong number of joint
values, a value outside its limits, a non-number) prints one line on stderr
and exits with status 2; no traceback.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable, Sequence

from app.robot_fields import RobotFileError

EXIT_USAGE = 2


class CliError(Exception):
    """A user error to print as one line."""


def _add_report(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("report", help="every dynamics quantity at every trajectory step")
    p.add_argument("robot", help="library name (e.g. NS, puma560) or path to a .toml file")
    p.add_argument("--q0", help="initial joint values, deg (R) / m (P), comma-separated; default: the robot's home pose")
    p.add_argument("--q1", help="goal joint values, same units; default: the robot's goal pose")
    p.add_argument("--steps", type=int, default=30, help="number of time intervals (default 30, i.e. 31 samples)")
    p.add_argument("--duration", type=float, default=2.0, help="trajectory duration [s] (default 2)")
    p.add_argument("--profile", default="cubic", choices=("cubic", "quintic", "linear"))
    p.add_argument("--method", default="newton_euler", choices=("newton_euler", "lagrange_euler", "pinocchio"))
    p.add_argument("--actuators", action="store_true", help="include the robot file's rotor inertia G^2 Jm")
    p.add_argument("--format", default="table", choices=("table", "json", "csv"))
    p.set_defaults(run=_run_report)


def parse_values(text: str, option: str) -> list[float]:
    """Comma-separated numbers from a command-line option, or CliError naming it."""
    values = []
    for item in text.replace(" ", "").split(","):
        try:
            values.append(float(item))
        except ValueError:
            raise CliError(f"{option}: {item!r} is not a number (give comma-separated values, deg for R, m for P)") from None
    return values


def _run_report(args: argparse.Namespace) -> int:
    from app import analyze_trajectory, load_robot, trajectory
    from app.report import to_csv, to_json, to_table
    from app.robots import joint_values

    robot = load_robot(args.robot)
    q0 = joint_values(parse_values(args.q0, "--q0"), robot.joints, "--q0") if args.q0 else robot.pose("home")
    q1 = joint_values(parse_values(args.q1, "--q1"), robot.joints, "--q1") if args.q1 else robot.pose("goal")
    traj = trajectory(robot, q0, q1, steps=args.steps, duration=args.duration, profile=args.profile)
    terms = analyze_trajectory(robot, traj, method=args.method, actuators=args.actuators)
    if args.format == "json":
        text = to_json(robot, terms, {"profile": args.profile, "duration": args.duration})
    elif args.format == "csv":
        text = to_csv(terms)
    else:
        text = to_table(robot, terms)
    sys.stdout.write(text if text.endswith("\n") else text + "\n")
    return 0


def _add_serve(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("serve", help="the web app (one session per browser tab)")
    p.add_argument("robot", nargs="?", default="NS", help="robot shown first (default NS)")
    p.add_argument("--host", default="127.0.0.1", help="bind address (default loopback; 0.0.0.0 serves a classroom)")
    p.add_argument("--port", type=int, default=8080, help="port (the next free one is used if taken)")
    p.add_argument("--shared", action="store_true", help="one shared session for every browser (lecture mode)")
    p.set_defaults(run=_run_serve)


def _run_serve(args: argparse.Namespace) -> int:
    from app.ui.server import serve

    return serve(args.robot, host=args.host, port=args.port, shared=args.shared)


def _add_screenshot(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("screenshot", help="a PNG of the app, rendered by headless Chromium")
    p.add_argument("robot")
    p.add_argument("--out", required=True, help="PNG file to write")
    p.add_argument("--step", type=int, default=None, help="trajectory step to show (default: the last)")
    p.add_argument("--panel", default=None, help="panel to bring to the front (e.g. torques, mass, energy)")
    p.add_argument("--size", default="1600x1000", help="WIDTHxHEIGHT in pixels")
    p.add_argument("--chromium", default=None, help="path to the Chromium binary (default: /usr/bin/chromium)")
    p.set_defaults(run=_run_screenshot)


def _run_screenshot(args: argparse.Namespace) -> int:
    from app.ui.screenshot import screenshot_command

    return screenshot_command(args)


def _add_bench(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("bench", help="the performance table")
    p.add_argument("--robot", default="puma560")
    p.add_argument("--repeat", type=int, default=200, help="timed repetitions per row")
    p.add_argument("--symbolic", action="store_true", help="also time the symbolic derivations")
    p.add_argument("--latency", action="store_true", help="also measure slider-to-plot latency in headless Chromium")
    p.add_argument("--changes", type=int, default=50, help="goal changes for --latency (default 50)")
    p.set_defaults(run=_run_bench)


def _run_bench(args: argparse.Namespace) -> int:
    from app.bench import run_bench

    print(run_bench(args.robot, repeat=args.repeat, symbolic=args.symbolic), flush=True)
    if args.latency:
        from app.ui.latency import measure

        print("\nslider-to-plot latency (headless Chromium, software WebGL)\n")
        print(measure(changes=args.changes).table())
    return 0


def _add_robots(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("robots", help="list the robot library")
    p.add_argument("--write-readme", action="store_true", help="regenerate robots/README.md from the files")
    p.set_defaults(run=_run_robots)


def _run_robots(args: argparse.Namespace) -> int:
    from app.robots import load_robot, robot_names

    if args.write_readme:
        from app.library_doc import main as write_readme

        write_readme()
        return 0
    for name in robot_names():
        robot = load_robot(name)
        print(f"{name:<12} {robot.joint_types:<8} {robot.title}")
    return 0


def _add_export(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("export", help="the robot for other tools")
    p.add_argument("robot")
    p.add_argument("--urdf", required=True, help="URDF file to write")
    p.set_defaults(run=_run_export)


def _run_export(args: argparse.Namespace) -> int:
    from app.export import write_urdf
    from app.robots import load_robot

    path = write_urdf(load_robot(args.robot), args.urdf)
    print(f"wrote {path}")
    return 0


def _add_derive(sub: argparse._SubParsersAction) -> None:
    from app.symbolic.cli import add_parser

    add_parser(sub)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="robodyn", description="Robot dynamics toolbox: web app and command line.")
    sub = parser.add_subparsers(dest="command", required=True)
    adders: Sequence[Callable[[argparse._SubParsersAction], None]] = (
        _add_serve, _add_report, _add_derive, _add_export, _add_screenshot, _add_bench, _add_robots,
    )
    for add in adders:
        add(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of ``robodyn`` and ``python -m app``; returns the exit status."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.run(args) or 0)
    except (CliError, RobotFileError, ValueError, FileNotFoundError, PermissionError) as exc:
        print(f"robodyn {args.command}: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":
    sys.exit(main())
