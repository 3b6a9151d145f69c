"""Roughness profiles and the CSV loader (physics.md §1: depression positive)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from wheelrail.contact import (
    MeasuredRoughness,
    SineRoughness,
    SmoothRail,
    load_roughness_csv,
)
from wheelrail.errors import InputDataError, ParameterError

SPLINE_EXACT_RTOL = 1e-12
"""A cubic spline reproduces a cubic polynomial exactly (not-a-knot), up to round-off."""
FD_RTOL = 1e-6
"""Central differences, step 1e-5 L: truncation ~(kh)²/6 ~ 1e-9, round-off ~1e-10."""
ARG_ROUNDOFF_M = 1e-17
"""A sin(kx + φ) computed in another order: argument round-off ~1e-15 rad times A = 5e-5 m."""


def test_sine_values_and_derivatives_against_finite_differences() -> None:
    p = SineRoughness(0.06, 50e-6, phase=0.3)
    x = np.linspace(-0.1, 0.2, 101)
    assert np.allclose(p.r(x), 50e-6 * np.sin(2 * math.pi * x / 0.06 + 0.3), rtol=0,
                       atol=ARG_ROUNDOFF_M)
    h = 0.06 * 1e-5
    fd1 = (p.r(x + h) - p.r(x - h)) / (2 * h)
    fd2 = (p.slope(x + h) - p.slope(x - h)) / (2 * h)
    assert np.allclose(p.slope(x), fd1, rtol=FD_RTOL, atol=FD_RTOL * p.max_slope)
    scale = 50e-6 * (2 * math.pi / 0.06) ** 2
    assert np.allclose(p.curvature(x), fd2, rtol=FD_RTOL, atol=FD_RTOL * scale)
    assert p.max_slope == pytest.approx(50e-6 * 2 * math.pi / 0.06, rel=1e-15)
    assert p.extent == (-math.inf, math.inf)
    p.require_coverage(-1e3, 1e3)  # periodic: always covered


def test_valley_of_sine_is_at_quarter_wavelength() -> None:
    # Depression positive: r is largest (deepest valley) at x = L/4 for phase 0.
    p = SineRoughness(0.08, 20e-6)
    assert p.r(0.02) == pytest.approx(20e-6, rel=1e-15)
    assert p.curvature(0.02) < 0.0


@pytest.mark.parametrize(
    ("kwargs", "fragment"),
    [
        ({"wavelength": 0.0, "amplitude": 1e-6}, "wavelength must be > 0 m"),
        ({"wavelength": -0.06, "amplitude": 1e-6}, "wavelength must be > 0 m"),
        ({"wavelength": 0.06, "amplitude": -1e-6}, "amplitude must be >= 0 m"),
        ({"wavelength": math.nan, "amplitude": 1e-6}, "wavelength must be a finite number"),
        ({"wavelength": 0.06, "amplitude": math.inf}, "amplitude must be a finite number"),
    ],
)
def test_sine_rejects_bad_parameters(kwargs: dict[str, float], fragment: str) -> None:
    with pytest.raises(ParameterError, match=fragment):
        SineRoughness(**kwargs)


def test_smooth_rail_is_zero() -> None:
    p = SmoothRail()
    x = np.linspace(0, 5, 7)
    for f in (p.r, p.slope, p.curvature):
        assert np.array_equal(f(x), np.zeros(7))
    assert p.max_slope == 0.0
    assert math.isinf(p.length)


def test_measured_spline_reproduces_a_cubic_exactly() -> None:
    x = np.linspace(0.0, 2.0, 9)
    y = 1e-5 * (x**3 - 2 * x**2 + 0.5 * x)
    p = MeasuredRoughness(x, y)
    xe = np.linspace(0.0, 2.0, 57)
    assert np.allclose(p.r(xe), 1e-5 * (xe**3 - 2 * xe**2 + 0.5 * xe),
                       rtol=SPLINE_EXACT_RTOL, atol=1e-5 * SPLINE_EXACT_RTOL)
    assert np.allclose(p.slope(xe), 1e-5 * (3 * xe**2 - 4 * xe + 0.5),
                       rtol=SPLINE_EXACT_RTOL, atol=1e-5 * SPLINE_EXACT_RTOL)
    assert np.allclose(p.curvature(xe), 1e-5 * (6 * xe - 4),
                       rtol=SPLINE_EXACT_RTOL, atol=1e-5 * SPLINE_EXACT_RTOL)
    # |r'| = 1e-5 |3x^2 - 4x + 0.5| on [0, 2]: max at x = 2 (4.5e-5), vertex value 0.8333e-5.
    assert p.max_slope == pytest.approx(4.5e-5, rel=SPLINE_EXACT_RTOL)
    assert p.extent == (0.0, 2.0)
    assert p.length == 2.0


def test_measured_slope_bound_finds_interior_extremum() -> None:
    # r' = 1e-5 (3x^2 - 4x + 0.5) on [0.2, 1.2]: the largest |r'| is at the vertex x = 2/3.
    x = np.linspace(0.2, 1.2, 6)
    p = MeasuredRoughness(x, 1e-5 * (x**3 - 2 * x**2 + 0.5 * x))
    assert p.max_slope == pytest.approx(1e-5 * (4 / 3 - 0.5), rel=SPLINE_EXACT_RTOL)


def test_measured_refuses_evaluation_outside_extent() -> None:
    p = MeasuredRoughness([0.0, 0.5, 1.0, 1.5, 2.0], [0, 1e-6, 0, -1e-6, 0], source="rail.csv")
    msg = r"'rail\.csv' covers 0–2 m but was evaluated at 2\.5 m"
    with pytest.raises(InputDataError, match=msg):
        p.r(np.array([1.0, 2.5]))
    with pytest.raises(InputDataError, match=r"evaluated at -0\.1 m"):
        p.slope(-0.1)


def test_require_coverage_message() -> None:
    p = MeasuredRoughness([0.0, 0.5, 1.0, 1.5, 2.0], [0, 1e-6, 0, -1e-6, 0])
    p.require_coverage(0.0, 2.0)
    with pytest.raises(InputDataError) as err:
        p.require_coverage(0.0, 3.5)
    assert str(err.value) == "roughness profile covers 0–2 m but the run needs 0–3.5 m"


@pytest.mark.parametrize(
    ("x", "y", "fragment"),
    [
        ([0, 1, 2], [0, 0, 0], "3 samples, need at least 4"),
        ([0, 1, 1, 2], [0, 0, 0, 0], r"duplicate position_m\[2\]"),
        ([0, 2, 1, 3], [0, 0, 0, 0], r"unsorted position_m\[2\]"),
        ([0, 1, 2, 3], [0, math.nan, 0, 0], r"roughness_m\[1\] is nan"),
        ([0, 1, math.inf, 3], [0, 0, 0, 0], r"position_m\[2\] is inf"),
        ([0, 1, 2, 3], [0, 0, 0], "equal length"),
    ],
)
def test_measured_validation(x: list[float], y: list[float], fragment: str) -> None:
    with pytest.raises(InputDataError, match=fragment):
        MeasuredRoughness(x, y)


def _write(tmp_path: Path, text: str) -> Path:
    p = tmp_path / "rough.csv"
    p.write_text(text)
    return p


def test_csv_loader_reads_columns_in_any_order_with_extras(tmp_path: Path) -> None:
    text = "# measured on site\nnote,roughness_m,position_m\n"
    xs = np.linspace(0.0, 1.0, 11)
    text += "".join(f"a,{1e-6 * math.sin(6 * x)!r},{float(x)!r}\n" for x in xs)
    p = load_roughness_csv(_write(tmp_path, text + "\n"))
    assert isinstance(p, MeasuredRoughness)
    assert np.array_equal(p.position_m, xs)
    assert np.allclose(p.r(xs), 1e-6 * np.sin(6 * xs), rtol=1e-14, atol=1e-22)
    assert "rough.csv" in p.describe()


@pytest.mark.parametrize(
    ("text", "fragment"),
    [
        ("", "empty roughness file"),
        ("x,y\n0,0\n1,0\n2,0\n3,0\n", r"missing column\(s\) position_m, roughness_m"),
        ("position_m\n0\n1\n2\n3\n", r"missing column\(s\) roughness_m"),
        ("0,0\n1,0\n2,0\n3,0\n", "missing column"),  # no header row
        ("position_m,roughness_m\n0,0\n1,nan\n2,0\n3,0\n", "line 3: column roughness_m is nan"),
        ("position_m,roughness_m\n0,0\n1,0\ninf,0\n3,0\n", "line 4: column position_m is inf"),
        ("position_m,roughness_m\n0,0\n1,abc\n2,0\n3,0\n", "line 3: column roughness_m: 'abc'"),
        ("position_m,roughness_m\n0,0\n1\n2,0\n3,0\n", "line 3: column roughness_m is empty"),
        ("position_m,roughness_m\n0,0\n2,0\n1,0\n3,0\n", "line 4: unsorted position_m 1.0"),
        ("position_m,roughness_m\n0,0\n1,0\n1,0\n3,0\n", "line 4: duplicate position_m 1.0"),
        ("position_m,roughness_m\n0,0\n1,0\n2,0\n", "3 data row"),
    ],
)
def test_csv_loader_errors_name_the_problem(tmp_path: Path, text: str, fragment: str) -> None:
    path = _write(tmp_path, text)
    with pytest.raises(InputDataError, match=fragment) as err:
        load_roughness_csv(path)
    msg = str(err.value)
    assert "\n" not in msg
    assert str(path) in msg


def test_csv_loader_missing_file(tmp_path: Path) -> None:
    with pytest.raises(InputDataError, match="cannot read roughness file"):
        load_roughness_csv(tmp_path / "nope.csv")
