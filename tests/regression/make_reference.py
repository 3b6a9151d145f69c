"""Regenerate tests/regression/data/reference.json (run after an intended change of results).

Run: python tests/regression/make_reference.py
The regression test compares the current code with these stored numbers; a difference
means the results changed — intended or not — and must be explained in the commit.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from wheelrail.contact import SineRoughness
from wheelrail.io import load_parameters
from wheelrail.solve import simulate
from wheelrail.track import receptance

CASES = [
    {"speed": 15.0},
    {"speed": 29.0},
    {"speed": 42.0, "wavelength": 0.08, "amplitude": 20e-6},
]
FREQUENCIES_HZ = [10.0, 73.0, 240.0, 430.0, 1075.0, 1120.0, 2000.0]


def compute(cache=None) -> dict:  # type: ignore[no-untyped-def]
    """The reference numbers (time-domain summaries and receptances)."""
    params = load_parameters()
    out: dict = {"simulations": [], "receptance": {}}
    for case in CASES:
        rough = (SineRoughness(case["wavelength"], case["amplitude"])
                 if "wavelength" in case else None)
        s = simulate(params, case["speed"], roughness=rough, cache=cache).summary
        h = sorted(s["harmonics"], key=lambda e: -e["amplitude_n"])[:3]
        out["simulations"].append({
            **case,
            **{k: s[k] for k in ("mean_force_n", "max_force_n", "min_force_n",
                                 "effective_force_n", "contact_loss_fraction")},
            "top_harmonics": [[e["frequency_hz"], e["amplitude_n"]] for e in h],
        })
    for name, x in (("sleeper", 0.0), ("midspan", 0.5 * params.sleeper.d)):
        a = receptance(params, FREQUENCIES_HZ, x)
        out["receptance"][name] = [[float(v.real), float(v.imag)] for v in np.atleast_1d(a)]
    return out


if __name__ == "__main__":
    path = Path(__file__).with_name("data") / "reference.json"
    path.write_text(json.dumps(compute(), indent=1) + "\n")
    print(f"wrote {path}")
