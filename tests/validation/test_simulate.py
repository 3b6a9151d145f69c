"""The Green's-function time-domain solver against independent references (issue 3)."""

from __future__ import annotations

import numpy as np
import pytest

from wheelrail.contact import (
    SineRoughness,
    hertz_constant,
    linearised_contact_stiffness,
)
from wheelrail.solve import run_kernel, simulate
from wheelrail.track import receptance

SLOW_LOAD_RTOL = 1e-3
"""A 3 m/s load against the static receptance: the moving-load effect is ~(V/c_cr)² ≈ 6e-5
and the memory cut ~1e-4 (the static correction restores the compliance above fmax)."""
SLOW_VARIATION_RTOL = 0.01
"""The sleeper-to-mid-span difference of the static deflection (3 % of it) within 1 %."""
PLAIN_RECIPE_DEFICIT = (0.005, 0.03)
"""Without the static correction the truncated recipe's track is stiffer by the receptance
above 2872 Hz: 1.1 % (sleeper) and 1.3 % (mid-span) measured; ~10 % of the variation."""
CARRIER_BRACKET_RTOL = 0.05
"""The moving contact sees a receptance that varies between its above-sleeper and mid-span
values; the frequency-domain (moving-irregularity) model at a fixed point gives those two
bounds. 5 % margin for the parametric modulation's second-order interaction and the Doppler
shift (V/c ≈ 1e-2)."""
CONVERGENCE_RTOL = 0.01
"""Issue 3: halving the step and lengthening the memory each change the effective force by
less than 1 %."""


@pytest.mark.parametrize("corrected", [True, False])
def test_slow_load_gives_static_deflection(params, corrected):
    sim = simulate(params, 3.0, step=0.25e-3, bays=8, static_correction=corrected)
    ds = sim.dataset
    x = ds["position"].values
    d = params.sleeper.d
    w, static = [], []
    for xi in (0.0, 0.5 * d):
        i = int(np.argmin(np.abs(x - (6 * d + xi))))
        static.append(receptance(params, [1e-3], xi).real[0] * ds["contact_force"].values[i])
        w.append(ds["rail_displacement"].values[i])
    if corrected:
        assert w == pytest.approx(static, rel=SLOW_LOAD_RTOL)
        assert w[1] - w[0] == pytest.approx(static[1] - static[0], rel=SLOW_VARIATION_RTOL)
    else:
        for wi, si in zip(w, static, strict=True):
            assert PLAIN_RECIPE_DEFICIT[0] < 1.0 - wi / si < PLAIN_RECIPE_DEFICIT[1]


def test_small_corrugation_matches_moving_irregularity(params, green_cache):
    V, L, r0 = 20.0, 0.1, 1e-6
    opts = {"wheel_radius": False, "variable_hertz": False, "cache": green_cache}
    smooth = simulate(params, V, **opts)
    rough = simulate(params, V, roughness=SineRoughness(L, r0), **opts)
    Nd = 600
    dq = (rough.dataset["contact_force"].values - smooth.dataset["contact_force"].values)[-Nd:]
    k_carrier = round(params.sleeper.d / L)  # the carrier V/L is the 6th harmonic of V/d
    carrier = 2.0 * abs(np.fft.rfft(dq)[k_carrier]) / Nd
    w = 2.0 * np.pi * V / L
    c_h = float(hertz_constant(params.contact, params.wheel.R, 0.0))
    a_h = 1.0 / float(linearised_contact_stiffness(c_h, params.wheel.Q0))
    a_w = -1.0 / (params.wheel.M_w * w**2)
    bounds = [r0 * abs(1.0 / (receptance(params, [V / L], x)[0] + a_w + a_h))
              for x in (0.0, 0.5 * params.sleeper.d)]
    assert min(bounds) * (1 - CARRIER_BRACKET_RTOL) < carrier
    assert carrier < max(bounds) * (1 + CARRIER_BRACKET_RTOL)


@pytest.mark.slow
def test_step_and_memory_converged(params, green_cache):
    base = simulate(params, 29.0, cache=green_cache).summary["effective_force_n"]
    half = simulate(params, 29.0, step=0.5e-3, cache=green_cache).summary["effective_force_n"]
    longer = simulate(params, 29.0, memory=0.060, cache=green_cache).summary["effective_force_n"]
    assert half == pytest.approx(base, rel=CONVERGENCE_RTOL)
    assert longer == pytest.approx(base, rel=CONVERGENCE_RTOL)


def test_filter_off_is_the_plain_roughness(params, green_cache):
    profile = SineRoughness(0.06, 30e-6)
    sim = simulate(params, 42.0, roughness=profile, wheel_radius=False, variable_hertz=False,
                   bays=8, cache=green_cache)
    ds = sim.dataset
    x = ds["position"].values
    np.testing.assert_array_equal(ds["equivalent_roughness"].values, profile.r(x))
    c_h = float(hertz_constant(params.contact, params.wheel.R, 0.0))
    np.testing.assert_allclose(ds["hertz_constant"].values, c_h, rtol=1e-14)
    gm, _ = green_cache.get_or_build(params, 42.0, 1e-3)
    Q0 = params.wheel.Q0
    w0 = gm.S[0].sum() * Q0
    z0 = w0 + profile.r(x[:1])[0] + (Q0 / c_h) ** (2 / 3)
    Q, _, _ = run_kernel(gm.S, 0, np.full(gm.n_memory, Q0), z0, 0.0, 0.0, profile.r(x),
                         np.full(x.size, c_h), params.wheel.M_w, Q0, gm.dt)
    np.testing.assert_array_equal(ds["contact_force"].values, Q)
