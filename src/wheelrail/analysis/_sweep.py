"""Sweeps of the time-domain simulation over speed and corrugation amplitude.

A sweep is a list of :class:`SweepCase` (speed, and optionally a sinusoidal
corrugation) run through :func:`wheelrail.solve.simulate` on any
:class:`concurrent.futures.Executor` — a local process pool or a Dask
cluster (``distributed.Client.get_executor()``): the code path is the same.

It is resumable and loss-free. Every case has a stable key, a hash of the
resolved parameters, the case, the simulate options and the package version
(:func:`case_key`). Each finished case is written atomically to
``out_dir/points/<key>.json`` as soon as it completes; a new run with the same
inputs loads the existing point files and submits only the missing cases; the
table (``sweep.csv``, ``sweep.nc``) is assembled from the point files at the
end, so a sweep killed half-way and run again ends with the same table.

Table conventions
-----------------
* ``effective_force_n`` is the RMS of ``Q - Q0`` over an integer number of
  periods in steady state (physics.md §7, Assumption).
* ``harmonicN_n`` is the amplitude of the component of ``Q`` at ``N V/d``
  (the N-th harmonic of the sleeper-passing frequency, physics.md §7). For
  corrugation the simulation's spectrum is taken over the common period of
  bay and wavelength, and the line at ``N V/d`` is picked from it.
* A smooth rail is written ``wavelength_m = NaN`` (no corrugation, so no
  wavelength) and ``amplitude_m = 0``. A corrugation case with amplitude 0
  keeps its wavelength and is simulated as a smooth rail.
"""

from __future__ import annotations

import json
import math
import multiprocessing
import os
import re
import sys
import time
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from concurrent.futures import CancelledError, Executor, Future, as_completed
from concurrent.futures import ProcessPoolExecutor as _ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from contextlib import contextmanager
from dataclasses import dataclass
from datetime import UTC, datetime
from hashlib import sha256
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from wheelrail.errors import ParameterError, WheelrailError, check_range

if TYPE_CHECKING:
    import xarray as xr

    from wheelrail.green import GreenCache
    from wheelrail.model import Parameters

CSV_COLUMNS = (
    "speed_m_s", "wavelength_m", "amplitude_m", "mean_force_n", "effective_force_n",
    "max_force_n", "min_force_n", "contact_loss_fraction", "harmonic1_n", "harmonic2_n",
    "harmonic3_n",
)
"""Columns of ``sweep.csv``, in order."""

RESULT_FIELDS = (*CSV_COLUMNS[3:], "period_s")
"""Per-case results stored in the point files and in ``sweep.nc``."""

N_HARMONICS = 3
"""Number of harmonics of ``V/d`` tabulated (``harmonic1_n`` ... ``harmonic3_n``)."""

MAX_POINTS = 100_000
"""Largest number of values a range such as ``8:80:0.5`` may expand to."""

MAX_RESTARTS = 3
"""Default number of fresh executors tried after workers died."""

SIMULATE_OPTIONS = ("wheel_radius", "variable_hertz", "step", "start", "bays", "solver",
                    "memory", "df", "fmax", "model", "static_correction")
"""Keyword arguments of :func:`wheelrail.solve.simulate` a sweep may fix for all cases.

``roughness`` comes from each case and ``cache`` from :func:`run_sweep`'s
``cache`` argument (it does not change results, so it is not hashed).
"""

_RANGE_TOL = 1e-9
"""Relative slack (in steps) for an inclusive range stop: ``0:1e-4:5e-6`` has
21 points although ``1e-4/5e-6`` is 19.999999999999996 in floating point."""

_SIGNIFICANT_DIGITS = 12
"""Range values are rounded to this many significant digits, so that
``0:100e-6:5e-6`` yields ``1.5e-05`` rather than ``1.5000000000000002e-05``
(and the case keys stay readable and stable)."""

_HARMONIC_REL_TOL = 1e-3
"""Relative tolerance on ``N V/d`` when picking a harmonic from the spectrum:
far above the round-off of ``Δt = Δx/V`` and, capped at a quarter of the line
spacing, below the distance to any neighbouring line."""

