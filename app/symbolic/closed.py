"""Closed forms tau = M(q) qdd + c(q, qd) + g(q) from the angle-tagged recursion.

The recursion in closed-form mode (app.symbolic.newton_euler, no
temporaries) returns tau as nested expressions in which every rotation
inside a parallel-axis group is already an angle sum.  For small arms one
``sympy.expand`` -- multiplying out, no trigonometric rewriting -- turns tau
into a sum of monomials, and the monomials are sorted into M (linear in
qdd), c (quadratic in qd) and g (proportional to the gravity magnitude), so
tau == M qdd + c + g holds term for term.  For larger arms the full
expansion costs seconds to tens of seconds (6 joints: ~10^3 monomials per
joint), so their closed forms are the programs with the temporaries
substituted back: exact, shared expression trees (:func:`shared_forms`).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import sympy as sp

from app.symbolic.newton_euler import Mode, Motion, newton_euler
from app.symbolic.params import GRAVITY, LinkParameters
from app.symbolic.program import Program
from app.symbolic.trig import JointGeometry

Expr = sp.Expr
CHOP = 1e-12


@dataclass(frozen=True)
class ClosedForms:
    """tau (n,), M (n, n), c (n,), g (n,) as sympy expressions."""

    tau: tuple[Expr, ...]
    M: sp.ImmutableMatrix
    c: tuple[Expr, ...]
    g: tuple[Expr, ...]


def closed_forms(
    geo: Sequence[JointGeometry],
    motion: Motion,
    pars: Sequence[LinkParameters],
    armature: Sequence[Expr] | None,
    gravity_value: Expr,
    tick: Callable[[str], None],
) -> ClosedForms:
    """Expanded closed forms; ``motion.gravity`` must be GRAVITY times a direction, ``gravity_value`` replaces GRAVITY."""
    tau = [pythagoras(_chop(sp.expand(t))) for t in newton_euler(Mode(), geo, motion, pars, armature, tick)]
    M, c, g = _split(tau, motion)
    put = {GRAVITY: gravity_value}
    return ClosedForms(
        tau=tuple(t.xreplace(put) for t in tau),
        M=sp.ImmutableMatrix(M),
        c=tuple(c),
        g=tuple(sp.sympify(x).xreplace(put) for x in g),
    )


def shared_forms(programs: Mapping[str, Program]) -> ClosedForms:
    """Closed forms as shared (unexpanded) trees: the programs with their temporaries substituted back."""
    tau, M, c, g = (programs[k].expand() for k in ("tau", "M", "c", "g"))
    n = len(tau)
    return ClosedForms(tau=tau, M=sp.ImmutableMatrix(n, n, M), c=c, g=g)


def _split(tau: Sequence[Expr], motion: Motion) -> tuple[list[list[Expr]], list[Expr], list[Expr]]:
    """Sort the monomials of expanded tau into M qdd, c and g."""
    n = len(tau)
    qdd, rates = set(motion.qdd), set(motion.qd)
    M = [[sp.S.Zero] * n for _ in range(n)]
    c, g = [sp.S.Zero] * n, [sp.S.Zero] * n
    col = {s: j for j, s in enumerate(motion.qdd)}
    for i, t in enumerate(tau):
        for term in sp.Add.make_args(t):
            free = term.free_symbols
            acc = free & qdd
            if acc:
                (s,) = acc
                M[i][col[s]] += term / s
            elif GRAVITY in free and not free & rates:
                g[i] += term
            else:
                c[i] += term
    return M, c, g


def pythagoras(expr: Expr) -> Expr:
    """Contract every pair k m sin(x)^2 + k m cos(x)^2 of an expanded sum into k m (equal k only).

    The recursion turns vectors into a frame and back (Rot^T Rot = E), which
    the expansion leaves as such pairs; this undoes exactly that, in one pass
    over the monomials, and leaves k1 S^2 + k2 C^2 with k1 != k2 as printed in
    the textbooks (no general trigonometric simplification).
    """
    terms: dict[frozenset, Expr] = {}
    for term in sp.Add.make_args(expr):
        k, rest = term.as_coeff_Mul()
        key = frozenset(rest.as_powers_dict().items())
        terms[key] = terms.get(key, sp.S.Zero) + k
    changed = True
    while changed:
        changed = False
        for key in list(terms):
            if key in terms and _contract(terms, key):
                changed = True
    return sp.Add(*[k * sp.Mul(*[b**e for b, e in key]) for key, k in terms.items() if k != 0])


def _contract(terms: dict[frozenset, Expr], key: frozenset) -> bool:
    """Replace terms[key] (with a sin(x)^e, e >= 2) and its cos(x)^2 partner by the cofactor; True if done."""
    powers = dict(key)
    for base, e in powers.items():
        if not (isinstance(base, sp.sin) and e >= 2):
            continue
        cos = sp.cos(base.args[0])
        partner = {**powers, base: e - 2, cos: powers.get(cos, 0) + 2}
        pkey = frozenset((b, x) for b, x in partner.items() if x != 0)
        k = terms[key]
        if pkey in terms and _same(terms[pkey], k):
            del terms[key], terms[pkey]
            cofactor = frozenset((b, x) for b, x in {**powers, base: e - 2}.items() if x != 0)
            terms[cofactor] = terms.get(cofactor, sp.S.Zero) + k
            if _negligible(terms[cofactor], k):
                del terms[cofactor]
            return True
    return False


def _same(a: Expr, b: Expr) -> bool:
    if isinstance(a, sp.Float) or isinstance(b, sp.Float):
        return abs(float(a) - float(b)) <= CHOP * max(abs(float(a)), abs(float(b)))
    return a == b


def _negligible(total: Expr, scale: Expr) -> bool:
    if isinstance(total, sp.Float) or isinstance(scale, sp.Float):
        return abs(float(total)) <= CHOP * abs(float(scale))
    return total == 0


def _chop(expr: Expr) -> Expr:
    """Drop monomials whose float coefficient is below CHOP times the largest one (rounding residue)."""
    terms = sp.Add.make_args(expr)
    coeffs = [t.as_coeff_Mul()[0] for t in terms]
    top = max((abs(float(k)) for k in coeffs), default=0.0)
    return sp.Add(*[t for t, k in zip(terms, coeffs) if not isinstance(k, sp.Float) or abs(float(k)) >= CHOP * top])
