"""Time-stepping kernel of the Green's-function solver (physics.md §7).

At step ``n`` (wheel centre at ``x_n``, bay sample ``q = (q0 + n) mod N_d``):

1. rail displacement under the wheel ``w_n = Σ_{k≥1} S[q, k] Q_{n−k} + S[q, 0] Q_n``
   (the ``Q_n`` weight is the end correction of the trapezoidal convolution plus
   the quasi-static compliance above fmax, :func:`wheelrail.green.track_green_matrix`);
2. wheel ``M_w z̈ = Q0 − Q`` by Newmark's average-acceleration rule, so that
   ``z_n = z_pred + Δt²/(4M_w) (Q0 − Q_n)``;
3. contact ``Q_n = C_H,n <z_n − w_n − Δr_n>^{3/2}``: with ``z_n`` and ``w_n``
   affine in ``Q_n`` one scalar implicit equation, solved by
   :func:`wheelrail.contact.solve_contact_force`.

:func:`run_kernel_numpy` is the plain-numpy reference; :func:`run_kernel` runs
the numba-compiled twin (:mod:`wheelrail.solve._numba_kernel`, same signature,
held equal by a test).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from wheelrail.contact import solve_contact_force

KernelOutput = tuple[NDArray, NDArray, NDArray]


def run_kernel_numpy(S: NDArray, q0: int, q_hist: NDArray, z0: float, v0: float, a0: float,
                     delta_r: NDArray, c_h: NDArray, M_w: float, Q0: float, dt: float
                     ) -> KernelOutput:
    """Plain-numpy reference kernel; returns (Q [N], z_w [m], w [m]) per step.

    Parameters
    ----------
    S : ndarray (N_d, K+1)
        Receiver-indexed track Green matrix [m/N] (:class:`wheelrail.green.GreenMatrix`).
    q0 : int
        Bay sample index of the wheel at step 0.
    q_hist : ndarray (K,)
        Contact forces [N] of the K steps before step 0, oldest first.
    z0, v0, a0 : float
        Wheel displacement [m], velocity [m/s], acceleration [m/s²] before step 0.
    delta_r, c_h : ndarray (n_steps,)
        Equivalent roughness [m] and Hertz constant [N/m^1.5] under the wheel.
    M_w, Q0, dt : float
        Wheel mass [kg], static load [N], time step [s].
    """
    Nd, K1 = S.shape
    K = K1 - 1
    n_steps = delta_r.shape[0]
    Q = np.empty(K + n_steps)  # Q[K + n] is the force at step n
    Q[:K] = q_hist
    z_out = np.empty(n_steps)
    w_out = np.empty(n_steps)
    z, v, a = z0, v0, a0
    b = dt * dt / (4.0 * M_w)
    for n in range(n_steps):
        q = (q0 + n) % Nd
        w_hist = float(np.dot(S[q, 1:], Q[n:K + n][::-1]))
        z_pred = z + dt * v + 0.25 * dt * dt * a
        qn = solve_contact_force(z_pred + b * Q0 - w_hist - delta_r[n], b + S[q, 0], c_h[n])
        a_new = (Q0 - qn) / M_w
        v = v + 0.5 * dt * (a + a_new)
        z = z_pred + 0.25 * dt * dt * a_new
        a = a_new
        Q[K + n] = qn
        z_out[n] = z
        w_out[n] = w_hist + S[q, 0] * qn
    return Q[K:].copy(), z_out, w_out


def run_kernel(S: NDArray, q0: int, q_hist: NDArray, z0: float, v0: float, a0: float,
               delta_r: NDArray, c_h: NDArray, M_w: float, Q0: float, dt: float
               ) -> KernelOutput:
    """Numba-compiled kernel; same signature and results as :func:`run_kernel_numpy`."""
    from wheelrail.solve._numba_kernel import green_kernel

    return green_kernel(np.ascontiguousarray(S, float), int(q0),
                        np.ascontiguousarray(q_hist, float), float(z0), float(v0), float(a0),
                        np.ascontiguousarray(delta_r, float), np.ascontiguousarray(c_h, float),
                        float(M_w), float(Q0), float(dt))
