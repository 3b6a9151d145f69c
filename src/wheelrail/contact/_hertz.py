"""Hertz constant and contact ellipse from the contact curvatures (physics.md §9).

The gap between wheel and rail near the contact point is ``A x² + B y²``
with

    A = ½ (1/R + κ_r),    B = ½ (1/R_wy + 1/R_ry),

(``κ_r``: longitudinal rail-surface curvature at the contact point, hill > 0;
``1/R_wy = 0`` for a straight/conical tread). With ``A <= B`` (swap
otherwise) the eccentricity ``e`` of the contact ellipse solves

    B/A = (E(e)/(1-e²) - K(e)) / (K(e) - E(e)),

and ``Q = C_H δ^{3/2}`` with ``C_H = 2πE*/(3 K^{3/2}) sqrt((K - E)/(A e²))``,
``E* = E / (2(1-ν²))`` (same steel on both sides).

Numerics: ``(K - E)/e²`` is evaluated as Carlson's ``R_D(0, 1-e², 1)/3``
(no cancellation, finite at ``e = 0``), so the sphere-like limit
``C_H -> (4/3) E* sqrt(R_e)`` needs no special case. The eccentricity is found
by a vectorised safeguarded Newton method in ``s = ln(1 - e²)``, on which
the curvature ratio is monotone.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from wheelrail.errors import ParameterError, check_range
from wheelrail.model import Contact

FloatArray = NDArray[np.float64]

RATIO_ROOT_RTOL = 1e-12
"""Stop when a Newton step is below this fraction of ``|ln(1 - e²)|``; the step is still applied,
so by quadratic convergence the root is at round-off (smaller thresholds chase f's rounding)."""
RATIO_ROOT_ATOL = 8.0 * np.finfo(float).eps
"""Absolute part of that threshold: near e = 0 the rounding of ln(B/A) (~1e-16) limits s, and an
error of 1e-15 in e² moves C_H by ~1e-15 relative."""
SMALL_M = 1e-6
"""Below this e², the derivative term D' uses its limit (relative cancellation error eps/e²)."""
MAX_NEWTON_ITERATIONS = 100
"""Newton steps (4-6 needed; bisection fallback halves the bracket, 100 covers double precision)."""


class ContactEllipse(NamedTuple):
    """Semi-axes of the Hertz contact ellipse [m].

    ``a`` lies along the rail (rolling direction ``x``), ``b`` across it;
    ``a >= b`` whenever ``A <= B`` (the usual case for a wheel on a rail).
    """

    a: FloatArray
    b: FloatArray


def contact_modulus(contact: Contact) -> float:
    """Contact modulus ``E* = E / (2 (1 - ν²))`` [Pa] for identical wheel and rail steel."""
    return contact.E / (2.0 * (1.0 - contact.nu**2))


def _curvatures(contact: Contact, wheel_radius: float,
                rail_curvature: ArrayLike) -> tuple[FloatArray, FloatArray]:
    """Relative curvatures ``A`` (longitudinal) and ``B`` (transverse) [1/m]."""
    R = check_range("wheel_radius", wheel_radius, "m", gt=0.0)
    kappa = np.asarray(rail_curvature, dtype=float)
    if not np.all(np.isfinite(kappa)):
        bad = kappa[~np.isfinite(kappa)].ravel()[0]
        raise ParameterError(f"rail_curvature must be finite 1/m, got {bad!r}")
    A = 0.5 * (1.0 / R + kappa)
    if np.any(A <= 0.0):
        worst = float(np.min(kappa))
        raise ParameterError(
            f"rail_curvature {worst:.6g} 1/m gives 1/R + κ_r = {1.0 / R + worst:.6g} 1/m <= 0 "
            f"for wheel radius {R:g} m: the wheel cannot touch the bottom of so sharp a valley "
            "(it bridges it); use the curvature at the true contact point "
            "(equivalent_roughness)")
    r_wy = contact.wheel_transverse_radius
    inv_rwy = 0.0 if r_wy is None else 1.0 / r_wy
    B = np.full_like(A, 0.5 * (inv_rwy + 1.0 / contact.rail_crown_radius))
    return A, B


def _ratio_and_slope(s: FloatArray) -> tuple[FloatArray, FloatArray]:
    """``ln(B/A)`` as a function of ``s = ln(1 - e²)``, and its derivative (both vectorised).

    With ``m = e²``, ``K' = (K - D)/(2(1-m))`` and ``D' = (K - 2D + mD)/(2m(1-m))``
    (``D = (K - E)/m``); ``D'`` cancels for small ``m`` and is replaced by its limit
    ``3π/32`` below ``SMALL_M``; the derivative only steers Newton, the root is exact.
    """
    from scipy.special import ellipkm1, elliprd

    km = np.exp(s)  # 1 - m, accurate down to tiny values (m itself rounds to 1)
    m = -np.expm1(s)
    K = ellipkm1(km)
    D = elliprd(0.0, km, 1.0) / 3.0
    num = K - D
    f = np.log(num / (km * D))
    dK = num / (2.0 * km)
    small = m < SMALL_M
    dD = np.where(small, 3.0 * math.pi / 32.0,
                  (K - 2.0 * D + m * D) / (2.0 * np.where(small, 1.0, m) * km))
    df_dm = (dK - dD) / num + 1.0 / km - dD / D
    return f, -km * df_dm


def _eccentricity_sq(ratio: FloatArray) -> tuple[FloatArray, FloatArray]:
    """``e²`` and ``1 - e²`` of the Hertz ellipse for curvature ratios ``B/A >= 1``.

    Safeguarded Newton in ``s = ln(1 - e²)`` on ``ln(B/A)(s) = ln ratio``,
    which is decreasing in ``s``; started at Hertz's estimate
    ``b/a ≈ (A/B)^{2/3}``, i.e. ``s ≈ -(4/3) ln(B/A)`` (exact to 0.1 % for
    ``B/A < 2``), with bisection whenever a step leaves the bracket.
    """
    log_ratio = np.log(ratio)
    m = np.zeros_like(ratio)
    km = np.ones_like(ratio)
    need = log_ratio > 0.0
    if not np.any(need):
        return m, km
    target = log_ratio[need]
    hi = np.zeros_like(target)  # f(0) = -target < 0
    lo = -2.0 * target - 2.0  # past the root: ln(B/A) ≈ -s - ln(ln(4/k') - 1) as e -> 1
    s = -4.0 / 3.0 * target
    for _ in range(MAX_NEWTON_ITERATIONS):
        f, df = _ratio_and_slope(s)
        g = f - target
        lo = np.where(g > 0.0, s, lo)
        hi = np.where(g > 0.0, hi, s)
        with np.errstate(divide="ignore", invalid="ignore"):
            step = np.where(df < 0.0, g / df, np.inf)
        done = np.abs(step) <= RATIO_ROOT_RTOL * np.abs(s) + RATIO_ROOT_ATOL
        new = s - step
        bad = ~done & ~((new >= lo) & (new <= hi))
        s = np.where(bad, 0.5 * (lo + hi), new)
        if np.all(done):
            break
    else:
        i = int(np.flatnonzero(~done)[0])
        raise ParameterError(f"cannot solve the Hertz eccentricity for B/A = {ratio[need][i]:.6g}")
    m[need] = -np.expm1(s)
    km[need] = np.exp(s)
    return m, km


def _ellipse_terms(contact: Contact, wheel_radius: float, rail_curvature: ArrayLike
                   ) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, NDArray[np.bool_]]:
    """``A_min``, ``1 - e²``, ``K(e)``, ``(K-E)/e²`` and the mask ``A > B`` (swapped)."""
    from scipy.special import ellipkm1, elliprd

    A, B = _curvatures(contact, wheel_radius, rail_curvature)
    swapped = A > B
    a_min = np.minimum(A, B)
    _, km = _eccentricity_sq(np.maximum(A, B) / a_min)
    K = np.asarray(ellipkm1(km), dtype=float)
    D = np.asarray(elliprd(0.0, km, 1.0), dtype=float) / 3.0
    return np.asarray(a_min, dtype=float), km, K, D, swapped


