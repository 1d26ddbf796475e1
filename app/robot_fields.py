"""Field-level checks for robot files: each failure is one message naming file, joint and field."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


class RobotFileError(ValueError):
    """A robot file (or a joint value) that cannot be used; the message says where and why."""


@dataclass(frozen=True)
class Where:
    """A place in a robot file: the file, the joint (1-based; 0 = top level) and a field prefix."""

    file: str
    index: int = 0
    prefix: str = ""

    def joint(self, index: int) -> Where:
        return Where(self.file, index, "")

    def sub(self, prefix: str) -> Where:
        return Where(self.file, self.index, prefix)

    def at(self, field: str) -> str:
        """'file: joint i, prefix.field' ('file: field' at top level)."""
        name = ".".join(p for p in (self.prefix, field) if p)
        place = ", ".join(x for x in (f"joint {self.index}" if self.index else "", name) if x)
        return f"{self.file}: {place}" if place else self.file


def check_keys(table: dict, allowed: set[str], where: Where) -> None:
    """Reject keys of ``table`` not in ``allowed`` (typos must not pass silently)."""
    unknown = sorted(set(table) - allowed)
    if unknown:
        raise RobotFileError(f"{where.at(unknown[0])}: unknown key (allowed: {', '.join(sorted(allowed))})")


def need(table: dict, key: str, kind: type | tuple[type, ...], where: Where):
    """table[key], which must exist and be of ``kind``."""
    if key not in table:
        raise RobotFileError(f"{where.at(key)}: missing")
    value = table[key]
    if isinstance(value, bool) or not isinstance(value, kind):
        expected = kind.__name__ if isinstance(kind, type) else " or ".join(k.__name__ for k in kind)
        raise RobotFileError(f"{where.at(key)}: must be {_article(expected)}, got {value!r}")
    return value


def _article(name: str) -> str:
    words = {"str": "a string", "list": "an array", "dict": "a table", "int or float": "a number"}
    return words.get(name, name)


def number(value: object, at: str) -> float:
    """A finite float from ``value`` (int or float, not bool)."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise RobotFileError(f"{at}: must be a number, got {value!r}")
    if not math.isfinite(value):
        raise RobotFileError(f"{at}: must be finite, got {value!r}")
    return float(value)


def vector(value: object, length: int, at: str) -> np.ndarray:
    """(length,) float array from a list of numbers."""
    if isinstance(value, (tuple, np.ndarray)):
        value = list(value)
    if not isinstance(value, list):
        raise RobotFileError(f"{at}: must be an array of {length} numbers, got {value!r}")
    if len(value) != length:
        raise RobotFileError(f"{at}: must have {length} values, got {len(value)}")
    return np.array([number(v, f"{at}[{k}]") for k, v in enumerate(value)])
