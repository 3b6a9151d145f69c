"""The seed paper's time-domain findings (physics.md §10 T1–T12, Fig. 3.2–3.7).

Resonance speeds are checked quantitatively; the rest as the paper states them. The
measured values are in the closing note of issue 3 and in ``wheelrail reproduce``'s report.
"""

from __future__ import annotations

from functools import cache

import numpy as np
import pytest

from wheelrail.contact import SineRoughness
from wheelrail.green import GreenCache
from wheelrail.solve import Simulation, simulate

pytestmark = pytest.mark.slow

MAIN_RESONANCE_SPEED = (28.0, 30.0)
"""T1 / issue 5: V/d equals the first system resonance (48 Hz × 0.6 m = 28.8 m/s)."""
HALF_SUBHARMONIC_SPEED = (14.0, 15.0)
"""T2: the 1/2 sub-harmonic parametric resonance at 14–15 m/s."""
WHEEL_STILL_RATIO = 0.2
"""T9, T11: 'the wheel amplitude is much smaller than the rail's'; 'much' taken as < 1/5."""
PARAMETRIC_LINE_RTOL = 0.01
"""T10: away from the carrier harmonics the wheel radius has 'no significant influence'."""
LINEAR_FIT_R2 = 0.995
"""T12: 'a linear increase' before contact is lost (coefficient of determination)."""


_CACHE: dict[str, GreenCache] = {}


@pytest.fixture(autouse=True, scope="module")
def _use_session_cache(green_cache: GreenCache) -> None:
    _CACHE["green"] = green_cache


@cache
def _run(speed: float, wavelength: float = 0.0, amplitude: float = 0.0,
         wheel_radius: bool = True, variable_hertz: bool = True) -> Simulation:
    rough = SineRoughness(wavelength, amplitude) if amplitude > 0 else None
    return simulate(_params(), speed, roughness=rough, wheel_radius=wheel_radius,
                    variable_hertz=variable_hertz, cache=_CACHE["green"])


@cache
def _params():  # type: ignore[no-untyped-def]
    from wheelrail.io import load_parameters

    return load_parameters()


def _eff(v: float) -> float:
    return float(_run(v).summary["effective_force_n"])


def _harm(sim: Simulation, f: float) -> float:
    h = sim.summary["harmonics"]
    freqs = np.array([e["frequency_hz"] for e in h])
    i = int(np.argmin(np.abs(freqs - f)))
    assert abs(freqs[i] - f) < 1e-6 * f
    return float(h[i]["amplitude_n"])


def _window(sim: Simulation, name: str) -> np.ndarray:
    ds = sim.dataset
    return ds[name].values[ds["in_analysis_window"].values.astype(bool)]


def _phase_of_min(sim: Simulation, name: str) -> float:
    """Position of the minimum over the last bay, in bays after the sleeper."""
    v = _window(sim, name)
    nd = round(0.6 / sim.summary["step_m"])
    return float(np.argmin(v[-nd:]) / nd)


def test_t1_main_parametric_resonance():
    speeds = np.array([27.0, 28.0, 29.0, 30.0, 31.0])
    eff = np.array([_eff(v) for v in speeds])
    i = int(np.argmax(eff))
    assert 0 < i < speeds.size - 1
    # Parabolic refinement through the three points around the maximum.
    y0, y1, y2 = eff[i - 1: i + 2]
    peak = speeds[i] + 0.5 * (y0 - y2) / (y0 - 2 * y1 + y2) * (speeds[1] - speeds[0])
    assert MAIN_RESONANCE_SPEED[0] <= peak <= MAIN_RESONANCE_SPEED[1]


def test_t2_half_subharmonic_and_t4_second_harmonic():
    speeds = [13.0, 14.0, 15.0, 16.0]
    eff = [_eff(v) for v in speeds]
    i = int(np.argmax(eff))
    assert HALF_SUBHARMONIC_SPEED[0] <= speeds[i] <= HALF_SUBHARMONIC_SPEED[1]
    sim = _run(15.0)
    f0 = 15.0 / 0.6
    # T4: at 15 m/s the 2nd harmonic exceeds the fundamental (paper: 1.56 times).
    assert _harm(sim, 2 * f0) > _harm(sim, f0)


def test_t3_third_harmonic_amplified_near_10_m_s():
    """The 1/3 sub-harmonic: the 3rd harmonic of V/d meets the 48 Hz system resonance."""
    a3 = [_harm(_run(v), 3 * v / 0.6) for v in (8.5, 9.5, 10.5)]
    assert a3[1] > a3[0] and a3[1] > a3[2]


def test_t5_second_harmonic_dominates_at_60_m_s():
    sim = _run(60.0)
    assert _harm(sim, 200.0) > _harm(sim, 100.0)