def hertz_constant(contact: Contact, wheel_radius: float,
                   rail_curvature: ArrayLike = 0.0) -> FloatArray:
    """Hertz constant ``C_H`` [N/m^1.5] of ``Q = C_H δ^{3/2}`` (physics.md §9, seed paper eq. 2.3).

    Parameters
    ----------
    contact : Contact
        Material and transverse curvatures (``E``, ``nu``, ``rail_crown_radius``,
        ``wheel_transverse_radius``), or an explicit ``C_H`` that overrides them.
    wheel_radius : float
        Wheel rolling radius ``R`` [m].
    rail_curvature : array_like, optional
        Longitudinal curvature ``κ_r`` [1/m] of the rail surface at the contact
        point, hill > 0, valley < 0 (0: straight rail).

    Returns
    -------
    ndarray
        ``C_H`` with the shape of ``rail_curvature`` (0-d for a scalar);
        ``contact.C_H`` broadcast when it is given.

    Raises
    ------
    ParameterError
        ``wheel_radius`` not > 0, a non-finite curvature, or
        ``1/R + κ_r <= 0`` (a valley the wheel cannot touch at its bottom).
    """
    kappa = np.asarray(rail_curvature, dtype=float)
    if contact.C_H is not None:
        check_range("wheel_radius", wheel_radius, "m", gt=0.0)
        return np.full(kappa.shape, float(contact.C_H))
    # Solve once per distinct curvature (a smooth rail has one).
    values, inverse = np.unique(kappa, return_inverse=True)
    a_min, _, K, D, _ = _ellipse_terms(contact, wheel_radius, values)
    e_star = contact_modulus(contact)
    c_h = 2.0 * math.pi * e_star / (3.0 * K**1.5) * np.sqrt(D / a_min)
    return np.asarray(c_h[inverse].reshape(kappa.shape))


