"""Resonances, anti-resonances and crossings of frequency-response curves.

Peaks are located on the grid (``scipy.signal.find_peaks`` on ``ln|a|`` with a
prominence threshold, so that small ripples are not reported) and refined
below the grid spacing with a three-point parabola:

* resonance: parabola through ``1/|a|²``. Near a single mode
  ``a ≈ c/(f0 − f + iγ)`` this is exactly ``((f − f0)² + γ²)/|c|²``, so the
  vertex is exact even for an undamped (infinite) peak, such as the
  mid-span pinned-pinned peak of ``timo_v`` / ``euler_v`` (physics.md §3.5);
* anti-resonance: parabola through ``|a|²`` (``a ≈ c (f − f0) + iγ``);
* crossing ``|a| = |b|``: linear interpolation of ``ln|a| − ln|b|``.

Non-finite magnitudes (an undamped peak hit exactly) count as infinitely high.
"""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from wheelrail.errors import ParameterError

DEFAULT_PROMINENCE = 0.05
"""Default minimum prominence of a peak of ``ln|a|`` (≈ 5 %): ignores round-off
and finite-track ripple far below a physical resonance."""


class Extremum(NamedTuple):
    """A resonance or anti-resonance: refined frequency [Hz] and ``|a|`` there."""

    frequency_hz: float
    magnitude: float


class Crossing(NamedTuple):
    """A crossing ``|a| = |b|``: frequency [Hz], common magnitude, and whether
    ``|a| > |b|`` just below the crossing."""

    frequency_hz: float
    magnitude: float
    a_above_below: bool


def _prepare(frequencies_hz: ArrayLike, values: ArrayLike,
             band: tuple[float, float] | None) -> tuple[NDArray, NDArray]:
    f = np.asarray(frequencies_hz, dtype=float)
    mag = np.abs(np.asarray(values))
    if f.ndim != 1 or mag.shape != f.shape:
        raise ParameterError(
            f"frequencies and values must be 1-D of the same length, got {f.shape} and "
            f"{mag.shape}")
    if f.size > 1 and not np.all(np.diff(f) > 0):
        raise ParameterError("frequencies must be strictly increasing")
    if band is not None:
        lo, hi = float(band[0]), float(band[1])
        if not lo < hi:
            raise ParameterError(f"band must be (low, high) with low < high, got {band!r}")
        keep = (f >= lo) & (f <= hi)
        f, mag = f[keep], mag[keep]
    return f, mag


def _vertex(f: NDArray, y: NDArray, i: int) -> float:
    """Abscissa of the parabola's vertex through points i−1, i, i+1 (clipped to them)."""
    f0, f1, f2 = f[i - 1], f[i], f[i + 1]
    y0, y1, y2 = y[i - 1], y[i], y[i + 1]
    num = (f1 - f0) ** 2 * (y1 - y2) - (f1 - f2) ** 2 * (y1 - y0)
    den = (f1 - f0) * (y1 - y2) - (f1 - f2) * (y1 - y0)
    if den == 0.0 or not np.isfinite(num / den):
        return float(f1)
    return float(np.clip(f1 - 0.5 * num / den, f0, f2))


def _peaks(f: NDArray, logmag: NDArray, prominence: float) -> NDArray:
    from scipy.signal import find_peaks

    finite = logmag[np.isfinite(logmag)]
    if finite.size == 0:
        return np.array([], dtype=int)
    # +inf (an undamped peak hit exactly): far above everything; -inf or nan: bottom.
    y = np.where(np.isfinite(logmag), logmag,
                 np.where(logmag > 0, finite.max() + 50.0, finite.min()))
    idx, _ = find_peaks(y, prominence=prominence)
    return idx


def find_resonances(frequencies_hz: ArrayLike, values: ArrayLike,
                    band: tuple[float, float] | None = None, *,
                    prominence: float = DEFAULT_PROMINENCE) -> list[Extremum]:
    """Local maxima of ``|values|`` within ``band`` [Hz], refined below the grid.

    Parameters
    ----------
    frequencies_hz : array_like
        Strictly increasing frequencies [Hz].
    values : array_like
        Complex (or real) response on that grid.
    band : (float, float), optional
        Search only in ``low ≤ f ≤ high`` [Hz]; peaks at the band edges are not
        reported.
    prominence : float
        Minimum prominence of the peak of ``ln|values|``.

    Returns
    -------
    list of Extremum
        In increasing frequency; ``magnitude`` is ``|values|`` at the nearest
        grid point (``inf`` for an undamped peak).
    """
    f, mag = _prepare(frequencies_hz, values, band)
    with np.errstate(divide="ignore", invalid="ignore"):
        logmag = np.log(mag)
        inv2 = 1.0 / mag**2
    inv2 = np.where(np.isfinite(inv2), inv2, 0.0)
    return [Extremum(_vertex(f, inv2, int(i)), float(mag[i]))
            for i in _peaks(f, logmag, prominence)]


