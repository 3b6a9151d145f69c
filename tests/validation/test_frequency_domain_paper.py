"""The seed paper's frequency-domain numbers (physics.md §10 #1–#13, seed paper §3, Fig. 3.1).

Full model, exact infinite track, 1–3000 Hz at 1 Hz (the CLI default), features
refined below the grid by :mod:`wheelrail.analysis`. Tolerances are those of
physics.md §10; "S" above a sleeper, "M" at mid-span.
"""

from __future__ import annotations

import numpy as np
import pytest

from wheelrail.analysis import find_antiresonances, find_crossings, find_resonances
from wheelrail.model import Parameters
from wheelrail.track import frequency_grid, frequency_response

TRACK_RES_1 = (73.0, 3.0)
"""#1 first track resonance ~73 Hz, ±3 Hz."""
TRACK_RES_2 = (436.0, 10.0)
"""#2 second track resonance (rail on pads) ~436 Hz, ±10 Hz."""
ABSORBER_BRACKET = (220.0, 260.0)
"""#3 anti-resonance (sleeper as absorber) ~240 Hz, S and M differ: bracket 220–260 Hz."""
PP_RES = (1075.0, 10.0)
"""#4 pinned-pinned resonance (M) ~1075 Hz, ±10 Hz."""
PP_ANTI = (1120.0, 10.0)
"""#5 anti-resonance above the sleeper 1120 Hz, ±10 Hz."""
PP2 = (2872.0, 10.0)
"""#6 second pinned-pinned (deep minimum of both point receptances) 2872 Hz, ±10 Hz."""
WHEEL_RAIL_CROSS = (48.0, 3.0)
"""#8 wheel/rail receptance crossing ~48 Hz, ±3 Hz."""
CONTACT_RAIL_CROSS = (1000.0, 70.0)
"""#9 contact/rail receptance crossing ~1000 Hz (p-p zone), ±70 Hz."""
SYSTEM_RES_1 = (48.0, 2.0)
"""#10 first wheel/rail system resonance of |Q/r| 48 Hz, ±2 Hz."""
SYSTEM_RES_2_BRACKET = (215.0, 255.0)
"""#11 second system resonance of |Q/r| 240 Hz: bracket 215–255 Hz."""
DISPLACEMENT_CROSS = (48.0, 3.0)
"""#12 wheel displacement > rail displacement below ~48 Hz, ±3 Hz."""
PP_ZONE = (1000.0, 1150.0)
"""#13 'near the pinned-pinned' zone: between the p-p resonance and anti-resonance (±75 Hz)."""

POSITIONS = {"S": 0, "M": 1}


@pytest.fixture(scope="module")
def ds(params: Parameters):  # type: ignore[no-untyped-def]
    return frequency_response(params, frequency_grid(1.0, 3000.0, 1.0))


def _rail(ds, pos: str) -> np.ndarray:  # type: ignore[no-untyped-def]
    return ds["rail_receptance"].values[:, POSITIONS[pos]]


def _f(ds) -> np.ndarray:  # type: ignore[no-untyped-def]
    return ds["frequency"].values


def _only(items: list, what: str) -> float:
    assert len(items) == 1, f"{what}: expected one feature, found {items}"
    return items[0].frequency_hz


@pytest.mark.parametrize("pos", ["S", "M"])
def test_1_first_track_resonance(ds, pos: str) -> None:  # type: ignore[no-untyped-def]
    f = _only(find_resonances(_f(ds), _rail(ds, pos), band=(30, 150)), "#1")
    assert abs(f - TRACK_RES_1[0]) <= TRACK_RES_1[1]


@pytest.mark.parametrize("pos", ["S", "M"])
def test_2_second_track_resonance(ds, pos: str) -> None:  # type: ignore[no-untyped-def]
    f = _only(find_resonances(_f(ds), _rail(ds, pos), band=(300, 700)), "#2")
    assert abs(f - TRACK_RES_2[0]) <= TRACK_RES_2[1]


@pytest.mark.parametrize("pos", ["S", "M"])
def test_3_absorber_antiresonance(ds, pos: str) -> None:  # type: ignore[no-untyped-def]
    f = _only(find_antiresonances(_f(ds), _rail(ds, pos), band=(150, 350)), "#3")
    assert ABSORBER_BRACKET[0] <= f <= ABSORBER_BRACKET[1]


