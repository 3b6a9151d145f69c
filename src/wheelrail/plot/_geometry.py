"""Plots of the wheel-radius filter and the Hertz constant on a corrugation (paper Fig. 2.2b–c).

Both functions take the Dataset of :func:`wheelrail.contact.corrugation_geometry`
and an optional matplotlib ``ax``, and return the axes.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Literal

from wheelrail.plot._common import new_axes

if TYPE_CHECKING:
    import xarray as xr
    from matplotlib.axes import Axes


def plot_equivalent_roughness(ds: xr.Dataset, ax: Axes | None = None) -> Axes:
    """Roughness and equivalent roughness versus wheel position (seed paper Fig. 2.2b).

    Parameters
    ----------
    ds : xarray.Dataset
        Result of :func:`wheelrail.contact.corrugation_geometry`.
    ax : matplotlib Axes, optional
        Where to draw; a new figure if omitted.

    Returns
    -------
    matplotlib Axes
    """
    ax = new_axes(ax, (7.0, 4.0))
    x_mm = ds["x"].values * 1e3
    ax.plot(x_mm, ds["roughness"].values * 1e6, label="roughness r")
    ax.plot(x_mm, ds["equivalent_roughness"].values * 1e6, "--",
            label=f"equivalent roughness Δr (R = {ds.attrs['wheel_radius_m']:g} m)")
    ax.set_xlabel("wheel position x [mm]")
    ax.set_ylabel("roughness, depression positive [µm]")
    diff = (ds["roughness"] - ds["equivalent_roughness"]).values
    ax.set_title(f"Wheel-radius filter: max(r − Δr) = {diff.max() * 1e6:.3f} µm")
    ax.grid(True, alpha=0.3)
    ax.margins(y=0.3)  # room for the legend above the curves
    ax.legend(loc="upper right", ncols=2)
    return ax


def plot_hertz_along(ds: xr.Dataset, ax: Axes | None = None, *,
                     quantity: Literal["contact_stiffness", "hertz_constant"] = "contact_stiffness"
                     ) -> Axes:
    """Contact stiffness (or ``C_H``) along the corrugation, hills and valleys marked (Fig. 2.2c).

    Parameters
    ----------
    ds : xarray.Dataset
        Result of :func:`wheelrail.contact.corrugation_geometry`.
    ax : matplotlib Axes, optional
        Where to draw; a new figure if omitted.
    quantity : {"contact_stiffness", "hertz_constant"}
        The linearised stiffness ``1.5 C_H^{2/3} Q^{1/3}`` [N/m] at the
        dataset's load, or ``C_H`` [N/m^1.5].

    Returns
    -------
    matplotlib Axes
    """
    import numpy as np

    ax = new_axes(ax, (7.0, 4.0))
    x_mm = ds["x"].values * 1e3
    if quantity == "contact_stiffness":
        y, label = ds["contact_stiffness"].values / 1e9, "contact stiffness k_H [GN/m]"
    elif quantity == "hertz_constant":
        y, label = ds["hertz_constant"].values / 1e9, "Hertz constant C_H [GN/m^1.5]"
    else:
        raise ValueError(f"quantity must be 'contact_stiffness' or 'hertz_constant', "
                         f"got {quantity!r}")
    ax.plot(x_mm, y, color="C2")
    # corrugation_geometry puts valley bottoms at L/4 + kL and hill tops at 3L/4 + kL on the grid.
    n = int(ds.attrs["n_per_wavelength"])
    valleys = np.arange(n // 4, x_mm.size, n)
    hills = np.arange(3 * n // 4, x_mm.size, n)
    ax.plot(x_mm[valleys], y[valleys], "v", color="C0", label="valley (max depression)")
    ax.plot(x_mm[hills], y[hills], "^", color="C3", label="hill (crest)")
    ax.margins(y=0.3)
    ax.legend(loc="upper right", ncols=2)
    ax.set_xlabel("wheel position x [mm]")
    ax.set_ylabel(label)
    ax.set_title(f"Along the corrugation (Q = {ds.attrs['load_n'] / 1e3:g} kN)")
    ax.grid(True, alpha=0.3)
    return ax
