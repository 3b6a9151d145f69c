"""Green's-function solver vs direct finite elements, side by side in one process (issue 4).

Run: python benchmarks/bench_fe_vs_green.py
Same case for both: seed-paper track, 29 m/s, smooth rail, 1 mm step, 40 bays from a
static start (steady state), through :func:`wheelrail.solve.simulate`. Prints the wall
times (best of a few calls, after a warm-up that compiles the numba kernels), the
effective force each solver finds, and the ratios
  * FE / Green including the Green-matrix build (issue target >= 10x),
  * FE / Green with the Green matrix taken from the disk cache (issue target >= 50x).
"Equal accuracy": each solver at its default discretisation, both converged to < 1 % in
effective force by their own refinement studies; the residual difference between the two
(the Green recipe's 2872 Hz truncation) is printed too.
"""

from __future__ import annotations

import tempfile
import time
from collections.abc import Callable
from typing import Any

from wheelrail.green import GreenCache
from wheelrail.io import load_parameters
from wheelrail.solve import simulate


def best_of(n: int, fn: Callable[[], Any]) -> tuple[float, Any]:
    """Best wall time [s] of n calls and the last result."""
    best, out = float("inf"), None
    for _ in range(n):
        t = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t)
    return best, out


def main() -> None:
    """Print the timings and ratios."""
    params = load_parameters()
    V = 29.0
    with tempfile.TemporaryDirectory() as tmp:
        cache = GreenCache(tmp)
        simulate(params, V, bays=8, solver="fe")  # warm-up: numba compilation, imports
        simulate(params, V, bays=8, cache=cache)
        t_build, g = best_of(2, lambda: simulate(params, V, solver="green"))
        simulate(params, V, solver="green", cache=cache)  # fill the cache
        t_cached, gc = best_of(3, lambda: simulate(params, V, solver="green", cache=cache))
        t_fe, fe = best_of(2, lambda: simulate(params, V, solver="fe"))
    q_g = g.summary["effective_force_n"]
    q_fe = fe.summary["effective_force_n"]
    print(f"29 m/s, smooth rail, 40 bays, step 1 mm (N = {40 * 600} steps)")
    print(f"  Green, matrix built : {t_build:8.3f} s   effective force {q_g:8.1f} N")
    print(f"  Green, matrix cached: {t_cached:8.3f} s   effective force "
          f"{gc.summary['effective_force_n']:8.1f} N")
    print(f"  FE (default mesh)   : {t_fe:8.3f} s   effective force {q_fe:8.1f} N")
    print(f"  FE / Green (built)  : {t_fe / t_build:8.1f} x   (target >= 10)")
    print(f"  FE / Green (cached) : {t_fe / t_cached:8.1f} x   (target >= 50)")
    print(f"  effective force, FE / Green - 1: {q_fe / q_g - 1:+.2%}")


if __name__ == "__main__":
    main()