_FIELD_META: dict[str, tuple[str, str]] = {
    "speed_m_s": ("m/s", "wheel speed V"),
    "wavelength_m": ("m", "corrugation wavelength (NaN: smooth rail)"),
    "amplitude_m": ("m", "corrugation amplitude r0 (0: smooth rail)"),
    "mean_force_n": ("N", "mean contact force over the analysed periods"),
    "effective_force_n": ("N", "effective contact force: RMS of Q - Q0 over an integer number "
                          "of periods in steady state (physics.md §7 assumption)"),
    "max_force_n": ("N", "maximum contact force"),
    "min_force_n": ("N", "minimum contact force"),
    "contact_loss_fraction": ("1", "fraction of time out of contact"),
    "harmonic1_n": ("N", "amplitude of the contact force component at V/d"),
    "harmonic2_n": ("N", "amplitude of the contact force component at 2 V/d"),
    "harmonic3_n": ("N", "amplitude of the contact force component at 3 V/d"),
    "period_s": ("s", "period of the steady state analysed (bay, or common period of bay "
                 "and corrugation wavelength)"),
}


class SweepError(WheelrailError, RuntimeError):
    """A sweep could not be completed (failed cases or repeated worker loss)."""


class SweepInterrupted(WheelrailError, KeyboardInterrupt):
    """The sweep was interrupted (Ctrl-C); the finished points are kept on disk."""


# --------------------------------------------------------------------------- cases


@dataclass(frozen=True)
class SweepCase:
    """One point of a sweep: a speed and, optionally, a sinusoidal corrugation.

    Parameters
    ----------
    speed_m_s : float
        Wheel speed ``V`` [m/s], > 0.
    wavelength_m, amplitude_m : float or None
        Corrugation ``r = r0 sin(2π x / L)`` (physics.md §8): wavelength ``L``
        [m] > 0 and amplitude ``r0`` [m] ≥ 0, both given or both None (smooth
        rail). ``r0 = 0`` is simulated as a smooth rail.
    """

    speed_m_s: float
    wavelength_m: float | None = None
    amplitude_m: float | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "speed_m_s",
                           check_range("speed", self.speed_m_s, "m/s", gt=0.0))
        if (self.wavelength_m is None) != (self.amplitude_m is None):
            raise ParameterError(
                "a corrugated case needs both wavelength and amplitude, got wavelength="
                f"{self.wavelength_m!r} m, amplitude={self.amplitude_m!r} m")
        if self.wavelength_m is not None and self.amplitude_m is not None:
            object.__setattr__(self, "wavelength_m",
                               check_range("wavelength", self.wavelength_m, "m", gt=0.0))
            object.__setattr__(self, "amplitude_m",
                               check_range("amplitude", self.amplitude_m, "m", ge=0.0))

    @property
    def smooth(self) -> bool:
        """True if the rail is simulated smooth (no corrugation, or amplitude 0)."""
        return not self.amplitude_m

    def to_dict(self) -> dict[str, float | None]:
        """The case as a JSON-ready dict (the form that is hashed)."""
        return {"speed_m_s": self.speed_m_s, "wavelength_m": self.wavelength_m,
                "amplitude_m": self.amplitude_m}

    def label(self) -> str:
        """Short human-readable description, e.g. ``V=29 m/s, 60 mm / 70 µm``."""
        text = f"V={self.speed_m_s:g} m/s"
        if self.wavelength_m is not None and self.amplitude_m is not None:
            text += f", {self.wavelength_m * 1e3:g} mm / {self.amplitude_m * 1e6:g} µm"
        return text


def sweep_cases(speeds_m_s: Iterable[float], amplitudes_m: Iterable[float] | None = None,
                wavelength_m: float | None = None) -> list[SweepCase]:
    """The cases of a speed × amplitude grid (speed outer, amplitude inner).

    Parameters
    ----------
    speeds_m_s : iterable of float
        Speeds [m/s].
    amplitudes_m : iterable of float, optional
        Corrugation amplitudes [m]; requires ``wavelength_m``. None: smooth rail.
    wavelength_m : float, optional
        Corrugation wavelength [m]; requires ``amplitudes_m``.
    """
    speeds = list(speeds_m_s)
    if not speeds:
        raise ParameterError("a sweep needs at least one speed, got none")
    if amplitudes_m is None:
        if wavelength_m is not None:
            raise ParameterError(
                f"wavelength = {wavelength_m!r} m given without amplitudes; give both or neither")
        return [SweepCase(v) for v in speeds]
    if wavelength_m is None:
        raise ParameterError("amplitudes given without a wavelength; give both or neither")
    amps = list(amplitudes_m)
    if not amps:
        raise ParameterError("amplitudes given but empty")
    return [SweepCase(v, wavelength_m, a) for v in speeds for a in amps]


