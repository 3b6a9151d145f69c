"""A wheel at 42 m/s on an 80 mm / 20 µm corrugation (seed paper Fig. 3.4).

Run: python examples/simulate_corrugation.py
"""

from __future__ import annotations

from wheelrail.contact import SineRoughness
from wheelrail.io import load_parameters
from wheelrail.solve import simulate


def main() -> dict[str, float]:
    """Return the strongest spectral line [Hz] and the effective force [N]."""
    params = load_parameters()
    sim = simulate(params, 42.0, roughness=SineRoughness(wavelength=0.08, amplitude=20e-6))
    s = sim.summary
    top = max(s["harmonics"], key=lambda h: h["amplitude_n"])
    print(f"period of the steady state: {s['period_s'] * 1e3:.2f} ms")
    print(f"strongest line: {top['frequency_hz']:.0f} Hz ({top['amplitude_n']:.0f} N)")
    print(f"effective force (RMS of Q - Q0): {s['effective_force_n']:.0f} N")
    ds = sim.dataset  # xarray Dataset: time series with units
    print(ds["contact_force"].attrs["units"], ds.sizes["time"], "samples")
    return {"carrier_hz": top["frequency_hz"], "effective_force_n": s["effective_force_n"]}


if __name__ == "__main__":
    main()
