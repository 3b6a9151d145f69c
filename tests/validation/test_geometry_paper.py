"""Seed paper Fig. 2.2b and physics.md §10 #14: the wheel-radius filter on a corrugation."""

from __future__ import annotations

import math

import numpy as np
import pytest

from wheelrail.contact import (
    SineRoughness,
    corrugation_geometry,
    corrugation_summary,
    equivalent_roughness,
)
from wheelrail.io import load_parameters

PARAMS = load_parameters()
R = 0.46
"""Wheel radius of the paper's example [m]."""
L = 0.060
"""Corrugation wavelength [m]."""
A = 50e-6
"""Corrugation amplitude [m]."""

PAPER_MAX_DIFF_UM = 6.27
"""Seed paper §2: max(roughness - equivalent roughness) for R = 460 mm, 60 mm, 50 µm."""
PAPER_TOL_UM = 0.01
"""physics.md §10 #14; the paper quotes three significant figures (rounding ±0.005 µm)."""


PEAK_GRID = 20001
"""Wheel positions over [-L/8, L/8]: step 7.9e-5 rad in kx, peak error ~(step/2)² ~ 1.6e-9."""
NEXT_ORDER_MARGIN = 1.5
"""Room above the next-order term ε1²/12 for the O(ε1⁴) and O((r0 k)²) terms (< 1e-6 relative)."""
EXPANSION_RTOL = 0.01
"""Deviation = -ε1²/12 up to its own next terms, O(ε1²) + 12 (r0 k)²/ε1² ≈ 5e-3; twice that."""


def _max_diff(amplitude: float, wavelength: float = L) -> float:
    """max of r - Δr [m]: near the zero crossing at x = 0, where it peaks (at sin kx = ε1/2)."""
    p = SineRoughness(wavelength, amplitude)
    x = np.linspace(-wavelength / 8, wavelength / 8, PEAK_GRID)
    eq = equivalent_roughness(p, R, x)
    return float(np.max(p.r(x) - eq.delta_r))


def test_paper_6_27_micrometres() -> None:
    ds = corrugation_geometry(PARAMS, L, A, radius=R)
    got = corrugation_summary(ds)["max_roughness_minus_equivalent_um"]
    assert got == pytest.approx(PAPER_MAX_DIFF_UM, abs=PAPER_TOL_UM)


def test_small_slope_estimate_small_amplitude() -> None:
    """max(r - Δr) ≈ R r0² k²/2 (physics.md §8) for a small amplitude.

    Expanding Δr = min_u [r(x - u) + u²/(2R)] in ε1 = R r0 k² (curvature ratio)
    gives max(r - Δr) = (R r0² k²/2)(1 - ε1²/12 + O(ε1⁴)); the circle's
    departure from the parabola adds a relative O((r0 k)²). The estimate's
    relative error is therefore the next-order term ε1²/12 (5.3e-5 here).
    """
    r0 = 5e-6
    k = 2 * math.pi / L
    eps1 = R * r0 * k**2
    estimate = R * r0**2 * k**2 / 2
    next_order = eps1**2 / 12
    rel = _max_diff(r0) / estimate - 1
    assert -NEXT_ORDER_MARGIN * next_order <= rel <= 0.0
    assert rel == pytest.approx(-next_order, rel=EXPANSION_RTOL)  # it is that term


def test_two_term_expansion_at_paper_amplitude() -> None:
    # At the paper's amplitude ε1 = 0.252: (ε1/2)(1 - ε1²/12) r0 must hold to O(ε1⁴) = 4e-3.
    k = 2 * math.pi / L
    eps1 = R * A * k**2
    two_term = R * A**2 * k**2 / 2 * (1 - eps1**2 / 12)
    assert _max_diff(A) == pytest.approx(two_term, rel=eps1**4)
    assert R * A**2 * k**2 / 2 * 1e6 == pytest.approx(6.31, abs=0.005)  # physics.md §8 figure
