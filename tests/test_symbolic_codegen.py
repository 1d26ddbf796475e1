"""Generated Python and C run and agree with Derivation.function() (C compiled with gcc, called through ctypes)."""

from __future__ import annotations

import ctypes
import subprocess
from pathlib import Path

import numpy as np
import pytest
from factory import random_state
from symbolic_helpers import derived

from app.robots import load_robot, robot_names

CASES = [("puma560", "numeric"), ("puma560", "symbolic"), ("stanford3", "numeric"), ("pendulum2", "symbolic")]
CASES = [c for c in CASES if c[0] in robot_names()]


def _state(name: str, batch: int | None = None):
    return random_state(np.random.default_rng(9), load_robot(name), batch=batch)


@pytest.mark.parametrize("name,parameters", CASES)
def test_python_source_runs_and_agrees(name: str, parameters: str) -> None:
    d = derived(name, parameters=parameters)
    namespace: dict = {}
    exec(compile(d.python_source(), "generated.py", "exec"), namespace)
    extra = (np.array(d.parameter_values),) if d.parameter_symbols else ()
    q, qd, qdd = _state(name, batch=4)
    f = d.functions()
    np.testing.assert_allclose(namespace["robodyn_tau"](q, qd, qdd, *extra), f["tau"](q, qd, qdd), rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(namespace["robodyn_M"](q, *extra), f["M"](q), rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(namespace["robodyn_c"](q, qd, *extra), f["c"](q, qd), rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(namespace["robodyn_g"](q, *extra), f["g"](q), rtol=1e-12, atol=1e-12)


def test_function_shapes() -> None:
    d = derived("stanford3")
    f = d.functions()
    q, qd, qdd = _state("stanford3")
    assert f["tau"](q, qd, qdd).shape == (3,)
    assert f["M"](q).shape == (3, 3)
    qb, qdb, qddb = _state("stanford3", batch=5)
    assert f["tau"](qb, qdb, qddb).shape == (5, 3)
    assert f["M"](qb).shape == (5, 3, 3)
    assert f["c"](qb, qdb).shape == f["g"](qb).shape == (5, 3)
    np.testing.assert_allclose(f["tau"](qb, qdb, qddb)[2], f["tau"](qb[2], qdb[2], qddb[2]))


def _compile(source: str, tmp_path: Path) -> ctypes.CDLL:
    c_file, lib = tmp_path / "robodyn.c", tmp_path / "librobodyn.so"
    c_file.write_text(source)
    subprocess.run(["gcc", "-O2", "-std=c99", "-Wall", "-Werror", "-shared", "-fPIC", str(c_file), "-o", str(lib), "-lm"], check=True)
    return ctypes.CDLL(str(lib))


def _ptr(x: np.ndarray):
    return np.ascontiguousarray(x, dtype=np.float64).ctypes.data_as(ctypes.POINTER(ctypes.c_double))


@pytest.mark.parametrize("name,parameters", CASES)
def test_c_source_compiles_and_agrees(name: str, parameters: str, tmp_path: Path) -> None:
    d = derived(name, parameters=parameters)
    lib = _compile(d.c_source(), tmp_path)
    n = d.joints
    p = [np.array(d.parameter_values)] if d.parameter_symbols else []
    f = d.functions()
    for k in range(3):
        q, qd, qdd = (np.ascontiguousarray(x) for x in random_state(np.random.default_rng(k), load_robot(name)))
        tau, M, c, g = np.zeros(n), np.zeros(n * n), np.zeros(n), np.zeros(n)
        lib.robodyn_tau(_ptr(q), _ptr(qd), _ptr(qdd), *map(_ptr, p), _ptr(tau))
        lib.robodyn_M(_ptr(q), *map(_ptr, p), M.ctypes.data_as(ctypes.POINTER(ctypes.c_double)))
        lib.robodyn_c(_ptr(q), _ptr(qd), *map(_ptr, p), c.ctypes.data_as(ctypes.POINTER(ctypes.c_double)))
        lib.robodyn_g(_ptr(q), *map(_ptr, p), g.ctypes.data_as(ctypes.POINTER(ctypes.c_double)))
        np.testing.assert_allclose(tau, f["tau"](q, qd, qdd), rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(M.reshape(n, n), f["M"](q), rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(c, f["c"](q, qd), rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(g, f["g"](q), rtol=1e-12, atol=1e-12)
