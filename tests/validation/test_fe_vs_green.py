"""Second method: Green's-function solver against direct FE time integration (issue 4).

The two solvers share the parameters, the excitation and the contact; only the track
response differs (infinite periodic track through the Green matrix, vs a long finite
FE track). Tolerances are the issue's.
"""

from __future__ import annotations

import pytest

from wheelrail.contact import SineRoughness
from wheelrail.solve import simulate

pytestmark = pytest.mark.slow

EFFECTIVE_FORCE_RTOL = 0.03
"""Issue 4: effective force within 3 % on the smooth rail at 15, 29 and 60 m/s."""
EXTREME_FORCE_RTOL = 0.03
"""Issue 4: max and min force within 3 % at 42 m/s on 80 mm / 20 µm corrugation."""
LOSS_FRACTION_ATOL = 0.01
"""Issue 4: contact-loss fraction within 0.01 at 64 m/s on 60 mm / 70 µm corrugation."""


_FE: dict[tuple, dict] = {}


def _fe(params, speed, roughness=None):  # type: ignore[no-untyped-def]
    key = (speed, repr(roughness))
    if key not in _FE:
        _FE[key] = simulate(params, speed, roughness=roughness, solver="fe").summary
    return _FE[key]


def _pair(params, green_cache, speed, roughness=None):  # type: ignore[no-untyped-def]
    g = simulate(params, speed, roughness=roughness, cache=green_cache).summary
    return g, _fe(params, speed, roughness)


@pytest.mark.parametrize("speed", [15.0, 29.0, 60.0])
def test_effective_force_smooth_rail(params, green_cache, speed):
    g, f = _pair(params, green_cache, speed)
    assert g["effective_force_n"] == pytest.approx(f["effective_force_n"],
                                                   rel=EFFECTIVE_FORCE_RTOL)


def test_extreme_forces_on_corrugation(params, green_cache):
    g, f = _pair(params, green_cache, 42.0, SineRoughness(0.08, 20e-6))
    assert g["max_force_n"] == pytest.approx(f["max_force_n"], rel=EXTREME_FORCE_RTOL)
    assert g["min_force_n"] == pytest.approx(f["min_force_n"], rel=EXTREME_FORCE_RTOL)


def test_contact_loss_fraction(params, green_cache):
    g, f = _pair(params, green_cache, 64.0, SineRoughness(0.06, 70e-6))
    assert f["contact_loss_fraction"] > 0.0
    assert g["contact_loss_fraction"] == pytest.approx(f["contact_loss_fraction"],
                                                       abs=LOSS_FRACTION_ATOL)


def test_plain_recipe_misses_the_fe_reference(params, green_cache):
    """Evidence for the static correction: without it the Green solver's 15 m/s effective
    force is ~20 % below the FE reference (the parametric excitation is under-resolved)."""
    plain = simulate(params, 15.0, cache=green_cache, static_correction=False).summary
    f = _fe(params, 15.0)
    assert plain["effective_force_n"] < (1 - EFFECTIVE_FORCE_RTOL) * f["effective_force_n"]
