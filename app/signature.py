"""The two-letter-code signature of an arm, computed from its geometry.

The sixteen library arms (``shared/reference/arms.md``) are told apart by the
joint types of joints 1-3 and by how their axes meet: ``|`` parallel,
``^`` perpendicular, for the pairs (1, 2) and (2, 3).  The signature is read
from the joint axes z_i (base frame) at several random configurations within
the limits, never copied from the file, so a file whose DH rows disagree with
its classification is caught.

>>> from app.robots import load_robot
>>> signature(load_robot("NS"))
'RRP ^ ^'
"""

from __future__ import annotations

import numpy as np

from app.kinematics import joint_frames
from app.robot import Robot

PARALLEL, PERPENDICULAR, OBLIQUE, VARYING = "|", "^", "/", "~"


def axis_relation(z_i: np.ndarray, z_j: np.ndarray, tol: float = 1e-6) -> str:
    """Relation of two unit axes (3,): "|" if |z_i . z_j| = 1, "^" if 0, "/" otherwise (within ``tol``)."""
    c = abs(float(np.dot(z_i, z_j)))
    if c > 1.0 - tol:
        return PARALLEL
    if c < tol:
        return PERPENDICULAR
    return OBLIQUE


def sample_configurations(robot: Robot, count: int, seed: int = 0) -> np.ndarray:
    """(count, n) joint values [rad | m] drawn uniformly within the joint limits, reproducibly."""
    rng = np.random.default_rng(seed)
    return rng.uniform(robot.lower, robot.upper, size=(count, robot.n))


def axis_relations(robot: Robot, pairs: tuple[tuple[int, int], ...], samples: int = 8, seed: int = 0) -> list[str]:
    """Relation of each (i, j) pair of joint axes (0-based), checked at ``samples`` configurations.

    A relation that differs between configurations is reported as "~".
    """
    q = sample_configurations(robot, samples, seed)
    z = joint_frames(robot.chain, q).z  # (samples, n, 3) joint axes in the base frame
    result = []
    for i, j in pairs:
        seen = {axis_relation(z[k, i], z[k, j]) for k in range(samples)}
        result.append(seen.pop() if len(seen) == 1 else VARYING)
    return result


def signature(robot: Robot, samples: int = 8, seed: int = 0) -> str:
    """Signature such as "RRP ^ ^": joint types of joints 1-3, then the relations of axes (1,2) and (2,3).

    Computed from the kinematics at ``samples`` random in-limit configurations
    (the relation of consecutive axes is fixed by alpha, so it must agree at
    all of them; a disagreement shows as "~").  A robot with fewer than three
    joints gets what it has, e.g. "RR |" for a planar double pendulum.
    """
    k = min(robot.n, 3)
    rel = axis_relations(robot, tuple((i, i + 1) for i in range(k - 1)), samples, seed)
    return " ".join([robot.joint_types[:k], *rel])
