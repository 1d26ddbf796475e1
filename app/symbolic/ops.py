"""Operation counts of a straight-line program (what a compiled evaluation costs).

Rules, applied to every assignment and output once (temporaries are not
re-counted where they are used):

* an n-term sum is n - 1 additions (a subtraction counts as an addition);
* an n-factor product is n - 1 multiplications; a coefficient of +-1 is a
  sign, not a factor (negation is free: it folds into the add/sub);
* ``x**k`` (integer k >= 2) is k - 1 multiplications, ``x**-k`` k (one is the division);
* each ``sin``/``cos`` is one trigonometric call (the builder makes each one temporary).

These are the conventions of the SymPyBotics and Khalil-Kleinfinger counts.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from app.symbolic.program import Program


@dataclass(frozen=True)
class Ops:
    """Operation counts: multiplications, additions, trigonometric calls."""

    multiplications: int = 0
    additions: int = 0
    trig: int = 0

    def __add__(self, other: Ops) -> Ops:
        return Ops(self.multiplications + other.multiplications, self.additions + other.additions, self.trig + other.trig)

    def __str__(self) -> str:
        return f"{self.multiplications} multiplications, {self.additions} additions, {self.trig} trig calls"


def expr_ops(expr: sp.Basic) -> Ops:
    """Operations to evaluate one expression tree (each node counted where it stands)."""
    if expr.is_Atom:
        return Ops()
    here = Ops()
    if expr.is_Add:
        here = Ops(0, len(expr.args) - 1, 0)
    elif expr.is_Mul:
        factors = [a for a in expr.args if not (a.is_Number and abs(a) == 1)]
        here = Ops(max(len(factors) - 1, 0), 0, 0)
    elif expr.is_Pow and expr.exp.is_Integer:
        k = int(expr.exp)
        here = Ops(k - 1 if k > 0 else -k, 0, 0)
    elif isinstance(expr, (sp.sin, sp.cos)):
        here = Ops(0, 0, 1)
    total = here
    for arg in expr.args:
        total = total + expr_ops(arg)
    return total


def program_ops(program: Program) -> Ops:
    """Total operations of ``program``: its assignments and outputs."""
    total = Ops()
    for _, expr in program.assignments:
        total = total + expr_ops(expr)
    for out in program.outputs:
        total = total + expr_ops(sp.sympify(out))
    return total
