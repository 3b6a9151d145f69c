"""Unit tests of the finite-element time integration (wheelrail.fe.fe_time_history)."""

from __future__ import annotations

import numpy as np
import pytest

from wheelrail.errors import ParameterError
from wheelrail.fe import build_track, fe_time_history
from wheelrail.fe._time import _integrate, reference_moving_contact
from wheelrail.model import Parameters

C_H = 1.0e11
"""A Hertz constant of the seed paper's order [N/m^1.5]."""
Q_SCALE = 1e5
"""Force scale [N] (static load) for absolute tolerances."""
TWIN_TOL = 1e-12
"""numba kernel vs numpy reference: same arithmetic, equal to round-off (STYLE habit 13)."""


def _run_inputs(speed: float, n: int, dx: float = 1e-3) -> tuple[np.ndarray, float]:
    return -0.3 + np.arange(n) * dx, dx / speed


def _bump(x: np.ndarray) -> np.ndarray:
    """A 30 mm-long, 300 µm-deep dip (depression +) the wheel cannot follow: contact loss."""
    return np.where(np.abs(x - 0.05) < 15e-3, 300e-6, 0.0)


def _hertz_consistent(Q: np.ndarray, zw: np.ndarray, w: np.ndarray, dr: np.ndarray) -> None:
    """Every step satisfies Q = C_H <z_w - w - Δr>^{3/2} (physics.md §2.5)."""
    delta = np.maximum(zw - w - dr, 0.0)
    assert np.allclose(Q, C_H * delta**1.5, rtol=1e-9, atol=1e-9 * Q_SCALE)


@pytest.mark.parametrize("start", ["static", "rest"])
def test_numba_kernel_equals_numpy_reference(params: Parameters, start: str) -> None:
    x, dt = _run_inputs(30.0, 400)
    dr = _bump(x)
    ch = np.full(x.size, C_H)
    track = build_track(params, "full", first_sleeper=-12, n_bays=24, elements_per_bay=4)
    fast = _integrate(track, params, x, dr, ch, dt, start)
    ref = _integrate(track, params, x, dr, ch, dt, start, kernel=reference_moving_contact)
    for a, b in zip(fast, ref, strict=True):
        assert np.allclose(a, b, rtol=TWIN_TOL, atol=TWIN_TOL * np.abs(b).max())


def test_static_start_and_contact_loss(params: Parameters) -> None:
    x, dt = _run_inputs(30.0, 400)
    Q, zw, w = fe_time_history(params, 30.0, x, _bump(x), np.full(x.size, C_H), dt,
                               n_bays=24, elements_per_bay=4)
    q0 = params.wheel.Q0
    assert Q[0] == q0
    assert zw[0] - w[0] == pytest.approx((q0 / C_H) ** (2 / 3), rel=1e-12)
    assert np.all(Q >= 0.0)
    lost = Q == 0.0
    assert lost.any(), "the bump must lift the wheel off the rail"
    # where contact is lost the wheel is above the rail surface: z_w - w - Δr <= 0
    assert np.all((zw - w - _bump(x))[lost] <= 1e-15)
    assert Q[-1] > 0.0  # contact regained after the dip
    _hertz_consistent(Q, zw, w, _bump(x))


def test_rest_start_drops_the_wheel(params: Parameters) -> None:
    x, dt = _run_inputs(30.0, 50)
    Q, zw, w = fe_time_history(params, 30.0, x, np.zeros(x.size), np.full(x.size, C_H), dt,
                               start="rest", n_bays=24, elements_per_bay=4)
    assert Q[0] == 0.0 and zw[0] == 0.0
    # first step: nearly free fall under Q0 (z = Q0/M_w dt²/2), the contact force just starts
    free_fall = 0.5 * params.wheel.Q0 / params.wheel.M_w * dt**2
    assert zw[1] == pytest.approx(free_fall, rel=1e-3)
    assert 0.0 < Q[1] < 1e-3 * params.wheel.Q0
    assert np.all(np.diff(zw[:20]) > 0.0)  # the wheel moves down as the load is picked up
    _hertz_consistent(Q, zw, w, np.zeros(x.size))


def test_bad_input(params: Parameters) -> None:
    x, dt = _run_inputs(30.0, 20)
    zeros, ch = np.zeros(x.size), np.full(x.size, C_H)
    with pytest.raises(ParameterError, match="speed"):
        fe_time_history(params, -1.0, x, zeros, ch, dt)
    with pytest.raises(ParameterError, match="uniform"):
        fe_time_history(params, 30.0, x * 1.01, zeros, ch, dt)
    with pytest.raises(ParameterError, match="one length"):
        fe_time_history(params, 30.0, x, zeros[:-1], ch, dt)
    with pytest.raises(ParameterError, match="c_h"):
        fe_time_history(params, 30.0, x, zeros, -ch, dt)
    with pytest.raises(ParameterError, match="start"):
        fe_time_history(params, 30.0, x, zeros, ch, dt, start="moving")
    with pytest.raises(ParameterError, match="n_bays must be >= 21"):
        fe_time_history(params, 30.0, x, zeros, ch, dt, n_bays=15)
