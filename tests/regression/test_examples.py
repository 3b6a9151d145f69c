"""Every script in examples/ runs and gives the value it documents."""

from __future__ import annotations

import runpy
from pathlib import Path

import pytest

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def _main(name: str):  # type: ignore[no-untyped-def]
    return runpy.run_path(str(EXAMPLES / name))["main"]()


def test_receptance_example():
    out = _main("receptance.py")
    assert out["pinned_pinned_hz"] == pytest.approx(1077.0, abs=2.0)  # physics.md §10 #4
    assert 5e7 < out["static_stiffness_n_per_m"] < 2e8


def test_corrugation_example():
    out = _main("simulate_corrugation.py")
    assert out["carrier_hz"] == pytest.approx(525.0)  # V/L = 42/0.08 (physics.md §10 T9)
    assert out["effective_force_n"] > 0.0


def test_speed_sweep_example(tmp_path):
    out = runpy.run_path(str(EXAMPLES / "speed_sweep.py"))["main"](tmp_path / "sweep")
    assert 28.0 <= out["resonance_speed_m_s"] <= 30.0  # physics.md §10 T1
    assert (tmp_path / "sweep" / "sweep.csv").is_file()


def test_every_example_is_tested():
    tested = {"receptance.py", "simulate_corrugation.py", "speed_sweep.py"}
    assert {p.name for p in EXAMPLES.glob("*.py")} == tested
