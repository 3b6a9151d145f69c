"""Rail roughness profiles ``r(x)`` (depression positive, physics.md §1).

A profile gives the roughness ``r`` [m], its slope ``r'`` [1] and its second
derivative ``r''`` [1/m], vectorised over numpy arrays of positions ``x``
[m]. The rail head surface height is ``-r``: a positive ``r`` is a valley.

Besides the values, a profile states what the wheel-radius filter
(:func:`wheelrail.contact.equivalent_roughness`) needs to search it safely:
its ``extent`` (where it is defined), a bound ``max_slope`` on ``|r'|`` (which
bounds the contact-point shift) and a ``feature_length`` (the shortest length
over which it changes shape, which sets the search grid).
"""

from __future__ import annotations

import csv
import math
from abc import ABC, abstractmethod
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike, NDArray

from wheelrail.errors import InputDataError, check_range

FloatArray = NDArray[np.float64]

MIN_POINTS = 4
"""A measured profile needs at least this many samples (a cubic spline has 4 coefficients)."""

POSITION_COLUMN = "position_m"
ROUGHNESS_COLUMN = "roughness_m"


def _fmt_m(value: float) -> str:
    return f"{value:.6g}"


class RoughnessProfile(ABC):
    """Interface of a rail roughness profile ``r(x)`` [m], depression positive.

    Subclasses implement :meth:`r`, :meth:`slope`, :meth:`curvature` and the
    properties :attr:`extent`, :attr:`max_slope` and :attr:`feature_length`.
    """

    @abstractmethod
    def r(self, x: ArrayLike) -> FloatArray:
        """Roughness ``r(x)`` [m] (positive for a depression)."""

    @abstractmethod
    def slope(self, x: ArrayLike) -> FloatArray:
        """Slope ``r'(x)`` [1]."""

    @abstractmethod
    def curvature(self, x: ArrayLike) -> FloatArray:
        """Second derivative ``r''(x)`` [1/m].

        Not the geometric curvature of the rail surface: that is
        :func:`wheelrail.contact.rail_surface_curvature`.
        """

    @property
    @abstractmethod
    def extent(self) -> tuple[float, float]:
        """Interval ``(x_min, x_max)`` [m] on which the profile is defined (may be infinite)."""

    @property
    @abstractmethod
    def max_slope(self) -> float:
        """An upper bound of ``|r'(x)|`` over :attr:`extent` [1]."""

    @property
    @abstractmethod
    def feature_length(self) -> float:
        """Shortest length [m] over which the profile changes shape (``inf`` if flat)."""

    @property
    def length(self) -> float:
        """Length of :attr:`extent` [m] (``inf`` for an unbounded profile)."""
        lo, hi = self.extent
        return hi - lo

    def describe(self) -> str:
        """A short label used in messages and reports."""
        return "roughness profile"

    def require_coverage(self, x_min: float, x_max: float) -> None:
        """Raise :class:`InputDataError` unless the profile covers ``[x_min, x_max]`` [m].

        The message names both ranges, e.g. ``"roughness profile covers
        0–2 m but the run needs 0–3.5 m"``.
        """
        lo, hi = self.extent
        if x_min < lo or x_max > hi:
            raise InputDataError(
                f"{self.describe()} covers {_fmt_m(lo)}–{_fmt_m(hi)} m but the run needs "
                f"{_fmt_m(x_min)}–{_fmt_m(x_max)} m"
            )


class SmoothRail(RoughnessProfile):
    """A perfectly smooth rail: ``r = 0`` everywhere."""

    def r(self, x: ArrayLike) -> FloatArray:
        """Roughness ``r(x) = 0`` [m]."""
        return np.zeros_like(np.asarray(x, dtype=float))

    def slope(self, x: ArrayLike) -> FloatArray:
        """Slope ``r'(x) = 0``."""
        return np.zeros_like(np.asarray(x, dtype=float))

    def curvature(self, x: ArrayLike) -> FloatArray:
        """Second derivative ``r''(x) = 0`` [1/m]."""
        return np.zeros_like(np.asarray(x, dtype=float))

    @property
    def extent(self) -> tuple[float, float]:
        """The whole real line."""
        return (-math.inf, math.inf)

    @property
    def max_slope(self) -> float:
        """Zero."""
        return 0.0

    @property
    def feature_length(self) -> float:
        """Infinite (nothing changes)."""
        return math.inf

    def describe(self) -> str:
        """``"smooth rail"``."""
        return "smooth rail"


