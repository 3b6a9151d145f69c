"""Benchmark of the Green's-function solver (issue 3 targets), one run, side by side.

Run: python benchmarks/bench_green.py
Measures, at 29 m/s with the 1 mm step on the seed-paper track:
  1. building the track Green matrix (target <= 1 s),
  2. a 40-bay time integration once the Green matrix exists (target <= 0.2 s),
  3. a whole `simulate` call whose Green matrix comes from the disk cache (target <= 0.3 s),
and, for scale, the numba kernel against its plain-numpy twin.
"""

from __future__ import annotations

import tempfile
import time

import numpy as np

from wheelrail.green import GreenCache, track_green_matrix
from wheelrail.io import load_parameters
from wheelrail.solve import run_kernel, run_kernel_numpy, simulate


def best_of(n: int, fn) -> float:  # type: ignore[no-untyped-def]
    """Best wall time [s] of n calls."""
    times = []
    for _ in range(n):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)


def main() -> None:
    """Print the timings and ratios."""
    params = load_parameters()
    V, step = 29.0, 1e-3
    gm = track_green_matrix(params, V, step)  # warm-up (imports, BLAS threads)
    t_green = best_of(3, lambda: track_green_matrix(params, V, step))
    n = 40 * gm.n_per_bay
    Q0 = params.wheel.Q0
    args = (gm.S, 0, np.full(gm.n_memory, Q0), gm.S[0].sum() * Q0 + (Q0 / 9.4e10) ** (2 / 3),
            0.0, 0.0, np.zeros(n), np.full(n, 9.4e10), params.wheel.M_w, Q0, gm.dt)
    run_kernel(*args)  # compile
    t_kernel = best_of(5, lambda: run_kernel(*args))
    t_numpy = best_of(1, lambda: run_kernel_numpy(*args))
    with tempfile.TemporaryDirectory() as tmp:
        cache = GreenCache(tmp)
        t_first = best_of(1, lambda: simulate(params, V, cache=cache))
        t_cached = best_of(5, lambda: simulate(params, V, cache=cache))
    print(f"Green matrix, 29 m/s, 1 mm ({gm.n_per_bay} x {gm.n_memory + 1}): {t_green:.3f} s "
          f"(target <= 1 s)")
    print(f"40-bay time integration, numba kernel ({n} steps): {t_kernel:.4f} s "
          f"(target <= 0.2 s); numpy twin {t_numpy:.3f} s, ratio {t_numpy / t_kernel:.0f}x")
    print(f"simulate end to end: cold cache {t_first:.3f} s, warm cache {t_cached:.3f} s "
          f"(target <= 0.3 s), ratio {t_first / t_cached:.1f}x")


if __name__ == "__main__":
    main()