_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_RANGE_RE = re.compile(rf"^\s*({_NUMBER})\s*:\s*({_NUMBER})\s*:\s*({_NUMBER})\s*$")
_NUMBER_RE = re.compile(rf"^\s*({_NUMBER})\s*$")


def _round(value: float) -> float:
    return float(f"{value:.{_SIGNIFICANT_DIGITS}g}")


def parse_values(text: str, *, name: str = "values", unit: str = "") -> tuple[float, ...]:
    """Parse ``start:stop:step`` (stop inclusive), a number, or a comma list of those.

    Parameters
    ----------
    text : str
        For example ``"8:80:0.5"`` (145 values), ``"15,29,60"`` or
        ``"0:20e-6:5e-6,40e-6"``. Duplicates are dropped, order is kept.
    name, unit : str
        Used in error messages (``--speeds``, ``m/s``).

    Returns
    -------
    tuple of float
        The values, rounded to 12 significant digits.

    Raises
    ------
    ParameterError
        Bad syntax, a non-finite number, ``step <= 0``, ``stop < start`` or
        more than :data:`MAX_POINTS` values.
    """
    u = f" {unit}" if unit else ""
    values: list[float] = []
    items = text.split(",")
    for item in items:
        if m := _RANGE_RE.match(item):
            start, stop, step = (float(g) for g in m.groups())
            for v, what in ((start, "start"), (stop, "stop"), (step, "step")):
                if not math.isfinite(v):
                    raise ParameterError(
                        f"{name}: range {what} must be finite, got {item.strip()!r}")
            if step <= 0:
                raise ParameterError(
                    f"{name}: range step must be > 0{u}, got {step:g} in {item.strip()!r}")
            if stop < start:
                raise ParameterError(
                    f"{name}: range stop must be >= start, got {item.strip()!r}")
            n_steps = (stop - start) / step
            if n_steps + 1 > MAX_POINTS:
                raise ParameterError(
                    f"{name}: range {item.strip()!r} has {math.floor(n_steps) + 1} values, "
                    f"at most {MAX_POINTS} allowed")
            n = math.floor(n_steps + _RANGE_TOL) + 1
            values.extend(_round(start + i * step) for i in range(n))
        elif m := _NUMBER_RE.match(item):
            v = float(m.group(1))
            if not math.isfinite(v):
                raise ParameterError(f"{name}: values must be finite, got {item.strip()!r}")
            values.append(_round(v))
        else:
            raise ParameterError(
                f"{name}: cannot read {item.strip()!r}; expected start:stop:step (stop "
                "inclusive, e.g. 8:80:0.5), a number, or a comma-separated list of those")
        if len(values) > MAX_POINTS:
            raise ParameterError(f"{name}: more than {MAX_POINTS} values given")
    return tuple(dict.fromkeys(values))


# --------------------------------------------------------------------------- one case


def harmonic_amplitudes(harmonics: Sequence[Mapping[str, float]], fundamental_hz: float,
                        orders: int = N_HARMONICS) -> list[float]:
    """Amplitudes of the spectral lines at ``k * fundamental_hz``, ``k = 1..orders``.

    Parameters
    ----------
    harmonics : sequence of mappings
        The simulation summary's ``harmonics``: ``{"frequency_hz", "amplitude_n"}``
        lowest first, on the analysed period (which may be a multiple of the
        bay period for corrugation).
    fundamental_hz : float
        ``V/d`` [Hz].
    orders : int
        Number of harmonics wanted.

    Returns
    -------
    list of float
        Amplitude [N] of each harmonic; NaN where the spectrum has no line
        at that frequency (e.g. above its upper limit).
    """
    freqs = np.array([float(h["frequency_hz"]) for h in harmonics])
    amps = np.array([float(h["amplitude_n"]) for h in harmonics])
    spacing = float(np.min(np.diff(freqs))) if freqs.size > 1 else math.inf
    out = []
    for k in range(1, orders + 1):
        target = k * fundamental_hz
        tol = min(_HARMONIC_REL_TOL * target, 0.25 * spacing)
        if freqs.size == 0:
            out.append(math.nan)
            continue
        i = int(np.argmin(np.abs(freqs - target)))
        out.append(float(amps[i]) if abs(freqs[i] - target) <= tol else math.nan)
    return out


