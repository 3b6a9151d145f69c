"""``wheelrail sweep``: many simulations over speed (and corrugation amplitude).

A thin layer over :func:`wheelrail.analysis.run_sweep`: on a local process
pool by default, or on a Dask cluster with ``--scheduler``. Resumable: run
the same command again after an interruption and only the missing points are
computed.
"""

from __future__ import annotations

import sys
from collections.abc import Iterator
from contextlib import ExitStack, contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from wheelrail.cli._app import (
    CacheDirOption,
    NoCacheOption,
    NoStaticCorrectionOption,
    OutOption,
    QuietOption,
    TrackOption,
    app,
    load_track,
    make_cache,
)
from wheelrail.errors import ConfigError, ParameterError

if TYPE_CHECKING:
    from concurrent.futures import Executor

    import xarray as xr

MAX_AMPLITUDE_PLOTS = 6
"""At most this many speeds get their own force-against-amplitude plot."""


@contextmanager
def scheduler_executor(address: str) -> Iterator[Executor]:
    """A :class:`concurrent.futures.Executor` on the Dask scheduler at ``address``.

    A context manager: the client is closed on exit. Raises
    :class:`ConfigError` if dask distributed is not installed or the
    scheduler cannot be reached.
    """
    try:
        from distributed import Client
    except ImportError:
        raise ConfigError(
            "--scheduler needs dask distributed, which is not installed; "
            "install it with: pip install 'wheelrail[cluster]'") from None
    try:
        client = Client(address, timeout="20s")
    except (OSError, TimeoutError, ValueError) as exc:
        raise ConfigError(f"cannot connect to the Dask scheduler at {address!r}: {exc}") from None
    try:
        yield client.get_executor()
    finally:
        client.close()


def sweep_plots(ds: xr.Dataset, out: Path) -> list[Path]:
    """Write the Fig. 3.3- and Fig. 3.7-style plots that the sweep's shape allows."""
    import numpy as np

    from wheelrail.plot import plot_effective_force_vs_speed, plot_force_vs_amplitude, save_figure

    written = []
    speeds = np.unique(ds["speed_m_s"].values)
    if speeds.size > 1:
        written.append(save_figure(plot_effective_force_vs_speed(ds), out / "sweep_speed.png"))
    if np.unique(ds["amplitude_m"].values).size > 1:
        if speeds.size == 1:
            written.append(save_figure(plot_force_vs_amplitude(ds), out / "sweep_amplitude.png"))
        else:
            for v in speeds[:MAX_AMPLITUDE_PLOTS]:
                ax = plot_force_vs_amplitude(ds, speed_m_s=float(v))
                written.append(save_figure(ax, out / f"sweep_amplitude_{v:g}mps.png"))
    return written


def _summarise(ds: xr.Dataset) -> None:
    import numpy as np

    from wheelrail.analysis import contact_loss_onset, find_local_maxima

    typer.echo(f"{ds.sizes['case']} points")
    speeds = ds["speed_m_s"].values
    amps = ds["amplitude_m"].values
    if np.unique(speeds).size > 1 and np.unique(amps).size == 1:
        maxima = find_local_maxima(speeds, ds["effective_force_n"].values)
        if maxima:
            typer.echo("local maxima of the effective force (parabolic refinement):")
            for m in sorted(maxima, key=lambda m: -m.y):
                typer.echo(f"  {m.x:7.2f} m/s  {m.y / 1e3:9.3f} kN")
    if np.unique(amps).size > 1:
        for v in np.unique(speeds):
            sel = speeds == v
            onset = contact_loss_onset(amps[sel], ds["min_force_n"].values[sel],
                                       ds["contact_loss_fraction"].values[sel])
            text = "no contact loss" if onset is None else f"{onset * 1e6:.2f} µm"
            typer.echo(f"  {v:g} m/s: contact loss onset: {text}")


@app.command()
def sweep(
    speeds: Annotated[str, typer.Option(
        "--speeds", help="Speeds (m/s): start:stop:step (stop inclusive), or a comma list "
        "(e.g. 8:80:0.5 or 15,29,60).")],
    out: OutOption,
    amplitudes: Annotated[str | None, typer.Option(
        "--amplitudes", help="Corrugation amplitudes (m), same syntax (e.g. 0:100e-6:5e-6); "
        "needs --wavelength.")] = None,
    wavelength: Annotated[float | None, typer.Option(
        "--wavelength", help="Corrugation wavelength in m (e.g. 0.06); needs --amplitudes.")
    ] = None,
    track: TrackOption = None,
    workers: Annotated[int | None, typer.Option(
        "--workers", help="Local worker processes (default: all cores).")] = None,
    scheduler: Annotated[str | None, typer.Option(
        "--scheduler", help="Run on the Dask cluster at this address (tcp://HOST:PORT) instead "
        "of a local process pool.")] = None,
    cache_dir: CacheDirOption = None,
    no_cache: NoCacheOption = False,
    wheel_radius: Annotated[bool, typer.Option(
        "--wheel-radius/--no-wheel-radius",
        help="Equivalent roughness with the wheel-radius filter (default) or plain roughness.")
    ] = True,
    constant_hertz: Annotated[bool, typer.Option(
        "--constant-hertz", help="Keep C_H constant along the corrugation.")] = False,
    bays: Annotated[int | None, typer.Option(
        "--bays", help="Sleeper bays travelled per simulation (default 40).")] = None,
    step: Annotated[float | None, typer.Option(
        "--step", help="Sample step in mm (default 0.5 below 16 m/s, 1 above).")] = None,
    no_static_correction: NoStaticCorrectionOption = False,
    quiet: QuietOption = False,
) -> None:
    """Simulate every speed (× amplitude), resumable; write sweep.csv, sweep.nc and plots.

    A smooth rail is written wavelength_m = nan, amplitude_m = 0. Stopped
    half-way (Ctrl-C, kill), the same command computes only the missing points.
    """
    from wheelrail.analysis import SweepInterrupted, parse_values, run_sweep, sweep_cases

    if (amplitudes is None) != (wavelength is None):
        raise ParameterError("--amplitudes and --wavelength must be given together")
    if workers is not None and scheduler is not None:
        raise ParameterError("--workers is for the local pool; with --scheduler the cluster's "
                             "workers are used")
    params = load_track(track)
    cases = sweep_cases(
        parse_values(speeds, name="--speeds", unit="m/s"),
        None if amplitudes is None else parse_values(amplitudes, name="--amplitudes", unit="m"),
        wavelength)
    cache = make_cache(cache_dir, no_cache)
    options: dict[str, object] = {"wheel_radius": wheel_radius,
                                  "variable_hertz": not constant_hertz}
    if bays is not None:
        options["bays"] = bays
    if step is not None:
        options["step"] = step * 1e-3
    if no_static_correction:
        options["static_correction"] = False
    try:
        with ExitStack() as stack:
            executor = (stack.enter_context(scheduler_executor(scheduler))
                        if scheduler is not None else None)
            ds = run_sweep(params, cases, out_dir=out, executor=executor, workers=workers,
                           progress=not quiet, simulate_options=options, cache=cache)
    except SweepInterrupted as exc:
        print(f"wheelrail: {exc}", file=sys.stderr)
        raise typer.Exit(130) from None
    plots = sweep_plots(ds, out)
    _summarise(ds)
    typer.echo(f"wrote {out / 'sweep.csv'}, {out / 'sweep.nc'}"
               + "".join(f", {p.name}" for p in plots))
