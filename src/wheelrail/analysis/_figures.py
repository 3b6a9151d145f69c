"""The seed paper's figure builders, registered with :func:`wheelrail.analysis.figure_builder`.

One builder per paper figure group (2.2b–c, 3.1a–c, 3.2a–c, 3.3, 3.4, 3.5,
3.6, 3.7). Each calls the library (``wheelrail.contact``, ``wheelrail.track``,
``wheelrail.solve``, the sweeps of :mod:`wheelrail.analysis._sweep`), writes
PNGs and the data behind them, and returns comparisons with physics.md §10.

Where a quantity has to be picked out of a list of found features (e.g. "the
second track resonance"), the builder uses an identification window stated in
its comparison note; windows are wide bands around the physical mechanism,
not tolerances.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from wheelrail.analysis._report import (
    BuildContext,
    Comparison,
    FigureOutput,
    figure_builder,
)
from wheelrail.errors import ParameterError

if TYPE_CHECKING:
    import xarray as xr

    from wheelrail.solve import Simulation

# =========================================================================== helpers


def _window(sim: Simulation) -> tuple[np.ndarray, xr.Dataset]:
    ds = sim.dataset
    return ds["in_analysis_window"].values.astype(bool), ds


def _timeseries_columns(sim: Simulation) -> dict[str, Any]:
    sel, ds = _window(sim)
    return {"time_s": ds["time"].values[sel], "position_m": ds["position"].values[sel],
            "contact_force_n": ds["contact_force"].values[sel],
            "wheel_displacement_m": ds["wheel_displacement"].values[sel],
            "rail_displacement_m": ds["rail_displacement"].values[sel],
            "equivalent_roughness_m": ds["equivalent_roughness"].values[sel]}


def _spectrum_columns(sim: Simulation) -> dict[str, Any]:
    h = sim.summary["harmonics"]
    return {"frequency_hz": [e["frequency_hz"] for e in h],
            "amplitude_n": [e["amplitude_n"] for e in h]}


def _offset_from_sleeper(x: float, d: float) -> float:
    """Position relative to the nearest sleeper, in ``[-d/2, d/2)`` [m]."""
    return (x + 0.5 * d) % d - 0.5 * d


def _argmin_offset_mm(sim: Simulation, variable: str, d: float) -> float:
    sel, ds = _window(sim)
    i = int(np.argmin(ds[variable].values[sel]))
    return 1e3 * _offset_from_sleeper(float(ds["position"].values[sel][i]), d)


def _peak_to_peak(sim: Simulation, variable: str) -> float:
    sel, ds = _window(sim)
    v = ds[variable].values[sel]
    return float(v.max() - v.min())


def _harmonic_ratio(sim: Simulation, d: float) -> float:
    from wheelrail.analysis._sweep import harmonic_amplitudes

    a1, a2, _ = harmonic_amplitudes(sim.summary["harmonics"], sim.summary["speed_m_s"] / d)
    return a2 / a1


def _simulation_figures(ctx: BuildContext, sim: Simulation, name: str) -> list[Path]:
    from wheelrail.plot import plot_contact_force, plot_displacements, plot_spectrum

    return [ctx.save(plot_displacements(sim), f"{name}_displacements"),
            ctx.save(plot_contact_force(sim), f"{name}_force"),
            ctx.save(plot_spectrum(sim), f"{name}_spectrum")]


def _pick(features: list[dict[str, Any]], kind: str, quantity: str, position: str,
          band: tuple[float, float], index: int = 0) -> float | None:
    """Frequency of the ``index``-th feature of that kind in ``band`` [Hz], or None."""
    found = sorted(f["frequency_hz"] for f in features
                   if f["kind"] == kind and f["quantity"] == quantity
                   and f["position"] == position and band[0] <= f["frequency_hz"] <= band[1])
    return float(found[index]) if len(found) > index else None


# =========================================================================== builders


@figure_builder("2.2", "Equivalent roughness and Hertz constant on a corrugation (b–c)")
def _fig_2_2(ctx: BuildContext) -> FigureOutput:
    from wheelrail.contact import corrugation_geometry, corrugation_summary
    from wheelrail.plot import plot_equivalent_roughness, plot_hertz_along

    ds = corrugation_geometry(ctx.params, 0.06, 50e-6)
    s = corrugation_summary(ds)
    images = [ctx.save(plot_equivalent_roughness(ds), "fig2_2b"),
              ctx.save(plot_hertz_along(ds, quantity="hertz_constant"), "fig2_2c")]
    data = [ctx.table("fig2_2", {
        "x_m": ds["x"].values, "roughness_m": ds["roughness"].values,
        "equivalent_roughness_m": ds["equivalent_roughness"].values,
        "hertz_constant_n_per_m1p5": ds["hertz_constant"].values})]
    valley, hill = s["hertz_constant_valley_n_per_m1p5"], s["hertz_constant_hill_n_per_m1p5"]
    comparisons = [
        Comparison("max(roughness − equivalent roughness), 60 mm / 50 µm, R = 0.46 m", 6.27,
                   s["max_roughness_minus_equivalent_um"], "µm", tolerance=0.01,
                   note="physics.md §10 #14"),
        Comparison("C_H valley / C_H hill (Q0 = 100 kN)", (1.0, None), valley / hill,
                   note=f"valley {valley:.4g}, hill {hill:.4g} N/m^1.5: higher in the valley "
                        "(physics.md §10 #15)"),
    ]
    return FigureOutput(images, data, comparisons)


@figure_builder("3.1", "Receptances and moving-irregularity response (a–c)")
def _fig_3_1(ctx: BuildContext) -> FigureOutput:
    from wheelrail.analysis._resonances import frequency_response_features
    from wheelrail.plot import plot_displacement_ratios, plot_force_ratio, plot_receptances
    from wheelrail.track import frequency_grid, frequency_response

    ds = frequency_response(ctx.params, frequency_grid(1.0, 3000.0, 1.0))
    feats = frequency_response_features(ds)["features"]
    images = [ctx.save(plot_receptances(ds), "fig3_1a"),
              ctx.save(plot_displacement_ratios(ds), "fig3_1b"),
              ctx.save(plot_force_ratio(ds), "fig3_1c")]
    cols: dict[str, Any] = {"frequency_hz": ds["frequency"].values}
    for i, pos in enumerate(ds["label"].values):
        for var in ("rail_receptance", "force_per_roughness", "wheel_per_roughness",
                    "rail_per_roughness"):
            cols[f"{var}_{pos}_abs"] = np.abs(ds[var].values[:, i])
    cols["wheel_receptance_abs"] = np.abs(ds["wheel_receptance"].values)
    cols["contact_receptance_abs"] = np.abs(ds["contact_receptance"].values)
    data = [ctx.table("fig3_1", cols)]
    rr, qr = "rail_receptance", "force_per_roughness"
    f = ds["frequency"].values
    f_pp = _pick(feats, "resonance", rr, "midspan", (900.0, 1300.0))
    force_ratio = None
    if f_pp is not None:
        i = int(np.argmin(np.abs(f - f_pp)))
        q = np.abs(ds[qr].values[i])
        force_ratio = float(q[0] / q[1])
    win = "identification window"
    comparisons = [
        Comparison("1st track resonance (sleeper)", 73.0,
                   _pick(feats, "resonance", rr, "sleeper", (20.0, 150.0)), "Hz", 3.0,
                   f"lowest rail-receptance resonance, {win} 20–150 Hz (#1)"),
        Comparison("2nd track resonance (sleeper)", 436.0,
                   _pick(feats, "resonance", rr, "sleeper", (300.0, 700.0)), "Hz", 10.0,
                   f"{win} 300–700 Hz (#2)"),
        Comparison("sleeper anti-resonance (sleeper)", (220.0, 260.0),
                   _pick(feats, "anti-resonance", rr, "sleeper", (150.0, 350.0)), "Hz",
                   note=f"{win} 150–350 Hz (#3)"),
        Comparison("sleeper anti-resonance (mid-span)", (220.0, 260.0),
                   _pick(feats, "anti-resonance", rr, "midspan", (150.0, 350.0)), "Hz",
                   note=f"{win} 150–350 Hz (#3)"),
        Comparison("pinned-pinned resonance (mid-span)", 1075.0, f_pp, "Hz", 10.0,
                   f"{win} 900–1300 Hz (#4)"),
        Comparison("anti-resonance above sleeper", 1120.0,
                   _pick(feats, "anti-resonance", rr, "sleeper", (900.0, 1300.0)), "Hz", 10.0,
                   f"{win} 900–1300 Hz (#5)"),
        Comparison("2nd pinned-pinned (sleeper anti-resonance)", 2872.0,
                   _pick(feats, "anti-resonance", rr, "sleeper", (2500.0, 3000.0)), "Hz", 10.0,
                   f"{win} 2500–3000 Hz (#6)"),
        Comparison("wheel/rail receptance crossing (sleeper)", 48.0,
                   _pick(feats, "crossing", "wheel_receptance|rail_receptance", "sleeper",
                         (1.0, 3000.0)), "Hz", 3.0, "lowest crossing (#8)"),
        *(Comparison(f"contact/rail receptance crossing ({label})", 1000.0,
                     _pick(feats, "crossing", "contact_receptance|rail_receptance", pos,
                           (700.0, 1400.0)), "Hz", 70.0, f"{win} 700–1400 Hz (#9)")
          for pos, label in (("sleeper", "sleeper"), ("midspan", "mid-span"))),
        Comparison("1st system resonance |Q/r| (sleeper)", 48.0,
                   _pick(feats, "resonance", qr, "sleeper", (20.0, 150.0)), "Hz", 2.0,
                   f"{win} 20–150 Hz (#10)"),
        Comparison("2nd system resonance |Q/r| (sleeper)", (215.0, 255.0),
                   _pick(feats, "resonance", qr, "sleeper", (150.0, 350.0)), "Hz",
                   note=f"{win} 150–350 Hz (#11)"),
        Comparison("wheel/rail displacement crossing (sleeper)", 48.0,
                   _pick(feats, "crossing", "wheel_per_roughness|rail_per_roughness",
                         "sleeper", (1.0, 3000.0)), "Hz", 3.0, "lowest crossing (#12)"),
        Comparison("|Q/r| sleeper / mid-span at the pinned-pinned resonance", (1.0, None),
                   force_ratio, note="force higher above the sleeper (#13)"),
    ]
    return FigureOutput(images, data, comparisons)


FIG_3_2_SPEEDS = (15.0, 29.0, 60.0)
"""Speeds of the seed paper's Fig. 3.2 [m/s] (named in its text)."""


