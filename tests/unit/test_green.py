"""Track Green functions and the moving-contact Green matrix (physics.md §5–6)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from wheelrail.errors import ParameterError
from wheelrail.green import (
    frequency_grid,
    green_function,
    samples_per_bay,
    track_green_matrix,
)
from wheelrail.track import receptance

pytestmark = pytest.mark.filterwarnings("ignore::wheelrail.green.GreenTruncationWarning")

MATRIX_VS_DIRECT_RTOL = 1e-10
"""The Green matrix (BLAS product over separated phases) and the direct inverse transform
of the receptance are the same sum in a different order: agreement to round-off."""
SYMMETRY_RTOL = 1e-9
"""Reciprocity and periodicity hold exactly in the model; round-off of 6×6 eigen-solves."""

FAST = {"df": 8.0, "fmax": 1200.0}  # a cheap grid for structural (not accuracy) checks


def test_frequency_grid_trapezoid():
    f, w = frequency_grid(8.0, 2872.0)
    assert f[0] == 8.0 and f[-1] == 2872.0 and f.size == 359
    assert w[-1] == pytest.approx(0.5 * w[0]) and w[0] == pytest.approx(2 * np.pi * 8.0)


@pytest.mark.parametrize(("df", "fmax"), [(0.0, 100.0), (8.0, 2870.0), (8.0, 8.0)])
def test_bad_grids(df, fmax):
    with pytest.raises(ParameterError):
        frequency_grid(df, fmax)


def test_step_must_divide_bay():
    assert samples_per_bay(0.6, 1e-3) == 600
    with pytest.raises(ParameterError, match="step must divide"):
        samples_per_bay(0.6, 0.7e-3)


def test_memory_limited_by_grid_period(params):
    with pytest.raises(ParameterError, match=r"memory must be < 1/\(2 df\) = 62.5 ms"):
        track_green_matrix(params, 29.0, 1e-3, memory=0.070)


def test_matrix_equals_direct_transform(params):
    """Second method: each entry of G against the direct sine transform of α(x, x', ω)."""
    gm = track_green_matrix(params, 40.0, 5e-3, memory=0.02, static_correction=False, **FAST)
    Nd, dt, dx = gm.n_per_bay, gm.dt, gm.step
    rng = np.random.default_rng(1)
    for q, k in zip(rng.integers(0, Nd, 12), rng.integers(1, gm.n_memory + 1, 12), strict=True):
        x_recv = q * dx
        x_src = x_recv - k * dx
        direct = green_function(params, x_src, x_recv, [k * dt], **FAST)[0]
        assert gm.S[q, k] / dt == pytest.approx(
            direct, rel=MATRIX_VS_DIRECT_RTOL, abs=MATRIX_VS_DIRECT_RTOL * np.abs(gm.S).max() / dt)
    # End correction S[q, 0] = Δt² G_q'(0)/12 against a one-sided difference of the
    # direct transform (G_q(0) = 0; the O(τ) truncation of the difference is < 1e-5 here).
    for q in (0, Nd // 2):
        tau = 1e-8
        slope = green_function(params, q * dx - gm.speed * tau, q * dx, [tau], **FAST)[0] / tau
        assert gm.S[q, 0] == pytest.approx(dt**2 * slope / 12.0, rel=1e-5)


def test_static_correction_is_the_missing_static_compliance(params):
    """Corrected, the instantaneous term restores ∫g dt + S[q,0] = α(x_q, x_q, 0)."""
    kw = {"memory": 0.02, **FAST}
    plain = track_green_matrix(params, 40.0, 5e-3, static_correction=False, **kw)
    corr = track_green_matrix(params, 40.0, 5e-3, **kw)
    np.testing.assert_array_equal(plain.S[:, 1:], corr.S[:, 1:])
    t = np.linspace(0.0, corr.memory, 4001)
    for q in (0, corr.n_per_bay // 2):
        x = q * corr.step
        integral = np.trapezoid(green_function(params, x, x, t, **FAST), t)
        static = receptance(params, [1e-3], x).real[0]
        assert corr.S[q, 0] - plain.S[q, 0] == pytest.approx(static - integral, rel=1e-4)


def test_sine_form_is_causal_at_zero(params):
    assert green_function(params, 0.1, 0.1, [0.0], **FAST)[0] == 0.0


@settings(max_examples=15, deadline=None)
@given(x1=st.floats(-0.6, 0.6), x2=st.floats(-0.6, 0.6), t=st.floats(1e-4, 0.03))
def test_reciprocity_and_periodicity(params, x1, x2, t):
    g12 = green_function(params, x1, x2, [t], **FAST)[0]
    g21 = green_function(params, x2, x1, [t], **FAST)[0]
    gshift = green_function(params, x1 + params.sleeper.d, x2 + params.sleeper.d, [t], **FAST)[0]
    scale = abs(green_function(params, x1, x1, [5e-4], **FAST)[0])
    assert g12 == pytest.approx(g21, rel=SYMMETRY_RTOL, abs=SYMMETRY_RTOL * scale)
    assert g12 == pytest.approx(gshift, rel=SYMMETRY_RTOL, abs=SYMMETRY_RTOL * scale)


def test_truncation_warning(params):
    from wheelrail.green import GreenTruncationWarning

    with pytest.warns(GreenTruncationWarning, match="before the Green functions decayed"):
        track_green_matrix(params, 40.0, 5e-3, memory=0.004, **FAST)


def test_cache_round_trip(params, tmp_path):
    from wheelrail.green import GreenCache

    cache = GreenCache(tmp_path)
    a, hit_a = cache.get_or_build(params, 40.0, 5e-3, memory=0.02, **FAST)
    b, hit_b = cache.get_or_build(params, 40.0, 5e-3, memory=0.02, **FAST)
    assert (hit_a, hit_b) == (False, True)
    np.testing.assert_array_equal(a.S, b.S)
    assert a.dt == b.dt
    _, hit_c = cache.get_or_build(params, 41.0, 5e-3, memory=0.02, **FAST)
    assert hit_c is False
    assert not list(tmp_path.glob(".*.tmp"))
