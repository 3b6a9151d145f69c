"""Green's-function solver vs direct finite elements, side by side in one process (issue 4).

Run: python benchmarks/bench_fe_vs_green.py
Same case for both: seed-paper track, 29 m/s, smooth rail, 1 mm step, 40 bays from a
static start (steady state), through :func:`wheelrail.solve.simulate`. Prints the wall
times (best of a few calls, after a warm-up that compiles the numba kernels), the
effective force each solver finds, and the ratios
  * FE / Green including the Green-matrix build (issue target >= 10x),
  * FE / Green with the Green matrix taken from the disk cache (issue target >= 50x).
"Equal accuracy": each solver at its default discretisation, both converged to < 1 % in
effective force by their own refinement studies (the FE default mesh is within ~0.1 % of its
32-element mesh); the difference between the two solvers is printed too. A second Green line
uses a 2 mm step, whose effective force is printed beside the 0.5 mm value: its error is far
below the FE default mesh's, so it is still a comparison at equal (or better) accuracy.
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
        t_coarse, gco = best_of(3, lambda: simulate(params, V, step=2e-3, solver="green"))
        fine = simulate(params, V, step=0.5e-3, solver="green").summary["effective_force_n"]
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
    q_c = gco.summary["effective_force_n"]
    print(f"  Green, 2 mm step, matrix built: {t_coarse:6.3f} s   effective force {q_c:8.1f} N "
          f"(0.5 mm step: {fine:.1f} N, {q_c / fine - 1:+.3%})")
    print(f"  FE / Green (2 mm, built): {t_fe / t_coarse:6.1f} x   (target >= 10)")


if __name__ == "__main__":
    main()
