"""Plots (matplotlib, imported lazily inside each function)."""

from wheelrail.plot._common import new_axes, save_figure
from wheelrail.plot._geometry import plot_equivalent_roughness, plot_hertz_along
from wheelrail.plot._receptance import (
    plot_displacement_ratios,
    plot_force_ratio,
    plot_model_comparison,
    plot_receptances,
)
from wheelrail.plot._sweep import (
    plot_effective_force_vs_speed,
    plot_force_vs_amplitude,
    plot_spectrum_ratio,
)
from wheelrail.plot._timeseries import (
    plot_contact_force,
    plot_displacements,
    plot_simulation,
    plot_spectrum,
)

__all__ = [
    "new_axes",
    "plot_contact_force",
    "plot_displacement_ratios",
    "plot_displacements",
    "plot_effective_force_vs_speed",
    "plot_equivalent_roughness",
    "plot_force_ratio",
    "plot_force_vs_amplitude",
    "plot_hertz_along",
    "plot_model_comparison",
    "plot_receptances",
    "plot_simulation",
    "plot_spectrum",
    "plot_spectrum_ratio",
    "save_figure",
]