def summary_row(summary: Mapping[str, Any], case: SweepCase, bay_m: float) -> dict[str, float]:
    """The table row of one case from a simulation summary.

    Parameters
    ----------
    summary : mapping
        ``Simulation.summary`` (keys ``mean_force_n``, ``max_force_n``,
        ``min_force_n``, ``effective_force_n``, ``contact_loss_fraction``,
        ``period_s``, ``harmonics``).
    case : SweepCase
        The case simulated.
    bay_m : float
        Sleeper bay ``d`` [m]; harmonics are picked at ``k V/d``.
    """
    row = {"speed_m_s": case.speed_m_s,
           "wavelength_m": math.nan if case.wavelength_m is None else case.wavelength_m,
           "amplitude_m": 0.0 if case.amplitude_m is None else case.amplitude_m}
    for key in ("mean_force_n", "effective_force_n", "max_force_n", "min_force_n",
                "contact_loss_fraction"):
        row[key] = float(summary[key])
    period = summary.get("period_s")
    row["period_s"] = math.nan if period is None else float(period)  # None: no exact period
    for k, amp in enumerate(harmonic_amplitudes(summary["harmonics"],
                                                case.speed_m_s / bay_m), start=1):
        row[f"harmonic{k}_n"] = amp
    return row


def run_case(params: Parameters, case: SweepCase, options: Mapping[str, Any],
             cache: GreenCache | None = None) -> dict[str, float]:
    """Simulate one case and return its table row (the sweep's unit of work).

    A top-level function, so that it pickles by reference to any executor.

    Parameters
    ----------
    params : Parameters
        Track and wheel.
    case : SweepCase
        Speed and corrugation; a corrugated case is passed to the simulation
        as ``wheelrail.contact.SineRoughness(wavelength, amplitude)``.
    options : mapping
        Keyword arguments of :func:`wheelrail.solve.simulate` (names in
        :data:`SIMULATE_OPTIONS`).
    cache : GreenCache, optional
        Green-matrix cache passed to ``simulate`` (None: no caching).

    Returns
    -------
    dict
        :func:`summary_row` plus ``wall_time_s``.
    """
    from wheelrail.solve import simulate

    roughness = None
    if case.wavelength_m is not None and case.amplitude_m:  # amplitude 0: smooth rail
        from wheelrail.contact import SineRoughness

        roughness = SineRoughness(case.wavelength_m, case.amplitude_m)
    t0 = time.perf_counter()
    sim = simulate(params, case.speed_m_s, roughness=roughness, cache=cache, **options)
    row = summary_row(sim.summary, case, params.sleeper.d)
    row["wall_time_s"] = time.perf_counter() - t0
    return row


# --------------------------------------------------------------------------- keys & points


def _check_options(options: Mapping[str, Any] | None) -> dict[str, Any]:
    opts = dict(options or {})
    unknown = sorted(set(opts) - set(SIMULATE_OPTIONS))
    if unknown:
        raise ParameterError(
            f"unknown simulate option(s) {', '.join(unknown)} for a sweep; allowed: "
            f"{', '.join(SIMULATE_OPTIONS)} (roughness comes from the cases, cache from "
            "the cache argument)")
    try:
        json.dumps(opts, sort_keys=True, allow_nan=False)
    except (TypeError, ValueError) as exc:
        raise ParameterError(f"simulate options must be plain JSON values: {exc}") from None
    return opts


def case_key(params: Parameters, case: SweepCase, options: Mapping[str, Any] | None = None) -> str:
    """Stable key of a case: a hash of parameters, case, options and package version.

    Two runs agree on the key exactly when they would compute the same
    result, which is how a resumed sweep knows which points are done.

    Returns
    -------
    str
        24 hexadecimal digits (96 bits of SHA-256).
    """
    from wheelrail import __version__
    from wheelrail.io import parameters_to_toml

    doc = {"parameters": parameters_to_toml(params), "case": case.to_dict(),
           "options": _check_options(options), "wheelrail_version": __version__}
    return sha256(json.dumps(doc, sort_keys=True).encode()).hexdigest()[:24]


