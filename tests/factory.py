"""Random physical robots for property tests: random DH rows, joint types and mass properties."""

from __future__ import annotations

import numpy as np

from app.robot import Robot
from app.robots import robot_from_dict


def random_inertia(rng: np.random.Generator, scale: float = 0.2) -> dict[str, float]:
    """A physical inertia about the COM (PSD, triangle inequality), as the file's named fields."""
    a, b, c = rng.uniform(0.05, 1.0, 3) * scale  # semi-axes of a solid ellipsoid of unit mass
    principal = np.array([b * b + c * c, a * a + c * c, a * a + b * b]) / 5.0
    Q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    inertia = Q @ np.diag(principal) @ Q.T * rng.uniform(0.5, 5.0)
    return {"xx": inertia[0, 0], "yy": inertia[1, 1], "zz": inertia[2, 2], "xy": inertia[0, 1], "xz": inertia[0, 2], "yz": inertia[1, 2]}


def random_robot_dict(rng: np.random.Generator, n: int = 6, convention: str | None = None, types: str | None = None) -> dict:
    """TOML-shaped dict of a random robot (degrees, metres, kg)."""
    convention = convention or str(rng.choice(["modified", "standard"]))
    types = types or "".join(rng.choice(["R", "P"], size=n))
    joints = []
    for t in types:
        joints.append(
            {
                "type": t,
                "alpha": float(rng.choice([0.0, 90.0, -90.0, rng.uniform(-180, 180)])),
                "a": float(rng.uniform(-0.5, 0.5)),
                "d": float(rng.uniform(-0.5, 0.5)),
                "theta": float(rng.uniform(-180, 180)),
                "limits": [-0.5, 0.8] if t == "P" else [-180.0, 180.0],
                "link": {"mass": float(rng.uniform(0.5, 10.0)), "com": rng.uniform(-0.3, 0.3, 3).tolist(), "inertia": random_inertia(rng)},
            }
        )
    g = rng.normal(size=3)
    return {
        "name": "random",
        "title": "random robot",
        "convention": convention,
        "gravity": (9.81 * g / np.linalg.norm(g)).tolist(),
        "tool": {"xyz": rng.uniform(-0.2, 0.2, 3).tolist(), "rpy": rng.uniform(-180, 180, 3).tolist()},
        "joints": joints,
    }


def random_robot(rng: np.random.Generator, n: int = 6, convention: str | None = None, types: str | None = None) -> Robot:
    return robot_from_dict(random_robot_dict(rng, n, convention, types), "<random>")


def random_state(rng: np.random.Generator, robot: Robot, batch: int | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Random q (within limits), qd, qdd of shape (n,) or (batch, n)."""
    shape = (robot.n,) if batch is None else (batch, robot.n)
    q = rng.uniform(robot.lower, robot.upper, size=shape)
    return q, rng.normal(size=shape), rng.normal(size=shape)
