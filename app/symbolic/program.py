"""Straight-line programs: the recursion's result as temporaries ``x_k = expr`` (Khalil's method).

The builder gives every nonzero intermediate component its own temporary as
it is formed, so no expression ever holds more than one recursion step; an
expression met twice (or its negative) reuses the temporary (hash-consing),
and each sine/cosine is one temporary.  :func:`finish` then keeps only what
the outputs need, lets sympy's ``cse`` find the products the recursion
formed more than once, and orders the assignments.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import sympy as sp

Expr = sp.Expr


@dataclass(frozen=True)
class Program:
    """Temporaries in evaluation order, then the outputs (expressions in temporaries and inputs)."""

    assignments: tuple[tuple[sp.Symbol, Expr], ...]
    outputs: tuple[Expr, ...]

    def expand(self) -> tuple[Expr, ...]:
        """The outputs with every temporary substituted back (a shared expression tree, unexpanded)."""
        env: dict[sp.Symbol, Expr] = {}
        for sym, expr in self.assignments:
            env[sym] = expr.xreplace(env)
        return tuple(sp.sympify(out).xreplace(env) for out in self.outputs)


class Builder:
    """Collects temporaries ``x_k = expr``; :meth:`let` returns the symbol standing for ``expr``."""

    def __init__(self, prefix: str = "x") -> None:
        self.prefix = prefix
        self.assignments: list[tuple[sp.Symbol, Expr]] = []
        self._memo: dict[Expr, sp.Symbol] = {}
        self._trig: dict[Expr, tuple[Expr, Expr]] = {}

    def let(self, expr: Expr) -> Expr:
        """A temporary for ``expr`` (atoms, and negated atoms, are returned as they are)."""
        expr = sp.sympify(expr)
        if expr.is_Atom or (-expr).is_Atom:
            return expr
        negative = expr.could_extract_minus_sign()
        core = -expr if negative else expr
        sym = self._memo.get(core)
        if sym is None:
            sym = sp.Symbol(f"{self.prefix}{len(self.assignments)}", real=True)
            self._memo[core] = sym
            self.assignments.append((sym, core))
        return -sym if negative else sym

    def trig(self, angle: Expr) -> tuple[Expr, Expr]:
        """(cos, sin) of ``angle``, each one temporary shared by every use."""
        if angle == 0:
            return sp.S.One, sp.S.Zero
        if angle not in self._trig:
            self._trig[angle] = (self.let(sp.cos(angle)), self.let(sp.sin(angle)))
        return self._trig[angle]


def finish(builder: Builder, outputs: Sequence[Expr], prefix: str = "t") -> Program:
    """The program computing ``outputs``: dead temporaries dropped, common products shared (sympy cse), renumbered."""
    defs = dict(builder.assignments)
    live = _live(defs, outputs)
    syms = [s for s, _ in builder.assignments if s in live]
    exprs = [defs[s] for s in syms] + [sp.sympify(o) for o in outputs]
    extra, reduced = sp.cse(exprs, symbols=sp.numbered_symbols(prefix, real=True), order="none")
    defs = dict(extra)
    defs.update(zip(syms, reduced[: len(syms)]))
    outs = tuple(reduced[len(syms) :])
    return _renumbered(_ordered(defs, outs), outs, builder.prefix)


def _renumbered(assignments: Sequence[tuple[sp.Symbol, Expr]], outputs: Sequence[Expr], prefix: str) -> Program:
    """The program with its temporaries renamed x0, x1, ... in evaluation order."""
    new = {old: sp.Symbol(f"{prefix}{k}", real=True) for k, (old, _) in enumerate(assignments)}
    return Program(
        tuple((new[s], e.xreplace(new)) for s, e in assignments),
        tuple(sp.sympify(o).xreplace(new) for o in outputs),
    )


def _live(defs: dict[sp.Symbol, Expr], outputs: Sequence[Expr]) -> set[sp.Symbol]:
    """Temporaries reachable from ``outputs``."""
    live: set[sp.Symbol] = set()
    stack = [s for o in outputs for s in sp.sympify(o).free_symbols if s in defs]
    while stack:
        s = stack.pop()
        if s not in live:
            live.add(s)
            stack.extend(t for t in defs[s].free_symbols if t in defs and t not in live)
    return live


def _ordered(defs: dict[sp.Symbol, Expr], outputs: Sequence[Expr]) -> tuple[tuple[sp.Symbol, Expr], ...]:
    """Assignments needed by ``outputs`` in dependency order (iterative depth-first post-order)."""
    order: list[tuple[sp.Symbol, Expr]] = []
    done: set[sp.Symbol] = set()
    for out in outputs:
        stack: list[tuple[sp.Symbol, bool]] = [(s, False) for s in sorted(sp.sympify(out).free_symbols & defs.keys(), key=str)]
        while stack:
            s, expanded = stack.pop()
            if s in done:
                continue
            if expanded:
                done.add(s)
                order.append((s, defs[s]))
                continue
            stack.append((s, True))
            stack.extend((t, False) for t in sorted(defs[s].free_symbols & defs.keys(), key=str) if t not in done)
    return tuple(order)
