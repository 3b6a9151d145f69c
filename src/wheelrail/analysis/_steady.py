"""Steady state and spectra of a moving-wheel time history (physics.md §7).

The steady state of the wheel on a smooth rail is periodic with the sleeper
bay ``d`` (period ``d/V``); on a sinusoidal corrugation of wavelength ``L``
with the least common multiple of ``d`` and ``L``. The analysis takes the
last whole periods of the run, checks that the last period repeats the one
before it, and gives the amplitude spectrum of ``Q`` over one period.

**Assumption** (the seed paper does not define it): the *effective contact
force* is the RMS of ``Q − Q0`` over the analysed whole periods.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from wheelrail.errors import ParameterError

EFFECTIVE_FORCE_DEFINITION = "RMS of Q - Q0 over the analysed whole periods"
SPECTRUM_SCALING = "amplitude (peak) of each harmonic of one period"
ANALYSIS_LENGTH_BAYS = 3
"""Length of the analysed window in sleeper bays (the seed paper's Fig. 3.2 shows bays 22–25)."""


def common_period_samples(n_per_bay: int, wavelength_samples: float | None,
                          max_samples: int) -> int | None:
    """Samples in one period of the steady state: lcm(bay, wavelength), or None.

    ``wavelength_samples`` is ``L/Δx`` (None for a smooth rail: the period is
    one bay). Returns None when ``L/Δx`` is not an integer or the common
    period exceeds ``max_samples`` (no exact period fits in the run).
    """
    if wavelength_samples is None:
        return n_per_bay
    nl = round(wavelength_samples)
    if nl < 1 or abs(nl - wavelength_samples) > 1e-6 * wavelength_samples:
        return None
    period = n_per_bay * nl // math.gcd(n_per_bay, nl)
    return period if period <= max_samples else None


def period_spectrum(q_period: NDArray, period_s: float,
                        fmax: float) -> list[dict[str, float]]:
    """Amplitude spectrum of one period of ``Q``: harmonics ``k/T`` up to ``fmax`` [Hz].

    Returns ``[{"frequency_hz": k/T, "amplitude_n": 2|X_k|/N}, ...]`` for
    ``k = 1, 2, …`` (the mean, ``k = 0``, is reported separately).
    """
    n = q_period.size
    X = np.fft.rfft(q_period) / n
    k = np.arange(X.size)
    f = k / period_s
    keep = (k >= 1) & (f <= fmax) & (k < n / 2)
    return [{"frequency_hz": float(fk), "amplitude_n": float(2.0 * abs(xk))}
            for fk, xk in zip(f[keep], X[keep], strict=True)]


@dataclass(frozen=True)
class SteadyState:
    """The analysed window of a run and the statistics of the contact force there."""

    start: int
    """First analysed sample."""
    stop: int
    """One past the last analysed sample (the end of the run)."""
    period_samples: int | None
    """Samples per period (None: no exact period; the window is analysed as a whole)."""
    summary: dict[str, object]
    """Mean, max, min and effective force, contact-loss fraction, period, harmonics."""


def analyse_steady_state(Q: NDArray, Q0: float, dt: float, n_per_bay: int,
                         wavelength_samples: float | None, fmax: float) -> SteadyState:
    """Analyse the last whole periods of a run (physics.md §7).

    Parameters
    ----------
    Q : ndarray
        Contact force per step [N].
    Q0 : float
        Static load [N].
    dt : float
        Time step [s].
    n_per_bay : int
        Samples per sleeper bay.
    wavelength_samples : float or None
        Corrugation wavelength in samples (None: smooth rail or measured profile
        handled as a window of :data:`ANALYSIS_LENGTH_BAYS` bays).
    fmax : float
        Highest harmonic frequency reported [Hz].
    """
    n = Q.size
    window = ANALYSIS_LENGTH_BAYS * n_per_bay
    period = common_period_samples(n_per_bay, wavelength_samples, max_samples=n // 3)
    if period is not None:
        n_periods = max(1, window // period)
        length = n_periods * period
    else:
        n_periods = 0
        length = window
    if 2 * length > n and (period is None or length + period > n):
        raise ParameterError(
            f"the run has {n} steps, too short to analyse {length} steps after a transient; "
            "increase bays")
    start = n - length
    q = Q[start:]
    one = q[-period:] if period is not None else q
    change = (float(np.max(np.abs(Q[n - period:] - Q[n - 2 * period:n - period])) / Q0)
              if period is not None else float("nan"))
    period_s = (period * dt) if period is not None else None
    summary: dict[str, object] = {
        "mean_force_n": float(np.mean(q)),
        "max_force_n": float(np.max(q)),
        "min_force_n": float(np.min(q)),
        "effective_force_n": float(np.sqrt(np.mean((q - Q0) ** 2))),
        "effective_force_definition": EFFECTIVE_FORCE_DEFINITION,
        "contact_loss_fraction": float(np.mean(q <= 0.0)),
        "period_s": period_s,
        "periods_analysed": n_periods,
        "steady_state_change": change,
        "spectrum_scaling": SPECTRUM_SCALING,
        "harmonics": period_spectrum(one, one.size * dt, fmax),
    }
    return SteadyState(start=start, stop=n, period_samples=period, summary=summary)
