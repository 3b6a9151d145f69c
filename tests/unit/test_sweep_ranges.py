"""Range parsing and case construction of sweeps (``--speeds 8:80:0.5``)."""

from __future__ import annotations

import math

import pytest

from wheelrail.analysis import SweepCase, parse_values, sweep_cases
from wheelrail.analysis._sweep import MAX_POINTS
from wheelrail.errors import ParameterError


def test_inclusive_range_of_the_fig_3_3_sweep() -> None:
    v = parse_values("8:80:0.5")
    assert len(v) == 145  # the 145 speeds
    assert v[0] == 8.0 and v[-1] == 80.0 and v[1] == 8.5


def test_inclusive_stop_despite_floating_point() -> None:
    """1e-4/5e-6 = 19.999999999999996: the stop is still included, values are clean."""
    a = parse_values("0:100e-6:5e-6")
    assert len(a) == 21
    assert a[-1] == 100e-6
    assert a[3] == 1.5e-05  # not 1.5000000000000002e-05


def test_stop_not_on_the_grid_is_not_exceeded() -> None:
    assert parse_values("1:2:0.3") == (1.0, 1.3, 1.6, 1.9)


def test_lists_numbers_and_mixed_items() -> None:
    assert parse_values("15,29,60") == (15.0, 29.0, 60.0)
    assert parse_values(" 29 ") == (29.0,)
    assert parse_values("8:10:1, 29, 9") == (8.0, 9.0, 10.0, 29.0)  # duplicates dropped
    assert parse_values("5:5:1") == (5.0,)


@pytest.mark.parametrize(("text", "message"), [
    ("8:80", "cannot read '8:80'"),
    ("8:80:0.5:1", "cannot read"),
    ("abc", "cannot read 'abc'"),
    ("", "cannot read ''"),
    ("8,,9", "cannot read ''"),
    ("8:80:0", "step must be > 0"),
    ("8:80:-1", "step must be > 0"),
    ("80:8:1", "stop must be >= start"),
    ("0:1:1e-6", f"at most {MAX_POINTS}"),
    ("inf", "cannot read"),
])
def test_bad_ranges_are_clear_errors(text: str, message: str) -> None:
    with pytest.raises(ParameterError, match="--speeds") as err:
        parse_values(text, name="--speeds", unit="m/s")
    assert message in str(err.value)


def test_too_many_values_across_items() -> None:
    """Two ranges of 60 000 values each: each is allowed, together they are not."""
    with pytest.raises(ParameterError, match=f"more than {MAX_POINTS} values"):
        parse_values("1:60000:1,100001:160000:1")


def test_grid_is_speed_outer_amplitude_inner() -> None:
    cases = sweep_cases([10.0, 20.0], [0.0, 1e-5], 0.06)
    assert [(c.speed_m_s, c.amplitude_m) for c in cases] == [
        (10.0, 0.0), (10.0, 1e-5), (20.0, 0.0), (20.0, 1e-5)]
    assert all(c.wavelength_m == 0.06 for c in cases)
    assert cases[0].smooth and not cases[1].smooth


def test_amplitudes_and_wavelength_go_together() -> None:
    with pytest.raises(ParameterError, match="without a wavelength"):
        sweep_cases([10.0], [1e-5])
    with pytest.raises(ParameterError, match="without amplitudes"):
        sweep_cases([10.0], None, 0.06)
    with pytest.raises(ParameterError, match="both wavelength and amplitude"):
        SweepCase(10.0, 0.06, None)


@pytest.mark.parametrize(("kwargs", "message"), [
    ({"speed_m_s": 0.0}, "speed must be > 0 m/s, got 0.0"),
    ({"speed_m_s": math.nan}, "speed must be a finite number"),
    ({"speed_m_s": 10.0, "wavelength_m": -0.06, "amplitude_m": 1e-5},
     "wavelength must be > 0 m"),
    ({"speed_m_s": 10.0, "wavelength_m": 0.06, "amplitude_m": -1e-5},
     "amplitude must be >= 0 m"),
])
def test_case_validation_names_the_parameter(kwargs: dict[str, float], message: str) -> None:
    with pytest.raises(ParameterError) as err:
        SweepCase(**kwargs)
    assert message in str(err.value)


def test_cases_are_hashable_values() -> None:
    assert SweepCase(10) == SweepCase(10.0)
    assert len({SweepCase(10.0), SweepCase(10.0), SweepCase(10.0, 0.06, 0.0)}) == 2
