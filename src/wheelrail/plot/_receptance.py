"""Plots of the frequency-domain results (seed paper Fig. 3.1a–c, model comparison).

Each function takes the Dataset of :func:`wheelrail.track.frequency_response`
(or :func:`wheelrail.track.model_comparison`) and an optional matplotlib
``ax``, draws log-log magnitudes and returns the axes.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from wheelrail.plot._common import new_axes

_STYLE = {"sleeper": "-", "midspan": "--"}


def _per_position(ax: Any, ds: Any, var: str, name: str, color: str | None = None) -> None:
    f = ds["frequency"].values
    for pos in range(ds.sizes["position"]):
        label = str(ds["label"].values[pos])
        ax.loglog(f, np.abs(ds[var].values[:, pos]), _STYLE.get(label, ":"), color=color,
                  label=f"{name}, {label}")


def _finish(ax: Any, ylabel: str, title: str) -> Any:
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize="small")
    return ax


def plot_receptances(ds: Any, ax: Any = None) -> Any:
    """Fig. 3.1a: |receptance| of the rail (each position), the wheel and the contact [m/N]."""
    ax = new_axes(ax, (7.0, 4.5))
    f = ds["frequency"].values
    _per_position(ax, ds, "rail_receptance", "rail", "C0")
    ax.loglog(f, np.abs(ds["wheel_receptance"].values), color="C1", label="wheel")
    ax.loglog(f, np.abs(ds["contact_receptance"].values), color="C2", label="contact")
    return _finish(ax, "receptance magnitude [m/N]",
                   f"Receptances ({ds.attrs.get('model', '')}, {ds.attrs.get('method', '')})")


def plot_displacement_ratios(ds: Any, ax: Any = None) -> Any:
    """Fig. 3.1b: wheel |z_w/r| and rail |w/r| displacement per unit roughness [m/m]."""
    ax = new_axes(ax, (7.0, 4.5))
    _per_position(ax, ds, "wheel_per_roughness", "wheel", "C1")
    _per_position(ax, ds, "rail_per_roughness", "rail", "C0")
    return _finish(ax, "displacement / roughness [m/m]", "Wheel and rail displacement")


def plot_force_ratio(ds: Any, ax: Any = None) -> Any:
    """Fig. 3.1c: contact force per unit roughness |Q/r| [N/m]."""
    ax = new_axes(ax, (7.0, 4.5))
    _per_position(ax, ds, "force_per_roughness", "contact force", "C3")
    return _finish(ax, "contact force / roughness [N/m]", "Contact force")


def plot_model_comparison(ds: Any, ax: Any = None) -> Any:
    """|rail point receptance| of the track models around the pinned-pinned resonance [m/N]."""
    ax = new_axes(ax, (7.0, 4.5))
    f = ds["frequency"].values
    for k, model in enumerate(ds["model"].values):
        ax.semilogy(f, np.abs(ds["rail_receptance"].values[k]), label=str(model))
    return _finish(ax, "receptance magnitude [m/N]",
                   f"Track models at x = {ds.attrs.get('x', float('nan')):g} m")
