"""Input/output: parameter files, results (netCDF/CSV/JSON), atomic writes."""

from wheelrail.io._config import (
    PRESETS,
    load_parameters,
    parameters_from_dict,
    parameters_to_toml,
    to_si,
)
from wheelrail.io._results import (
    atomic_path,
    provenance,
    write_csv,
    write_json,
    write_netcdf,
    write_simulation,
    write_text,
)

__all__ = [
    "PRESETS",
    "atomic_path",
    "load_parameters",
    "parameters_from_dict",
    "parameters_to_toml",
    "provenance",
    "to_si",
    "write_csv",
    "write_json",
    "write_netcdf",
    "write_simulation",
    "write_text",
]
