"""contact_tables: the Δr and C_H tables the time-domain solvers use (physics.md §8-9)."""

from __future__ import annotations

import numpy as np
import pytest

from wheelrail.contact import (
    MeasuredRoughness,
    SineRoughness,
    SmoothRail,
    contact_tables,
    corrugation_geometry,
    corrugation_summary,
    equivalent_roughness,
    hertz_constant,
    rail_surface_curvature,
)
from wheelrail.errors import InputDataError, ParameterError
from wheelrail.io import load_parameters

PARAMS = load_parameters()
X = np.linspace(0.0, 0.24, 1201)


def test_smooth_rail_tables() -> None:
    dr, ch = contact_tables(PARAMS, SmoothRail(), X)
    assert np.array_equal(dr, np.zeros_like(X))
    assert np.all(ch == float(hertz_constant(PARAMS.contact, PARAMS.wheel.R)))


def test_default_uses_equivalent_roughness_and_contact_point_curvature() -> None:
    p = SineRoughness(0.06, 50e-6)
    dr, ch = contact_tables(PARAMS, p, X)
    eq = equivalent_roughness(p, PARAMS.wheel.R, X)
    assert np.array_equal(dr, eq.delta_r)
    assert np.array_equal(ch, hertz_constant(PARAMS.contact, PARAMS.wheel.R, eq.rail_curvature))


def test_plain_roughness_option() -> None:
    p = SineRoughness(0.06, 50e-6)
    dr, ch = contact_tables(PARAMS, p, X, wheel_radius=False)
    assert np.array_equal(dr, p.r(X))
    assert np.array_equal(ch, hertz_constant(PARAMS.contact, PARAMS.wheel.R,
                                             rail_surface_curvature(p, X)))


def test_constant_hertz_option() -> None:
    p = SineRoughness(0.06, 50e-6)
    for wr in (True, False):
        _, ch = contact_tables(PARAMS, p, X, wheel_radius=wr, variable_hertz=False)
        assert np.all(ch == float(hertz_constant(PARAMS.contact, PARAMS.wheel.R)))


def test_explicit_c_h_is_constant() -> None:
    params = PARAMS.model_copy(update={"contact": PARAMS.contact.model_copy(update={"C_H": 8e10})})
    _, ch = contact_tables(params, SineRoughness(0.06, 50e-6), X)
    assert np.all(ch == 8e10)


def test_plain_roughness_sharper_than_wheel_is_refused() -> None:
    # r0 k^2 = 4.9 1/m > 1/R: at the valley bottom the plain-roughness curvature is impossible.
    with pytest.raises(ParameterError, match="bridges"):
        contact_tables(PARAMS, SineRoughness(0.02, 50e-6), X, wheel_radius=False)
    # With the wheel-radius filter the contact point never lies there: no error.
    _, ch = contact_tables(PARAMS, SineRoughness(0.02, 50e-6), X)
    assert np.all(np.isfinite(ch))


def test_measured_profile_coverage_in_tables() -> None:
    m = MeasuredRoughness(np.linspace(0.0, 0.1, 51), np.zeros(51))
    for wr in (True, False):
        with pytest.raises(InputDataError, match=r"covers 0–0\.1 m but the run needs 0–0\.24 m"):
            contact_tables(PARAMS, m, X, wheel_radius=wr)


def test_corrugation_geometry_dataset_and_inputs() -> None:
    ds = corrugation_geometry(PARAMS, 0.08, 20e-6, n_per_wavelength=400)
    assert ds.sizes["position"] == 801
    assert ds["x"].values[-1] == pytest.approx(0.16, rel=1e-15)
    for name in ("roughness", "equivalent_roughness", "hertz_constant", "contact_stiffness"):
        assert "units" in ds[name].attrs and "long_name" in ds[name].attrs
    assert "parameters_toml" in ds.attrs
    s = corrugation_summary(ds)
    assert s["valley_x_m"] == pytest.approx(0.02, rel=1e-12)
    assert s["hill_x_m"] == pytest.approx(0.06, rel=1e-12)
    assert s["hertz_constant_valley_n_per_m1p5"] == s["hertz_constant_max_n_per_m1p5"]
    assert s["hertz_constant_hill_n_per_m1p5"] == s["hertz_constant_min_n_per_m1p5"]
    assert s["assumptions"]["rail_crown_radius_m"] == 0.30


@pytest.mark.parametrize(
    ("kwargs", "fragment"),
    [
        ({"wavelength": 0.0, "amplitude": 1e-6}, "wavelength must be > 0 m"),
        ({"wavelength": 0.06, "amplitude": -1e-6}, "amplitude must be >= 0 m"),
        ({"wavelength": 0.06, "amplitude": 1e-6, "radius": -0.4}, "radius must be > 0 m"),
        ({"wavelength": 0.06, "amplitude": 1e-6, "load": float("nan")}, "load must be a finite"),
        ({"wavelength": 0.06, "amplitude": 1e-6, "n_per_wavelength": 10**9},
         "n_per_wavelength must be <="),
        ({"wavelength": 0.06, "amplitude": 1e-6, "n_per_wavelength": 1001}, "multiple of 4"),
    ],
)
def test_corrugation_geometry_bad_input(kwargs: dict[str, float], fragment: str) -> None:
    with pytest.raises(ParameterError, match=fragment):
        corrugation_geometry(PARAMS, **kwargs)  # type: ignore[arg-type]
