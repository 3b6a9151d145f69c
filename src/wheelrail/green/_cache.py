"""On-disk cache of track Green matrices.

A matrix is stored as ``<key>.npz`` where the key is a SHA-256 of every input
that changes it (resolved track parameters, model, speed, step, frequency
grid, memory, package version). Files are written atomically (temporary
file, then rename), so concurrent sweep workers can share one cache folder.
"""

from __future__ import annotations

import hashlib
import json
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from wheelrail.green._functions import (
    DEFAULT_DF,
    DEFAULT_FMAX,
    DEFAULT_MEMORY,
    GreenMatrix,
    track_green_matrix,
)
from wheelrail.model import Parameters, TrackModel


def default_cache_dir() -> Path:
    """The platform's user cache folder for wheelrail (e.g. ``~/.cache/wheelrail``)."""
    import platformdirs

    return Path(platformdirs.user_cache_dir("wheelrail")) / "green"


def cache_key(params: Parameters, speed: float, step: float, memory: float, df: float,
              fmax: float, model: TrackModel | str, static_correction: bool = True) -> str:
    """Hash of everything a Green matrix depends on (the wheel and contact excluded)."""
    from wheelrail import __version__

    track = params.model_dump(include={"rail", "pad", "sleeper", "ballast"})
    payload = json.dumps(
        {"track": track, "model": str(TrackModel(model)), "speed": repr(float(speed)),
         "step": repr(float(step)), "memory": repr(float(memory)), "df": repr(float(df)),
         "fmax": repr(float(fmax)), "static_correction": bool(static_correction),
         "version": __version__},
        sort_keys=True)
    return hashlib.sha256(payload.encode()).hexdigest()[:32]


@dataclass(frozen=True)
class GreenCache:
    """A folder of cached Green matrices; ``GreenCache(None)`` uses the default location."""

    directory: Path | None = None

    @property
    def path(self) -> Path:
        """The cache folder."""
        return Path(self.directory) if self.directory is not None else default_cache_dir()

    def get_or_build(self, params: Parameters, speed: float, step: float, *,
                     memory: float = DEFAULT_MEMORY, df: float = DEFAULT_DF,
                     fmax: float = DEFAULT_FMAX, model: TrackModel | str = TrackModel.FULL,
                     static_correction: bool = True) -> tuple[GreenMatrix, bool]:
        """Return (Green matrix, True if it came from the cache)."""
        from wheelrail.io import atomic_path

        key = cache_key(params, speed, step, memory, df, fmax, model, static_correction)
        file = self.path / f"{key}.npz"
        if file.is_file():
            try:
                with np.load(file) as z:
                    meta = z["meta"]
                    gm = GreenMatrix(S=z["S"], speed=float(meta[0]), step=float(meta[1]),
                                     dt=float(meta[2]), memory=float(meta[3]),
                                     tail_fraction=float(meta[4]),
                                     static_correction=bool(meta[5]))
                return gm, True
            except (OSError, KeyError, ValueError, IndexError):
                warnings.warn(f"ignoring unreadable Green-matrix cache file {file}",
                              stacklevel=2)
        gm = track_green_matrix(params, speed, step, memory=memory, df=df, fmax=fmax,
                                model=model, static_correction=static_correction)
        meta = np.array([gm.speed, gm.step, gm.dt, gm.memory, gm.tail_fraction,
                         float(gm.static_correction)])
        with atomic_path(file) as tmp:
            with open(tmp, "wb") as fh:
                np.savez(fh, S=gm.S, meta=meta)
        return gm, False