class SineRoughness(RoughnessProfile):
    """Sinusoidal corrugation ``r = A sin(2πx/L + φ)`` (seed paper §2, ``r = r0 sin kx``).

    Parameters
    ----------
    wavelength : float
        Corrugation wavelength ``L`` [m], > 0.
    amplitude : float
        Amplitude ``A = r0`` [m], >= 0 (depression positive).
    phase : float, optional
        Phase ``φ`` [rad]; 0 puts the first valley bottom at ``x = L/4``.
    """

    def __init__(self, wavelength: float, amplitude: float, phase: float = 0.0) -> None:
        self.wavelength = check_range("wavelength", wavelength, "m", gt=0.0)
        self.amplitude = check_range("amplitude", amplitude, "m", ge=0.0)
        self.phase = check_range("phase", phase, "rad")
        self.wavenumber = 2.0 * math.pi / self.wavelength

    def __repr__(self) -> str:
        return (f"SineRoughness(wavelength={self.wavelength!r}, amplitude={self.amplitude!r}, "
                f"phase={self.phase!r})")

    def _arg(self, x: ArrayLike) -> FloatArray:
        return self.wavenumber * np.asarray(x, dtype=float) + self.phase

    def r(self, x: ArrayLike) -> FloatArray:
        """Roughness ``A sin(kx + φ)`` [m]."""
        return self.amplitude * np.sin(self._arg(x))

    def slope(self, x: ArrayLike) -> FloatArray:
        """Slope ``A k cos(kx + φ)``."""
        return self.amplitude * self.wavenumber * np.cos(self._arg(x))

    def curvature(self, x: ArrayLike) -> FloatArray:
        """Second derivative ``-A k² sin(kx + φ)`` [1/m]."""
        return -self.amplitude * self.wavenumber**2 * np.sin(self._arg(x))

    @property
    def extent(self) -> tuple[float, float]:
        """The whole real line (periodic)."""
        return (-math.inf, math.inf)

    @property
    def max_slope(self) -> float:
        """``A k`` (exact)."""
        return self.amplitude * self.wavenumber

    @property
    def feature_length(self) -> float:
        """The wavelength ``L`` [m]."""
        return self.wavelength

    def describe(self) -> str:
        """e.g. ``"sine roughness (L = 0.06 m, A = 5e-05 m)"``."""
        return f"sine roughness (L = {self.wavelength:g} m, A = {self.amplitude:g} m)"


class MeasuredRoughness(RoughnessProfile):
    """A sampled roughness profile, interpolated by a cubic spline (not-a-knot).

    Parameters
    ----------
    position_m : array_like
        Strictly increasing sample positions [m], at least 4, finite.
    roughness_m : array_like
        Roughness at those positions [m], depression positive, finite.
    source : str, optional
        Where the data came from (a file name), used in error messages.

    Raises
    ------
    InputDataError
        Bad samples (the message names the array and the first bad index), or
        evaluation outside ``[position_m[0], position_m[-1]]``.
    """

    def __init__(self, position_m: ArrayLike, roughness_m: ArrayLike, *,
                 source: str | None = None) -> None:
        from scipy.interpolate import CubicSpline

        self.source = source
        x = np.asarray(position_m, dtype=float)
        y = np.asarray(roughness_m, dtype=float)
        where = self.describe()
        if x.ndim != 1 or y.ndim != 1 or x.shape != y.shape:
            raise InputDataError(
                f"{where}: position_m and roughness_m must be 1-D arrays of equal length, "
                f"got shapes {x.shape} and {y.shape}")
        if x.size < MIN_POINTS:
            raise InputDataError(
                f"{where}: {x.size} samples, need at least {MIN_POINTS} for a cubic spline")
        for name, arr in ((POSITION_COLUMN, x), (ROUGHNESS_COLUMN, y)):
            bad = np.flatnonzero(~np.isfinite(arr))
            if bad.size:
                i = int(bad[0])
                raise InputDataError(f"{where}: {name}[{i}] is {float(arr[i])!r}, must be finite")
        bad = np.flatnonzero(np.diff(x) <= 0.0)
        if bad.size:
            i = int(bad[0]) + 1
            kind = "duplicate" if x[i] == x[i - 1] else "unsorted"
            raise InputDataError(
                f"{where}: {kind} position_m[{i}] = {float(x[i])!r} after {float(x[i - 1])!r} "
                "(positions must be strictly increasing)")
        self.position_m = x
        self.roughness_m = y
        self._spline = CubicSpline(x, y)
        self._d1 = self._spline.derivative(1)
        self._d2 = self._spline.derivative(2)
        self._max_slope = self._slope_bound()

    def _slope_bound(self) -> float:
        # r' is a quadratic on each piece: its extreme is at a knot or at the
        # vertex of the piece's parabola, so this maximum is exact.
        c = self._spline.c  # (4, n): r = c0 t^3 + c1 t^2 + c2 t + c3 on each piece
        h = np.diff(self.position_m)
        candidates = [np.abs(self._d1(self.position_m))]
        with np.errstate(divide="ignore", invalid="ignore"):
            t = -c[1] / (3.0 * c[0])
        inside = np.isfinite(t) & (t > 0.0) & (t < h)
        if np.any(inside):
            xv = self.position_m[:-1][inside] + t[inside]
            candidates.append(np.abs(self._d1(xv)))
        return float(max(np.max(a) for a in candidates))

    def _check(self, x: ArrayLike) -> FloatArray:
        xa = np.asarray(x, dtype=float)
        if xa.size:
            lo, hi = self.extent
            x_min, x_max = float(np.min(xa)), float(np.max(xa))
            if not (lo <= x_min and x_max <= hi):
                raise InputDataError(
                    f"{self.describe()} covers {_fmt_m(lo)}–{_fmt_m(hi)} m but was evaluated "
                    f"at {_fmt_m(x_min if x_min < lo else x_max)} m")
        return xa

    def r(self, x: ArrayLike) -> FloatArray:
        """Spline roughness [m]; :class:`InputDataError` outside :attr:`extent`."""
        return np.asarray(self._spline(self._check(x)), dtype=float)

    def slope(self, x: ArrayLike) -> FloatArray:
        """Spline slope [1]; :class:`InputDataError` outside :attr:`extent`."""
        return np.asarray(self._d1(self._check(x)), dtype=float)

    def curvature(self, x: ArrayLike) -> FloatArray:
        """Spline second derivative [1/m]; :class:`InputDataError` outside :attr:`extent`."""
        return np.asarray(self._d2(self._check(x)), dtype=float)

    @property
    def extent(self) -> tuple[float, float]:
        """First and last sample positions [m]."""
        return (float(self.position_m[0]), float(self.position_m[-1]))

    @property
    def max_slope(self) -> float:
        """Exact maximum of ``|r'|`` of the spline [1]."""
        return self._max_slope

    @property
    def feature_length(self) -> float:
        """The smallest sample spacing [m]."""
        return float(np.min(np.diff(self.position_m)))

    def describe(self) -> str:
        """``"roughness profile 'file.csv'"`` or ``"roughness profile"``."""
        return f"roughness profile '{self.source}'" if self.source else "roughness profile"


