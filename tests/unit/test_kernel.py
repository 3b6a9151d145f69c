"""The numba time-stepping kernel against its plain-numpy twin, and the contact law."""

from __future__ import annotations

import numpy as np
import pytest

from wheelrail.contact import SineRoughness, contact_tables, hertz_force, solve_contact_force
from wheelrail.green import track_green_matrix
from wheelrail.solve import run_kernel, run_kernel_numpy

pytestmark = pytest.mark.filterwarnings("ignore::wheelrail.green.GreenTruncationWarning")

TWIN_RTOL = 1e-12
"""Same algorithm, only the summation order of the history dot product differs."""


@pytest.fixture(scope="module")
def case(params):
    gm = track_green_matrix(params, 64.0, 1e-3, memory=0.03, fmax=2000.0)
    x = np.arange(6 * gm.n_per_bay) * gm.step
    dr, ch = contact_tables(params, SineRoughness(0.06, 70e-6), x)
    K = gm.n_memory
    Q0 = params.wheel.Q0
    w0 = gm.S[0].sum() * Q0
    z0 = w0 + dr[0] + (Q0 / ch[0]) ** (2 / 3)
    args = (gm.S, 0, np.full(K, Q0), z0, 0.0, 0.0, dr, ch, params.wheel.M_w, Q0, gm.dt)
    return args


def test_numba_equals_numpy(case):
    a = run_kernel(*case)
    b = run_kernel_numpy(*case)
    for u, v in zip(a, b, strict=True):
        np.testing.assert_allclose(u, v, rtol=TWIN_RTOL, atol=TWIN_RTOL * np.abs(v).max())


def test_force_is_hertz_of_compression_and_zero_out_of_contact(case):
    Q, z_w, w = run_kernel(*case)
    dr, ch = case[6], case[7]
    delta = z_w - w - dr
    assert np.any(delta < 0.0), "this case (64 m/s, 60 mm / 70 µm) must lose contact"
    assert np.all(Q[delta <= 0.0] == 0.0)
    expected = ch * np.clip(delta, 0.0, None) ** 1.5
    np.testing.assert_allclose(Q, expected, rtol=1e-9, atol=1e-9 * Q.max())


@pytest.mark.parametrize(("delta0", "b", "c_h"), [(1e-4, 1e-9, 1e11), (5e-5, 0.0, 9e10),
                                                  (2e-4, 1e-6, 1e11), (-1e-6, 1e-9, 1e11)])
def test_scalar_contact_solve(delta0, b, c_h):
    q = solve_contact_force(delta0, b, c_h)
    assert q >= 0.0
    if delta0 <= 0.0:
        assert q == 0.0
        return
    # Residual in compression (well conditioned even when b·C_H is large).
    assert (q / c_h) ** (2 / 3) == pytest.approx(delta0 - b * q, rel=1e-10, abs=1e-12 * delta0)
    assert q == pytest.approx(hertz_force(delta0 - b * q, c_h), rel=1e-6)
