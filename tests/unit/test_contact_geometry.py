"""Wheel-radius geometric filter (physics.md §8, seed paper eq. 2.4)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from wheelrail.contact import (
    MeasuredRoughness,
    SineRoughness,
    SmoothRail,
    equivalent_roughness,
    rail_surface_curvature,
)
from wheelrail.errors import InputDataError, ParameterError

R = 0.46
"""Seed-paper wheel radius [m]."""
ROUNDOFF_M = 4 * R * np.finfo(float).eps
"""Round-off of R(1 - cos ε) and of the circle drop, ~ a few ulp of R [m]."""
ANGLE_ROUNDOFF = 1e-15
"""Newton converges to round-off: ε from sin ε = Δx/R and tan ε = r'(ξ*) agree to ~1e-17 rad."""
SPLINE_M = 1e-11
"""Cubic-spline error of a sine sampled at L/200: (5/384) h^4 A k^4 ≈ 6e-13 m, with margin."""


def test_smooth_rail_gives_zeros() -> None:
    x = np.linspace(-1.0, 4.0, 11)
    eq = equivalent_roughness(SmoothRail(), R, x)
    for arr in (eq.delta_r, eq.contact_shift, eq.contact_angle, eq.rail_curvature):
        assert np.array_equal(arr, np.zeros_like(x))
    assert np.array_equal(eq.contact_point, x)


def test_zero_amplitude_sine_gives_zeros() -> None:
    x = np.linspace(0.0, 0.1, 5)
    eq = equivalent_roughness(SineRoughness(0.06, 0.0), R, x)
    assert np.array_equal(eq.delta_r, np.zeros(5))
    assert np.array_equal(eq.contact_shift, np.zeros(5))


def test_eq_2_4_identity_and_tangency() -> None:
    """Δr = r(x_w - Δx) + R(1 - cos ε), with ε from the tangency tan ε = r'(ξ*) (eq. 2.4)."""
    p = SineRoughness(0.06, 50e-6, phase=0.7)
    x = np.linspace(0.0, 0.12, 2401)
    eq = equivalent_roughness(p, R, x)
    eps_tangent = np.arctan(p.slope(eq.contact_point))
    assert np.max(np.abs(eps_tangent - eq.contact_angle)) <= ANGLE_ROUNDOFF
    rhs = p.r(x - eq.contact_shift) + R * (1.0 - np.cos(eps_tangent))
    assert np.max(np.abs(rhs - eq.delta_r)) <= ROUNDOFF_M
    # The wheel never sinks below the plain roughness: Δr <= r(x_w) (ξ = x_w is a candidate).
    assert np.all(eq.delta_r <= p.r(x) + ROUNDOFF_M)


def test_contact_shift_sign_and_small_slope_size() -> None:
    # Small-slope estimate Δx ≈ R r0 k cos(kx) (physics.md §8); its relative error is of
    # order R r0 k^2 (the curvature ratio, 0.25 here) - a loose check of sign and size.
    p = SineRoughness(0.06, 50e-6)
    x = np.array([0.0, 0.03])  # rising and falling zero crossings of r
    eq = equivalent_roughness(p, R, x)
    est = R * p.amplitude * p.wavenumber * np.cos(p.wavenumber * x)
    ratio = R * p.amplitude * p.wavenumber**2
    assert np.all(np.sign(eq.contact_shift) == np.sign(est))
    assert np.allclose(eq.contact_shift, est, rtol=ratio, atol=0)


def test_output_shape_follows_input() -> None:
    x = np.linspace(0.0, 0.06, 12).reshape(3, 4)
    eq = equivalent_roughness(SineRoughness(0.06, 50e-6), R, x)
    assert eq.delta_r.shape == (3, 4)
    assert eq.rail_curvature.shape == (3, 4)
    flat = equivalent_roughness(SineRoughness(0.06, 50e-6), R, x.ravel())
    assert np.array_equal(flat.delta_r.reshape(3, 4), eq.delta_r)
    scalar = equivalent_roughness(SineRoughness(0.06, 50e-6), R, 0.01)
    assert scalar.delta_r.shape == ()


def test_measured_profile_matches_analytic_sine() -> None:
    s = SineRoughness(0.06, 50e-6)
    xs = np.linspace(-0.03, 0.15, 601)  # L/200 spacing
    m = MeasuredRoughness(xs, s.r(xs))
    x = np.linspace(0.0, 0.12, 801)
    a = equivalent_roughness(s, R, x)
    b = equivalent_roughness(m, R, x)
    assert np.max(np.abs(a.delta_r - b.delta_r)) <= SPLINE_M


def test_measured_profile_coverage() -> None:
    m = MeasuredRoughness(np.linspace(0, 2.0, 21), 1e-6 * np.sin(np.linspace(0, 2.0, 21)))
    with pytest.raises(InputDataError, match=r"covers 0–2 m but the run needs 0–3\.5 m"):
        equivalent_roughness(m, R, np.linspace(0.0, 3.5, 8))
    # Near the ends the contact point stays inside the data.
    eq = equivalent_roughness(m, R, np.array([0.0, 2.0]))
    assert np.all((eq.contact_point >= 0.0) & (eq.contact_point <= 2.0))


def test_rail_surface_curvature_sign_hill_positive() -> None:
    p = SineRoughness(0.06, 50e-6)
    hill, valley = 0.045, 0.015  # r = -A (crest) and r = +A (deepest point)
    k2 = p.amplitude * p.wavenumber**2
    assert rail_surface_curvature(p, hill) == pytest.approx(k2, rel=1e-12)
    assert rail_surface_curvature(p, valley) == pytest.approx(-k2, rel=1e-12)


@pytest.mark.parametrize("radius", [0.0, -0.46, math.nan])
def test_bad_radius(radius: float) -> None:
    with pytest.raises(ParameterError, match="radius must be"):
        equivalent_roughness(SineRoughness(0.06, 50e-6), radius, [0.0])


def test_non_finite_position() -> None:
    with pytest.raises(ParameterError, match="x_wheel must be finite"):
        equivalent_roughness(SineRoughness(0.06, 50e-6), R, [0.0, math.nan])
