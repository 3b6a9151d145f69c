"""Time-domain Green functions of the track and the moving-contact track Green matrix."""

from wheelrail.green._cache import GreenCache, cache_key, default_cache_dir
from wheelrail.green._functions import (
    DEFAULT_DF,
    DEFAULT_FMAX,
    DEFAULT_MEMORY,
    GreenMatrix,
    GreenTruncationWarning,
    check_memory,
    frequency_grid,
    green_function,
    samples_per_bay,
    track_green_matrix,
)

__all__ = [
    "DEFAULT_DF",
    "DEFAULT_FMAX",
    "DEFAULT_MEMORY",
    "GreenCache",
    "GreenMatrix",
    "GreenTruncationWarning",
    "cache_key",
    "check_memory",
    "default_cache_dir",
    "frequency_grid",
    "green_function",
    "samples_per_bay",
    "track_green_matrix",
]
