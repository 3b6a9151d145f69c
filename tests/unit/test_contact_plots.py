"""Plots of the corrugation geometry (seed paper Fig. 2.2b-c): axes, labels, data."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

from wheelrail.contact import corrugation_geometry
from wheelrail.io import load_parameters
from wheelrail.plot import plot_equivalent_roughness, plot_hertz_along

DS = corrugation_geometry(load_parameters(), 0.06, 50e-6, n_per_wavelength=400)


def test_equivalent_roughness_plot() -> None:
    ax = plot_equivalent_roughness(DS)
    assert "[mm]" in ax.get_xlabel() and "[µm]" in ax.get_ylabel()
    lines = ax.get_lines()
    assert len(lines) == 2
    assert np.allclose(lines[0].get_ydata(), DS["roughness"].values * 1e6)
    assert np.allclose(lines[1].get_ydata(), DS["equivalent_roughness"].values * 1e6)
    plt.close(ax.figure)


@pytest.mark.parametrize(("quantity", "unit"),
                         [("contact_stiffness", "[GN/m]"), ("hertz_constant", "[GN/m^1.5]")])
def test_hertz_plot_marks_hills_and_valleys(quantity: str, unit: str) -> None:
    fig, ax = plt.subplots()
    out = plot_hertz_along(DS, ax=ax, quantity=quantity)  # type: ignore[arg-type]
    assert out is ax
    assert unit in ax.get_ylabel()
    curve, valleys, hills = ax.get_lines()
    assert np.allclose(valleys.get_xdata(), [15.0, 75.0])  # x = L/4 + nL [mm]
    assert np.allclose(hills.get_xdata(), [45.0, 105.0])
    assert np.all(valleys.get_ydata() > hills.get_ydata())
    assert np.max(curve.get_ydata()) == pytest.approx(valleys.get_ydata()[0], rel=1e-12)
    plt.close(fig)


def test_hertz_plot_rejects_unknown_quantity() -> None:
    with pytest.raises(ValueError, match="quantity must be"):
        plot_hertz_along(DS, quantity="force")  # type: ignore[arg-type]