@figure_builder("3.2", "Smooth rail: displacements, contact force and spectra (a–c)")
def _fig_3_2(ctx: BuildContext) -> FigureOutput:
    d = ctx.params.sleeper.d
    images: list[Path] = []
    data: list[Path] = []
    comparisons: list[Comparison] = []
    for v in FIG_3_2_SPEEDS:
        sim = ctx.simulate(v)
        name = f"fig3_2_{v:g}mps"
        images += _simulation_figures(ctx, sim, name)
        data += [ctx.table(name, _timeseries_columns(sim)),
                 ctx.table(f"{name}_spectrum", _spectrum_columns(sim))]
        paper_ratio = {15.0: 1.56, 60.0: 1.15}.get(v)
        comparisons.append(Comparison(f"{v:g} m/s: 2nd / 1st harmonic of Q", paper_ratio,
                                      _harmonic_ratio(sim, d),
                                      note="amplitudes at 2V/d and V/d (T4, T5)"))
        comparisons.append(Comparison(
            f"{v:g} m/s: position of minimum rail displacement from the sleeper",
            0.0 if v == 15.0 else (0.0, 0.5e3 * d), _argmin_offset_mm(sim,
                                                                      "rail_displacement", d),
            "mm", note="paper: above the sleeper at 15 m/s, after it at higher speed (T6)"))
        comparisons.append(Comparison(
            f"{v:g} m/s: position of minimum contact force from the sleeper", 0.0,
            _argmin_offset_mm(sim, "contact_force", d), "mm",
            note="paper: minimum above the sleeper (T7)"))
        comparisons.append(Comparison(f"{v:g} m/s: effective force", None,
                                      sim.summary["effective_force_n"], "N",
                                      note="RMS of Q − Q0 over whole periods"))
    return FigureOutput(images, data, comparisons)


