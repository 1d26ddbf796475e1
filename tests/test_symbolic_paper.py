"""The Piogram paper's examples (Cheng, Weng & Chen 1988) reproduced from robots/pendulum2.toml and robots/stanford3.toml.

Each test derives the robot with symbolic parameters, maps the barycentric
symbols back to the file's own mass / COM / inertia-about-COM symbols
(app.symbolic.params.link_frame_substitution), renames them as the paper
does, and compares tau term by term -- coefficient of every qdd_j, qd_j qd_k
and g -- with the printed equations transcribed below.  DH lengths are the
files' numbers (a1 = 0.4, a2 = 0.3 m; d2 = 0.154 m).
"""

from __future__ import annotations

import pytest
import sympy as sp
from symbolic_helpers import assert_term_by_term

from app.robots import load_robot
from app.symbolic import derive
from app.symbolic.params import GRAVITY, actuator_symbol, link_frame_substitution, link_frame_symbols

g = GRAVITY
cos, sin = sp.cos, sp.sin


def in_paper_symbols(name: str, actuators: bool, keep: dict[int, tuple[str, ...]]) -> tuple[tuple[sp.Expr, ...], object]:
    """tau of ``name`` in the file's link-frame symbols; COM coordinates and inertia entries not in ``keep`` set to 0."""
    robot = load_robot(name)
    d = derive(robot, parameters="symbolic", actuators=actuators)
    zero = {}
    for i in range(1, robot.n + 1):
        m, c, I = link_frame_symbols(i)
        for sym in (*c, I[0][0], I[0][1], I[0][2], I[1][1], I[1][2], I[2][2]):
            if sym.name.split("_")[0] not in keep.get(i, ()):
                zero[sym] = sp.S.Zero
    to_link = {k: v.xreplace(zero) for k, v in link_frame_substitution(robot).items()}
    return tuple(sp.expand(t.xreplace(to_link)) for t in d.tau), d


@pytest.mark.parametrize("actuators", [False, True])
def test_double_pendulum_eqs_33_34(actuators: bool) -> None:
    """Table I double pendulum: eqs. 33-34, with and without the actuator inertia of eq. 19.

    Conventions (robots/pendulum2.toml): standard DH as Table I; x0 points down,
    along gravity (the paper's g vector, eq. 23, is +g x0); theta_i from the
    downward vertical, counter-clockwise about z0; tau_i about z_{i-1}.  Point
    masses at the link ends (eqs. 21-22).

    Printed (extracted): eq. 33 gives tau1 = -th1''(-m2 a1^2 - 2 m2 a1 a2 C2 - m1 a1^2
    - m2 a2^2 - Ia1) + th2''(m2 a2^2 + m2 a1 a2 C2); the rest of eq. 33 is missing
    from the extraction and is the hand-derived textbook remainder
    -m2 a1 a2 S2 (2 th1' th2' + th2'^2) + g (m1 a1 S1 + m2 a1 S1 + m2 a2 S12).
    Eq. 34 is readable except one sign: tau2 = -th1''(-m2 a2^2 - m2 a1 a2 C2)
    + th2''(m2 a2^2 + Ia2) + g (m2 a2 S12) + th1'^2 (m2 a1 a2 S2); the extraction
    shows "- th2''(...)", which would make M22 negative, so the plus sign is
    taken (it is what the derivation gives).
    """
    tau, d = in_paper_symbols("pendulum2", actuators, {})
    robot = load_robot("pendulum2")
    a1, a2 = (sp.Float(j.a) for j in robot.joints)
    m1, m2 = link_frame_symbols(1)[0], link_frame_symbols(2)[0]
    Ia1, Ia2 = (actuator_symbol(1), actuator_symbol(2)) if actuators else (0, 0)
    (q1, q2), (w1, w2), (a_1, a_2) = d.q, d.qd, d.qdd
    C2, S2, S1, S12 = cos(q2), sin(q2), sin(q1), sin(q1 + q2)
    tau1 = -a_1 * (-m2 * a1**2 - 2 * m2 * a1 * a2 * C2 - m1 * a1**2 - m2 * a2**2 - Ia1) + a_2 * (m2 * a2**2 + m2 * a1 * a2 * C2)
    tau1 += -m2 * a1 * a2 * S2 * (2 * w1 * w2 + w2**2) + g * (m1 * a1 * S1 + m2 * a1 * S1 + m2 * a2 * S12)
    tau2 = -a_1 * (-m2 * a2**2 - m2 * a1 * a2 * C2) + a_2 * (m2 * a2**2 + Ia2) + g * (m2 * a2 * S12) + w1**2 * (m2 * a1 * a2 * S2)
    syms = (*d.qdd, *d.qd, g)
    assert_term_by_term(tau[0], tau1, syms, d.q)
    assert_term_by_term(tau[1], tau2, syms, d.q)


