"""Validation of the finite-element time integration (issue 4, physics.md §7, §12)."""

from __future__ import annotations

import numpy as np
import pytest

from wheelrail.fe import fe_time_history
from wheelrail.model import Parameters
from wheelrail.track import receptance

C_H = 1.0e11
"""Hertz constant [N/m^1.5], the seed paper's order."""
SPEED = 29.0
"""Main parametric resonance speed (physics.md §10 T1) [m/s]."""
STEP = 1e-3
"""Sample step [m] (seed paper: 1 mm from 16 m/s on)."""
RUN_BAYS, ANALYSED_BAYS = 10, 5
"""Run length and the analysed last bays (the static start's transient is gone after ~3 bays)."""
MESH_CONVERGENCE = 0.01
"""Issue 4: the default mesh converges to within 1 % on the effective contact force."""
SPURIOUS_LINE = 0.01
"""The line at V/L_e may differ from the mesh-independent value by < 1 % of the fundamental
harmonic. Without the in-series local deflection (physics.md §12) the difference is
~900 N = 28 % of the fundamental at 29 m/s (measured); with it ~15 N."""
LENGTHENING = 1e-3
"""Doubling the track beyond the run changes the effective force by < 0.1 %."""


def _run(params: Parameters, epb: int, n_bays: int | None = None) -> np.ndarray:
    n = round(RUN_BAYS * params.sleeper.d / STEP)
    x = np.arange(n) * STEP
    Q, _, _ = fe_time_history(params, SPEED, x, np.zeros(n), np.full(n, C_H), STEP / SPEED,
                              elements_per_bay=epb, n_bays=n_bays)
    return Q[-round(ANALYSED_BAYS * params.sleeper.d / STEP):]


def _effective(q: np.ndarray, q0: float) -> float:
    return float(np.sqrt(np.mean((q - q0) ** 2)))


def _harmonics(q: np.ndarray) -> np.ndarray:
    """Amplitude [N] of the harmonics k V/d, k = 0, 1, ... over the analysed whole bays."""
    amp = np.abs(np.fft.rfft(q - q.mean())) / q.size * 2
    return amp[::ANALYSED_BAYS]


@pytest.fixture(scope="module")
def runs(params: Parameters) -> dict[str, np.ndarray]:
    return {"8": _run(params, 8), "12": _run(params, 12), "16": _run(params, 16),
            "8-long": _run(params, 8, n_bays=RUN_BAYS + 160)}


def test_effective_force_mesh_converged(params: Parameters, runs: dict[str, np.ndarray]) -> None:
    q0 = params.wheel.Q0
    default, fine = _effective(runs["8"], q0), _effective(runs["16"], q0)
    assert abs(default / fine - 1) < MESH_CONVERGENCE


def test_no_spurious_line_at_element_passing_frequency(runs: dict[str, np.ndarray]) -> None:
    # with 8 elements per bay V/L_e is the 8th harmonic of V/d; with 12 it is not an
    # element-passing harmonic (those are multiples of 12), so 12 gives the true line
    h8, h12 = _harmonics(runs["8"]), _harmonics(runs["12"])
    assert abs(h8[8] - h12[8]) < SPURIOUS_LINE * h12[1]
    assert abs(h8[16] - h12[16]) < SPURIOUS_LINE * h12[1]


def test_model_ends_do_not_matter(params: Parameters, runs: dict[str, np.ndarray]) -> None:
    q0 = params.wheel.Q0
    assert abs(_effective(runs["8"], q0) / _effective(runs["8-long"], q0) - 1) < LENGTHENING


def test_slow_moving_load_follows_static_receptance(params: Parameters) -> None:
    # at 0.5 m/s the sleeper-passing excitation (0.8 Hz) is far below every resonance
    # (48 Hz: quasi-static error ~ (0.8/48)^2 = 3e-4), so w = α_static(x) Q at each step
    speed, dx = 0.5, 2e-3
    x = np.arange(round(params.sleeper.d / dx) + 1) * dx
    Q, _, w = fe_time_history(params, speed, x, np.zeros(x.size), np.full(x.size, C_H),
                              dx / speed)
    idx = np.arange(0, x.size, 25)
    static = np.array([receptance(params, [1e-3], xi)[0].real for xi in x[idx]])
    assert np.allclose(w[idx] / Q[idx], static, rtol=1e-3)
