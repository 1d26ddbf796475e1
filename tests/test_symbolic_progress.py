"""Progress reports and cancellation of derive() (for the app's background worker), and the benchmark table."""

from __future__ import annotations

import threading

import pytest

from app.symbolic import DerivationCancelled, derive
from app.symbolic.bench import bench_rows, format_table


def test_progress_rises_to_one() -> None:
    seen: list[tuple[float, str]] = []
    derive("stanford3", progress=lambda f, m: seen.append((f, m)))
    fractions = [f for f, _ in seen]
    assert len(seen) > 10 and fractions == sorted(fractions)
    assert 0.0 < fractions[0] and fractions[-1] == 1.0
    assert all(isinstance(m, str) and m for _, m in seen)


def test_cancel_from_the_progress_callback() -> None:
    cancel = threading.Event()
    calls: list[float] = []

    def progress(fraction: float, message: str) -> None:
        calls.append(fraction)
        if len(calls) == 3:
            cancel.set()

    with pytest.raises(DerivationCancelled):
        derive("puma3", progress=progress, cancel=cancel)
    assert len(calls) == 3


def test_cancel_before_start() -> None:
    cancel = threading.Event()
    cancel.set()
    calls: list[float] = []
    with pytest.raises(DerivationCancelled):
        derive("pendulum2", progress=lambda f, m: calls.append(f), cancel=cancel)
    assert calls == []


def test_bench_rows_and_table() -> None:
    rows = bench_rows((("A: double pendulum", "pendulum2", "numeric", "PIODYM-I 7 s"),))
    (row,) = rows
    assert row["joints"] == 2 and row["seconds"] > 0 and row["multiplications"] > 0 and row["trig"] == 4
    table = format_table(rows)
    lines = table.splitlines()
    assert len(lines) == 3 and lines[0].startswith("| case |") and "| pendulum2 | 2 | numeric |" in lines[2]