def load_roughness_csv(path: str | Path) -> MeasuredRoughness:
    """Read a measured roughness profile from CSV.

    The file has a header row naming the columns; ``position_m`` [m] and
    ``roughness_m`` [m, depression positive] are required, other columns are
    ignored. Blank lines and lines starting with ``#`` are skipped.

    Parameters
    ----------
    path : str or Path
        The CSV file.

    Returns
    -------
    MeasuredRoughness
        The cubic-spline profile.

    Raises
    ------
    InputDataError
        One line naming the file, and where relevant the line and column:
        unreadable file, missing header or column, a value that is not a
        number or not finite, unsorted or duplicate positions, fewer than 4
        rows.
    """
    p = Path(path)
    name = str(p)
    try:
        text = p.read_text()
    except OSError as exc:
        raise InputDataError(f"{name}: cannot read roughness file ({exc.strerror})") from None
    lines = [(i + 1, line) for i, line in enumerate(text.splitlines())
             if line.strip() and not line.lstrip().startswith("#")]
    if not lines:
        raise InputDataError(f"{name}: empty roughness file (need a header with "
                             f"{POSITION_COLUMN},{ROUGHNESS_COLUMN})")
    rows = list(csv.reader([line for _, line in lines]))
    header = [h.strip() for h in rows[0]]
    missing = [c for c in (POSITION_COLUMN, ROUGHNESS_COLUMN) if c not in header]
    if missing:
        raise InputDataError(
            f"{name}: missing column(s) {', '.join(missing)} in header "
            f"(found: {', '.join(header) or 'nothing'})")
    cols = {c: header.index(c) for c in (POSITION_COLUMN, ROUGHNESS_COLUMN)}
    data: dict[str, list[float]] = {c: [] for c in cols}
    for (lineno, _), row in zip(lines[1:], rows[1:], strict=True):
        for c, j in cols.items():
            if j >= len(row) or not row[j].strip():
                raise InputDataError(f"{name} line {lineno}: column {c} is empty")
            cell = row[j].strip()
            try:
                v = float(cell)
            except ValueError:
                raise InputDataError(
                    f"{name} line {lineno}: column {c}: {cell!r} is not a number") from None
            if not math.isfinite(v):
                raise InputDataError(f"{name} line {lineno}: column {c} is {cell}, must be finite")
            data[c].append(v)
        xs = data[POSITION_COLUMN]
        if len(xs) > 1 and xs[-1] <= xs[-2]:
            kind = "duplicate" if xs[-1] == xs[-2] else "unsorted"
            raise InputDataError(
                f"{name} line {lineno}: {kind} {POSITION_COLUMN} {xs[-1]!r} after {xs[-2]!r} "
                "(positions must be strictly increasing)")
    n = len(data[POSITION_COLUMN])
    if n < MIN_POINTS:
        raise InputDataError(
            f"{name}: {n} data row(s), need at least {MIN_POINTS} for a cubic spline")
    return MeasuredRoughness(data[POSITION_COLUMN], data[ROUGHNESS_COLUMN], source=name)