def test_t6_t7_positions_of_the_minima():
    # T6: minimum displacement near the sleeper at 15 m/s, after it at higher speed.
    phases = [_phase_of_min(_run(v), "rail_displacement") for v in (15.0, 29.0, 42.0)]
    assert phases[0] < 0.1
    assert phases[1] > phases[0] and phases[2] > phases[0]
    # T7: contact force minimal above the sleeper (within 5 % of the bay) below resonance.
    for v in (15.0, 20.0):
        ph = _phase_of_min(_run(v), "contact_force")
        assert min(ph, 1.0 - ph) < 0.05


def test_t8_displacements_decrease_above_resonance():
    p2p = [np.ptp(_window(_run(v), "rail_displacement")) for v in (29.0, 35.0, 42.0)]
    assert p2p[0] > p2p[1] > p2p[2]


def test_t9_amplitude_modulation_at_42_m_s():
    sim = _run(42.0, 0.08, 20e-6)
    assert sim.summary["period_s"] == pytest.approx(1.2 / 42.0)
    h = sim.summary["harmonics"]
    top = max(h, key=lambda e: e["amplitude_n"])
    assert top["frequency_hz"] == pytest.approx(525.0)
    for side in (455.0, 595.0):  # f_c ± f_0 stand above their neighbours (f_c ± f_0 ± 35 Hz)
        assert _harm(sim, side) > _harm(sim, side - 35.0)
        assert _harm(sim, side) > _harm(sim, side + 35.0)
    # 'The wheel amplitude is much smaller than the rail's' at the carrier (as in Fig. 3.1b);
    # the wheel's slow parametric motion (35/70 Hz) is not part of that statement.
    z, w = _window(sim, "wheel_displacement"), _window(sim, "rail_displacement")
    k = round(525.0 * sim.summary["period_s"])
    assert abs(np.fft.rfft(z)[k]) < WHEEL_STILL_RATIO * abs(np.fft.rfft(w)[k])


def test_t10_wheel_radius_matters_at_carrier_harmonics():
    eq = _run(42.0, 0.08, 20e-6)
    plain = _run(42.0, 0.08, 20e-6, wheel_radius=False, variable_hertz=False)
    for f in (70.0, 140.0):  # parametric lines
        assert _harm(eq, f) == pytest.approx(_harm(plain, f), rel=PARAMETRIC_LINE_RTOL)
    ratio_2fc = _harm(eq, 1050.0) / _harm(plain, 1050.0)
    ratio_fc = _harm(eq, 525.0) / _harm(plain, 525.0)
    assert abs(ratio_2fc - 1.0) > 5 * abs(ratio_fc - 1.0)


def test_t11_contact_loss_at_64_m_s():
    sim = _run(64.0, 0.06, 70e-6)
    s = sim.summary
    assert s["contact_loss_fraction"] > 0.0 and s["min_force_n"] == 0.0
    z, w = _window(sim, "wheel_displacement"), _window(sim, "rail_displacement")
    assert np.ptp(z) < WHEEL_STILL_RATIO * np.ptp(w)


def test_t12_force_against_corrugation_amplitude():
    amps = np.arange(5e-6, 100.1e-6, 5e-6)
    rows = [_run(64.0, 0.06, float(a)).summary for a in amps]
    loss = np.array([r["contact_loss_fraction"] for r in rows])
    mx = np.array([r["max_force_n"] for r in rows])
    mn = np.array([r["min_force_n"] for r in rows])
    eff = np.array([r["effective_force_n"] for r in rows])
    before = loss == 0.0
    assert before.sum() >= 4 and (~before).sum() >= 3

    def r2(x: np.ndarray, y: np.ndarray) -> float:
        fit = np.polyval(np.polyfit(x, y, 1), x)
        return 1.0 - float(np.sum((y - fit) ** 2) / np.sum((y - y.mean()) ** 2))

    for y in (mx, eff):
        assert r2(amps[before], y[before]) > LINEAR_FIT_R2
    # The minimum falls linearly while the contact stays stiff; near loss the Hertz law
    # softens (k_H ∝ Q^{1/3}) and its slope shrinks (measured; see the issue note).
    stiff = before & (mn > 0.5 * _params().wheel.Q0)
    assert stiff.sum() >= 3 and r2(amps[stiff], mn[stiff]) > LINEAR_FIT_R2
    assert np.all(np.diff(mn[before]) < 0)
    slope_before = np.polyfit(amps[before], mx[before], 1)[0]
    slope_after = np.polyfit(amps[~before][1:], mx[~before][1:], 1)[0]
    assert 0.0 < slope_after < slope_before