def find_antiresonances(frequencies_hz: ArrayLike, values: ArrayLike,
                        band: tuple[float, float] | None = None, *,
                        prominence: float = DEFAULT_PROMINENCE) -> list[Extremum]:
    """Local minima of ``|values|`` within ``band`` [Hz], refined below the grid.

    Same arguments as :func:`find_resonances`; the refinement fits ``|values|²``.
    """
    f, mag = _prepare(frequencies_hz, values, band)
    with np.errstate(divide="ignore"):
        neg_log = -np.log(mag)
    sq = np.where(np.isfinite(mag), mag**2, np.inf)
    return [Extremum(_vertex(f, sq, int(i)), float(mag[i]))
            for i in _peaks(f, neg_log, prominence)]


def find_crossings(frequencies_hz: ArrayLike, a: ArrayLike, b: ArrayLike,
                   band: tuple[float, float] | None = None) -> list[Crossing]:
    """Frequencies where ``|a| = |b|`` within ``band`` [Hz].

    A crossing is a sign change of ``ln|a| − ln|b|`` between two grid points;
    its frequency is the zero of the interpolant linear in ``ln f`` (exact for
    two power laws, e.g. the wheel's ``f⁻²`` against a flat receptance), its
    magnitude ``|a|`` interpolated the same way. Returns a list of
    :class:`Crossing` in increasing frequency.
    """
    f, ma = _prepare(frequencies_hz, a, band)
    _, mb = _prepare(frequencies_hz, b, band)
    with np.errstate(divide="ignore", invalid="ignore"):
        la, g = np.log(ma), np.log(ma) - np.log(mb)
    out: list[Crossing] = []
    for i in np.flatnonzero(np.isfinite(g[:-1]) & np.isfinite(g[1:]) &
                            (np.sign(g[:-1]) * np.sign(g[1:]) < 0)):
        t = g[i] / (g[i] - g[i + 1])
        lf = np.log(f[i]) + t * (np.log(f[i + 1]) - np.log(f[i])) if f[i] > 0 else None
        out.append(Crossing(float(np.exp(lf)) if lf is not None else
                            float(f[i] + t * (f[i + 1] - f[i])),
                            float(np.exp(la[i] + t * (la[i + 1] - la[i]))),
                            bool(g[i] > 0)))
    return out


def frequency_response_features(ds: Any, *, prominence: float = DEFAULT_PROMINENCE
                                ) -> dict[str, Any]:
    """Resonances, anti-resonances and crossings of a frequency-response Dataset.

    Takes the result of :func:`wheelrail.track.frequency_response` and, per
    contact position, finds the resonances and anti-resonances of the rail
    receptance and of ``|Q/r|``, and the crossings wheel/rail receptance,
    contact/rail receptance and wheel/rail displacement (seed paper §3,
    physics.md §10 #1–#13). Returns a JSON-ready dict.
    """
    f = ds["frequency"].values
    features: list[dict[str, Any]] = []

    def add(kind: str, quantity: str, units: str, pos: int,
            found: list[Extremum] | list[Crossing], **extra: str) -> None:
        for item in found:
            entry: dict[str, Any] = {
                "kind": kind, "quantity": quantity, **extra,
                "position": str(ds["label"].values[pos]), "x_m": float(ds["x"].values[pos]),
                "frequency_hz": round(item.frequency_hz, 3),
                "magnitude": item.magnitude, "units": units,
            }
            if isinstance(item, Crossing):
                entry["first_above_below"] = item.a_above_below
            features.append(entry)

    for pos in range(ds.sizes["position"]):
        rail = ds["rail_receptance"].values[:, pos]
        force = ds["force_per_roughness"].values[:, pos]
        add("resonance", "rail_receptance", "m/N", pos,
            find_resonances(f, rail, prominence=prominence))
        add("anti-resonance", "rail_receptance", "m/N", pos,
            find_antiresonances(f, rail, prominence=prominence))
        add("resonance", "force_per_roughness", "N/m", pos,
            find_resonances(f, force, prominence=prominence))
        add("anti-resonance", "force_per_roughness", "N/m", pos,
            find_antiresonances(f, force, prominence=prominence))
        add("crossing", "wheel_receptance|rail_receptance", "m/N", pos,
            find_crossings(f, ds["wheel_receptance"].values, rail))
        add("crossing", "contact_receptance|rail_receptance", "m/N", pos,
            find_crossings(f, ds["contact_receptance"].values, rail))
        add("crossing", "wheel_per_roughness|rail_per_roughness", "m/m", pos,
            find_crossings(f, ds["wheel_per_roughness"].values[:, pos],
                           ds["rail_per_roughness"].values[:, pos]))
    return {"model": ds.attrs.get("model"), "method": ds.attrs.get("method"),
            "n_bays": ds.attrs.get("n_bays"), "prominence": prominence,
            "features": features}
