"""FE receptance vs the exact infinite-track receptance (issue 4, physics.md §3).

The second method is :func:`wheelrail.track.receptance` (Floquet waves of the
infinite periodic track), independent of the finite-element matrices.
"""

from __future__ import annotations

import numpy as np
import pytest

from wheelrail.fe import fe_receptance
from wheelrail.model import Parameters, TrackModel
from wheelrail.track import receptance

PP_BAND_HZ = (800.0, 1300.0)
"""Pinned-pinned band excluded from the 2 % check (issue 4; physics.md §3.4)."""
AGREEMENT = 0.02
"""Issue 4: FE and exact receptance agree within 2 % outside the pinned-pinned band."""
F_MAX_CHECK_HZ = 2500.0
"""Upper frequency of the 2 % check. Above, the deep minimum at the 2nd pinned-pinned
frequency (2872 Hz) makes the relative error ill-conditioned (measured 2.3 % at 2700 Hz
and 66 % at 2872 Hz with the default 16 elements per bay)."""
SLEEPER, MID_SPAN = 0.0, 0.3


def _rel_err(params: Parameters, f: np.ndarray, x: float, model: str = "full",
             **kw: int) -> np.ndarray:
    exact = receptance(params, f, x, model=model)
    fe = fe_receptance(params, f, x, model=model, **kw)
    return np.abs(fe - exact) / np.abs(exact)


@pytest.mark.parametrize("x", [SLEEPER, MID_SPAN, 0.1234])
def test_fe_receptance_matches_infinite_track(params: Parameters, x: float) -> None:
    f = np.arange(10.0, F_MAX_CHECK_HZ, 30.0)
    f = f[(f < PP_BAND_HZ[0]) | (f > PP_BAND_HZ[1])]
    err = _rel_err(params, f, x)
    assert err.max() < AGREEMENT, f"max error {err.max():.3%} at {f[err.argmax()]:g} Hz"


@pytest.mark.parametrize("model", [TrackModel.TIMO_VROT, TrackModel.TIMO_V, TrackModel.EULER_V])
def test_reduced_models_match_infinite_track(params: Parameters, model: TrackModel) -> None:
    f = np.array([20.0, 73.0, 240.0, 436.0, 700.0, 1500.0, 2000.0, 2400.0])
    err = _rel_err(params, f, SLEEPER, model=model)
    assert err.max() < AGREEMENT, f"max error {err.max():.3%} at {f[err.argmax()]:g} Hz"


def test_receptance_converges_as_elements_shrink(params: Parameters) -> None:
    # the exact-interpolation element is O(L_e²) in dynamics (shear part interpolated
    # linearly): the error must fall by ~4 per halving. A rate, not a single number.
    f = np.array([600.0, 1500.0, 2000.0, 2400.0])
    errs = [_rel_err(params, f, MID_SPAN, n_bays=80, elements_per_bay=n).max()
            for n in (4, 8, 16)]
    rates = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all(rates > 1.8), f"errors {errs}, observed orders {rates}"


def test_model_length_does_not_matter_in_pinned_pinned_band(params: Parameters) -> None:
    # lengthening check of END_BAYS = 40 (the weakly decaying pinned-pinned waves)
    f = np.arange(900.0, 1250.0, 25.0)
    short = fe_receptance(params, f, MID_SPAN, n_bays=80, elements_per_bay=8)
    long = fe_receptance(params, f, MID_SPAN, n_bays=240, elements_per_bay=8)
    # 0.5 %: a 40-bay margin changes the mid-span receptance by 0.15 % (measured), the
    # tolerance leaves room but stays far below the 2 % accuracy claimed
    assert np.abs(short / long - 1).max() < 5e-3


@pytest.mark.parametrize("model", list(TrackModel))
def test_point_receptance_is_passive(params: Parameters, model: TrackModel) -> None:
    # e^{+iωt}: a dissipative structure has Im α(x, x) <= 0 at every frequency
    f = np.linspace(5.0, 3000.0, 40)
    alpha = fe_receptance(params, f, 0.2, model=model, n_bays=40, elements_per_bay=4)
    assert np.all(alpha.imag <= 1e-9 * np.abs(alpha).max())


def test_static_limit_and_reciprocity(params: Parameters) -> None:
    # f = 0: static compliance (exact element + in-element correction): equals the exact
    # static receptance to the infinite-track solver's precision at any abscissa
    x = np.array([0.0, 0.05, 0.3])
    fe0 = np.array([fe_receptance(params, [0.0], xi)[0] for xi in x])
    exact = np.array([receptance(params, [1e-3], xi)[0] for xi in x])
    assert np.allclose(fe0.real, exact.real, rtol=1e-4)
    a12 = fe_receptance(params, [50.0, 900.0], 0.05, 0.9)
    a21 = fe_receptance(params, [50.0, 900.0], 0.9, 0.05)
    assert np.allclose(a12, a21, rtol=1e-9)
    both = fe_receptance(params, [50.0], 0.05, [0.05, 0.9])
    assert both.shape == (1, 2)
