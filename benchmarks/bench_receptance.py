"""Benchmark: full-model receptance above a sleeper and at mid-span, 1-3000 Hz at 1 Hz.

Exact infinite track (target <= 1 s on the 2-core reference machine) measured
side by side with the 80-bay finite track in the same run. Plain script:

    /work/venv/bin/python benchmarks/bench_receptance.py
"""

from __future__ import annotations

import time

import numpy as np

from wheelrail.io import load_parameters
from wheelrail.track import finite_receptance, frequency_grid, receptance

TARGET_S = 1.0


def _best_of(fn, repeat: int = 3) -> float:  # type: ignore[no-untyped-def]
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def main() -> None:
    params = load_parameters()
    f = frequency_grid(1.0, 3000.0, 1.0)
    d = params.sleeper.d

    def infinite() -> None:
        for x in (0.0, 0.5 * d):
            receptance(params, f, x)

    def finite() -> None:
        for x in (0.0, 0.5 * d):
            finite_receptance(params, f, x, n_bays=80)

    infinite()  # warm-up (imports, caches)
    t_inf = _best_of(infinite)
    t_fin = _best_of(finite)
    print(f"full model, 2 positions, {f.size} frequencies (best of 3)")
    print(f"  infinite (Floquet):   {t_inf:7.3f} s   target <= {TARGET_S:g} s: "
          f"{'met' if t_inf <= TARGET_S else 'NOT met'}")
    print(f"  finite, 80 bays:      {t_fin:7.3f} s")
    print(f"  ratio finite/infinite {t_fin / t_inf:7.2f}")


if __name__ == "__main__":
    main()
