"""Effective contact force around the main parametric resonance (seed paper Fig. 3.3).

Run: python examples/speed_sweep.py
Resumable: run it twice and the second run loads the finished points from disk.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np

from wheelrail.analysis import find_local_maxima, run_sweep, sweep_cases
from wheelrail.io import load_parameters


def main(out_dir: str | Path | None = None) -> dict[str, float]:
    """Return the refined resonance speed [m/s] and its effective force [N]."""
    params = load_parameters()
    cases = sweep_cases(np.arange(26.0, 32.01, 1.0))  # m/s
    out = Path(out_dir) if out_dir is not None else Path(tempfile.mkdtemp()) / "sweep"
    table = run_sweep(params, cases, out_dir=out, progress=False)  # local process pool
    v, q = table["speed_m_s"].values, table["effective_force_n"].values
    peak = max(find_local_maxima(v, q), key=lambda m: m.y)
    print(f"main parametric resonance at {peak.x:.2f} m/s, effective force {peak.y:.0f} N")
    print(f"table written to {out / 'sweep.csv'}")
    return {"resonance_speed_m_s": peak.x, "effective_force_n": peak.y}


if __name__ == "__main__":
    main()
