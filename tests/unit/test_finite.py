"""Unit tests of the finite track: exact span elements and the assembled receptance."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from wheelrail.errors import ParameterError
from wheelrail.model import Parameters
from wheelrail.track import (
    bar_element_stiffness,
    bending_element_stiffness,
    finite_receptance,
)

ELEMENT_RTOL = 1e-9
"""Exact element vs independent closed forms: only round-off of a 4×4 matrix exponential
evaluated in O(1) dimensionless variables (entries of order 1e3 at most)."""

RECIPROCITY_RTOL = 1e-9
"""α(x1, x2) = α(x2, x1) of a symmetric global matrix: round-off of the banded LU."""
NODE_CLEARANCE = 1e-3
"""Fraction of the bay kept between a sampled point and the support/mid-span nodes: a much
shorter exact element is ill-conditioned (1e-5 d from a node costs ~1e-6 relative accuracy,
documented in finite_receptance), which is a limit of the formulation, not of reciprocity."""


def _clear_of_nodes(x: float, d: float = 0.6) -> bool:
    r = (x / (0.5 * d)) % 1.0
    return min(r, 1.0 - r) * 0.5 > NODE_CLEARANCE

SIGN_SLACK = 1e-12
"""Im α ≤ SIGN_SLACK·|α|: round-off allowance on the dissipation sign."""


def _timoshenko_waves(params: Parameters, omega: float) -> list[complex]:
    """The four wavenumbers k of e^{ikx} free waves: roots of the Timoshenko dispersion
    relation (κGS k² − mω²)(EI k² + κGS − ρIω²) − (κGS k)² = 0."""
    r = params.rail
    w2 = omega**2
    a = r.kGS * r.EI
    b = -r.kGS * r.rhoI * w2 - r.EI * r.m * w2
    c = -r.m * w2 * (r.kGS - r.rhoI * w2)
    roots_k2 = np.roots([a, b, c]).astype(complex)
    return [s * np.sqrt(k2) for k2 in roots_k2 for s in (1.0, -1.0)]


@pytest.mark.parametrize("f_hz", [0.5, 300.0, 1100.0, 2900.0])
@pytest.mark.parametrize("length", [0.05, 0.3, 0.6])
def test_bending_element_reproduces_free_waves(params: Parameters, f_hz: float,
                                               length: float) -> None:
    """K times the nodal values of an exact free wave gives its end section forces.

    Independent of the transfer-matrix derivation: the wave e^{ikx}, θ = Θ e^{ikx} with
    k from the dispersion relation and Θ from the first Timoshenko equation; the nodes
    exert −[T, M](0) and +[T, M](L) on the element.
    """
    r = params.rail
    omega = 2 * np.pi * f_hz
    K = bending_element_stiffness(params, [omega], length)[0]
    for k in _timoshenko_waves(params, omega):
        theta = (omega**2 * r.m - r.kGS * k**2) / (1j * r.kGS * k)

        def state(x: float, k: complex = k, theta: complex = theta) -> np.ndarray:
            e = np.exp(1j * k * x)
            w, th = e, theta * e
            T = r.kGS * (1j * k - theta) * e
            M = r.EI * 1j * k * theta * e
            return np.array([w, th, T, M])

        s0, sL = state(0.0), state(length)
        q = np.array([s0[0], s0[1], sL[0], sL[1]])
        expected = np.array([-s0[2], -s0[3], sL[2], sL[3]])
        np.testing.assert_allclose(K @ q, expected, rtol=ELEMENT_RTOL,
                                   atol=ELEMENT_RTOL * np.abs(expected).max())


def test_bending_element_static_limit(params: Parameters) -> None:
    """ω → 0: the classical static Timoshenko beam element (shear parameter Φ = 12EI/κGS L²)."""
    r, L = params.rail, 0.3
    phi = 12 * r.EI / (r.kGS * L**2)
    c = r.EI / (L**3 * (1 + phi))
    static = c * np.array([
        [12, 6 * L, -12, 6 * L],
        [6 * L, (4 + phi) * L**2, -6 * L, (2 - phi) * L**2],
        [-12, -6 * L, 12, -6 * L],
        [6 * L, (2 - phi) * L**2, -6 * L, (4 + phi) * L**2],
    ])
    K = bending_element_stiffness(params, [0.0], L)[0]
    np.testing.assert_allclose(K.real, static, rtol=ELEMENT_RTOL, atol=ELEMENT_RTOL * c * 12)


def test_euler_element_static_limit(params: Parameters) -> None:
    """Euler limit (κGS → ∞) of the static element: Φ = 0."""
    r, L = params.rail, 0.3
    c = r.EI / L**3
    static = c * np.array([[12, 6 * L, -12, 6 * L], [6 * L, 4 * L**2, -6 * L, 2 * L**2],
                           [-12, -6 * L, 12, -6 * L], [6 * L, 2 * L**2, -6 * L, 4 * L**2]])
    K = bending_element_stiffness(params, [0.0], L, model="euler_v")[0]
    np.testing.assert_allclose(K.real, static, rtol=ELEMENT_RTOL, atol=ELEMENT_RTOL * c * 12)


def test_bar_element_wave(params: Parameters) -> None:
    """Bar: u = cos kx gives end forces −N(0) = 0 and N(L) = −ES k sin kL."""
    r, L, omega = params.rail, 0.3, 2 * np.pi * 2000.0
    k = omega * np.sqrt(r.m / r.ES)
    K = bar_element_stiffness(params, [omega], L)[0]
    np.testing.assert_allclose(K @ np.array([1.0, np.cos(k * L)]),
                               [0.0, -r.ES * k * np.sin(k * L)], atol=ELEMENT_RTOL * r.ES * k)
    np.testing.assert_allclose(bar_element_stiffness(params, [0.0], L)[0].real,
                               r.ES / L * np.array([[1, -1], [-1, 1]]), rtol=ELEMENT_RTOL)


@settings(max_examples=15, deadline=None)
@given(x1=st.floats(-2.9, 2.9), x2=st.floats(-2.9, 2.9),
       model=st.sampled_from(["full", "timo_vrot", "timo_v", "euler_v"]))
def test_reciprocity(params: Parameters, x1: float, x2: float, model: str) -> None:
    """α(x1, x2) = α(x2, x1) for any two points of a 10-bay track (clear of the nodes)."""
    assume(_clear_of_nodes(x1) and _clear_of_nodes(x2) and abs(x1 - x2) > NODE_CLEARANCE * 0.6)
    f = [30.0, 450.0, 1075.0, 2500.0]
    a12 = finite_receptance(params, f, x1, [x2], model, n_bays=10)[:, 0]
    a21 = finite_receptance(params, f, x2, [x1], model, n_bays=10)[:, 0]
    np.testing.assert_allclose(a12, a21, rtol=RECIPROCITY_RTOL,
                               atol=RECIPROCITY_RTOL * np.abs(a12).max())


@pytest.mark.parametrize("model", ["full", "timo_vrot", "timo_v", "euler_v"])
@pytest.mark.parametrize("ends", ["free", "pinned"])
def test_dissipation_sign(params: Parameters, model: str, ends: str) -> None:
    """Im α(x, x) ≤ 0 at every frequency (energy dissipated, e^{+iωt}), sleeper and mid-span."""
    f = np.arange(1.0, 3001.0, 7.0)
    a = finite_receptance(params, f, 0.0, [0.0], model, n_bays=20, ends=ends)[:, 0]
    b = finite_receptance(params, f, 0.3, [0.3], model, n_bays=20, ends=ends)[:, 0]
    for alpha in (a, b):
        assert np.all(alpha.imag <= SIGN_SLACK * np.abs(alpha))


def test_shapes_and_symmetry(params: Parameters) -> None:
    """Scalar / array responses; a symmetric track gives α(0, x) = α(0, −x)."""
    f = [10.0, 500.0]
    assert finite_receptance(params, f, 0.0, n_bays=8).shape == (2,)
    a = finite_receptance(params, f, 0.0, [-0.45, 0.45, 0.0], n_bays=8)
    assert a.shape == (2, 3)
    np.testing.assert_allclose(a[:, 0], a[:, 1], rtol=RECIPROCITY_RTOL)
    np.testing.assert_allclose(a[:, 2], finite_receptance(params, f, 0.0, n_bays=8),
                               rtol=RECIPROCITY_RTOL)


@pytest.mark.parametrize(("kwargs", "match"), [
    ({"x_force": 2.4}, "x_force"),
    ({"x_force": float("nan")}, "x_force"),
    ({"x_force": 0.0, "x_response": [0.0, -3.0]}, "x_response"),
    ({"x_force": 0.0, "n_bays": 1}, "n_bays"),
    ({"x_force": 0.0, "n_bays": 10**7}, "n_bays"),
    ({"x_force": 0.0, "n_bays": 8.5}, "n_bays"),
    ({"x_force": 0.0, "ends": "clamped"}, "ends"),
    ({"x_force": 0.0, "frequencies_hz": [-1.0]}, "frequencies_hz"),
])
def test_bad_input(params: Parameters, kwargs: dict, match: str) -> None:
    args = {"frequencies_hz": [10.0], "n_bays": 8, **kwargs}
    with pytest.raises(ParameterError, match=match):
        finite_receptance(params, **args)
