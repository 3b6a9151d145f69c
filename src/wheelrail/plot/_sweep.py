"""Plots of sweeps: effective force against speed (seed paper Fig. 3.3) and
contact force against corrugation amplitude (Fig. 3.7).

Functions take the Dataset of :func:`wheelrail.analysis.run_sweep` and an
optional ``ax``; they return the axes. matplotlib is imported lazily.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from wheelrail.errors import ParameterError
from wheelrail.plot._common import new_axes

if TYPE_CHECKING:
    import xarray as xr
    from matplotlib.axes import Axes


def _groups(ds: xr.Dataset, by: tuple[str, ...]) -> list[tuple[tuple[float, ...], np.ndarray]]:
    """Indices of the cases sharing the values of ``by`` (NaN equal to NaN)."""
    cols = [np.asarray(ds[name].values, dtype=float) for name in by]
    keys: dict[tuple[float, ...], list[int]] = {}
    for i in range(ds.sizes["case"]):
        k = tuple(-math.inf if math.isnan(c[i]) else float(c[i]) for c in cols)
        keys.setdefault(k, []).append(i)
    return [(tuple(math.nan if v == -math.inf else v for v in k), np.array(idx))
            for k, idx in sorted(keys.items())]


def _corrugation_label(wavelength: float, amplitude: float) -> str:
    if math.isnan(wavelength) or amplitude == 0:
        return "smooth rail"
    return f"{wavelength * 1e3:g} mm / {amplitude * 1e6:g} µm"


def plot_effective_force_vs_speed(ds: xr.Dataset, ax: Axes | None = None, *,
                                  mark_maxima: bool = True, min_prominence_n: float = 0.0,
                                  ) -> Axes:
    """Effective contact force against speed, local maxima marked (seed paper Fig. 3.3).

    One line per corrugation (wavelength, amplitude) in the sweep.

    Parameters
    ----------
    ds : xarray.Dataset
        A sweep (``speed_m_s``, ``effective_force_n`` over ``case``).
    ax : matplotlib Axes, optional
    mark_maxima : bool
        Mark and label the local maxima found by
        :func:`wheelrail.analysis.find_local_maxima`.
    min_prominence_n : float
        Only mark maxima at least this prominent [N].
    """
    from wheelrail.analysis._sweep import find_local_maxima

    ax = new_axes(ax, (7.0, 4.2))
    groups = _groups(ds, ("wavelength_m", "amplitude_m"))
    for (wavelength, amplitude), idx in groups:
        v = ds["speed_m_s"].values[idx]
        q = ds["effective_force_n"].values[idx]
        order = np.argsort(v)
        line, = ax.plot(v[order], q[order] / 1e3, marker=".", ms=3,
                        label=_corrugation_label(wavelength, amplitude))
        if mark_maxima:
            for m in find_local_maxima(v, q, min_prominence=min_prominence_n):
                ax.plot(m.x, m.y / 1e3, "v", color=line.get_color(), ms=7)
                ax.annotate(f"{m.x:.1f} m/s", (m.x, m.y / 1e3), textcoords="offset points",
                            xytext=(0, 8), ha="center", fontsize=8)
    ax.set_xlabel("speed V [m/s]")
    ax.set_ylabel("effective contact force [kN]")
    ax.set_title("Effective contact force against speed")
    ax.grid(True, alpha=0.3)
    if len(groups) > 1:
        ax.legend(fontsize=8)
    return ax


def plot_force_vs_amplitude(ds: xr.Dataset, ax: Axes | None = None, *,
                            speed_m_s: float | None = None, mark_loss: bool = True) -> Axes:
    """Max, min and effective contact force against corrugation amplitude (Fig. 3.7).

    Parameters
    ----------
    ds : xarray.Dataset
        A sweep over ``amplitude_m`` at one wavelength.
    ax : matplotlib Axes, optional
    speed_m_s : float, optional
        The speed to plot; required if the sweep has several.
    mark_loss : bool
        Mark the onset of contact loss
        (:func:`wheelrail.analysis.contact_loss_onset`).
    """
    from wheelrail.analysis._sweep import contact_loss_onset

    speeds = np.unique(ds["speed_m_s"].values)
    if speed_m_s is None:
        if speeds.size != 1:
            raise ParameterError(
                f"the sweep has {speeds.size} speeds ({', '.join(f'{s:g}' for s in speeds[:5])}"
                f"{', ...' if speeds.size > 5 else ''} m/s); choose one with speed_m_s")
        speed_m_s = float(speeds[0])
    sel = np.flatnonzero(np.isclose(ds["speed_m_s"].values, speed_m_s, rtol=1e-12, atol=0))
    if sel.size == 0:
        raise ParameterError(f"speed_m_s = {speed_m_s:g} m/s is not in the sweep")
    a = ds["amplitude_m"].values[sel]
    order = np.argsort(a)
    a = a[order]
    pick = {name: ds[name].values[sel][order] for name in
            ("max_force_n", "min_force_n", "effective_force_n", "contact_loss_fraction")}
    ax = new_axes(ax, (7.0, 4.2))
    ax.plot(a * 1e6, pick["max_force_n"] / 1e3, "o-", ms=3, label="maximum")
    ax.plot(a * 1e6, pick["effective_force_n"] / 1e3, "s-", ms=3, label="effective (RMS of Q−Q0)")
    ax.plot(a * 1e6, pick["min_force_n"] / 1e3, "^-", ms=3, label="minimum")
    if mark_loss:
        onset = contact_loss_onset(a, pick["min_force_n"], pick["contact_loss_fraction"])
        if onset is not None:
            ax.axvline(onset * 1e6, color="k", ls="--", lw=0.8)
            ax.annotate(f"contact loss from {onset * 1e6:.1f} µm", (onset * 1e6, 0),
                        textcoords="offset points", xytext=(4, 6), fontsize=8)
    wavelengths = np.unique(ds["wavelength_m"].values[sel])
    wl = f", λ = {wavelengths[0] * 1e3:g} mm" if wavelengths.size == 1 and \
        np.isfinite(wavelengths[0]) else ""
    ax.set_xlabel("corrugation amplitude [µm]")
    ax.set_ylabel("contact force [kN]")
    ax.set_title(f"Contact force against corrugation amplitude (V = {speed_m_s:g} m/s{wl})")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    return ax


def plot_spectrum_ratio(frequency_hz: np.ndarray, ratio: np.ndarray, ax: Axes | None = None,
                        *, marks_hz: Sequence[float] = (), title: str = "") -> Axes:
    """Ratio of two amplitude spectra line by line (seed paper Fig. 3.5).

    Parameters
    ----------
    frequency_hz, ratio : array_like
        Line frequencies [Hz] and amplitude ratios (e.g. with / without the
        wheel-radius filter).
    ax : matplotlib Axes, optional
    marks_hz : sequence of float
        Frequencies to mark with vertical lines (e.g. the carrier harmonics).
    title : str
    """
    ax = new_axes(ax, (7.0, 4.2))
    ax.semilogy(frequency_hz, ratio, "o", ms=3, color="C0")
    ax.axhline(1.0, color="0.4", lw=0.8)
    for f in marks_hz:
        ax.axvline(f, color="C3", lw=0.8, ls="--")
    ax.set_xlabel("frequency [Hz] (dashed: carrier harmonics)")
    ax.set_ylabel("amplitude ratio [-]")
    ax.set_title(title or "Ratio of contact-force spectra")
    ax.grid(True, which="both", alpha=0.3)
    return ax
