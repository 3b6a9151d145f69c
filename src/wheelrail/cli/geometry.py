"""``wheelrail geometry``: wheel-radius filter and Hertz constant on a corrugation (Fig. 2.2b–c)."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from wheelrail.cli._app import OutOption, TrackOption, app, load_track

if TYPE_CHECKING:
    import xarray as xr

CSV_COLUMNS = (
    "x_m",
    "roughness_m",
    "equivalent_roughness_m",
    "contact_shift_m",
    "contact_angle_rad",
    "hertz_constant_n_per_m1p5",
)
"""Columns of ``geometry.csv``, in order."""


@app.command()
def geometry(
    wavelength: Annotated[float, typer.Option(
        "--wavelength", help="Corrugation wavelength L \\[m].")],
    amplitude: Annotated[float, typer.Option(
        "--amplitude",
        help="Corrugation amplitude A \\[m] (r = A sin 2πx/L, depression positive).")],
    out: OutOption,
    radius: Annotated[float | None, typer.Option(
        "--radius", help="Wheel radius R \\[m]; default: the track's wheel.R.")] = None,
    load: Annotated[float | None, typer.Option(
        "--load", help="Static load Q \\[N] for the contact stiffness; default: wheel.Q0.")] = None,
    track: TrackOption = None,
) -> None:
    """Equivalent roughness and Hertz constant over two corrugation wavelengths (physics.md §8-9).

    Writes DIR/geometry.csv, DIR/summary.json, DIR/equivalent_roughness.png
    (like the seed paper's Fig. 2.2b) and DIR/contact_stiffness.png (Fig. 2.2c).
    """
    from wheelrail.contact import corrugation_geometry, corrugation_summary
    from wheelrail.io import write_csv, write_json

    params = load_track(track)
    ds = corrugation_geometry(params, wavelength, amplitude, radius=radius, load=load)
    summary = corrugation_summary(ds)
    out.mkdir(parents=True, exist_ok=True)
    write_csv(out / "geometry.csv", dict(zip(CSV_COLUMNS, (
        ds["x"].values,
        ds["roughness"].values,
        ds["equivalent_roughness"].values,
        ds["contact_shift"].values,
        ds["contact_angle"].values,
        ds["hertz_constant"].values,
    ), strict=True)))
    write_json(out / "summary.json", summary)
    _plots(ds, out)
    a = summary["assumptions"]
    typer.echo(
        f"corrugation L = {summary['wavelength_m']:g} m, A = {summary['amplitude_m']:g} m; "
        f"wheel R = {summary['wheel_radius_m']:g} m, Q = {summary['load_n']:g} N\n"
        f"  max(r - Δr)          = {summary['max_roughness_minus_equivalent_um']:.4f} µm "
        f"(small-slope estimate R A²k²/2 = {summary['small_slope_estimate_um']:.4f} µm)\n"
        f"  max |contact shift|  = {summary['max_abs_contact_shift_m'] * 1e3:.4f} mm\n"
        f"  C_H valley / hill    = {summary['hertz_constant_valley_n_per_m1p5']:.4e} / "
        f"{summary['hertz_constant_hill_n_per_m1p5']:.4e} N/m^1.5 "
        f"(straight rail {summary['hertz_constant_straight_rail_n_per_m1p5']:.4e})\n"
        f"  k_H valley / hill    = {summary['contact_stiffness_valley_n_per_m']:.4e} / "
        f"{summary['contact_stiffness_hill_n_per_m']:.4e} N/m\n"
        f"  assumptions: E = {a['young_modulus_pa']:g} Pa, nu = {a['poisson_ratio']:g}, "
        f"rail crown R_ry = {a['rail_crown_radius_m']} m, "
        f"wheel transverse R_wy = {a['wheel_transverse_radius_m']}, "
        f"explicit C_H = {a['explicit_hertz_constant_n_per_m1p5']}\n"
        f"  wrote {out / 'geometry.csv'}, summary.json, equivalent_roughness.png, "
        "contact_stiffness.png"
    )


def _plots(ds: xr.Dataset, out: Path) -> None:
    """Write the two PNG figures (Fig. 2.2b and 2.2c)."""
    from wheelrail.plot import plot_equivalent_roughness, plot_hertz_along, save_figure

    for name, fn in (("equivalent_roughness.png", plot_equivalent_roughness),
                     ("contact_stiffness.png", plot_hertz_along)):
        save_figure(fn(ds), out / name, dpi=120)