def fig_3_3_speeds(quick: bool) -> tuple[float, ...]:
    """Speeds of the Fig. 3.3 sweep [m/s]: 8–80 every 0.5 (quick: every 2)."""
    from wheelrail.analysis._sweep import parse_values

    return parse_values("8:80:2" if quick else "8:80:0.5")


SUBHARMONIC_WINDOW = 0.15
"""Half-width of the search window for the 1/n sub-harmonic resonance, as a fraction of
V_main/n (the resonance sits at V_main/n; the window only excludes the other ones)."""


@figure_builder("3.3", "Effective contact force against speed")
def _fig_3_3(ctx: BuildContext) -> FigureOutput:
    from wheelrail.analysis._sweep import find_local_maxima, run_sweep, sweep_cases
    from wheelrail.plot import plot_effective_force_vs_speed

    folder = ctx.out_dir / "sweeps" / "fig3_3"
    ds = run_sweep(ctx.params, sweep_cases(fig_3_3_speeds(ctx.quick)), out_dir=folder,
                   executor=ctx.executor, progress=ctx.progress, cache=ctx.cache)
    v, q = ds["speed_m_s"].values, ds["effective_force_n"].values
    maxima = find_local_maxima(v, q)
    images = [ctx.save(plot_effective_force_vs_speed(ds), "fig3_3")]
    comparisons = []
    if maxima:
        main = max(maxima, key=lambda m: m.y)
        comparisons.append(Comparison("main parametric resonance speed", (28.0, 30.0), main.x,
                                      "m/s", note="highest local maximum, parabolic "
                                      "refinement (T1; V/d = 48 Hz gives 28.8 m/s)"))
        comparisons.append(Comparison("effective force at the main resonance", None, main.y,
                                      "N"))
        for n, paper in ((2, (14.0, 15.0)), (3, 10.0)):
            centre = main.x / n
            near = [m for m in maxima if abs(m.x - centre) <= SUBHARMONIC_WINDOW * centre]
            best = max(near, key=lambda m: m.y) if near else None
            comparisons.append(Comparison(
                f"1/{n} sub-harmonic resonance speed", paper, None if best is None else best.x,
                "m/s", note=f"highest local maximum within ±{SUBHARMONIC_WINDOW:.0%} of "
                f"V_main/{n} = {centre:.1f} m/s (T{n})"))
            if best is not None:
                comparisons.append(Comparison(f"effective force at the 1/{n} sub-harmonic",
                                              None, best.y, "N"))
            # the mechanism the paper names: harmonic n of V/d amplified by the main resonance
            h = [m for m in find_local_maxima(v, ds[f"harmonic{n}_n"].values)
                 if abs(m.x - centre) <= SUBHARMONIC_WINDOW * centre]
            hbest = max(h, key=lambda m: m.y) if h else None
            comparisons.append(Comparison(
                f"1/{n} sub-harmonic: speed of the maximum of harmonic {n}", paper,
                None if hbest is None else hbest.x, "m/s",
                note=f"local maximum of the amplitude at {n}V/d, same window"))
    step = np.min(np.diff(np.sort(v))) if v.size > 1 else math.nan
    listing = ", ".join(f"{m.x:.2f} m/s ({m.y:.0f} N)" for m in maxima)
    return FigureOutput(images, [folder / "sweep.csv"], comparisons,
                        f"{v.size} speeds every {step:g} m/s; local maxima: {listing or 'none'}.")


