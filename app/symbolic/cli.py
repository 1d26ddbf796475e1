"""``robodyn derive``: closed-form equations of motion on the command line.

    robodyn derive ROBOT [--joints K] [--parameters numeric|symbolic]
                         [--format text|latex|mathml|python|c] [--form auto|closed|program]
                         [--actuators] [--out FILE]

The equations (or source code) go to stdout, or to FILE with ``--out``; the
summary line -- derivation time and operation counts after CSE -- goes to
stderr, so ``--format python > f.py`` stays valid code.  Bad input (unknown
robot, malformed file, K out of range, an unwritable FILE) prints one line
on stderr and exits with status 2.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from app.robot_fields import RobotFileError

if TYPE_CHECKING:
    from app.symbolic.derivation import Derivation

EXIT_USAGE = 2
FORMATS = ("text", "latex", "mathml", "python", "c")


def add_parser(subparsers: argparse._SubParsersAction) -> argparse.ArgumentParser:
    """Register the ``derive`` subcommand; its handler is ``args.run`` (= :func:`run`)."""
    p = subparsers.add_parser("derive", help="closed-form equations of motion tau = M(q) qdd + c(q, qd) + g(q)")
    p.add_argument("robot", help="library name (e.g. NS, puma560, stanford3) or path to a .toml file")
    p.add_argument("--joints", type=int, default=None, metavar="K", help="derive the first K joints only (default: all)")
    p.add_argument("--parameters", default="numeric", choices=("numeric", "symbolic"), help="file values, or symbols m_i, MX_i, XX_i, ..., g")
    p.add_argument("--format", default="text", choices=FORMATS, help="output format (default text)")
    p.add_argument("--form", default="auto", choices=("auto", "closed", "program"), help="closed form or straight-line program (text/latex/mathml)")
    p.add_argument("--actuators", action="store_true", help="add the actuator inertia terms Ia_i qdd_i (G^2 Jm)")
    p.add_argument("--out", metavar="FILE", help="write to FILE instead of stdout")
    p.set_defaults(run=run)
    return p


def summary(d: Derivation) -> str:
    """One line: what was derived, how long it took and what it costs."""
    others = "; ".join(f"{k}: {d.term_ops[k]}" for k in ("M", "c", "g"))
    return (
        f"derived {d.robot_name}, {d.joints} joints, {d.parameters} parameters{' with actuators' if d.actuators else ''}"
        f" in {d.seconds:.3f} s; tau: {d.ops} after CSE ({others})"
    )


def render(d: Derivation, fmt: str, form: str) -> str:
    """The derivation ``d`` in output format ``fmt``."""
    if fmt == "python":
        return d.python_source()
    if fmt == "c":
        return d.c_source()
    if form == "closed" and not d.expanded:
        raise ValueError(f"--form closed needs at most 3 joints (got {d.joints}); use --form program or --joints 3")
    return {"text": d.text, "latex": d.latex, "mathml": d.mathml}[fmt](form) + "\n"


def run(args: argparse.Namespace) -> int:
    """Run ``robodyn derive``; 0 on success, 2 (one line on stderr) on bad input."""
    from app.symbolic import derive

    try:
        d = derive(args.robot, joints=args.joints, parameters=args.parameters, actuators=args.actuators)
        out = render(d, args.format, args.form)
        if args.out:
            Path(args.out).write_text(out, encoding="utf-8")
        else:
            sys.stdout.write(out)
    except (RobotFileError, ValueError, OSError) as exc:
        print(f"robodyn derive: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    print(summary(d) + (f"; wrote {args.out}" if args.out else ""), file=sys.stderr)
    return 0
