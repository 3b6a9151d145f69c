"""Benchmark of the Fig. 3.3 speed sweep (issue 5 targets), cold and warm cache in one run.

Run: python benchmarks/bench_sweep.py
The full sweep 8:80:0.5 m/s (145 speeds, smooth rail, seed-paper track) on a local process
pool over all cores:
  1. Green matrices from scratch (empty cache; target <= 3 min),
  2. again into a new output folder with the Green matrices cached (target <= 30 s).
Prints both wall times and their ratio.
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

from wheelrail.analysis import parse_values, run_sweep, sweep_cases
from wheelrail.green import GreenCache
from wheelrail.io import load_parameters


def main() -> None:
    """Print the timings."""
    params = load_parameters()
    cases = sweep_cases(parse_values("8:80:0.5"))
    with tempfile.TemporaryDirectory() as tmp:
        cache = GreenCache(Path(tmp) / "cache")
        t = time.perf_counter()
        cold = run_sweep(params, cases, out_dir=Path(tmp) / "cold", cache=cache, progress=False)
        t_cold = time.perf_counter() - t
        t = time.perf_counter()
        warm = run_sweep(params, cases, out_dir=Path(tmp) / "warm", cache=cache, progress=False)
        t_warm = time.perf_counter() - t
    same = bool((cold["effective_force_n"] == warm["effective_force_n"]).all())
    print(f"Fig. 3.3 sweep, {len(cases)} speeds, local pool on all cores")
    print(f"  Green matrices from scratch: {t_cold:7.1f} s   (target <= 180 s)")
    print(f"  Green matrices cached      : {t_warm:7.1f} s   (target <= 30 s)")
    print(f"  ratio {t_cold / t_warm:.1f}x; identical tables: {same}")


if __name__ == "__main__":
    main()
