"""Joint reactions f_i, n_i of the Newton-Euler inward pass (eqs. 25-26), which the friction model needs.

At rest, the base holds the whole arm: the force on link 1 from the base is
-(sum m_i) g and its moment about frame 1's origin balances every link's
weight; in general the reaction on link i balances the momentum rate of
links i..n.
"""

from __future__ import annotations

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from app.dynamics.newton_euler import rne
from app.kinematics import com_positions, joint_frames
from factory import random_robot, random_state


@given(seed=st.integers(0, 2**32 - 1))
def test_at_rest_the_base_carries_the_weight_of_the_arm(seed: int) -> None:
    rng = np.random.default_rng(seed)
    robot = random_robot(rng)
    chain = robot.chain
    q, _, _ = random_state(rng, robot, batch=2)
    zero = np.zeros_like(q)
    result = rne(chain, q, zero, zero, chain.gravity)
    frames = joint_frames(chain, q)
    R1, o1 = frames.R[:, 0], frames.o[:, 0]
    f1 = np.einsum("bij,bj->bi", R1, result.f[:, 0])
    n1 = np.einsum("bij,bj->bi", R1, result.n[:, 0])
    weight = chain.mass.sum() * chain.gravity
    assert np.allclose(f1, -weight[None], atol=1e-9)
    p_c = com_positions(frames, chain.com)
    moment = np.einsum("i,bix->bx", chain.mass, np.cross(p_c - o1[:, None], chain.gravity[None, None]))
    assert np.allclose(n1, -moment, atol=1e-9)


@given(seed=st.integers(0, 2**32 - 1))
def test_the_reaction_on_the_last_link_is_its_momentum_rate_minus_its_weight(seed: int) -> None:
    rng = np.random.default_rng(seed)
    robot = random_robot(rng)
    chain = robot.chain
    q, qd, qdd = random_state(rng, robot, batch=1)
    h = 1e-5
    # COM velocity of the last link by finite differences of its position along the motion
    def com(t: float) -> np.ndarray:
        qt = q + qd * t + 0.5 * qdd * t * t
        return com_positions(joint_frames(chain, qt), chain.com)[0, -1]
    acc = (com(h) - 2 * com(0.0) + com(-h)) / h**2
    result = rne(chain, q, qd, qdd, chain.gravity)
    R = joint_frames(chain, q).R[0, -1]
    f_world = R @ result.f[0, -1]
    assert np.allclose(f_world, chain.mass[-1] * (acc - chain.gravity), atol=1e-4 * max(1.0, np.abs(f_world).max()))
