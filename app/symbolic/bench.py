"""Benchmark of the symbolic derivation beside the Piogram paper's Table IV and the SymPyBotics anchor.

Cases: the paper's three Table IV models (A double pendulum, B 3-DOF Stanford
arm, C 3-DOF PUMA; numeric parameters), the full 6-DOF PUMA 560 and NS
(numeric), and the 6-DOF PUMA 560 with symbolic inertial parameters.
Seconds are the wall time of one ``derive()`` call (all four programs tau,
M, c, g plus the closed forms) with sympy's cache cleared first, so earlier
cases do not speed up later ones; operation counts are those of the
inverse-dynamics (tau) program after CSE.
"""

from __future__ import annotations

from sympy.core.cache import clear_cache

from app.symbolic.derive import derive

CASES: tuple[tuple[str, str, str, str], ...] = (
    ("A: double pendulum", "pendulum2", "numeric", "PIODYM-I 7 s (PC/AT); MACSYMA 19 s + 45 s simplification; ARM 11 s"),
    ("B: 3-DOF Stanford arm", "stanford3", "numeric", "PIODYM-I 30 s; MACSYMA 69 s + 137 s simplification"),
    ("C: 3-DOF PUMA", "puma3", "numeric", "PIODYM-I 45 s; ARM 65.93 s"),
    ("6-DOF PUMA 560", "puma560", "numeric", ""),
    ("6-DOF NS (Stanford arm)", "NS", "numeric", ""),
    ("6-DOF PUMA 560, symbolic inertial parameters", "puma560", "symbolic", "SymPyBotics 0.18 s, 515 mult, 472 add (incl. friction); Kane 4 s, Lagrange 34 s"),
)


def bench_rows(cases: tuple[tuple[str, str, str, str], ...] = CASES) -> list[dict]:
    """One row per case: case, robot, joints, parameters, seconds, multiplications, additions, trig, anchor."""
    rows = []
    for case, robot, parameters, anchor in cases:
        clear_cache()
        d = derive(robot, parameters=parameters)
        rows.append(
            {
                "case": case,
                "robot": robot,
                "joints": d.joints,
                "parameters": parameters,
                "seconds": d.seconds,
                "multiplications": d.ops.multiplications,
                "additions": d.ops.additions,
                "trig": d.ops.trig,
                "anchor": anchor,
            }
        )
    return rows


def format_table(rows: list[dict]) -> str:
    """The rows as a markdown table."""
    head = "| case | robot | joints | parameters | seconds | mult | add | trig | anchor |\n|---|---|---:|---|---:|---:|---:|---:|---|"
    lines = [
        f"| {r['case']} | {r['robot']} | {r['joints']} | {r['parameters']} | {r['seconds']:.3f} | "
        f"{r['multiplications']} | {r['additions']} | {r['trig']} | {r['anchor']} |"
        for r in rows
    ]
    return "\n".join([head, *lines])
