"""A cheap, deterministic stand-in for the sweep's unit of work, plus its own checks.

:func:`fake_run_case` has the signature of :func:`wheelrail.analysis.run_case`
but builds a synthetic simulation summary instead of simulating, then goes
through the production :func:`~wheelrail.analysis.summary_row`. Tests install
it by monkeypatching ``wheelrail.analysis._sweep.run_case`` (which the sweep
looks up when it submits work); the function pickles by reference to this
module, which worker processes import from the propagated ``sys.path``.

Environment variables (inherited by worker processes):

``WHEELRAIL_FAKE_LOG``
    append ``<speed> <amplitude> <pid>`` per computed case (a recomputation counter);
``WHEELRAIL_FAKE_DELAY``
    sleep this many seconds per case;
``WHEELRAIL_FAKE_CRASH``
    path of a marker file: the first case with speed 13 m/s that finds no
    marker creates it and kills its worker process (``os._exit``);
``WHEELRAIL_FAKE_FAIL_SPEED``
    raise ValueError for this speed.
"""

from __future__ import annotations

import math
import os
import sys
import time
from pathlib import Path

import numpy as np

from wheelrail.analysis import SweepCase, summary_row

CRASH_SPEED = 13.0
"""Speed [m/s] whose case kills its worker once when WHEELRAIL_FAKE_CRASH is set."""

PEAK_SPEEDS = (10.0, 14.5, 29.0)
"""Speeds [m/s] of the fake effective-force bumps (the paper's resonances, Fig. 3.3)."""


def fake_effective_force(speed: float, amplitude: float) -> float:
    """Smooth synthetic effective force [N]: three Gaussian bumps plus a linear amplitude term."""
    bumps = sum(h * math.exp(-((speed - v) / w) ** 2)
                for v, h, w in zip(PEAK_SPEEDS, (300.0, 800.0, 3000.0), (0.8, 1.2, 2.5),
                                   strict=True))
    return 500.0 + bumps + 2e8 * amplitude


def fake_summary(case: SweepCase, bay_m: float, q0: float) -> dict[str, object]:
    """A simulation summary shaped like ``Simulation.summary``.

    Corrugated cases get a period of two bays, so their harmonic list has
    lines at half-integer multiples of ``V/d`` as a real common-period
    spectrum does; harmonic ``k`` of ``V/d`` has amplitude ``100 k`` N.
    """
    f0 = case.speed_m_s / bay_m
    amp = case.amplitude_m or 0.0
    per_bay = 1 if case.smooth else 2
    lines = [{"frequency_hz": m * f0 / per_bay,
              "amplitude_n": (100.0 * m / per_bay) if m % per_bay == 0 else 1.0}
             for m in range(1, 8 * per_bay)]
    eff = fake_effective_force(case.speed_m_s, amp)
    q_min = max(0.0, q0 - 3.0 * eff)
    return {"speed_m_s": case.speed_m_s, "mean_force_n": q0, "max_force_n": q0 + 3.0 * eff,
            "min_force_n": q_min, "effective_force_n": eff,
            "contact_loss_fraction": 0.0 if q_min > 0 else 0.1,
            "period_s": per_bay * bay_m / case.speed_m_s, "harmonics": lines}


def fake_run_case(params, case, options, cache=None):  # type: ignore[no-untyped-def]
    """Drop-in for :func:`wheelrail.analysis.run_case` (see module docstring)."""
    if os.environ.get("WHEELRAIL_FAKE_DELAY"):
        time.sleep(float(os.environ["WHEELRAIL_FAKE_DELAY"]))
    crash = os.environ.get("WHEELRAIL_FAKE_CRASH")
    if crash and case.speed_m_s == CRASH_SPEED and not Path(crash).exists():
        Path(crash).touch()
        os._exit(3)
    fail = os.environ.get("WHEELRAIL_FAKE_FAIL_SPEED")
    if fail and case.speed_m_s == float(fail):
        raise ValueError(f"fake failure at {case.speed_m_s} m/s")
    log = os.environ.get("WHEELRAIL_FAKE_LOG")
    if log:
        with open(log, "a") as fh:
            fh.write(f"{case.speed_m_s!r} {case.amplitude_m!r} {os.getpid()}\n")
    row = summary_row(fake_summary(case, params.sleeper.d, params.wheel.Q0), case,
                      params.sleeper.d)
    row["wall_time_s"] = 0.0
    return row


def install() -> None:
    """Make the sweep use :func:`fake_run_case` (for a subprocess driven by a test)."""
    import wheelrail.analysis._sweep as sweep_module

    sweep_module.run_case = fake_run_case  # type: ignore[assignment]


if __name__ == "__main__":
    # ``python test_sweep_fake.py <wheelrail CLI args>``: the CLI with the fake installed.
    # Import this file under its module name, so workers unpickle the fake from it.
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    import test_sweep_fake

    test_sweep_fake.install()
    from wheelrail.cli import main

    sys.argv = ["wheelrail", *sys.argv[1:]]
    main()


# --------------------------------------------------------------------------- checks


def test_fake_harmonics_are_picked_at_multiples_of_v_over_d() -> None:
    """summary_row picks 100, 200, 300 N for both the bay and the two-bay period."""
    for case in (SweepCase(20.0), SweepCase(20.0, 0.08, 1e-5)):
        row = summary_row(fake_summary(case, 0.6, 1e5), case, 0.6)
        assert [row[f"harmonic{k}_n"] for k in (1, 2, 3)] == [100.0, 200.0, 300.0]


def test_fake_force_has_its_bumps_at_the_peak_speeds() -> None:
    v = np.arange(8.0, 40.0, 0.01)
    q = np.array([fake_effective_force(s, 0.0) for s in v])
    interior = (q[1:-1] > q[:-2]) & (q[1:-1] > q[2:])
    assert np.allclose(v[1:-1][interior], PEAK_SPEEDS, atol=0.02)
