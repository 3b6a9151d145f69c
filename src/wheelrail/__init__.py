"""wheelrail: vertical dynamics of a railway wheel rolling on a discretely supported rail.

The package follows the seed paper's Green's-functions method: receptances of
the infinite periodic track (:mod:`wheelrail.track`), time-domain Green
functions and the moving-contact track Green matrix (:mod:`wheelrail.green`),
time stepping with nonlinear Hertz contact (:mod:`wheelrail.solve`) and the
analyses of the paper's figures (:mod:`wheelrail.analysis`).
"""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("wheelrail")
except PackageNotFoundError:  # pragma: no cover - running from a source tree
    __version__ = "0+unknown"

__all__ = ["__version__"]
