"""Frequency domain: support stiffness and receptances of the discretely supported track."""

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
    "MAX_GRID_POINTS",
    "FloquetWaves",
    "floquet_waves",
    "free_rail_matrix",
    "receptance",
    "source_amplitudes",
    "support_dynamic_matrix",
    "support_stiffness",
]
