"""Finders of resonances, anti-resonances and crossings on synthetic curves with known answers."""

from __future__ import annotations

import numpy as np
import pytest

from wheelrail.analysis import find_antiresonances, find_crossings, find_resonances
from wheelrail.errors import ParameterError

SDOF_TOL_HZ = 1e-6
"""A single-mode curve c/(f0 − f + iγ) makes 1/|a|² an exact parabola: the vertex is exact
up to round-off, whatever the grid."""

POWER_LAW_TOL_HZ = 1e-9
"""For two power laws ln|a| − ln|b| is linear in ln f: the interpolation in ln f is exact
up to round-off."""

GENERIC_TOL_FRACTION = 0.05
"""A smooth peak not of single-mode shape: the 3-point parabola must beat the grid 20×."""


def _sdof(f: np.ndarray, f0: float, gamma: float) -> np.ndarray:
    return 1.0 / (f0 - f + 1j * gamma)


@pytest.mark.parametrize("gamma", [5.0, 0.3, 0.0])
def test_resonance_single_mode_exact(gamma: float) -> None:
    f = np.arange(900.0, 1200.0, 1.0)
    f0 = 1071.3675
    (peak,) = find_resonances(f, 3e-9 * _sdof(f, f0, gamma))
    assert abs(peak.frequency_hz - f0) <= SDOF_TOL_HZ


def test_undamped_peak_hit_exactly_is_infinite() -> None:
    f = np.arange(900.0, 1200.0, 1.0)
    with np.errstate(divide="ignore"):
        a = 1.0 / (1000.0 - f)
    (peak,) = find_resonances(f, a)
    assert peak.frequency_hz == 1000.0 and np.isinf(peak.magnitude)


def test_antiresonance_single_zero_exact() -> None:
    f = np.arange(1000.0, 1300.0, 1.0)
    f0 = 1120.4321
    (dip,) = find_antiresonances(f, 2e-10 * ((f - f0) + 0.7j) + 1e-13j)
    assert abs(dip.frequency_hz - f0) <= SDOF_TOL_HZ


def test_generic_peak_subgrid() -> None:
    f = np.arange(0.0, 200.0, 2.0)
    f0 = 73.3
    (peak,) = find_resonances(f, np.exp(-((f - f0) / 30.0) ** 2))
    assert abs(peak.frequency_hz - f0) <= GENERIC_TOL_FRACTION * 2.0


def test_band_and_prominence() -> None:
    f = np.arange(1.0, 3000.0, 1.0)
    a = (_sdof(f, 73.0, 10.0) + 0.2 * _sdof(f, 1075.0, 3.0)) * (1 + 1e-3 * np.sin(f))  # ripple
    assert [round(p.frequency_hz) for p in find_resonances(f, a)] == [73, 1075]
    assert [round(p.frequency_hz) for p in find_resonances(f, a, band=(500, 2000))] == [1075]
    assert find_resonances(f, a, band=(80, 500)) == []  # no interior maximum


def test_crossings_power_laws() -> None:
    f = np.arange(1.0, 200.0, 0.5)
    wheel = -1.0 / (750.0 * (2 * np.pi * f) ** 2)
    rail = np.full(f.size, 1.3e-8)
    (c,) = find_crossings(f, wheel, rail)
    exact = np.sqrt(1.0 / (750.0 * 1.3e-8)) / (2 * np.pi)
    assert abs(c.frequency_hz - exact) <= POWER_LAW_TOL_HZ
    assert c.a_above_below and np.isclose(c.magnitude, 1.3e-8)
    assert find_crossings(f, wheel, rail, band=(1, 40)) == []


@pytest.mark.parametrize(("f", "a", "band"), [
    (np.array([1.0, 2.0]), np.array([1.0]), None),
    (np.array([2.0, 1.0, 3.0]), np.ones(3), None),
    (np.arange(5.0), np.ones(5), (3.0, 1.0)),
])
def test_bad_input(f: np.ndarray, a: np.ndarray, band: tuple | None) -> None:
    with pytest.raises(ParameterError):
        find_resonances(f, a, band=band)
