"""Wheel-radius geometric filter: the equivalent roughness (physics.md §8, seed paper eq. 2.4).

A rigid wheel of radius ``R`` with its centre at ``x_w`` rests on the profile
``r(x)`` (depression positive) at the point ``ξ*`` that minimises

    φ(ξ) = r(ξ) + R - sqrt(R² - (x_w - ξ)²),

and the equivalent roughness is ``Δr(x_w) = φ(ξ*)`` (physics.md §8 writes the
same as ``R - max_ξ[-r(ξ) + sqrt(R² - (x_w-ξ)²)]``). The circle term is
evaluated as ``d²/(R + sqrt(R² - d²))`` to avoid cancellation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from wheelrail.contact._roughness import RoughnessProfile
from wheelrail.errors import ParameterError, check_range

FloatArray = NDArray[np.float64]

GRID_CELLS_PER_FEATURE = 4
"""Search-grid cells per :attr:`RoughnessProfile.feature_length` (at least): a cubic-spline
piece holds about one local minimum of φ (φ'' is nearly linear on it)."""
GRID_CELLS_PER_HALF_WINDOW = 8
"""Search-grid cells per half search window ``R max|r'| / sqrt(1 + max r'^2)`` (at least)."""
WINDOW_MARGIN_CELLS = 2
"""Grid cells added on each side of the window (the bound on the shift is exact)."""
MAX_NEWTON_ITERATIONS = 60
"""Safeguarded Newton iterations (bisection fallback halves the bracket each time)."""
CHUNK_ELEMENTS = 2_000_000
"""Candidate evaluations per vectorised chunk (bounds the memory to ~16 MB per array)."""


@dataclass(frozen=True)
class EquivalentRoughness:
    """Wheel/rail contact geometry along the wheel-centre positions (physics.md §8).

    Attributes
    ----------
    x_wheel : ndarray
        Wheel-centre positions ``x_w`` [m].
    delta_r : ndarray
        Equivalent roughness ``Δr(x_w)`` [m] (depression positive), the
        relative wheel/rail displacement of seed paper eq. 2.3–2.4.
    contact_shift : ndarray
        ``Δx = x_w - ξ*`` [m] (positive: contact behind the wheel centre).
    contact_angle : ndarray
        ``ε`` [rad] with ``sin ε = Δx / R``.
    contact_point : ndarray
        ``ξ*`` [m], where the wheel touches the rail.
    rail_curvature : ndarray
        ``κ_r`` [1/m], longitudinal curvature of the rail surface at ``ξ*``
        (hill/crest > 0, valley < 0), see :func:`rail_surface_curvature`.
    """

    x_wheel: FloatArray
    delta_r: FloatArray
    contact_shift: FloatArray
    contact_angle: FloatArray
    contact_point: FloatArray
    rail_curvature: FloatArray


def rail_surface_curvature(profile: RoughnessProfile, x: ArrayLike) -> FloatArray:
    """Longitudinal curvature ``κ_r`` [1/m] of the rail surface at ``x``, convex (hill) > 0.

    The surface height is ``-r(x)`` (physics.md §1), so a convex crest (hill,
    minimum of ``r``) has ``r'' > 0`` and

        κ_r = r''(x) / (1 + r'(x)²)^{3/2}.

    Notes
    -----
    physics.md §9 prints ``κ_r = -r''/(1+r'²)^{3/2}``; with roughness
    positive for a depression that expression is negative on a hill, which
    contradicts the same section's "hill > 0" and would make the Hertz
    constant higher on hills, against the seed paper (Fig. 2.2c). The sign
    used here is the one consistent with both.
    """
    s = profile.slope(x)
    return profile.curvature(x) / (1.0 + s * s) ** 1.5


def _circle_drop(d: FloatArray, radius: float) -> FloatArray:
    """``R - sqrt(R² - d²)`` without cancellation [m]."""
    return d * d / (radius + np.sqrt(radius * radius - d * d))


def _search_window(profile: RoughnessProfile, radius: float,
                   grid_step: float | None) -> tuple[float, float]:
    """Half-width of the search window and the grid step [m]."""
    s = profile.max_slope
    shift_bound = radius * s / math.sqrt(1.0 + s * s)  # |Δx| = R|sin ε|, tan ε = r'(ξ*)
    if shift_bound == 0.0:
        return 0.0, 0.0
    if grid_step is None:
        h = min(profile.feature_length / GRID_CELLS_PER_FEATURE,
                shift_bound / GRID_CELLS_PER_HALF_WINDOW)
    else:
        h = check_range("grid_step", grid_step, "m", gt=0.0)
    half = min(shift_bound + WINDOW_MARGIN_CELLS * h, radius * (1.0 - 1e-9))
    return half, h


def equivalent_roughness(profile: RoughnessProfile, radius: float, x_wheel: ArrayLike, *,
                         grid_step: float | None = None) -> EquivalentRoughness:
    """Equivalent roughness of a rigid wheel of radius ``R`` on ``profile`` (seed paper eq. 2.4).

    Parameters
    ----------
    profile : RoughnessProfile
        The rail roughness ``r(x)`` [m], depression positive.
    radius : float
        Wheel rolling radius ``R`` [m].
    x_wheel : array_like
        Wheel-centre positions ``x_w`` [m] (any shape; the outputs have the same shape).
    grid_step : float, optional
        Step [m] of the global search grid; default
        ``min(feature_length/4, R max|r'|/8)``.

    Returns
    -------
    EquivalentRoughness
        ``Δr``, ``Δx``, ``ε``, ``ξ*`` and ``κ_r`` at every ``x_w``.

    Raises
    ------
    ParameterError
        ``radius`` not > 0, or a non-finite ``x_wheel``.
    InputDataError
        A wheel position outside a measured profile's extent.

    Notes
    -----
    1. Global search (physics.md §8): at the optimum ``tan ε = r'(ξ*)`` and
       ``Δx = R sin ε``, so ``|Δx| <= R max|r'| / sqrt(1 + max r'²)``. The
       minimum of ``φ`` is taken over a uniform grid of ``ξ`` covering this
       window (plus two cells); this picks the right one of several local
       minima, i.e. it handles a wheel bridging a short valley (touching its
       two shoulders, not its bottom). The two lowest local minima on the
       grid are both refined and the lower kept, so the choice stays right
       where the wheel passes from one shoulder to the other.
    2. Refinement: Newton on ``φ'(ξ) = r'(ξ) - (x_w-ξ)/sqrt(R²-(x_w-ξ)²) = 0``
       (the stationarity condition of physics.md §8), started at the best grid
       node and kept inside the grid cells around it, where ``φ'`` changes
       sign; a step that leaves the bracket, or meets ``φ'' <= 0``, is replaced
       by bisection.
    3. For a profile of finite extent the contact point is restricted to the
       extent: within ``R max|r'|`` of its ends the wheel is taken to rest on
       the known part only.

    Everything is vectorised over ``x_wheel`` (chunks of at most
    ``CHUNK_ELEMENTS`` candidate evaluations).
    """
    R = check_range("radius", radius, "m", gt=0.0)
    xw_in = np.asarray(x_wheel, dtype=float)
    shape = xw_in.shape
    xw = xw_in.ravel()
    if xw.size and not np.all(np.isfinite(xw)):
        bad = xw[~np.isfinite(xw)][0]
        raise ParameterError(f"x_wheel must be finite m, got {bad!r}")
    if xw.size:
        profile.require_coverage(float(xw.min()), float(xw.max()))
    half, h = _search_window(profile, R, grid_step)
    if half == 0.0 or xw.size == 0:
        xi = xw.copy()
    else:
        xi = np.empty_like(xw)
        n_half = math.ceil(half / h)
        offsets = np.linspace(-n_half * h, n_half * h, 2 * n_half + 1)
        chunk = max(1, CHUNK_ELEMENTS // offsets.size)
        for start in range(0, xw.size, chunk):
            sl = slice(start, start + chunk)
            xi[sl] = _contact_points(profile, R, xw[sl], offsets)
    d = xw - xi
    delta_r = profile.r(xi) + _circle_drop(d, R)
    return EquivalentRoughness(
        x_wheel=xw.reshape(shape),
        delta_r=delta_r.reshape(shape),
        contact_shift=d.reshape(shape),
        contact_angle=np.arcsin(d / R).reshape(shape),
        contact_point=xi.reshape(shape),
        rail_curvature=rail_surface_curvature(profile, xi).reshape(shape),
    )


def _phi(profile: RoughnessProfile, R: float, xw: FloatArray, xi: FloatArray) -> FloatArray:
    """``φ(ξ) = r(ξ) + R - sqrt(R² - (x_w - ξ)²)`` [m]."""
    return profile.r(xi) + _circle_drop(xw - xi, R)


def _newton(profile: RoughnessProfile, R: float, xw: FloatArray, z: FloatArray,
            lo: FloatArray, hi: FloatArray) -> FloatArray:
    """Root of ``φ'`` in ``[lo, hi]`` (``φ'(lo) <= 0 <= φ'(hi)``), started at ``z``.

    Newton on ``φ' = r' - d/sqrt(R² - d²)`` (``d = x_w - ξ``) with
    ``φ'' = r'' + R²/(R² - d²)^{3/2}``; a step that leaves the bracket (or
    meets ``φ'' <= 0``) is replaced by bisection, and the bracket shrinks with
    the sign of ``φ'``. Vectorised; converged entries drop out.
    """
    z, lo, hi = z.copy(), lo.copy(), hi.copy()
    tol = 4.0 * np.finfo(float).eps * (np.abs(z) + (hi - lo))
    active = np.arange(z.size)
    for _ in range(MAX_NEWTON_ITERATIONS):
        zi, xa = z[active], xw[active]
        d = xa - zi
        g = profile.slope(zi) - d / np.sqrt(R * R - d * d)
        gp = profile.curvature(zi) + R * R / (R * R - d * d) ** 1.5
        neg = g < 0.0
        la = np.where(neg, zi, lo[active])
        ha = np.where(neg, hi[active], zi)
        lo[active], hi[active] = la, ha
        with np.errstate(divide="ignore", invalid="ignore"):
            step = np.where(gp > 0.0, g / gp, np.inf)
        done = np.abs(step) <= tol[active]
        new = zi - step
        outside = ~done & ~((new >= la) & (new <= ha))
        z[active] = np.where(outside, 0.5 * (la + ha), new)
        active = active[~done]
        if active.size == 0:
            break
    return z


def _contact_points(profile: RoughnessProfile, R: float, xw: FloatArray,
                    offsets: FloatArray) -> FloatArray:
    """Contact points ``ξ*`` for a chunk of wheel positions (grid search + safeguarded Newton).

    The two lowest local minima of ``φ`` on the grid are refined and the lower
    one kept: where a bridging wheel passes from one shoulder to the other the
    two minima are nearly equal, and the grid alone could pick the wrong one.
    """
    lo_ext, hi_ext = profile.extent
    cand = np.clip(xw[:, None] + offsets[None, :], lo_ext, hi_ext)
    phi = _phi(profile, R, xw[:, None], cand)
    local = np.ones(phi.shape, dtype=bool)
    local[:, 1:] &= phi[:, 1:] <= phi[:, :-1]
    local[:, :-1] &= phi[:, :-1] <= phi[:, 1:]
    masked = np.where(local, phi, np.inf)
    rows = np.arange(xw.size)
    two = np.argpartition(masked, 1, axis=1)[:, :2]
    j1 = np.where(masked[rows, two[:, 0]] <= masked[rows, two[:, 1]], two[:, 0], two[:, 1])
    j2 = np.where(j1 == two[:, 0], two[:, 1], two[:, 0])
    j2 = np.where(np.isfinite(masked[rows, j2]), j2, j1)
    j = np.concatenate([j1, j2])
    r2 = np.concatenate([rows, rows])
    x2 = np.concatenate([xw, xw])
    last = offsets.size - 1
    xi_grid = cand[r2, j]
    a = cand[r2, np.maximum(j - 1, 0)]
    b = cand[r2, np.minimum(j + 1, last)]

    def dphi(xi: FloatArray) -> FloatArray:
        d = x2 - xi
        return profile.slope(xi) - d / np.sqrt(R * R - d * d)

    # A root of φ' (from - to +) lies in [a, b] unless the minimum sits on the
    # edge of the profile's extent (then the grid node is the answer).
    ok = (dphi(a) <= 0.0) & (dphi(b) >= 0.0) & (b > a)
    xi = xi_grid.copy()
    idx = np.flatnonzero(ok)
    if idx.size:
        xi[idx] = _newton(profile, R, x2[idx], xi_grid[idx], a[idx], b[idx])
    phi_new = _phi(profile, R, x2, xi)
    # Never worse than the grid node (guards against round-off at the optimum) ...
    better = phi_new <= phi[r2, j]
    xi = np.where(better, xi, xi_grid)
    phi_new = np.where(better, phi_new, phi[r2, j])
    # ... and the lower of the two refined minima.
    n = xw.size
    return np.where(phi_new[:n] <= phi_new[n:], xi[:n], xi[n:])
