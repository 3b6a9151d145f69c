"""``wheelrail receptance``: receptances and moving-irregularity response (seed paper Fig. 3.1)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any

import typer

from wheelrail.cli._app import OutOption, TrackOption, app, load_track

RECEPTANCE_COLUMNS = (
    "frequency_hz",
    "rail_sleeper_re", "rail_sleeper_im", "rail_midspan_re", "rail_midspan_im",
    "wheel_re", "wheel_im", "contact_re", "contact_im",
)
"""Columns of ``receptance.csv`` [Hz, m/N], in order."""

MOVING_IRREGULARITY_COLUMNS = (
    "frequency_hz",
    "force_sleeper_abs", "force_midspan_abs",
    "wheel_sleeper_abs", "wheel_midspan_abs",
    "rail_sleeper_abs", "rail_midspan_abs",
)
"""Columns of ``moving_irregularity.csv`` [Hz, N/m, m/m], in order."""

_MODELS = ("full", "timo_vrot", "timo_v", "euler_v")
_METHODS = ("infinite", "finite", "fe")


@app.command()
def receptance(
    out: OutOption,
    track: TrackOption = None,
    model: Annotated[str, typer.Option(
        "--model", help="Track model: full | timo_vrot | timo_v | euler_v.")] = "full",
    method: Annotated[str, typer.Option(
        "--method", help="Rail receptance: infinite (exact, periodic) | finite (N bays, "
        "free ends) | fe (finite elements).")] = "infinite",
    bays: Annotated[int, typer.Option(
        "--bays", help="Bays of the finite / finite-element track.")] = 40,
    fmin: Annotated[float, typer.Option("--fmin", help="Lowest frequency \\[Hz].")] = 1.0,
    fmax: Annotated[float, typer.Option("--fmax", help="Highest frequency \\[Hz].")] = 3000.0,
    df: Annotated[float, typer.Option("--df", help="Frequency step \\[Hz].")] = 1.0,
) -> None:
    """Rail, wheel and contact receptances; contact force and displacements per roughness.

    Writes DIR/receptance.csv, DIR/moving_irregularity.csv, DIR/receptance.nc,
    DIR/summary.json and the plots receptances.png (Fig. 3.1a),
    displacements.png (3.1b), contact_force.png (3.1c) and
    model_comparison.png (the four track models around the pinned-pinned
    resonance, mid-span).
    """
    from wheelrail.errors import ParameterError

    if model not in _MODELS:
        raise ParameterError(f"--model must be one of {', '.join(_MODELS)}, got {model!r}")
    if method not in _METHODS:
        raise ParameterError(f"--method must be one of {', '.join(_METHODS)}, got {method!r}")

    from wheelrail.analysis import frequency_response_features
    from wheelrail.io import write_csv, write_json, write_netcdf
    from wheelrail.track import (
        PINNED_PINNED_BAND_HZ,
        frequency_grid,
        frequency_response,
        model_comparison,
    )

    freqs = frequency_grid(fmin, fmax, df)
    params = load_track(track)
    ds = frequency_response(params, freqs, model, method, n_bays=bays)
    summary = frequency_response_features(ds)
    lo, hi = PINNED_PINNED_BAND_HZ
    comparison = model_comparison(params, frequency_grid(lo, hi, min(df, 1.0)),
                                  method=method, n_bays=bays)

    out.mkdir(parents=True, exist_ok=True)
    rail = ds["rail_receptance"].values
    wheel, contact = ds["wheel_receptance"].values, ds["contact_receptance"].values
    write_csv(out / "receptance.csv", dict(zip(RECEPTANCE_COLUMNS, (
        freqs, rail[:, 0].real, rail[:, 0].imag, rail[:, 1].real, rail[:, 1].imag,
        wheel.real, wheel.imag, contact.real, contact.imag), strict=True)))
    write_csv(out / "moving_irregularity.csv", dict(zip(MOVING_IRREGULARITY_COLUMNS, (
        freqs,
        *abs(ds["force_per_roughness"].values.T),
        *abs(ds["wheel_per_roughness"].values.T),
        *abs(ds["rail_per_roughness"].values.T)), strict=True)))
    nc = ds.assign(model_comparison_receptance=comparison["rail_receptance"].rename(
        frequency="comparison_frequency")).assign_coords(
        comparison_frequency=("comparison_frequency", comparison["frequency"].values,
                              {"units": "Hz", "long_name": "frequency of the model comparison"}))
    nc["model_comparison_receptance"].attrs.update(
        long_name=f"rail point receptance of each track model at x = {comparison.attrs['x']:g} m")
    write_netcdf(out / "receptance.nc", nc)
    write_json(out / "summary.json", summary)
    _plots(ds, comparison, out)
    typer.echo(_table(summary, out))


def _plots(ds: Any, comparison: Any, out: Path) -> None:
    from wheelrail.plot import (
        plot_displacement_ratios,
        plot_force_ratio,
        plot_model_comparison,
        plot_receptances,
        save_figure,
    )

    for name, fn, data in (("receptances.png", plot_receptances, ds),
                           ("displacements.png", plot_displacement_ratios, ds),
                           ("contact_force.png", plot_force_ratio, ds),
                           ("model_comparison.png", plot_model_comparison, comparison)):
        save_figure(fn(data), out / name, dpi=120)


def _table(summary: dict[str, Any], out: Path) -> str:
    lines = [f"model {summary['model']}, method {summary['method']}"
             + (f", {summary['n_bays']} bays" if summary["method"] != "infinite" else ""),
             f"{'position':<9} {'kind':<15} {'quantity':<40} {'f [Hz]':>9}"]
    lines += [f"{e['position']:<9} {e['kind']:<15} {e['quantity']:<40} {e['frequency_hz']:>9.1f}"
              for e in summary["features"]]
    lines.append(f"wrote {out}/receptance.csv, moving_irregularity.csv, receptance.nc, "
                 "summary.json, receptances.png, displacements.png, contact_force.png, "
                 "model_comparison.png")
    return "\n".join(lines)
