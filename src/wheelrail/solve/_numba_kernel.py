"""Numba twin of :func:`wheelrail.solve._kernel.run_kernel_numpy` (imported lazily).

Module-level compiled functions, so that numba's on-disk cache (``cache=True``)
serves every new process (sweep and Dask workers) without recompiling.
"""

from __future__ import annotations

import numba
import numpy as np
from numpy.typing import NDArray

from wheelrail.contact import solve_contact_force

_contact = numba.njit(cache=True)(solve_contact_force)


@numba.njit(cache=True, fastmath={"reassoc", "contract"})
def green_kernel(S: NDArray, q0: int, q_hist: NDArray, z0: float, v0: float, a0: float,
                 delta_r: NDArray, c_h: NDArray, M_w: float, Q0: float, dt: float
                 ) -> tuple[NDArray, NDArray, NDArray]:
    """The Green's-function time-stepping loop (see :mod:`wheelrail.solve._kernel`).

    The history sum runs over ``S`` reversed along the lag so that both operands are
    read forwards (vectorisable; the reassociated sum differs from the reference only
    by round-off).
    """
    Nd, K1 = S.shape
    K = K1 - 1
    Sr = np.ascontiguousarray(S[:, :0:-1])  # Sr[q, j] = S[q, K - j], j = 0..K-1
    n_steps = delta_r.shape[0]
    Q = np.empty(K + n_steps)
    Q[:K] = q_hist
    z_out = np.empty(n_steps)
    w_out = np.empty(n_steps)
    z, v, a = z0, v0, a0
    b = dt * dt / (4.0 * M_w)
    for n in range(n_steps):
        q = (q0 + n) % Nd
        w_hist = 0.0
        for j in range(K):
            w_hist += Sr[q, j] * Q[n + j]
        z_pred = z + dt * v + 0.25 * dt * dt * a
        qn = _contact(z_pred + b * Q0 - w_hist - delta_r[n], b + S[q, 0], c_h[n])
        a_new = (Q0 - qn) / M_w
        v = v + 0.5 * dt * (a + a_new)
        z = z_pred + 0.25 * dt * dt * a_new
        a = a_new
        Q[K + n] = qn
        z_out[n] = z
        w_out[n] = w_hist + S[q, 0] * qn
    return Q[K:].copy(), z_out, w_out
