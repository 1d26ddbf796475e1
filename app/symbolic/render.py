"""Equations for people: LaTeX, MathML and plain text of a derivation.

Two forms, chosen by ``form``:

* ``"closed"``: tau_i = sum_j M_ij qdd_j + sum_{j<=k} C_ijk qd_j qd_k + g_i,
  each coefficient a sum of monomials in the angle-summed sines and cosines
  (the Piogram paper's layout of eqs. 33-34 and 53-55);
* ``"program"``: the operation-minimal straight-line program (temporaries
  x_k = ..., then tau_i = ...), the readable form for six joints.

``"auto"`` picks closed when the closed forms are expanded (<= 3 joints).
The equations are built with floats rounded to ``digits`` significant
digits (None: all) and printed in the order built.
"""

from __future__ import annotations

from collections.abc import Sequence
from xml.dom import minidom

import sympy as sp
from sympy.printing.mathml import MathMLPresentationPrinter

from app.symbolic.params import GRAVITY
from app.symbolic.program import Program

Equation = tuple[sp.Basic, sp.Basic]
MATHML_NS = "http://www.w3.org/1998/Math/MathML"
ACCENTS = (("ddot", "\u00a8"), ("dot", "\u02d9"))
ENTITIES = {"&InvisibleTimes;": "&#8290;", "&ApplyFunction;": "&#8289;"}


def closed_equations(
    tau_names: Sequence[sp.Symbol], M: sp.Matrix, c: Sequence[sp.Expr], g: Sequence[sp.Expr], qd: Sequence[sp.Symbol], qdd: Sequence[sp.Symbol], digits: int | None
) -> list[Equation]:
    """tau_i = (M_i1) qdd_1 + ... + (C_ijk) qd_j qd_k + ... + g_i, in that order (kept unevaluated)."""
    out = []
    for i, name in enumerate(tau_names):
        parts = [(qdd[j], M[i, j]) for j in range(len(qdd))] + _by_monomial(c[i], qd) + _by_monomial(g[i], (GRAVITY,))
        terms = []
        for mono, coeff in parts:
            coeff = _rounded(coeff, digits)
            terms += list(sp.Add.make_args(coeff)) if mono == 1 else [_times(coeff, mono)] if coeff != 0 else []
        out.append((name, sp.Add(*terms, evaluate=False) if terms else sp.S.Zero))
    return out


def program_equations(program: Program, out_names: Sequence[sp.Symbol], digits: int | None) -> list[Equation]:
    """x_k = ... for every temporary, then name_i = output_i."""
    pairs = list(program.assignments) + [(n, sp.sympify(o)) for n, o in zip(out_names, program.outputs)]
    return [(lhs, _rounded(rhs, digits)) for lhs, rhs in pairs]


def _times(coeff: sp.Expr, mono: sp.Expr) -> sp.Expr:
    """coeff * mono, keeping a sum coefficient in parentheses before the monomial."""
    if not coeff.is_Add:
        return coeff * mono
    return sp.Mul(coeff, *sp.Mul.make_args(mono), evaluate=False)


def _by_monomial(expr: sp.Expr, syms: Sequence[sp.Symbol]) -> list[tuple[sp.Expr, sp.Expr]]:
    """[(monomial in syms, its coefficient)] of an expanded expression, in first-seen order of sorted monomials."""
    groups: dict[sp.Expr, list[sp.Expr]] = {}
    for term in sp.Add.make_args(sp.sympify(expr)):
        if term == 0:
            continue
        coeff, mono = term.as_independent(*syms, as_Add=False)
        groups.setdefault(mono, []).append(coeff)
    order = sorted(groups, key=sp.default_sort_key)
    return [(m, sp.Add(*groups[m])) for m in order]


def _rounded(expr: sp.Basic, digits: int | None) -> sp.Basic:
    if digits is None:
        return expr
    return expr.xreplace({f: sp.Float(f, digits) for f in expr.atoms(sp.Float)})


def latex(equations: Sequence[Equation]) -> str:
    """An ``aligned`` LaTeX block, one equation per line."""
    rows = [f"{sp.latex(lhs)} &= {sp.latex(rhs, order='none')}" for lhs, rhs in equations]
    return "\\begin{aligned}\n" + " \\\\\n".join(rows) + "\n\\end{aligned}"


def text(equations: Sequence[Equation]) -> str:
    """One ``lhs = rhs`` line per equation (sympy's string form)."""
    printer = sp.printing.str.StrPrinter({"order": "none"})
    return "\n".join(f"{lhs} = {printer.doprint(rhs)}" for lhs, rhs in equations)


class _MathML(MathMLPresentationPrinter):
    """Presentation MathML with q-dot / q-double-dot accents for symbols named ``qdot_1``, ``qddot_1``."""

    def _print_Symbol(self, sym: sp.Symbol, style: str = "plain") -> minidom.Element:
        node = super()._print_Symbol(sym, style)
        name = sym.name.split("_")[0]
        for suffix, mark in ACCENTS:
            if name.endswith(suffix) and len(name) > len(suffix):
                over = self.dom.createElement("mover")
                over.setAttribute("accent", "true")
                base, accent = self.dom.createElement("mi"), self.dom.createElement("mo")
                base.appendChild(self.dom.createTextNode(name[: -len(suffix)]))
                accent.appendChild(self.dom.createTextNode(mark))
                over.appendChild(base)
                over.appendChild(accent)
                target = node if node.tagName == "mi" else node.firstChild
                if target is node:
                    return over
                node.replaceChild(over, target)
                return node
        return node


def _signed_terms(rhs: sp.Basic) -> list[tuple[int, sp.Basic]]:
    """The terms of an (unevaluated) sum with their signs pulled out: [(+1 | -1, term)]."""
    terms = sp.Add.make_args(rhs) if isinstance(rhs, sp.Add) else (rhs,)
    return [(-1, -t) if t.could_extract_minus_sign() else (1, t) for t in terms]


def mathml(equations: Sequence[Equation]) -> str:
    """A ``<math display="block">`` element holding an ``mtable``: lhs = first term, then one row per
    further term (sign, term), so long equations read top to bottom instead of scrolling sideways.

    Named entities sympy emits (&InvisibleTimes;) become character references,
    so the result is well-formed XML as well as HTML.
    """
    printer = _MathML({"order": "none"})
    rows = []
    for lhs, rhs in equations:
        for k, (sign, term) in enumerate(_signed_terms(rhs)):
            first = k == 0
            cells = [printer.doprint(lhs) if first else "", "<mo>=</mo>" if first else "",
                     ("<mo>&#8722;</mo>" if sign < 0 else "") if first else f"<mo>{'&#8722;' if sign < 0 else '+'}</mo>",
                     printer.doprint(term)]
            rows.append("<mtr>" + "".join(f"<mtd>{c}</mtd>" for c in cells) + "</mtr>")
    body = "".join(rows)
    for named, numeric in ENTITIES.items():
        body = body.replace(named, numeric)
    return f'<math xmlns="{MATHML_NS}" display="block"><mtable columnalign="right center right left">{body}</mtable></math>'
