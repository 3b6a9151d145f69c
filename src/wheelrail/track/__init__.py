"""Frequency domain: support stiffness and receptances of the discretely supported track."""

from wheelrail.track._finite import (
    MAX_FINITE_BAYS,
    bar_element_stiffness,
    bending_element_stiffness,
    element_stiffness,
    finite_receptance,
)
from wheelrail.track._frequency_response import (
    METHODS,
    PINNED_PINNED_BAND_HZ,
    contact_stiffness,
    frequency_grid,
    frequency_response,
    model_comparison,
    rail_point_receptance,
)
from wheelrail.track._periodic import (
    MAX_GRID_POINTS,
    FloquetWaves,
    floquet_waves,
    free_rail_matrix,
    receptance,
    source_amplitudes,
)
from wheelrail.track._support import support_dynamic_matrix, support_stiffness

__all__ = [
    "MAX_FINITE_BAYS",
    "MAX_GRID_POINTS",
    "METHODS",
    "PINNED_PINNED_BAND_HZ",
    "FloquetWaves",
    "bar_element_stiffness",
    "bending_element_stiffness",
    "contact_stiffness",
    "element_stiffness",
    "finite_receptance",
    "floquet_waves",
    "free_rail_matrix",
    "frequency_grid",
    "frequency_response",
    "model_comparison",
    "rail_point_receptance",
    "receptance",
    "source_amplitudes",
    "support_dynamic_matrix",
    "support_stiffness",
]