def _read_point(path: Path, key: str) -> dict[str, float] | None:
    """The result stored in a point file, or None if absent or unusable."""
    try:
        doc = json.loads(path.read_text())
        result = doc["result"]
        if doc.get("key") != key:
            return None
        return {f: float(result[f]) for f in (*CSV_COLUMNS, "period_s")}
    except FileNotFoundError:
        return None
    except (OSError, ValueError, KeyError, TypeError) as exc:
        print(f"wheelrail: warning: ignoring unreadable point file {path} ({exc}); "
              "recomputing it", file=sys.stderr)
        return None


def _write_point(path: Path, key: str, case: SweepCase, options: Mapping[str, Any],
                 result: Mapping[str, float]) -> None:
    from wheelrail import __version__
    from wheelrail.io import write_json

    write_json(path, {
        "key": key, "wheelrail_version": __version__, "case": case.to_dict(),
        "options": dict(options),
        "result": {f: result[f] for f in (*CSV_COLUMNS, "period_s")},
        "wall_time_s": result.get("wall_time_s"),
        "finished": datetime.now(UTC).isoformat(timespec="seconds"),
    })


# --------------------------------------------------------------------------- executors


def _default_workers() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        return os.cpu_count() or 1


def _limit_threads(n_threads: int) -> None:
    """Worker initializer: share the cores between processes, not threads.

    The BLAS library is already loaded when the initializer runs (unpickling it
    imports numpy), so its thread pool is limited through threadpoolctl; the
    environment variables cover libraries loaded later. Oversubscribed BLAS
    threads made the Fig. 3.3 sweep 3.8x slower on 2 cores (157 s vs 41.5 s).
    """
    from threadpoolctl import threadpool_limits

    for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS",
                "NUMBA_NUM_THREADS"):
        os.environ.setdefault(var, str(n_threads))
    threadpool_limits(limits=n_threads)


