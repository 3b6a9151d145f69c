"""The moving-wheel simulation driver (seed paper §2–3, physics.md §6–7).

:func:`simulate` prepares the excitation (roughness → equivalent roughness
and Hertz constant under the wheel, :func:`wheelrail.contact.contact_tables`),
obtains the track response (Green's-function solver: the track Green matrix,
cached on disk; or the direct finite-element solver :mod:`wheelrail.fe`),
steps the wheel/rail system and analyses the periodic steady state. Both
solvers share everything but the track response.
"""

from __future__ import annotations

import math
import time
import warnings
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Literal

import numpy as np
from numpy.typing import NDArray

from wheelrail.analysis._steady import analyse_steady_state
from wheelrail.errors import ParameterError, check_range
from wheelrail.green import (
    DEFAULT_DF,
    DEFAULT_FMAX,
    DEFAULT_MEMORY,
    GreenCache,
    check_memory,
    frequency_grid,
    samples_per_bay,
    track_green_matrix,
)
from wheelrail.model import Parameters, TrackModel
from wheelrail.solve._kernel import run_kernel

if TYPE_CHECKING:
    import xarray as xr

    from wheelrail.contact import RoughnessProfile

Solver = Literal["green", "fe"]
Start = Literal["static", "rest"]

LOW_SPEED_STEP = 0.5e-3
"""Sample step below 16 m/s [m] (seed paper §3)."""
HIGH_SPEED_STEP = 1.0e-3
"""Sample step from 16 m/s on [m] (seed paper §3)."""
STEP_SWITCH_SPEED = 16.0
"""Speed [m/s] at which the default step changes (seed paper §3)."""
SAMPLES_PER_FMAX_PERIOD = 4
"""A time step must resolve the highest frequency of the Green functions with this many samples."""
STEADY_STATE_TOLERANCE = 1e-2
"""Warn when the last period differs from the one before by more than this fraction of Q0."""


def default_step(speed: float) -> float:
    """The seed paper's sample step [m]: 0.5 mm below 16 m/s, 1 mm above."""
    return LOW_SPEED_STEP if speed < STEP_SWITCH_SPEED else HIGH_SPEED_STEP


def critical_speed(params: Parameters) -> float:
    """Estimate of the track's critical speed [m/s].

    Winkler-beam value ``(4 k_f EI / m_e²)^{1/4}`` with the static support
    stiffness smeared over the bay (pad and ballast in series, ``k_f = k/d``)
    and the rail plus sleeper mass per length ``m_e = m + M_s/d``: a lower
    estimate of the lowest phase velocity of bending waves on the track.
    """
    k = 1.0 / (1.0 / params.pad.k_rz + 1.0 / params.ballast.k_bz)
    d = params.sleeper.d
    m_e = params.rail.m + params.sleeper.M_s / d
    return float((4.0 * (k / d) * params.rail.EI / m_e**2) ** 0.25)


@dataclass(frozen=True)
class Simulation:
    """Result of :func:`simulate`.

    Attributes
    ----------
    dataset : xarray.Dataset
        Time series over the whole run (dimension ``time``) with units.
    summary : dict
        Steady-state statistics (keys ``speed_m_s, mean_force_n, max_force_n,
        min_force_n, effective_force_n, contact_loss_fraction, period_s,
        harmonics``) and what the run used.
    """

    dataset: xr.Dataset
    summary: dict[str, Any]


def _wavelength(roughness: RoughnessProfile | None) -> float | None:
    from wheelrail.contact import SineRoughness

    return roughness.wavelength if isinstance(roughness, SineRoughness) else None


def validate_run(params: Parameters, speed: float, step: float | None, *, memory: float,
                 df: float, fmax: float, bays: int) -> tuple[float, int, float]:
    """Check speed, step and run length; return (step [m], N_d, Δt [s])."""
    V = check_range("speed", speed, "m/s", gt=0.0)
    vc = critical_speed(params)
    if V >= vc:
        raise ParameterError(
            f"speed must be below the track's critical speed (~{vc:.0f} m/s), got {V:g} m/s")
    dx = default_step(V) if step is None else step
    Nd = samples_per_bay(params.sleeper.d, dx)
    dx = params.sleeper.d / Nd
    dt = dx / V
    dt_max = 1.0 / (SAMPLES_PER_FMAX_PERIOD * fmax)
    if dt > dt_max * (1 + 1e-9):
        raise ParameterError(
            f"step {dx * 1e3:g} mm is too coarse at {V:g} m/s: time step {dt * 1e6:.1f} µs > "
            f"{dt_max * 1e6:.1f} µs = 1/({SAMPLES_PER_FMAX_PERIOD} fmax); use step <= "
            f"{V * dt_max * 1e3:.3g} mm")
    check_memory(memory, df)
    frequency_grid(df, fmax)
    if int(bays) != bays or bays < 2 * 3 + 1:
        raise ParameterError(f"bays must be an integer >= 7, got {bays!r}")
    return dx, Nd, dt


