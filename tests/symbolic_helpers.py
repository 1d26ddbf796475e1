"""Shared helpers for the symbolic-derivation tests: a per-session cache and exact comparisons."""

from __future__ import annotations

from collections.abc import Sequence
from functools import lru_cache

import sympy as sp

from app.robots import load_robot
from app.symbolic import Derivation, derive


@lru_cache(maxsize=None)
def derived(name: str, joints: int | None = None, parameters: str = "numeric", actuators: bool = False) -> Derivation:
    """derive() of a library robot, once per test session."""
    return derive(load_robot(name), joints, parameters, actuators=actuators)


def trig_remainder(expr: sp.Expr, q: Sequence[sp.Symbol]) -> sp.Expr:
    """``expr`` reduced modulo sin(q_i)^2 + cos(q_i)^2 = 1, angle sums expanded: 0 iff ``expr`` is identically 0."""
    expr = sp.expand(sp.expand_trig(sp.sympify(expr)))
    if expr == 0:
        return sp.S.Zero
    c = {sp.cos(x): sp.Symbol(f"c_{x}") for x in q}
    s = {sp.sin(x): sp.Symbol(f"s_{x}") for x in q}
    expr = expr.xreplace({**c, **s})
    gens = [*s.values(), *c.values()]
    others = sorted(expr.free_symbols - set(gens), key=str)
    _, rem = sp.reduced(expr, [s[sp.sin(x)] ** 2 + c[sp.cos(x)] ** 2 - 1 for x in q], *gens, *others)
    return rem


def max_coefficient(expr: sp.Expr) -> float:
    """Largest |numeric coefficient| of an expanded polynomial (0 for 0)."""
    expr = sp.expand(expr)
    if expr == 0:
        return 0.0
    return max(abs(float(t.as_coeff_Mul()[0])) for t in sp.Add.make_args(expr))


def assert_identical(a: sp.Expr, b: sp.Expr, q: Sequence[sp.Symbol], tol: float = 1e-12) -> None:
    """a == b as functions of q (trigonometric identities allowed), up to float rounding ``tol``."""
    rem = trig_remainder(sp.sympify(a) - sp.sympify(b), q)
    assert max_coefficient(rem) <= tol, f"difference {rem}"


def by_monomial(expr: sp.Expr, syms: Sequence[sp.Symbol]) -> dict[sp.Expr, sp.Expr]:
    """{monomial in syms: coefficient} of the expanded ``expr``."""
    out: dict[sp.Expr, sp.Expr] = {}
    for term in sp.Add.make_args(sp.expand(expr)):
        if term == 0:
            continue
        coeff, mono = term.as_independent(*syms, as_Add=False)
        out[mono] = out.get(mono, sp.S.Zero) + coeff
    return out


def assert_term_by_term(ours: sp.Expr, printed: sp.Expr, syms: Sequence[sp.Symbol], q: Sequence[sp.Symbol], tol: float = 1e-12) -> None:
    """The same monomials in ``syms`` (qdd, qd products, g) on both sides, each coefficient identical."""
    a, b = by_monomial(ours, syms), by_monomial(printed, syms)

    def nonzero(terms: dict[sp.Expr, sp.Expr]) -> set[sp.Expr]:
        return {m for m, k in terms.items() if max_coefficient(trig_remainder(k, q)) > tol}

    assert nonzero(a) == nonzero(b), f"monomials differ: ours {sorted(map(str, nonzero(a)))}, printed {sorted(map(str, nonzero(b)))}"
    for mono in nonzero(a):
        rem = trig_remainder(a[mono] - b[mono], q)
        assert max_coefficient(rem) <= tol, f"coefficient of {mono}: ours {a[mono]}, printed {b[mono]}"