def process_pool(workers: int | None = None) -> _ProcessPoolExecutor:
    """A local process pool for sweeps.

    Uses the ``spawn`` start method: safe with numba and threaded BLAS (no
    fork of a process with threads), and each worker starts from the current
    environment and ``sys.path`` (a ``forkserver`` keeps the environment of its
    first start). Each worker gets its share of the cores for its threads.

    Parameters
    ----------
    workers : int, optional
        Number of processes; default: all cores available to this process.
    """
    n = _default_workers() if workers is None else int(workers)
    if n < 1:
        raise ParameterError(f"workers must be >= 1, got {workers!r}")
    return _ProcessPoolExecutor(
        max_workers=n, mp_context=multiprocessing.get_context("spawn"),
        initializer=_limit_threads, initargs=(max(1, _default_workers() // n),))


def _is_worker_loss(exc: BaseException) -> bool:
    """True for the exceptions by which an executor reports a dead worker."""
    if isinstance(exc, BrokenProcessPool | CancelledError):
        return True
    # distributed is optional: recognise its exception without importing it
    return type(exc).__name__ == "KilledWorker" and type(exc).__module__.startswith("distributed")


# --------------------------------------------------------------------------- progress


class _Progress:
    """Progress on stderr: a rich bar with ETA on a terminal, else plain lines."""

    def __init__(self, total: int, done: int, enabled: bool, description: str) -> None:
        self.total, self.done, self.enabled = total, done, enabled
        self.description = description
        self._t0 = time.perf_counter()
        self._start_done = done
        self._bar: Any = None
        self._task: Any = None
        self._every = max(1, total // 20)

    def __enter__(self) -> _Progress:
        if not self.enabled:
            return self
        print(f"{self.description}: {self.total} points, {self.done} already done, "
              f"{self.total - self.done} to compute", file=sys.stderr)
        if sys.stderr.isatty():
            from rich.console import Console
            from rich.progress import (
                BarColumn,
                MofNCompleteColumn,
                Progress,
                TextColumn,
                TimeElapsedColumn,
                TimeRemainingColumn,
            )

            self._bar = Progress(TextColumn("{task.description}"), BarColumn(),
                                 MofNCompleteColumn(), TimeElapsedColumn(), TextColumn("ETA"),
                                 TimeRemainingColumn(), console=Console(stderr=True))
            self._bar.start()
            self._task = self._bar.add_task(self.description, total=self.total,
                                            completed=self.done)
        return self

    def advance(self) -> None:
        self.done += 1
        if not self.enabled:
            return
        if self._bar is not None:
            self._bar.update(self._task, completed=self.done)
        elif (self.done - self._start_done) % self._every == 0 or self.done == self.total:
            elapsed = time.perf_counter() - self._t0
            rate = (self.done - self._start_done) / elapsed if elapsed > 0 else 0.0
            eta = (self.total - self.done) / rate if rate > 0 else math.nan
            print(f"{self.description}: {self.done}/{self.total} points, "
                  f"{elapsed:.0f} s elapsed, ETA {eta:.0f} s", file=sys.stderr)

    def __exit__(self, *exc: object) -> None:
        if self._bar is not None:
            self._bar.stop()


# --------------------------------------------------------------------------- sweep


ExecutorSpec = Executor | Callable[[], Executor] | None
"""An executor to use as is, a factory making a fresh one per attempt, or None
(a :func:`process_pool` per attempt)."""


@contextmanager
def _executor_for_attempt(spec: ExecutorSpec, workers: int | None) -> Iterator[Executor]:
    if isinstance(spec, Executor):
        yield spec  # owned by the caller: not shut down here
        return
    ex = spec() if spec is not None else process_pool(workers)
    try:
        yield ex
    finally:
        ex.shutdown(wait=False, cancel_futures=True)


def run_sweep(
    params: Parameters,
    cases: Iterable[SweepCase],
    *,
    out_dir: str | Path,
    executor: ExecutorSpec = None,
    workers: int | None = None,
    progress: bool = True,
    simulate_options: Mapping[str, Any] | None = None,
    cache: GreenCache | None = None,
    max_restarts: int = MAX_RESTARTS,
) -> xr.Dataset:
    """Run every case (those not already on disk), then assemble the table.

    Parameters
    ----------
    params : Parameters
        Track and wheel.
    cases : iterable of SweepCase
        The points; duplicates are run once. Their order is the table's.
    out_dir : path
        Output folder: ``points/<key>.json`` (one per case, written as soon
        as it finishes), ``sweep.csv`` (columns :data:`CSV_COLUMNS`) and
        ``sweep.nc``.
    executor : Executor, callable or None
        A :class:`concurrent.futures.Executor` (used as is and not shut
        down, e.g. ``distributed.Client(address).get_executor()``), a factory
        returning a fresh executor for each attempt, or None for
        :func:`process_pool`.
    workers : int, optional
        Processes of the default pool (default: all cores).
    progress : bool
        Progress bar with ETA on stderr (plain lines when not a terminal).
    simulate_options : mapping, optional
        Keyword arguments of :func:`wheelrail.solve.simulate` common to all
        cases (:data:`SIMULATE_OPTIONS`); part of each case's key.
    cache : GreenCache, optional
        Green-matrix cache passed to ``simulate`` (None: none; not part of
        the key, since it does not change results). Workers share one folder
        safely (the cache writes atomically).
    max_restarts : int
        How many times the remaining cases are resubmitted after workers
        died (:class:`~concurrent.futures.process.BrokenProcessPool`,
        ``distributed.KilledWorker``).

    Returns
    -------
    xarray.Dataset
        Dimension ``case``; coordinates ``speed_m_s``, ``wavelength_m``,
        ``amplitude_m``, ``key``; one variable per result field, with
        ``units`` and ``long_name``; provenance in the attributes.

    Raises
    ------
    SweepError
        Some cases raised an error, or workers kept dying; the finished
        points are kept and a re-run computes only the others.
    SweepInterrupted
        On Ctrl-C, after the executor is shut down; finished points are kept.
    """
    out = Path(out_dir)
    points_dir = out / "points"
    options = _check_options(simulate_options)
    unique = list(dict.fromkeys(cases))
    if not unique:
        raise ParameterError("a sweep needs at least one case, got none")
    keys = [case_key(params, c, options) for c in unique]
    results: dict[str, dict[str, float]] = {}
    for key in keys:
        found = _read_point(points_dir / f"{key}.json", key)
        if found is not None:
            results[key] = found
    todo = {k: c for k, c in zip(keys, unique, strict=True) if k not in results}

    if todo:
        points_dir.mkdir(parents=True, exist_ok=True)
        _compute(params, todo, options, cache, points_dir, results, executor=executor,
                 workers=workers, progress=progress, max_restarts=max_restarts,
                 total=len(keys))
    elif progress:
        print(f"sweep: all {len(keys)} points already computed in {points_dir}",
              file=sys.stderr)

    ds = _assemble(params, unique, keys, results, options)
    from wheelrail.io import write_csv, write_netcdf

    write_csv(out / "sweep.csv", {c: ds[c].values for c in CSV_COLUMNS})
    write_netcdf(out / "sweep.nc", ds)
    return ds


def _compute(params: Parameters, todo: dict[str, SweepCase], options: dict[str, Any],
             cache: GreenCache | None, points_dir: Path, results: dict[str, dict[str, float]], *,
             executor: ExecutorSpec, workers: int | None, progress: bool,
             max_restarts: int, total: int) -> None:
    """Submit the missing cases; write each point as it completes; retry on worker loss."""
    failures: dict[str, tuple[SweepCase, BaseException]] = {}
    restarts = 0
    resume = (f"the {{done}} finished points are kept in {points_dir}; run the same sweep "
              "again to compute only the missing ones")
    with _Progress(total, total - len(todo), progress, "sweep") as bar:
        while todo:
            lost = False
            futures: dict[Future[dict[str, float]], str] = {}
            try:
                with _executor_for_attempt(executor, workers) as ex:
                    try:
                        for key, case in todo.items():
                            futures[ex.submit(run_case, params, case, options, cache)] = key
                    except BrokenProcessPool:
                        lost = True
                    for fut in as_completed(futures):
                        key = futures[fut]
                        try:
                            result = fut.result()
                        except Exception as exc:
                            if _is_worker_loss(exc):
                                lost = True
                                continue
                            failures[key] = (todo[key], exc)
                        else:
                            _write_point(points_dir / f"{key}.json", key, todo[key], options,
                                         result)
                            results[key] = result
                        del todo[key]
                        bar.advance()
            except KeyboardInterrupt:
                for fut in futures:
                    fut.cancel()
                raise SweepInterrupted(
                    "sweep interrupted; " + resume.format(done=len(results))) from None
            if todo and not lost:  # pragma: no cover - every future is accounted for
                raise SweepError(f"{len(todo)} cases neither finished nor failed")
            if todo:
                restarts += 1
                if restarts > max_restarts:
                    raise SweepError(
                        f"workers died {restarts} times; {len(todo)} points missing; "
                        + resume.format(done=len(results)))
                print(f"wheelrail: warning: a worker died; resubmitting the {len(todo)} "
                      f"remaining cases (restart {restarts} of {max_restarts})",
                      file=sys.stderr)
    if failures:
        first_case, first_exc = next(iter(failures.values()))
        raise SweepError(
            f"{len(failures)} of {total} cases failed; first ({first_case.label()}): "
            f"{type(first_exc).__name__}: {first_exc}; " + resume.format(done=len(results)))


def _assemble(params: Parameters, cases: Sequence[SweepCase], keys: Sequence[str],
              results: Mapping[str, Mapping[str, float]], options: Mapping[str, Any]
              ) -> xr.Dataset:
    import xarray as xr

    from wheelrail.io import provenance

    def var(name: str) -> tuple[str, np.ndarray, dict[str, str]]:
        units, long_name = _FIELD_META[name]
        values = np.array([results[k][name] for k in keys], dtype=float)
        return ("case", values, {"units": units, "long_name": long_name})

    coords: dict[str, Any] = {name: var(name) for name in CSV_COLUMNS[:3]}
    coords["key"] = ("case", np.array(keys), {"long_name": "stable case key (point file name)"})
    data = {name: var(name) for name in RESULT_FIELDS}
    ds = xr.Dataset(data, coords=coords)
    ds.attrs.update(provenance(params, simulate_options=dict(options), n_cases=len(cases)))
    ds.attrs["description"] = "wheelrail sweep: steady-state contact force per case"
    return ds


# --------------------------------------------------------------------------- analysis


@dataclass(frozen=True)
class LocalMaximum:
    """A local maximum of a sampled curve, refined by a parabola through 3 samples.

    Attributes
    ----------
    x, y : float
        Vertex of the parabola through the sample and its two neighbours.
    index : int
        Index of the highest sample (in the x-sorted order).
    x_sample, y_sample : float
        That sample.
    prominence : float
        Height above the higher of the two minima that separate it from
        higher ground (as :func:`scipy.signal.peak_prominences`).
    """

    x: float
    y: float
    index: int
    x_sample: float
    y_sample: float
    prominence: float


def find_local_maxima(x: Sequence[float] | np.ndarray, y: Sequence[float] | np.ndarray, *,
                      min_prominence: float = 0.0) -> list[LocalMaximum]:
    """Interior local maxima of ``y(x)``, refined by parabolic interpolation.

    Used on the effective force against speed (seed paper Fig. 3.3) to find
    the parametric resonance and its sub-harmonics (physics.md §10 T1-T3).

    Parameters
    ----------
    x, y : array_like
        Samples (any order; sorted by ``x`` here). ``x`` need not be uniform.
    min_prominence : float
        Keep maxima at least this prominent (same unit as ``y``).

    Returns
    -------
    list of LocalMaximum
        Sorted by ``x``. End points are never maxima (a rise at the edge of
        the range is not a resonance). NaN samples are dropped.
    """
    from scipy.signal import find_peaks

    xa = np.asarray(x, dtype=float)
    ya = np.asarray(y, dtype=float)
    if xa.shape != ya.shape or xa.ndim != 1:
        raise ParameterError(f"x and y must be 1-d of equal length, got {xa.shape}, {ya.shape}")
    keep = np.isfinite(xa) & np.isfinite(ya)
    order = np.argsort(xa[keep], kind="stable")
    xs, ys = xa[keep][order], ya[keep][order]
    if xs.size < 3:
        return []
    peaks, props = find_peaks(ys, prominence=(min_prominence, None))
    found = []
    for i, prom in zip(peaks, props["prominences"], strict=True):
        xv, yv = _parabola_vertex(xs[i - 1:i + 2], ys[i - 1:i + 2])
        found.append(LocalMaximum(x=xv, y=yv, index=int(i), x_sample=float(xs[i]),
                                  y_sample=float(ys[i]), prominence=float(prom)))
    return found


def _parabola_vertex(x3: np.ndarray, y3: np.ndarray) -> tuple[float, float]:
    """Vertex of the parabola through three points (x not necessarily uniform)."""
    x0 = x3[1]
    a, b, c = np.polyfit(x3 - x0, y3, 2)
    if a >= 0:  # flat top (equal neighbours): keep the sample
        return float(x3[1]), float(y3[1])
    xv = -b / (2 * a)
    xv = float(np.clip(xv, x3[0] - x0, x3[2] - x0))
    return float(x0 + xv), float(a * xv * xv + b * xv + c)


def contact_loss_onset(amplitude_m: Sequence[float] | np.ndarray,
                       min_force_n: Sequence[float] | np.ndarray,
                       loss_fraction: Sequence[float] | np.ndarray) -> float | None:
    """Corrugation amplitude at which contact loss starts (seed paper Fig. 3.7).

    Below the onset the minimum force falls linearly with the amplitude
    (physics.md §10 T12). The onset is where the straight line through the
    last two samples in contact reaches zero, kept inside the bracket
    between the last sample in contact and the first one with loss.

    Parameters
    ----------
    amplitude_m, min_force_n, loss_fraction : array_like
        Samples at one speed and wavelength (any order).

    Returns
    -------
    float or None
        Amplitude [m]; None if no sample loses contact. If the first sample
        already loses contact, that amplitude (an upper bound).
    """
    a = np.asarray(amplitude_m, dtype=float)
    q = np.asarray(min_force_n, dtype=float)
    f = np.asarray(loss_fraction, dtype=float)
    order = np.argsort(a, kind="stable")
    a, q, f = a[order], q[order], f[order]
    lost = np.flatnonzero(f > 0)
    if lost.size == 0:
        return None
    first = int(lost[0])
    if first == 0:
        return float(a[0])
    if first == 1:
        return float(a[0] + (a[1] - a[0]) * q[0] / (q[0] - q[1])) if q[0] > q[1] else float(a[1])
    slope = (q[first - 1] - q[first - 2]) / (a[first - 1] - a[first - 2])
    if slope >= 0:
        return float(a[first])
    onset = a[first - 1] - q[first - 1] / slope
    return float(np.clip(onset, a[first - 1], a[first]))