def simulate(params: Parameters, speed: float, *, roughness: RoughnessProfile | None = None,
             wheel_radius: bool = True, variable_hertz: bool = True, step: float | None = None,
             start: Start = "static", bays: int = 40, solver: Solver = "green",
             cache: GreenCache | None = None, memory: float = DEFAULT_MEMORY,
             df: float = DEFAULT_DF, fmax: float = DEFAULT_FMAX,
             model: TrackModel | str = TrackModel.FULL,
             static_correction: bool = True) -> Simulation:
    """Simulate a wheel rolling at constant speed on the discretely supported rail.

    Parameters
    ----------
    params : Parameters
        Track, wheel and contact parameters.
    speed : float
        Wheel speed V [m/s], below the track's critical speed.
    roughness : RoughnessProfile, optional
        Rail roughness (depression positive); default a smooth rail.
    wheel_radius : bool
        Apply the wheel-radius geometric filter (equivalent roughness, seed paper eq. 2.4).
    variable_hertz : bool
        Recompute C_H along the profile from the local rail curvature (physics.md §9).
    step : float, optional
        Sample step Δx [m] (default 0.5 mm below 16 m/s, 1 mm above); must divide d.
    start : {"static", "rest"}
        Static equilibrium (default) or the seed paper's null initial conditions.
    bays : int
        Sleeper bays travelled (default 40, the seed paper's model length); the
        last :data:`~wheelrail.analysis.ANALYSIS_LENGTH_BAYS` bays (whole periods) are analysed.
    solver : {"green", "fe"}
        Green's-function solver (default) or the direct finite-element cross-check.
    cache : GreenCache, optional
        On-disk cache of Green matrices (None: build without caching).
    memory, df, fmax : float
        Green-matrix memory [s], frequency step [Hz] and upper frequency [Hz].
    model : TrackModel or str
        Track model (default ``full``).
    static_correction : bool
        Add the compliance above ``fmax`` as a quasi-static term to the Green
        matrix (default; see :func:`wheelrail.green.track_green_matrix`);
        False is the seed paper's plain truncated recipe.

    Returns
    -------
    Simulation
        Time series and the steady-state summary.
    """
    from wheelrail.contact import SmoothRail, contact_tables

    t_start = time.perf_counter()
    model = TrackModel(model)
    if solver not in ("green", "fe"):
        raise ParameterError(f"solver must be 'green' or 'fe', got {solver!r}")
    if start not in ("static", "rest"):
        raise ParameterError(f"start must be 'static' or 'rest', got {start!r}")
    dx, Nd, dt = validate_run(params, speed, step, memory=memory, df=df, fmax=fmax, bays=bays)
    V = float(speed)
    profile = SmoothRail() if roughness is None else roughness
    n_steps = int(bays) * Nd
    x = np.arange(n_steps) * dx
    profile.require_coverage(float(x[0]), float(x[-1]))
    delta_r, c_h = contact_tables(params, profile, x, wheel_radius=wheel_radius,
                                  variable_hertz=variable_hertz)
    wheel = params.wheel
    cache_hit: bool | None = None
    if solver == "green":
        if cache is None:
            gm = track_green_matrix(params, V, dx, memory=memory, df=df, fmax=fmax, model=model,
                                    static_correction=static_correction)
        else:
            gm, cache_hit = cache.get_or_build(params, V, dx, memory=memory, df=df, fmax=fmax,
                                               model=model, static_correction=static_correction)
        K = gm.n_memory
        if start == "static":
            q_hist = np.full(K, wheel.Q0)
            w0 = float(gm.S[0].sum() * wheel.Q0)
            z0, a0 = w0 + delta_r[0] + (wheel.Q0 / c_h[0]) ** (2.0 / 3.0), 0.0
        else:
            q_hist = np.zeros(K)
            z0, a0 = 0.0, wheel.Q0 / wheel.M_w
        Q, z_w, w = run_kernel(gm.S, 0, q_hist, z0, 0.0, a0, delta_r, c_h, wheel.M_w,
                               wheel.Q0, dt)
        used_memory = gm.memory
    else:
        from wheelrail.fe import fe_time_history

        Q, z_w, w = fe_time_history(params, V, x, delta_r, c_h, dt, start=start, model=model)
        used_memory = float("nan")
    if not np.all(np.isfinite(Q)):
        raise ParameterError("the time integration diverged (non-finite contact force); "
                             "reduce the step")
    wl = _wavelength(profile)
    steady = analyse_steady_state(Q, wheel.Q0, dt, Nd, None if wl is None else wl / dx, fmax)
    change = steady.summary["steady_state_change"]
    if isinstance(change, float) and change > STEADY_STATE_TOLERANCE:
        warnings.warn(f"steady state not reached: the last period differs from the previous "
                      f"one by {change:.1%} of Q0; increase bays", RuntimeWarning, stacklevel=2)
    summary: dict[str, Any] = {"speed_m_s": V, **steady.summary}
    summary.update({
        "solver": solver,
        "model": str(model),
        "roughness": profile.describe(),
        "wheel_radius_filter": bool(wheel_radius),
        "variable_hertz": bool(variable_hertz),
        "start": start,
        "step_m": dx,
        "time_step_s": dt,
        "memory_s": used_memory,
        "static_correction": bool(static_correction) if solver == "green" else None,
        "frequency_step_hz": df,
        "frequency_max_hz": fmax,
        "bays_run": int(bays),
        "analysis_start_m": float(x[steady.start]),
        "analysis_end_m": float(x[-1] + dx),
        "bays_analysed": [float(x[steady.start] / params.sleeper.d),
                          float((x[-1] + dx) / params.sleeper.d)],
        "cache_hit": cache_hit,
    })
    in_window = np.zeros(n_steps, dtype=bool)
    in_window[steady.start:] = True
    ds = _dataset(params, x, dt, Q, z_w, w, delta_r, c_h, in_window, summary)
    summary["wall_time_s"] = time.perf_counter() - t_start
    return Simulation(dataset=ds, summary=summary)


