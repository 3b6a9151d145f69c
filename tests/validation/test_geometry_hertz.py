"""Hertz constant against an independent Hertz solution, and along the corrugation (§10 #15).

The reference solves Hertz's elliptical contact by quadrature of the
potential-theory integrals (no complete elliptic integrals, no eccentricity
equation), so it checks physics.md §9's formulas and their numerics.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import fsolve

from wheelrail.contact import (
    contact_ellipse,
    contact_modulus,
    corrugation_geometry,
    corrugation_summary,
    hertz_constant,
)
from wheelrail.io import load_parameters
from wheelrail.model import Contact

PARAMS = load_parameters()
R = 0.46
"""Seed-paper wheel radius [m]."""
Q0 = 100e3
"""Seed-paper static load [N] (Fig. 2.2c)."""
INTEGRAL_RTOL = 1e-9
"""Reference by quadrature (epsrel 1e-13) and fsolve (xtol 1e-12 on ln a, ln b): ~1.5e-12 on C_H."""


def _integrals(a: float, b: float) -> tuple[float, float, float]:
    """I0 = ∫ dw/sqrt((a²+w)(b²+w)w), Ia = ∫ dw/((a²+w) sqrt(...)), Ib likewise (w = u²)."""

    def q(f):  # type: ignore[no-untyped-def]
        return quad(f, 0.0, np.inf, epsabs=0.0, epsrel=1e-13, limit=200)[0]

    i0 = q(lambda u: 2.0 / math.sqrt((a * a + u * u) * (b * b + u * u)))
    ia = q(lambda u: 2.0 / ((a * a + u * u) ** 1.5 * math.sqrt(b * b + u * u)))
    ib = q(lambda u: 2.0 / ((b * b + u * u) ** 1.5 * math.sqrt(a * a + u * u)))
    return i0, ia, ib


def _hertz_by_quadrature(A: float, B: float, e_star: float, load: float
                         ) -> tuple[float, float, float]:
    """Independent Hertz solution: (C_H, semi-axis along A, semi-axis along B).

    The ellipsoidal pressure p0 sqrt(1 - x²/a² - y²/b²) carrying ``load``
    produces the gap coefficients A = c Ia, B = c Ib and the approach
    δ = c I0, with c = 3 load/(4π E*) (Love 1929; Johnson, Contact Mechanics
    §3.5). Solve the two for (a, b), then C_H = load/δ^{3/2}.
    """
    c = 3.0 * load / (4.0 * math.pi * e_star)
    a0 = (3.0 * load / (8.0 * e_star * math.sqrt(A * B))) ** (1.0 / 3.0)

    def residual(v):  # type: ignore[no-untyped-def]
        _, ia, ib = _integrals(math.exp(v[0]), math.exp(v[1]))
        return [math.log(c * ia / A), math.log(c * ib / B)]

    v = fsolve(residual, [math.log(a0)] * 2, xtol=1e-12)
    a, b = math.exp(v[0]), math.exp(v[1])
    delta = c * _integrals(a, b)[0]
    return load / delta**1.5, a, b


def test_reference_reproduces_sphere_hertz() -> None:
    # The reference itself against the textbook sphere on a plane: a³ = 3 Q R_e/(4 E*).
    e_star, re = 1.15e11, 0.2
    ch, a, b = _hertz_by_quadrature(1 / (2 * re), 1 / (2 * re), e_star, Q0)
    assert a == pytest.approx((3 * Q0 * re / (4 * e_star)) ** (1 / 3), rel=INTEGRAL_RTOL)
    assert b == pytest.approx(a, rel=INTEGRAL_RTOL)
    assert ch == pytest.approx(4 / 3 * e_star * math.sqrt(re), rel=INTEGRAL_RTOL)


@pytest.mark.parametrize(
    ("kappa", "transverse"),
    [(0.0, None), (0.548, None), (-0.548, None), (3.0, None), (0.0, 0.5), (-1.5, 2.0),
     (0.0, 0.01)],
)
def test_hertz_constant_against_quadrature(kappa: float, transverse: float | None) -> None:
    # B/A from 0.8 (swapped axes, κ = 3) to 48; the seed-paper straight rail has B/A = 1.53.
    contact = Contact(wheel_transverse_radius=transverse)
    A = 0.5 * (1 / R + kappa)
    B = 0.5 * ((0.0 if transverse is None else 1 / transverse) + 1 / 0.30)
    ch_ref, a_ref, b_ref = _hertz_by_quadrature(A, B, contact_modulus(contact), Q0)
    assert float(hertz_constant(contact, R, kappa)) == pytest.approx(ch_ref, rel=INTEGRAL_RTOL)
    ell = contact_ellipse(contact, R, Q0, kappa)
    assert float(ell.a) == pytest.approx(a_ref, rel=INTEGRAL_RTOL)
    assert float(ell.b) == pytest.approx(b_ref, rel=INTEGRAL_RTOL)


def test_valley_higher_than_hill_sign_and_size() -> None:
    """physics.md §10 #15 on the paper's corrugation (60 mm, 50 µm, R = 0.46 m, Q0 = 100 kN).

    At a valley bottom / hill top the contact point is under the wheel centre
    (symmetry), the slope is zero and κ_r = ∓ r0 k² = ∓ 0.548 1/m: C_H there
    must equal the quadrature Hertz solution with A = ½(1/R ∓ r0 k²).
    """
    ds = corrugation_geometry(PARAMS, 0.06, 50e-6, radius=R, load=Q0)
    s = corrugation_summary(ds)
    c_valley = s["hertz_constant_valley_n_per_m1p5"]
    c_hill = s["hertz_constant_hill_n_per_m1p5"]
    c_flat = s["hertz_constant_straight_rail_n_per_m1p5"]
    assert c_valley > c_flat > c_hill
    assert c_valley == s["hertz_constant_max_n_per_m1p5"]
    assert c_hill == s["hertz_constant_min_n_per_m1p5"]
    kappa = 50e-6 * (2 * math.pi / 0.06) ** 2
    B = 0.5 / PARAMS.contact.rail_crown_radius
    e_star = contact_modulus(PARAMS.contact)
    for c, sign in ((c_valley, -1.0), (c_hill, 1.0), (c_flat, 0.0)):
        ref, _, _ = _hertz_by_quadrature(0.5 * (1 / R + sign * kappa), B, e_star, Q0)
        assert c == pytest.approx(ref, rel=INTEGRAL_RTOL)
