"""Source code from the straight-line programs: a numpy Python module and self-contained C.

Both define four functions over the first n joints (symbolic mode adds the
parameter vector ``p`` in the order of ``Derivation.parameter_symbols``):

    robodyn_tau(q, qd, qdd[, p]) -> tau (n,)     tau = M qdd + c + g
    robodyn_M(q[, p])            -> M (n, n)     (C: row-major n*n)
    robodyn_c(q, qd[, p])        -> c (n,)
    robodyn_g(q[, p])            -> g (n,)

C signatures: ``void robodyn_tau(const double *q, const double *qd, const
double *qdd[, const double *p], double *tau)`` and likewise.  The Python
functions take (n,) or (B, n) arrays and return (n,) / (B, n) (M: (B, n, n)).
Floats are printed with ``repr`` (17 significant digits, exact round trip).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import sympy as sp
from sympy.printing.c import C99CodePrinter
from sympy.printing.pycode import PythonCodePrinter

from app.symbolic.program import Program


@dataclass(frozen=True)
class Signature:
    """One generated function: name, its input arrays (name, symbols) and the output array name and shape."""

    name: str
    inputs: tuple[tuple[str, tuple[sp.Symbol, ...]], ...]
    output: str
    shape: tuple[int, ...]


class _PyPrinter(PythonCodePrinter):
    def __init__(self, names: Mapping[sp.Symbol, str]) -> None:
        super().__init__({"fully_qualified_modules": False, "standard": "python3"})
        self._names = names

    def _print_Float(self, expr: sp.Float) -> str:
        return repr(float(expr))

    def _print_Symbol(self, expr: sp.Symbol) -> str:
        return self._names.get(expr, expr.name)


class _CPrinter(C99CodePrinter):
    def __init__(self, names: Mapping[sp.Symbol, str]) -> None:
        super().__init__()
        self._names = names

    def _print_Float(self, expr: sp.Float) -> str:
        return repr(float(expr))

    def _print_Symbol(self, expr: sp.Symbol) -> str:
        return self._names.get(expr, expr.name)

    def _print_Pow(self, expr: sp.Pow) -> str:
        if expr.exp.is_Integer and 2 <= int(expr.exp) <= 4:
            base = self.parenthesize(expr.base, 100)
            return "*".join([base] * int(expr.exp))
        return super()._print_Pow(expr)


def python_function(program: Program, sig: Signature) -> str:
    """A numpy function evaluating ``program`` (batched over leading axes); the result array is ``out``."""
    args = ", ".join(name for name, _ in sig.inputs)
    printer = _PyPrinter({})
    lines = [f"def {sig.name}({args}):"]
    for name, syms in sig.inputs:
        lines.append(f"    {name} = asarray({name}, dtype=float)")
        lines += [f"    {printer.doprint(s)} = {name}[..., {k}]" for k, s in enumerate(syms)]
    first = sig.inputs[0][0]
    lines.append(f"    out = zeros({first}.shape[:-1] + {sig.shape!r})")
    lines += [f"    {printer.doprint(s)} = {printer.doprint(e)}" for s, e in program.assignments]
    for k, out in enumerate(program.outputs):
        lines.append(f"    out[..., {_index(k, sig.shape)}] = {printer.doprint(sp.sympify(out))}")
    lines.append("    return out")
    return "\n".join(lines)


def c_function(program: Program, sig: Signature) -> str:
    """A C99 function evaluating ``program``: inputs as ``const double *``, the output array last."""
    names = {s: f"{name}[{k}]" for name, syms in sig.inputs for k, s in enumerate(syms)}
    printer = _CPrinter(names)
    params = ", ".join(f"const double *{name}" for name, _ in sig.inputs)
    lines = [f"void {sig.name}({params}, double *{sig.output})", "{"]
    lines += [f"    const double {s.name} = {printer.doprint(e)};" for s, e in program.assignments]
    lines += [f"    {sig.output}[{k}] = {printer.doprint(sp.sympify(out))};" for k, out in enumerate(program.outputs)]
    lines.append("}")
    return "\n".join(lines)


def _index(k: int, shape: Sequence[int]) -> str:
    """Python index of flat output k in an array of ``shape`` (row-major)."""
    if len(shape) == 1:
        return str(k)
    return f"{k // shape[1]}, {k % shape[1]}"


PY_HEADER = "from numpy import asarray, cos, sin, zeros\n"
C_HEADER = "#include <math.h>\n"