def _dataset(params: Parameters, x: NDArray, dt: float, Q: NDArray, z_w: NDArray, w: NDArray,
             delta_r: NDArray, c_h: NDArray, in_window: NDArray,
             summary: dict[str, Any]) -> xr.Dataset:
    import xarray as xr

    from wheelrail.io import provenance

    t = np.arange(x.size) * dt

    def var(data: NDArray, units: str, long_name: str) -> tuple[str, NDArray, dict[str, str]]:
        return ("time", data, {"units": units, "long_name": long_name})

    settings = {k: v for k, v in summary.items() if k != "harmonics"}
    ds = xr.Dataset(
        {
            "position": var(x, "m", "wheel-centre position from a sleeper"),
            "contact_force": var(Q, "N", "wheel/rail normal contact force Q"),
            "wheel_displacement": var(z_w, "m", "wheel vertical displacement (down +)"),
            "rail_displacement": var(w, "m", "rail vertical displacement under the wheel "
                                             "(down +)"),
            "equivalent_roughness": var(delta_r, "m", "equivalent roughness under the wheel "
                                                      "(depression +)"),
            "hertz_constant": var(c_h, "N/m^1.5", "Hertz constant C_H"),
            "in_analysis_window": ("time", in_window.astype(np.int8),
                                   {"units": "1", "long_name": "1 in the analysed periods"}),
        },
        coords={"time": ("time", t, {"units": "s", "long_name": "time"})},
        attrs=provenance(params, **settings),
    )
    ds.attrs["sleeper_bay_m"] = params.sleeper.d
    ds.attrs["static_load_n"] = params.wheel.Q0
    ds.attrs["harmonics_frequency_hz"] = np.array(
        [h["frequency_hz"] for h in summary["harmonics"]])
    ds.attrs["harmonics_amplitude_n"] = np.array(
        [h["amplitude_n"] for h in summary["harmonics"]])
    ds.attrs["period_s"] = summary["period_s"] if summary["period_s"] is not None else math.nan
    return ds