def contact_ellipse(contact: Contact, wheel_radius: float, load: ArrayLike,
                    rail_curvature: ArrayLike = 0.0) -> ContactEllipse:
    """Semi-axes of the Hertz contact ellipse under ``load`` (physics.md §9).

    ``a_major = [3 Q (K - E) / (2π E* A e²)]^{1/3}`` along the direction of the
    smaller relative curvature ``A`` and ``b_minor = a_major sqrt(1 - e²)``.

    Parameters
    ----------
    contact : Contact
        Material and curvatures (an explicit ``contact.C_H`` is not used here:
        the ellipse always follows from the curvatures).
    wheel_radius : float
        Wheel rolling radius ``R`` [m].
    load : array_like
        Normal contact force ``Q`` [N], > 0.
    rail_curvature : array_like, optional
        ``κ_r`` [1/m] at the contact point (hill > 0).

    Returns
    -------
    ContactEllipse
        ``a`` along the rail, ``b`` across it [m] (broadcast shapes).
    """
    q = np.asarray(load, dtype=float)
    if not np.all(np.isfinite(q) & (q > 0.0)):
        bad = q[~(np.isfinite(q) & (q > 0.0))].ravel()[0]
        raise ParameterError(f"load must be > 0 N, got {bad!r}")
    a_min, km, _, D, swapped = _ellipse_terms(contact, wheel_radius, rail_curvature)
    major = np.cbrt(3.0 * q * D / (2.0 * math.pi * contact_modulus(contact) * a_min))
    minor = major * np.sqrt(km)
    return ContactEllipse(a=np.where(swapped, minor, major), b=np.where(swapped, major, minor))


def linearised_contact_stiffness(c_h: ArrayLike, load: ArrayLike) -> FloatArray:
    """Contact stiffness ``k_H = dQ/dδ = 1.5 C_H^{2/3} Q0^{1/3}`` [N/m] at ``Q0`` (physics.md §4).

    Parameters
    ----------
    c_h : array_like
        Hertz constant [N/m^1.5], > 0.
    load : array_like
        Static load ``Q0`` [N], > 0.
    """
    c = np.asarray(c_h, dtype=float)
    q = np.asarray(load, dtype=float)
    for name, v, unit in (("c_h", c, "N/m^1.5"), ("load", q, "N")):
        good = np.isfinite(v) & (v > 0.0)
        if not np.all(good):
            raise ParameterError(f"{name} must be > 0 {unit}, got {v[~good].ravel()[0]!r}")
    return np.asarray(1.5 * np.cbrt(c * c) * np.cbrt(q))
