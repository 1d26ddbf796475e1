"""``robodyn derive``: formats, output file, errors and exit codes (app.symbolic.cli)."""

from __future__ import annotations

import argparse
import xml.etree.ElementTree as ET

import pytest

from app.symbolic.cli import add_parser


def run(*argv: str) -> int:
    parser = argparse.ArgumentParser(prog="robodyn")
    add_parser(parser.add_subparsers())
    args = parser.parse_args(["derive", *argv])
    return args.run(args)


def test_latex_of_the_papers_example_2(capsys: pytest.CaptureFixture[str]) -> None:
    assert run("NS", "--joints", "3", "--format", "latex") == 0
    out, err = capsys.readouterr()
    assert out.startswith("\\begin{aligned}") and "\\tau_{3}" in out and "\\tau_{4}" not in out
    assert err.count("\n") == 1 and "derived NS, 3 joints" in err and "multiplications" in err and " s;" in err


@pytest.mark.parametrize("fmt", ["text", "mathml", "python", "c"])
def test_formats(fmt: str, capsys: pytest.CaptureFixture[str]) -> None:
    assert run("pendulum2", "--format", fmt, "--parameters", "symbolic", "--actuators") == 0
    out, err = capsys.readouterr()
    assert "with actuators" in err
    if fmt == "python":
        compile(out, "derived.py", "exec")
        assert "def robodyn_tau(q, qd, qdd, p):" in out
    elif fmt == "c":
        assert "void robodyn_tau(const double *q, const double *qd, const double *qdd, const double *p, double *tau)" in out
    elif fmt == "mathml":
        ET.fromstring(out)
    else:
        assert out.startswith("tau_1 = ")


def test_out_file(tmp_path, capsys: pytest.CaptureFixture[str]) -> None:
    target = tmp_path / "eom.c"
    assert run("stanford3", "--format", "c", "--out", str(target)) == 0
    out, err = capsys.readouterr()
    assert out == "" and f"wrote {target}" in err
    assert "#include <math.h>" in target.read_text()


@pytest.mark.parametrize(
    "argv,needle",
    [
        (("nosuch",), "unknown robot"),
        (("NS", "--joints", "0"), "joints"),
        (("NS", "--joints", "7"), "joints"),
        (("NS", "--form", "closed"), "--form closed"),
        (("NS", "--out", "/nonexistent-dir/x.tex"), "No such file"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(argv: tuple[str, ...], needle: str, capsys: pytest.CaptureFixture[str]) -> None:
    assert run(*argv) == 2
    out, err = capsys.readouterr()
    assert out == "" and err.count("\n") == 1 and needle in err and "Traceback" not in err
