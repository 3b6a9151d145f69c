"""Green functions of the seed-paper track against independent references (physics.md §5)."""

from __future__ import annotations

import numpy as np
import pytest

from wheelrail.green import green_function
from wheelrail.track import receptance

STATIC_INTEGRAL_RTOL = 0.015
"""physics.md §5.2: ∫g dt approaches the static receptance "within about 1 %" with the
truncated 0–2872 Hz grid; measured 1.1 % above a sleeper and 1.3 % at mid-span. The deficit
is the receptance beyond 2872 Hz, which the next test shows shrinking as fmax grows."""
DEFICIT_RATIO_MAX = 0.6
"""1/ωmax tail: halving expected (measured 0.53); 0.6 leaves room for the non-asymptotic part."""
DECAY_FRACTION = 0.01
"""physics.md §5.3 / §10 #17: the point Green function falls below 1 % of its peak within
the 50 ms memory (roughly after 30 ms)."""
GRID_STEP_RTOL = 0.01
"""physics.md §5.2: the 8 Hz step itself costs well under 1 % (checked against 4 Hz)."""

T = np.arange(0.0, 0.0625, 1e-5)


@pytest.mark.parametrize("x", [0.0, 0.3])
def test_time_integral_is_static_receptance(params, x):
    g = green_function(params, x, x, T)
    static = receptance(params, [1e-3], x).real[0]
    assert np.trapezoid(g[T <= 0.05], T[T <= 0.05]) == pytest.approx(static,
                                                                     rel=STATIC_INTEGRAL_RTOL)


def test_static_deficit_is_the_truncation(params):
    """Convergence: the static deficit is the cut tail ∫_{ωmax}^∞ −Im α/ω dω.

    For the shear-dominated Timoshenko rail −Im α ~ 1/ω at high frequency, so the tail
    is ~ 1/ωmax: doubling fmax must roughly halve it (ratio < DEFICIT_RATIO_MAX).
    """
    static = receptance(params, [1e-3], 0.3).real[0]
    deficits = []
    for fm in (2872.0, 5744.0):
        t = np.arange(0.0, 0.05, 0.05 / fm)  # 20 samples per period of fmax
        deficits.append(abs(np.trapezoid(green_function(params, 0.3, 0.3, t, fmax=fm), t)
                            - static))
    assert deficits[1] < DEFICIT_RATIO_MAX * deficits[0]


@pytest.mark.parametrize("x", [0.0, 0.3])
def test_self_damping_within_memory(params, x):
    g = green_function(params, x, x, T)
    peak = np.abs(g).max()
    assert np.abs(g[(T > 0.040) & (T < 0.050)]).max() < DECAY_FRACTION * peak
    assert T[np.argmax(np.abs(g))] < 2e-3  # the peak is an early response


def test_frequency_step_converged(params):
    t = T[T < 0.05]
    g8 = green_function(params, 0.3, 0.3, t, df=8.0, fmax=2872.0)
    g4 = green_function(params, 0.3, 0.3, t, df=4.0, fmax=2872.0)
    assert np.abs(g8 - g4).max() < GRID_STEP_RTOL * np.abs(g4).max()
