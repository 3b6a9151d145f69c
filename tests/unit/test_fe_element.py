"""Unit tests of the finite-element rail elements (wheelrail.fe._element)."""

from __future__ import annotations

import numpy as np
import pytest

from wheelrail.fe._element import BeamElement, BeamSection, bar_matrices, clamped_point_compliance

ROUND_OFF = 1e-11
"""Relative tolerance for identities that hold up to floating-point round-off."""

EI, KGS, M, RHOI = 6.4155e6, 2.4854e8, 60.0, 0.23982  # physics.md §2.4
TIMOSHENKO = BeamSection(EI=EI, kGS=KGS, m=M, rhoI=RHOI)
EULER = BeamSection(EI=EI, kGS=np.inf, m=M, rhoI=0.0)


@pytest.mark.parametrize("length", [0.0375, 0.075, 0.3])
def test_stiffness_is_exact_timoshenko_stiffness(length: float) -> None:
    # closed-form static stiffness of a Timoshenko span, Φ = 12 EI/(κGS L²)
    L = length
    phi = 12 * EI / (KGS * L**2)
    exact = EI / ((1 + phi) * L**3) * np.array([
        [12, 6 * L, -12, 6 * L],
        [6 * L, (4 + phi) * L**2, -6 * L, (2 - phi) * L**2],
        [-12, -6 * L, 12, -6 * L],
        [6 * L, (2 - phi) * L**2, -6 * L, (4 + phi) * L**2]])
    k = BeamElement(TIMOSHENKO, L).stiffness
    assert np.allclose(k, exact, rtol=ROUND_OFF, atol=ROUND_OFF * np.abs(exact).max())


def test_euler_limit_gives_hermite_matrices() -> None:
    L = 0.075
    e = BeamElement(EULER, L)
    hermite_mass = M * L / 420 * np.array([
        [156, 22 * L, 54, -13 * L], [22 * L, 4 * L**2, 13 * L, -3 * L**2],
        [54, 13 * L, 156, -22 * L], [-13 * L, -3 * L**2, -22 * L, 4 * L**2]])
    hermite_k = EI / L**3 * np.array([
        [12, 6 * L, -12, 6 * L], [6 * L, 4 * L**2, -6 * L, 2 * L**2],
        [-12, -6 * L, 12, -6 * L], [6 * L, 2 * L**2, -6 * L, 4 * L**2]])
    assert np.allclose(e.mass, hermite_mass, rtol=ROUND_OFF, atol=ROUND_OFF * hermite_mass.max())
    assert np.allclose(e.stiffness, hermite_k, rtol=ROUND_OFF, atol=ROUND_OFF * hermite_k.max())


def test_shape_functions_interpolate_nodes_and_rigid_motion() -> None:
    e = BeamElement(TIMOSHENKO, 0.075)
    ends = np.array([0.0, 1.0])
    assert np.allclose(e.shape_w(ends), [[1, 0, 0, 0], [0, 0, 1, 0]], atol=ROUND_OFF)
    assert np.allclose(e.shape_theta(ends), [[0, 1, 0, 0], [0, 0, 0, 1]], atol=ROUND_OFF)
    xi = np.linspace(0, 1, 7)
    # rigid rotation θ = 1, w = x: no strain energy, reproduced exactly inside
    rot = np.array([0.0, 1.0, e.L, 1.0])
    assert np.allclose(e.shape_w(xi) @ rot, xi * e.L, atol=ROUND_OFF)
    assert np.allclose(e.shape_theta(xi) @ rot, 1.0, atol=ROUND_OFF)
    assert np.allclose(e.stiffness @ rot, 0.0, atol=ROUND_OFF * np.abs(e.stiffness).max())


def test_mass_matrix_carries_the_element_mass() -> None:
    e = BeamElement(TIMOSHENKO, 0.075)
    translation = np.array([1.0, 0.0, 1.0, 0.0])
    assert translation @ e.mass @ translation == pytest.approx(M * e.L, rel=ROUND_OFF)


def test_local_compliance_closed_forms() -> None:
    L = 0.075
    t = BeamElement(TIMOSHENKO, L)
    # clamped-clamped Timoshenko beam, load and response at mid-span
    assert t.local_compliance(0.5, 0.5) == pytest.approx(
        L**3 / (192 * EI) + L / (4 * KGS), rel=ROUND_OFF)
    eu = BeamElement(EULER, L)
    for xi in (0.1, 0.37, 0.8):
        a, b = xi * L, (1 - xi) * L
        assert eu.local_compliance(xi, xi) == pytest.approx(a**3 * b**3 / (3 * EI * L**3),
                                                            rel=ROUND_OFF)
    assert t.local_compliance(0.0, 0.4) == 0.0
    assert t.local_compliance(0.3, 0.7) == pytest.approx(t.local_compliance(0.7, 0.3),
                                                         rel=ROUND_OFF)  # reciprocity


@pytest.mark.parametrize("section", [TIMOSHENKO, EULER])
def test_vectorised_point_compliance_matches_general(section: BeamSection) -> None:
    e = BeamElement(section, 0.075)
    xi = np.array([0.0, 0.05, 0.33, 0.5, 0.91, 1.0])
    general = np.array([e.local_compliance(x, x) for x in xi])
    assert np.allclose(clamped_point_compliance(section, e.L, xi), general,
                       rtol=ROUND_OFF, atol=0.0)


def test_bar_element() -> None:
    k, m = bar_matrices(1.6149e9, M, 0.1)
    assert np.allclose(k @ np.ones(2), 0.0)
    assert np.ones(2) @ m @ np.ones(2) == pytest.approx(M * 0.1, rel=ROUND_OFF)
