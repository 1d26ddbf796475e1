"""LaTeX, MathML and text of the derivations."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import pytest
import sympy
from symbolic_helpers import derived

from app.robots import robot_names

MATHML = "{http://www.w3.org/1998/Math/MathML}"


@pytest.mark.parametrize("name", robot_names())
def test_mathml_is_well_formed_with_a_math_root(name: str) -> None:
    root = ET.fromstring(derived(name).mathml())
    assert root.tag == f"{MATHML}math"
    rows = root.findall(f"{MATHML}mtable/{MATHML}mtr")
    assert len(rows) >= derived(name).joints


def test_mathml_of_the_closed_form_has_dotted_q() -> None:
    root = ET.fromstring(derived("pendulum2").mathml())
    accents = {mo.text for mover in root.iter(f"{MATHML}mover") for mo in mover.iter(f"{MATHML}mo")}
    assert accents == {"\u00a8", "\u02d9"}
    rows = root.findall(f"{MATHML}mtable/{MATHML}mtr")
    heads = [row for row in rows if len(row[0])]
    assert len(heads) == 2, "one equation per joint: tau_1, tau_2"
    terms = sum(len(sympy.Add.make_args(rhs)) for _, rhs in derived("pendulum2").equations())
    assert len(rows) == terms, "then one row per term, so long equations read top to bottom"


def test_latex_closed_form_pieces() -> None:
    tex = derived("pendulum2", parameters="symbolic", actuators=True).latex()
    assert tex.startswith("\\begin{aligned}") and tex.endswith("\\end{aligned}")
    for piece in ("\\tau_{1} &=", "\\tau_{2} &=", "\\ddot{q}_{1}", "\\dot{q}_{1}^{2}", "\\sin{\\left(q_{1} + q_{2} \\right)}", "Ia_{1}", "MX_{2}", "g"):
        assert piece in tex, piece


def test_latex_program_form_for_six_joints() -> None:
    d = derived("puma560" if "puma560" in robot_names() else robot_names()[0])
    assert not d.expanded
    tex = d.latex()
    assert "x_{0} &=" in tex and "\\tau_{6} &=" in tex
    assert tex.count("\\\\") == len(d.programs["tau"].assignments) + d.joints - 1


def test_text_forms() -> None:
    d = derived("stanford3")
    closed = d.text()
    assert closed.splitlines()[0].startswith("tau_1 = ") and len(closed.splitlines()) == 3
    program = d.text(form="program")
    assert program.splitlines()[-1].startswith("tau_3 = ")
    assert "0.6545" in closed and "0.65450000" not in d.text(digits=4)
    with pytest.raises(ValueError, match="form"):
        d.text(form="pretty")


def test_package_docstring_example_runs() -> None:
    import doctest

    import app.symbolic

    result = doctest.testmod(app.symbolic)
    assert result.attempted > 0 and result.failed == 0