def _corrugated_builder(ctx: BuildContext, speed: float, corrugation: tuple[float, float],
                        name: str) -> tuple[Simulation, list[Path], list[Path]]:
    sim = ctx.simulate(speed, corrugation)
    images = _simulation_figures(ctx, sim, name)
    data = [ctx.table(name, _timeseries_columns(sim)),
            ctx.table(f"{name}_spectrum", _spectrum_columns(sim))]
    return sim, images, data


FIG_3_4 = (42.0, (0.08, 20e-6))
"""Fig. 3.4/3.5 case: 42 m/s on an 80 mm / 20 µm corrugation."""
FIG_3_6 = (64.0, (0.06, 70e-6))
"""Fig. 3.6 case: 64 m/s on a 60 mm / 70 µm corrugation."""


@figure_builder("3.4", "Corrugation 80 mm / 20 µm at 42 m/s")
def _fig_3_4(ctx: BuildContext) -> FigureOutput:
    speed, (wavelength, amplitude) = FIG_3_4
    sim, images, data = _corrugated_builder(ctx, speed, (wavelength, amplitude), "fig3_4")
    fc = speed / wavelength
    h = sim.summary["harmonics"]
    near = [e for e in h if 0.8 * fc <= e["frequency_hz"] <= 1.2 * fc]
    carrier = max(near, key=lambda e: e["amplitude_n"])["frequency_hz"] if near else None
    period = sim.summary["period_s"]
    ratio = _peak_to_peak(sim, "wheel_displacement") / _peak_to_peak(sim, "rail_displacement")
    comparisons = [
        Comparison("carrier frequency", 525.0, carrier, "Hz", 1.0,
                   "largest spectral line within ±20 % of V/λ (T9)"),
        Comparison("frequency of the periodic motion", 35.0,
                   None if period is None else 1.0 / period, "Hz", 0.01,
                   "1 / analysed period = V / lcm(d, λ) (T9)"),
        Comparison("modulation frequency V/d", 70.0, speed / ctx.params.sleeper.d, "Hz", 0.01,
                   "sleeper-passing frequency (T9)"),
        Comparison("wheel / rail displacement (peak to peak)", "≪ 1", ratio,
                   note="wheel amplitude much smaller than the rail's (T9)"),
        Comparison("max / min contact force", None,
                   f"{sim.summary['max_force_n']:.0f} / {sim.summary['min_force_n']:.0f} N"),
    ]
    return FigureOutput(images, data, comparisons)


