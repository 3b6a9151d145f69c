"""Plots of a moving-wheel simulation (seed paper Fig. 3.2a–c, 3.4, 3.6)."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from wheelrail.plot._common import new_axes, save_figure

if TYPE_CHECKING:
    from matplotlib.axes import Axes

    from wheelrail.solve import Simulation


def _window(sim: Simulation) -> tuple[np.ndarray, Any]:
    ds = sim.dataset
    sel = ds["in_analysis_window"].values.astype(bool)
    return sel, ds


def _mark_sleepers(ax: Axes, x: np.ndarray, d: float) -> None:
    for s in np.arange(np.ceil(x[0] / d), np.floor(x[-1] / d) + 1) * d:
        ax.axvline(s, color="0.6", lw=0.8, ls=":")


def plot_displacements(sim: Simulation, ax: Axes | None = None) -> Axes:
    """Wheel and rail displacement under the wheel over the analysed bays (Fig. 3.2a)."""
    ax = new_axes(ax, (7.0, 3.6))
    sel, ds = _window(sim)
    x = ds["position"].values[sel]
    ax.plot(x, ds["wheel_displacement"].values[sel] * 1e3, label="wheel $z_w$")
    ax.plot(x, ds["rail_displacement"].values[sel] * 1e3, label="rail $w$ under the wheel")
    if np.any(ds["equivalent_roughness"].values[sel] != 0.0):
        virt = ds["rail_displacement"].values[sel] + ds["equivalent_roughness"].values[sel]
        ax.plot(x, virt * 1e3, lw=0.8, label=r"rail head $w + \Delta r$")
    _mark_sleepers(ax, x, ds.attrs["sleeper_bay_m"])
    ax.invert_yaxis()
    ax.set_xlabel("wheel position x [m] (dotted: sleepers)")
    ax.set_ylabel("displacement, down + [mm]")
    ax.set_title(f"V = {sim.summary['speed_m_s']:g} m/s")
    ax.legend(loc="best", fontsize="small")
    return ax


def plot_contact_force(sim: Simulation, ax: Axes | None = None) -> Axes:
    """Contact force over the analysed bays with the sleepers marked (Fig. 3.2b)."""
    ax = new_axes(ax, (7.0, 3.6))
    sel, ds = _window(sim)
    x = ds["position"].values[sel]
    ax.plot(x, ds["contact_force"].values[sel] / 1e3, color="C3")
    ax.axhline(ds.attrs["static_load_n"] / 1e3, color="0.3", lw=0.8, ls="--", label="$Q_0$")
    _mark_sleepers(ax, x, ds.attrs["sleeper_bay_m"])
    ax.set_xlabel("wheel position x [m] (dotted: sleepers)")
    ax.set_ylabel("contact force Q [kN]")
    ax.set_title(f"V = {sim.summary['speed_m_s']:g} m/s, effective force "
                 f"{sim.summary['effective_force_n']:.0f} N")
    ax.legend(loc="best", fontsize="small")
    return ax


def plot_spectrum(sim: Simulation, ax: Axes | None = None) -> Axes:
    """Amplitude spectrum of Q over one period (Fig. 3.2c)."""
    ax = new_axes(ax, (7.0, 3.6))
    h = sim.summary["harmonics"]
    f = np.array([e["frequency_hz"] for e in h])
    a = np.array([e["amplitude_n"] for e in h])
    ax.vlines(f, 0.0, a / 1e3, color="C0")
    ax.plot(f, a / 1e3, "o", ms=3, color="C0")
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("amplitude of Q [kN]")
    period = sim.summary["period_s"]
    tag = f"one period {period * 1e3:.2f} ms" if period else "analysed window"
    ax.set_title(f"V = {sim.summary['speed_m_s']:g} m/s, spectrum over {tag}")
    return ax


def plot_simulation(sim: Simulation, out_dir: str | Path) -> list[Path]:
    """Write ``displacements.png``, ``contact_force.png`` and ``spectrum.png`` to ``out_dir``."""
    out = Path(out_dir)
    return [save_figure(fn(sim), out / f"{name}.png")
            for name, fn in (("displacements", plot_displacements),
                             ("contact_force", plot_contact_force), ("spectrum", plot_spectrum))]
