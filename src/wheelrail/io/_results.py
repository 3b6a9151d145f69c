"""Atomic writing of results: CSV, JSON, netCDF, and provenance attributes.

Every writer goes through :func:`atomic_path`: the data are written to a
temporary file in the destination folder, then renamed over the target, so a
reader (or a resumed sweep) never sees a half-written file.
"""

from __future__ import annotations

import json
import os
import tempfile
from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from datetime import UTC, datetime
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    import xarray as xr

    from wheelrail.model import Parameters


@contextmanager
def atomic_path(target: str | Path) -> Iterator[Path]:
    """Yield a temporary path beside ``target``; rename it over ``target`` on success."""
    target = Path(target)
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    os.close(fd)
    tmp_path = Path(tmp)
    try:
        yield tmp_path
        os.replace(tmp_path, target)
    finally:
        if tmp_path.exists():
            tmp_path.unlink()


def write_text(path: str | Path, text: str) -> None:
    """Write ``text`` to ``path`` atomically."""
    with atomic_path(path) as tmp:
        tmp.write_text(text)


def write_json(path: str | Path, data: Mapping[str, Any]) -> None:
    """Write ``data`` as indented JSON, atomically (numpy scalars allowed)."""

    def default(o: Any) -> Any:
        if isinstance(o, np.generic):
            return o.item()
        if isinstance(o, np.ndarray):
            return o.tolist()
        raise TypeError(f"cannot serialise {type(o).__name__}")

    write_text(path, json.dumps(data, indent=2, default=default) + "\n")


def write_csv(path: str | Path, columns: Mapping[str, Sequence[float] | np.ndarray]) -> None:
    """Write equal-length columns to CSV with a header row, atomically."""
    names = list(columns)
    data = np.column_stack([np.asarray(columns[n], dtype=float) for n in names])
    with atomic_path(path) as tmp:
        np.savetxt(tmp, data, delimiter=",", header=",".join(names), comments="", fmt="%.10g")


def write_netcdf(path: str | Path, ds: xr.Dataset) -> None:
    """Write an xarray Dataset to netCDF (h5netcdf engine, complex kept), atomically."""
    with atomic_path(path) as tmp:
        ds.to_netcdf(tmp, engine="h5netcdf", invalid_netcdf=True)


def provenance(params: Parameters | None = None, **settings: Any) -> dict[str, str]:
    """Attributes recorded with every result: version, time, parameters, settings."""
    from wheelrail import __version__
    from wheelrail.io._config import parameters_to_toml

    attrs = {
        "wheelrail_version": __version__,
        "created": datetime.now(UTC).isoformat(timespec="seconds"),
    }
    if params is not None:
        attrs["parameters_toml"] = parameters_to_toml(params)
    if settings:
        attrs["settings_json"] = json.dumps(settings, default=str)
    return attrs


def write_simulation(out_dir: str | Path, sim: Any) -> None:
    """Write a :class:`wheelrail.solve.Simulation`: ``timeseries.csv``, ``summary.json``,
    ``simulation.nc`` (each atomically; ``summary.json`` last, so its presence marks a
    complete output folder)."""
    out = Path(out_dir)
    ds = sim.dataset
    write_csv(out / "timeseries.csv", {
        "time_s": ds["time"].values,
        "position_m": ds["position"].values,
        "contact_force_n": ds["contact_force"].values,
        "wheel_displacement_m": ds["wheel_displacement"].values,
        "rail_displacement_m": ds["rail_displacement"].values,
        "equivalent_roughness_m": ds["equivalent_roughness"].values,
        "hertz_constant_n_per_m1p5": ds["hertz_constant"].values,
        "in_analysis_window": ds["in_analysis_window"].values,
    })
    write_netcdf(out / "simulation.nc", ds)
    write_json(out / "summary.json", sim.summary)