@figure_builder("3.5", "Effect of the wheel radius on the spectrum (80 mm / 20 µm, 42 m/s)")
def _fig_3_5(ctx: BuildContext) -> FigureOutput:
    from wheelrail.plot import plot_spectrum_ratio

    speed, corrugation = FIG_3_4
    with_r = ctx.simulate(speed, corrugation)
    without = ctx.simulate(speed, corrugation, wheel_radius=False)
    f = np.array([e["frequency_hz"] for e in with_r.summary["harmonics"]])
    f2 = np.array([e["frequency_hz"] for e in without.summary["harmonics"]])
    if f.shape != f2.shape or not np.allclose(f, f2, rtol=1e-9):
        raise ParameterError("the two spectra are not on the same lines; cannot form a ratio")
    a1 = np.array([e["amplitude_n"] for e in with_r.summary["harmonics"]])
    a0 = np.array([e["amplitude_n"] for e in without.summary["harmonics"]])
    # lines weaker than 1e-6 Q0 in both runs are round-off: their ratio means nothing
    keep = np.maximum(a0, a1) > 1e-6 * ctx.params.wheel.Q0
    ratio = np.where(keep, a1 / np.where(a0 > 0, a0, np.nan), np.nan)
    fc = speed / corrugation[0]
    carriers = [k * fc for k in (1, 2, 3) if k * fc <= f.max()]
    ax = plot_spectrum_ratio(f, ratio, marks_hz=carriers,
                             title="Contact-force spectrum: with / without wheel radius")
    images = [ctx.save(ax, "fig3_5")]
    data = [ctx.table("fig3_5", {"frequency_hz": f, "amplitude_with_radius_n": a1,
                                 "amplitude_without_radius_n": a0, "ratio": ratio})]
    comparisons = []
    for k, fk in enumerate(carriers, start=1):
        i = int(np.argmin(np.abs(f - fk)))
        comparisons.append(Comparison(f"ratio at carrier harmonic {k} ({fk:.0f} Hz)",
                                      "significant" if k > 1 else None, float(ratio[i]),
                                      note="T10: the 2nd carrier harmonic is the sensitive one"))
    low = (f < 0.5 * fc) & np.isfinite(ratio)
    if np.any(low):
        comparisons.append(Comparison(
            "median |ratio − 1| of the parametric lines below f_c/2", "≈ 0 (no influence)",
            float(np.median(np.abs(ratio[low] - 1.0))), note="T10"))
    return FigureOutput(images, data, comparisons)


