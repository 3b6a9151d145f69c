"""Hertz constant, contact ellipse and linearised stiffness (physics.md §9, §4).

The comparison with an independent (quadrature) Hertz solution is in
tests/validation/test_geometry_hertz.py.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from wheelrail.contact import (
    contact_ellipse,
    contact_modulus,
    hertz_constant,
    hertz_force,
    linearised_contact_stiffness,
)
from wheelrail.errors import ParameterError
from wheelrail.model import Contact

R = 0.46
"""Seed-paper wheel radius [m]."""
Q0 = 100e3
"""Seed-paper static load [N]."""
CLOSED_FORM_RTOL = 1e-14
"""Sphere-like limit: the Carlson form is exact at e = 0, only round-off remains."""
FD_RTOL = 1e-7
"""Central difference of Q(δ), step 1e-5 δ: truncation (h/δ)²/24 ~ 4e-12, round-off ~1e-10."""


def test_sphere_like_limit_closed_form() -> None:
    # A = B = 1/(2R): wheel R = 0.46 crossing a crown of 0.46 m (straight tread, flat rail),
    # crossed equal cylinders = a sphere of radius R_e = 1/(2A) = R on a plane.
    contact = Contact(rail_crown_radius=R)
    e_star = 210e9 / (2 * (1 - 0.3**2))
    assert contact_modulus(contact) == pytest.approx(e_star, rel=1e-15)
    ch = hertz_constant(contact, R)
    assert float(ch) == pytest.approx(4 / 3 * e_star * math.sqrt(R), rel=CLOSED_FORM_RTOL)
    ell = contact_ellipse(contact, R, Q0)
    a_sphere = (3 * Q0 * R / (4 * e_star)) ** (1 / 3)
    assert float(ell.a) == pytest.approx(a_sphere, rel=CLOSED_FORM_RTOL)
    assert float(ell.b) == pytest.approx(a_sphere, rel=CLOSED_FORM_RTOL)


def test_near_sphere_is_continuous() -> None:
    # B/A = 1 + 1e-12 must not suffer a 0/0: C_H changes by O(1e-12) only.
    contact = Contact(rail_crown_radius=R)
    ch0 = float(hertz_constant(contact, R, 0.0))
    ch1 = float(hertz_constant(contact, R, -2e-12))
    assert abs(ch1 / ch0 - 1) < 1e-11


@pytest.mark.parametrize("ratio", [1.0 + 1e-9, 1.001, 1.5276, 2.0, 10.0, 1e3, 1e6])
def test_eccentricity_solves_physics_md_equation(ratio: float) -> None:
    """e² returned satisfies B/A = (E/(1-e²) - K)/(K - E) evaluated with scipy's ellipk/ellipe."""
    from scipy.special import ellipe, ellipk

    from wheelrail.contact._hertz import _eccentricity_sq

    m, km = _eccentricity_sq(np.array([ratio]))
    K, E = ellipk(m[0]), ellipe(m[0])
    # This reference loses accuracy at both ends: K - E cancels for small e² (error ~ eps/e²),
    # and e² rounded near 1 perturbs K, E/(1-e²) by ~ eps/(1-e²).
    eps = np.finfo(float).eps
    tol = 1e-13 + 4 * eps / m[0] + 4 * eps / km[0]
    assert (E / km[0] - K) / (K - E) == pytest.approx(ratio, rel=tol)
    assert m[0] + km[0] == pytest.approx(1.0, rel=1e-15)


def test_seed_paper_contact_values_and_ordering() -> None:
    # Straight rail, seed-paper assumptions: A = 1.087, B = 1.667 1/m, so a (along x) > b.
    contact = Contact()
    ch = hertz_constant(contact, R, np.array([-0.548, 0.0, 0.548]))
    assert ch.shape == (3,)
    assert ch[0] > ch[1] > ch[2]  # valley (κ < 0) stiffer than straight, hill softer
    ell = contact_ellipse(contact, R, Q0)
    assert float(ell.a) > float(ell.b)


def test_explicit_c_h_overrides_and_broadcasts() -> None:
    contact = Contact(C_H=1.0e11)
    ch = hertz_constant(contact, R, np.array([[-1.0, 0.0, 1.0]]))
    assert ch.shape == (1, 3)
    assert np.all(ch == 1.0e11)


def test_vectorised_equals_scalar() -> None:
    contact = Contact()
    kappa = np.linspace(-2.0, 5.0, 29)
    vec = hertz_constant(contact, R, kappa)
    one = np.array([float(hertz_constant(contact, R, k)) for k in kappa])
    assert np.allclose(vec, one, rtol=1e-14, atol=0)
    assert np.all(np.diff(vec) < 0)  # C_H decreases as the rail becomes more convex


def test_refuses_valley_sharper_than_wheel() -> None:
    with pytest.raises(ParameterError, match=r"1/R \+ κ_r = .* <= 0.*bridges"):
        hertz_constant(Contact(), R, np.array([0.0, -1 / R - 0.1]))


@pytest.mark.parametrize("radius", [0.0, -1.0, math.inf])
def test_refuses_bad_radius(radius: float) -> None:
    with pytest.raises(ParameterError, match="wheel_radius must be"):
        hertz_constant(Contact(), radius)


def test_refuses_non_finite_curvature_and_load() -> None:
    with pytest.raises(ParameterError, match="rail_curvature must be finite"):
        hertz_constant(Contact(), R, [0.0, math.nan])
    with pytest.raises(ParameterError, match="load must be > 0 N"):
        contact_ellipse(Contact(), R, -1.0)


def test_linearised_stiffness_is_the_derivative_of_hertz_law() -> None:
    c_h = 9.4e10
    delta0 = (Q0 / c_h) ** (2 / 3)
    h = 1e-5 * delta0
    fd = (hertz_force(delta0 + h, c_h) - hertz_force(delta0 - h, c_h)) / (2 * h)
    assert float(linearised_contact_stiffness(c_h, Q0)) == pytest.approx(fd, rel=FD_RTOL)
    with pytest.raises(ParameterError, match="c_h must be > 0"):
        linearised_contact_stiffness(0.0, Q0)
