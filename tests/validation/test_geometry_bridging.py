"""Bridging: a wheel over a valley narrower than sqrt(R·depth) rests on its shoulders (§8).

Each case is checked against a brute-force minimum of
φ(ξ) = r(ξ) + R - sqrt(R² - (x_w - ξ)²) over a very fine uniform grid.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from numpy.typing import ArrayLike, NDArray

from wheelrail.contact import (
    MeasuredRoughness,
    RoughnessProfile,
    SineRoughness,
    contact_tables,
    equivalent_roughness,
)
from wheelrail.io import load_parameters

R = 0.46
"""Seed-paper wheel radius [m]."""
BRUTE_STEP = 1e-6
"""Brute-force grid step [m]."""


class GaussianPit(RoughnessProfile):
    """A depression r = D exp(-x²/(2σ²)), σ = σ_left for x < 0 and σ_right for x >= 0."""

    def __init__(self, depth: float, sigma_left: float, sigma_right: float | None = None) -> None:
        self.depth, self.sigma_left = depth, sigma_left
        self.sigma_right = sigma_left if sigma_right is None else sigma_right

    def _usg(self, x: ArrayLike) -> tuple[NDArray[np.float64], ...]:
        xa = np.asarray(x, dtype=float)
        sigma = np.where(xa < 0.0, self.sigma_left, self.sigma_right)
        u = xa / sigma
        return u, sigma, self.depth * np.exp(-0.5 * u * u)

    def r(self, x: ArrayLike) -> NDArray[np.float64]:
        return self._usg(x)[2]

    def slope(self, x: ArrayLike) -> NDArray[np.float64]:
        u, sigma, g = self._usg(x)
        return -u * g / sigma

    def curvature(self, x: ArrayLike) -> NDArray[np.float64]:
        u, sigma, g = self._usg(x)
        return (u * u - 1.0) * g / sigma**2

    @property
    def extent(self) -> tuple[float, float]:
        return (-math.inf, math.inf)

    @property
    def max_slope(self) -> float:
        return self.depth / (min(self.sigma_left, self.sigma_right) * math.sqrt(math.e))

    @property
    def feature_length(self) -> float:
        return min(self.sigma_left, self.sigma_right)


def _brute_force(p: RoughnessProfile, x: NDArray[np.float64]) -> NDArray[np.float64]:
    half = 1.05 * R * p.max_slope  # the contact shift is at most R max|r'|
    off = np.linspace(-half, half, int(2 * half / BRUTE_STEP) + 1)
    lo, hi = p.extent
    out = []
    for xw in x:
        xi = xw + off[(xw + off >= lo) & (xw + off <= hi)]  # the data's extent, as documented
        out.append(np.min(p.r(xi) + R - np.sqrt(R * R - (xw - xi) ** 2)))
    return np.array(out)


def _brute_tolerance(p: RoughnessProfile, x: NDArray[np.float64]) -> float:
    """Grid error of the brute force: max φ'' h²/8 with φ'' <= max r'' + 1/R (1/cos³ε ≈ 1)."""
    lo, hi = p.extent
    xs = np.linspace(max(lo, x.min() - 0.1), min(hi, x.max() + 0.1), 200001)
    phi2 = float(np.max(np.abs(p.curvature(xs)))) + 1.01 / R
    return phi2 * BRUTE_STEP**2 / 8 + 8 * R * np.finfo(float).eps


PIT = GaussianPit(depth=0.5e-3, sigma_left=2e-3)  # width 2σ = 4 mm << sqrt(R D) = 15 mm
SKEWED_PIT = GaussianPit(depth=0.5e-3, sigma_left=2e-3, sigma_right=3e-3)
SHORT_SINE = SineRoughness(0.02, 50e-6)  # r0 k² = 4.9 1/m > 1/R = 2.17 1/m
_xs = np.linspace(-0.02, 0.02, 801)
MEASURED_PIT = MeasuredRoughness(_xs, PIT.r(_xs))  # the pit as sampled data (50 µm spacing)


@pytest.mark.parametrize(
    ("profile", "x"),
    [
        (PIT, np.linspace(-0.03, 0.03, 61)),
        (SHORT_SINE, np.linspace(0.0, 0.04, 161)),
        (MEASURED_PIT, np.linspace(-0.01, 0.01, 41)),
        # Around x = 1.33 mm the contact jumps from one shoulder to the other; there the
        # grid's best node can lie in the wrong basin (refining it alone errs by 0.13 µm).
        (SKEWED_PIT, np.linspace(1.0e-3, 1.6e-3, 241)),
    ],
    ids=["gaussian-pit", "short-sine", "measured-pit", "skewed-pit-switch"],
)
def test_matches_brute_force(profile: RoughnessProfile, x: NDArray[np.float64]) -> None:
    eq = equivalent_roughness(profile, R, x)
    brute = _brute_force(profile, x)
    tol = _brute_tolerance(profile, x)
    # The refined minimum is never above the grid minimum, and within its grid error.
    assert np.all(eq.delta_r <= brute + 8 * R * np.finfo(float).eps)
    assert np.max(brute - eq.delta_r) <= tol


def test_wheel_does_not_touch_bottom_of_narrow_pit() -> None:
    eq = equivalent_roughness(PIT, R, np.array([0.0]))
    assert float(eq.delta_r[0]) < 0.1 * PIT.depth  # bridged: 44 µm of a 500 µm pit
    # It touches a shoulder, where the rail is convex (r'' > 0), at |ξ*| > σ.
    assert abs(float(eq.contact_point[0])) > PIT.sigma_left
    assert float(eq.rail_curvature[0]) >= 0.0
    # Two-point contact: the mirror contact point gives the same Δr.
    xi = -float(eq.contact_point[0])
    mirror = PIT.r(xi) + R - math.sqrt(R * R - xi * xi)
    assert float(mirror) == pytest.approx(float(eq.delta_r[0]), rel=1e-9)


def test_short_sine_is_bridged() -> None:
    x = np.linspace(0.0, 0.02, 401)
    eq = equivalent_roughness(SHORT_SINE, R, x)
    assert np.max(eq.delta_r) < 0.5 * SHORT_SINE.amplitude  # the valley bottoms are never reached


def test_contact_point_curvature_admissible_for_hertz() -> None:
    # At a true contact point φ'' >= 0 implies 1/R + κ_r >= 0: the Hertz constant exists
    # everywhere even though the plain-roughness valley curvature (-4.9 1/m) is impossible.
    params = load_parameters()
    for p in (PIT, SKEWED_PIT, SHORT_SINE):
        x = np.linspace(-0.02, 0.02, 401)
        eq = equivalent_roughness(p, R, x)
        assert np.all(1 / R + eq.rail_curvature >= 0.0)
        _, c_h = contact_tables(params, p, x)
        assert np.all(np.isfinite(c_h) & (c_h > 0))