@figure_builder("3.6", "Corrugation 60 mm / 70 µm at 64 m/s: contact loss")
def _fig_3_6(ctx: BuildContext) -> FigureOutput:
    speed, corrugation = FIG_3_6
    sim, images, data = _corrugated_builder(ctx, speed, corrugation, "fig3_6")
    ratio = _peak_to_peak(sim, "wheel_displacement") / _peak_to_peak(sim, "rail_displacement")
    comparisons = [
        Comparison("fraction of time out of contact", (0.0, None),
                   sim.summary["contact_loss_fraction"], note="contact loss occurs (T11)"),
        Comparison("minimum contact force", 0.0, sim.summary["min_force_n"], "N",
                   note="zero while out of contact (T11)"),
        Comparison("wheel / rail displacement (peak to peak)", "≪ 1 (wheel almost still)",
                   ratio, note="T11"),
        Comparison("maximum contact force", None, sim.summary["max_force_n"], "N"),
    ]
    return FigureOutput(images, data, comparisons)


def fig_3_7_amplitudes(quick: bool) -> tuple[float, ...]:
    """Amplitudes of the Fig. 3.7 sweep [m]: 0–100 µm every 5 µm (quick: every 10 µm)."""
    from wheelrail.analysis._sweep import parse_values

    return parse_values("0:100e-6:10e-6" if quick else "0:100e-6:5e-6")


def _line_fit(x: np.ndarray, y: np.ndarray) -> tuple[float, float]:
    """(slope, R²) of the least-squares line; NaN with fewer than 3 points."""
    if x.size < 3:
        return math.nan, math.nan
    slope, intercept = np.polyfit(x, y, 1)
    resid = y - (slope * x + intercept)
    total = np.sum((y - y.mean()) ** 2)
    return float(slope), float(1.0 - np.sum(resid**2) / total) if total > 0 else math.nan


@figure_builder("3.7", "Contact force against corrugation amplitude (60 mm, 64 m/s)")
def _fig_3_7(ctx: BuildContext) -> FigureOutput:
    from wheelrail.analysis._sweep import contact_loss_onset, run_sweep, sweep_cases
    from wheelrail.plot import plot_force_vs_amplitude

    speed, (wavelength, _) = FIG_3_6
    folder = ctx.out_dir / "sweeps" / "fig3_7"
    ds = run_sweep(ctx.params, sweep_cases([speed], fig_3_7_amplitudes(ctx.quick), wavelength),
                   out_dir=folder, executor=ctx.executor, progress=ctx.progress,
                   cache=ctx.cache)
    images = [ctx.save(plot_force_vs_amplitude(ds), "fig3_7")]
    a = ds["amplitude_m"].values
    onset = contact_loss_onset(a, ds["min_force_n"].values, ds["contact_loss_fraction"].values)
    before = a < (onset if onset is not None else math.inf)
    after = ~before
    comparisons = [Comparison("amplitude at which contact loss starts", (None, 70.0),
                              None if onset is None else onset * 1e6, "µm",
                              note="paper: contact lost at 70 µm (Fig. 3.6); onset from the "
                                   "linear fall of the minimum force")]
    for var, label in (("max_force_n", "maximum"), ("effective_force_n", "effective"),
                       ("min_force_n", "minimum")):
        y = ds[var].values
        slope, r2 = _line_fit(a[before], y[before])
        comparisons.append(Comparison(f"{label} force before loss: R² of a line", "linear",
                                      r2, note=f"slope {slope * 1e-6:.4g} N/µm (T12)"))
        if var != "min_force_n":
            slope_after, _ = _line_fit(a[after], y[after])
            comparisons.append(Comparison(
                f"{label} force: slope after / before loss", (None, 1.0),
                slope_after / slope if math.isfinite(slope_after) else None,
                note="growth continues with a smaller slope (T12)"))
    return FigureOutput(images, [folder / "sweep.csv"], comparisons)