def test_modified_stanford_arm_eqs_53_55() -> None:
    """Table II modified Stanford arm: eqs. 53-55 (with the actuator inertias Ia_i of eqs. 19-20).

    Conventions (robots/stanford3.toml): standard DH as Table II; z0 up, gravity
    -g z0; d3 is the prismatic variable q3; paper symbols z1, z3 are the COM
    coordinates along z of frames 1 and 3 (cz_1, cz_3), z2 the COM of link 2
    along the shoulder axis z1 = y2 of frame 2 (cy_2); I_Nxx.. are the diagonal
    inertias about the COMs in frame N (eq. 35).

    Readable in the extraction and transcribed as printed: eq. 54 (tau2) and eq.
    55 (f3) completely, and in eq. 53 (tau1) the th1' th2' C2 S2 coefficient, the
    th2'^2 S2, d3'' S2, th2'' C2, th1' d3' S2^2 and th2' d3' C2 terms and most of
    the th1'' coefficient.  Garbled and resolved by hand derivation (dM11/dtheta2
    and the Christoffel symbols, checked against Lagrange-Euler in
    test_symbolic_identities): the signs inside the th1' th2' coefficient
    ("- 2Z3, + U3, - 2Z2, + 2Z2,," read as -2 I3zz + 2 I3xx - 2 I2zz + 2 I2xx), the
    link-2 part of the th1'' coefficient ("m2(~2+dd~+md:" read as m2 (z2^2 + 2 d2 z2
    + d2^2) + m3 d2^2), "4yy+471" read as I1yy, and Ia1 th1'' (eq. 19, not
    legible in eq. 53).
    """
    diagonal = ("Ixx", "Iyy", "Izz")
    keep = {1: ("cz", *diagonal), 2: ("cy", *diagonal), 3: ("cz", *diagonal)}
    tau, d = in_paper_symbols("stanford3", True, keep)
    d2 = sp.Float(load_robot("stanford3").joints[1].d)
    (m1, c1, I1), (m2, c2, I2), (m3, c3, I3) = (link_frame_symbols(k) for k in (1, 2, 3))
    z1, z2, z3 = c1[2], c2[1], c3[2]
    I1yy = I1[1][1]
    I2xx, I2yy, I2zz = I2[0][0], I2[1][1], I2[2][2]
    I3xx, I3yy, I3zz = I3[0][0], I3[1][1], I3[2][2]
    Ia1, Ia2, Ia3 = (actuator_symbol(k) for k in (1, 2, 3))
    (_, t2, d3), (w1, w2, v3), (a1, a2, a3) = d.q, d.qd, d.qdd
    C2, S2 = cos(t2), sin(t2)
    tau1 = (
        w1 * w2 * (2 * m3 * z3**2 + 4 * m3 * d3 * z3 + 2 * m3 * d3**2 - 2 * I3zz + 2 * I3xx - 2 * I2zz + 2 * I2xx) * C2 * S2
        + w2**2 * (d2 * m3 * z3 + m3 * d2 * d3) * S2
        - m3 * a3 * d2 * S2
        + a1 * (m3 * (z3**2 + 2 * z3 * d3 + d3**2) * S2**2 + m2 * (z2**2 + 2 * d2 * z2 + d2**2) + m3 * d2**2
                + (I2xx + I3xx) * S2**2 + (I2zz + I3zz) * C2**2 + I1yy + m1 * z1**2 + Ia1)
        + w1 * v3 * (2 * m3 * (z3 + d3) * S2**2)
        + a2 * C2 * (-m3 * d2 * (z3 + d3))
        - 2 * m3 * d2 * v3 * w2 * C2
    )
    tau2 = (
        w1**2 * (-m3 * (z3 + d3) ** 2 + I3zz - I3xx + I2zz - I2xx) * S2 * C2
        - m3 * (z3 + d3) * g * S2
        - a1 * (m3 * d2 * d3 + m3 * d2 * z3) * C2
        + a2 * (m3 * (z3 + d3) ** 2 + I3yy + I2yy)
        + 2 * w2 * v3 * (m3 * (z3 + d3))
        + Ia2 * a2
    )
    f3 = m3 * ((-(z3 + d3) * w1**2 * S2 - d2 * a1) * S2 - (z3 + d3) * w2**2 + a3 + g * C2) + Ia3 * a3
    syms = (*d.qdd, *d.qd, g)
    for ours, printed in zip(tau, (tau1, tau2, f3)):
        assert_term_by_term(ours, printed, syms, d.q)