def test_3_sleeper_and_midspan_differ(ds) -> None:  # type: ignore[no-untyped-def]
    fs = [_only(find_antiresonances(_f(ds), _rail(ds, p), band=(150, 350)), "#3") for p in "SM"]
    assert abs(fs[0] - fs[1]) > 5.0


def test_4_pinned_pinned_resonance_midspan(ds) -> None:  # type: ignore[no-untyped-def]
    f = _only(find_resonances(_f(ds), _rail(ds, "M"), band=(900, 1300)), "#4")
    assert abs(f - PP_RES[0]) <= PP_RES[1]


def test_5_antiresonance_above_sleeper(ds) -> None:  # type: ignore[no-untyped-def]
    f = _only(find_antiresonances(_f(ds), _rail(ds, "S"), band=(900, 1300)), "#5")
    assert abs(f - PP_ANTI[0]) <= PP_ANTI[1]
    assert f > find_resonances(_f(ds), _rail(ds, "M"), band=(900, 1300))[0].frequency_hz


@pytest.mark.parametrize("pos", ["S", "M"])
def test_6_second_pinned_pinned(ds, pos: str) -> None:  # type: ignore[no-untyped-def]
    f = _only(find_antiresonances(_f(ds), _rail(ds, pos), band=(2600, 2999)), "#6")
    assert abs(f - PP2[0]) <= PP2[1]


@pytest.mark.parametrize("pos", ["S", "M"])
def test_8_wheel_rail_crossing(ds, pos: str) -> None:  # type: ignore[no-untyped-def]
    c = find_crossings(_f(ds), ds["wheel_receptance"].values, _rail(ds, pos))
    assert len(c) == 1 and c[0].a_above_below  # wheel above rail below the crossing
    assert abs(c[0].frequency_hz - WHEEL_RAIL_CROSS[0]) <= WHEEL_RAIL_CROSS[1]


def test_9_contact_rail_crossing(ds) -> None:  # type: ignore[no-untyped-def]
    """The crossing in the p-p zone: above the sleeper the rail receptance drops below the
    contact receptance towards the p-p anti-resonance (mid-span: only after the p-p peak)."""
    lo, hi = CONTACT_RAIL_CROSS[0] - 300, CONTACT_RAIL_CROSS[0] + 300
    c = find_crossings(_f(ds), ds["contact_receptance"].values, _rail(ds, "S"), band=(lo, hi))
    assert len(c) == 1
    assert abs(c[0].frequency_hz - CONTACT_RAIL_CROSS[0]) <= CONTACT_RAIL_CROSS[1]


@pytest.mark.parametrize("pos", ["S", "M"])
def test_10_first_system_resonance(ds, pos: str) -> None:  # type: ignore[no-untyped-def]
    q = ds["force_per_roughness"].values[:, POSITIONS[pos]]
    f = _only(find_resonances(_f(ds), q, band=(20, 100)), "#10")
    assert abs(f - SYSTEM_RES_1[0]) <= SYSTEM_RES_1[1]


@pytest.mark.parametrize("pos", ["S", "M"])
def test_11_second_system_resonance(ds, pos: str) -> None:  # type: ignore[no-untyped-def]
    q = ds["force_per_roughness"].values[:, POSITIONS[pos]]
    f = _only(find_resonances(_f(ds), q, band=(150, 350)), "#11")
    assert SYSTEM_RES_2_BRACKET[0] <= f <= SYSTEM_RES_2_BRACKET[1]


@pytest.mark.parametrize("pos", ["S", "M"])
def test_12_wheel_above_rail_below_48_hz(ds, pos: str) -> None:  # type: ignore[no-untyped-def]
    i = POSITIONS[pos]
    zw, w = ds["wheel_per_roughness"].values[:, i], ds["rail_per_roughness"].values[:, i]
    c = find_crossings(_f(ds), zw, w, band=(1, 200))
    assert len(c) == 1 and c[0].a_above_below
    assert abs(c[0].frequency_hz - DISPLACEMENT_CROSS[0]) <= DISPLACEMENT_CROSS[1]
    below = _f(ds) < c[0].frequency_hz
    assert np.all(np.abs(zw[below]) > np.abs(w[below]))


def test_13_contact_force_higher_above_sleeper_near_pp(ds) -> None:  # type: ignore[no-untyped-def]
    band = (_f(ds) >= PP_ZONE[0]) & (_f(ds) <= PP_ZONE[1])
    q = np.abs(ds["force_per_roughness"].values[band])
    assert np.all(q[:, 0] > q[:, 1])
