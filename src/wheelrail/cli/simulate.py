"""``wheelrail simulate``: one moving-wheel simulation to steady state."""

from __future__ import annotations

from enum import StrEnum
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from wheelrail.cli._app import (
    CacheDirOption,
    NoCacheOption,
    NoStaticCorrectionOption,
    OutOption,
    TrackOption,
    app,
    load_track,
    make_cache,
)

if TYPE_CHECKING:
    from wheelrail.contact import RoughnessProfile


class RoughnessKind(StrEnum):
    """Kinds of rail excitation."""

    smooth = "smooth"
    sine = "sine"
    file = "file"


class SolverKind(StrEnum):
    """Time-domain solvers."""

    green = "green"
    fe = "fe"


class StartKind(StrEnum):
    """Initial conditions."""

    static = "static"
    rest = "rest"


class ModelKind(StrEnum):
    """Track models."""

    full = "full"
    timo_vrot = "timo_vrot"
    timo_v = "timo_v"
    euler_v = "euler_v"


def make_roughness(kind: RoughnessKind, wavelength: float | None, amplitude: float | None,
                   roughness_file: Path | None) -> RoughnessProfile | None:
    """The roughness profile the options describe (None for a smooth rail)."""
    from wheelrail.contact import SineRoughness, load_roughness_csv
    from wheelrail.errors import ParameterError

    if kind is RoughnessKind.sine:
        if wavelength is None or amplitude is None:
            raise ParameterError("--roughness sine needs --wavelength and --amplitude")
        return SineRoughness(wavelength, amplitude)
    if kind is RoughnessKind.file:
        if roughness_file is None:
            raise ParameterError("--roughness file needs --roughness-file")
        return load_roughness_csv(roughness_file)
    if wavelength is not None or amplitude is not None or roughness_file is not None:
        raise ParameterError("--wavelength/--amplitude/--roughness-file need --roughness sine "
                             "or file")
    return None


@app.command()
def simulate(
    speed: Annotated[float, typer.Option("--speed", help="Wheel speed V [m/s].")],
    out: OutOption,
    track: TrackOption = None,
    roughness: Annotated[RoughnessKind, typer.Option(help="Rail excitation.")] =
    RoughnessKind.smooth,
    wavelength: Annotated[float | None, typer.Option(help="Corrugation wavelength [m].")] = None,
    amplitude: Annotated[float | None, typer.Option(help="Corrugation amplitude [m].")] = None,
    roughness_file: Annotated[Path | None, typer.Option(
        help="CSV with columns position_m,roughness_m (depression +).")] = None,
    no_wheel_radius: Annotated[bool, typer.Option(
        "--no-wheel-radius", help="Use the plain roughness (no wheel-radius filter).")] = False,
    constant_hertz: Annotated[bool, typer.Option(
        "--constant-hertz", help="Keep C_H constant along the profile.")] = False,
    bays: Annotated[int, typer.Option(help="Sleeper bays travelled.")] = 40,
    step: Annotated[float | None, typer.Option(
        help="Sample step [mm] (default 0.5 below 16 m/s, 1 above).")] = None,
    start: Annotated[StartKind, typer.Option(help="Initial conditions.")] = StartKind.static,
    solver: Annotated[SolverKind, typer.Option(help="Track response.")] = SolverKind.green,
    model: Annotated[ModelKind, typer.Option(help="Track model.")] = ModelKind.full,
    memory: Annotated[float, typer.Option(help="Green-matrix memory [ms].")] = 50.0,
    no_static_correction: NoStaticCorrectionOption = False,
    cache_dir: CacheDirOption = None,
    no_cache: NoCacheOption = False,
) -> None:
    """Simulate the wheel at constant speed to steady state; write time series and spectrum."""
    from wheelrail.io import write_simulation
    from wheelrail.solve import simulate as run

    params = load_track(track)
    profile = make_roughness(roughness, wavelength, amplitude, roughness_file)
    sim = run(params, speed, roughness=profile, wheel_radius=not no_wheel_radius,
              variable_hertz=not constant_hertz, step=None if step is None else step * 1e-3,
              start=start.value, bays=bays, solver=solver.value,
              cache=make_cache(cache_dir, no_cache), memory=memory * 1e-3, model=model.value,
              static_correction=not no_static_correction)
    write_simulation(out, sim)
    from wheelrail.plot import plot_simulation

    plot_simulation(sim, out)
    s = sim.summary
    h = s["harmonics"]
    typer.echo(f"V = {s['speed_m_s']:g} m/s, {s['roughness']}, solver {s['solver']}")
    typer.echo(f"  Q mean {s['mean_force_n'] / 1e3:.3f} kN, max {s['max_force_n'] / 1e3:.3f} kN, "
               f"min {s['min_force_n'] / 1e3:.3f} kN")
    typer.echo(f"  effective force (RMS of Q - Q0) {s['effective_force_n']:.1f} N, "
               f"contact loss {s['contact_loss_fraction']:.1%}")
    for k, hk in enumerate(h[:3], start=1):
        typer.echo(f"  harmonic {k}: {hk['frequency_hz']:.1f} Hz, {hk['amplitude_n']:.1f} N")
    typer.echo(f"  wrote {out}/timeseries.csv, summary.json, simulation.nc, *.png "
               f"({s['wall_time_s']:.2f} s)")
