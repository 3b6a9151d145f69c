"""Rail receptance of the seed-paper track above a sleeper and at mid-span.

Run: python examples/receptance.py
"""

from __future__ import annotations

import numpy as np

from wheelrail.io import load_parameters
from wheelrail.track import receptance


def main() -> dict[str, float]:
    """Return the pinned-pinned frequency [Hz] found at mid-span and the static stiffness [N/m]."""
    params = load_parameters()  # the built-in seed-paper preset
    f = np.arange(800.0, 1300.0, 1.0)
    d = params.sleeper.d
    midspan = receptance(params, f, d / 2)  # complex, m/N
    f_pp = float(f[np.argmax(np.abs(midspan))])
    static = receptance(params, [0.01], 0.0).real[0]
    print(f"pinned-pinned resonance at mid-span: {f_pp:.0f} Hz")
    print(f"static track stiffness above a sleeper: {1 / static / 1e6:.1f} MN/m")
    return {"pinned_pinned_hz": f_pp, "static_stiffness_n_per_m": 1 / static}


if __name__ == "__main__":
    main()
