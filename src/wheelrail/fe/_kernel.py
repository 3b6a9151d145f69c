"""Numba kernel of the finite-element time stepping (see :mod:`wheelrail.fe._time`).

Imported lazily by :func:`wheelrail.fe.fe_time_history` so that importing
:mod:`wheelrail.fe` does not load numba. Everything a step needs -- banded
Cholesky solves with the factor of ``K_eff``, CSR products with ``M`` and
``C``, the Newmark updates and the scalar Hertz equation
(:func:`wheelrail.contact.solve_contact_force`, compiled here) -- runs in one
compiled loop.
"""

from __future__ import annotations

import numba
import numpy as np
from numpy.typing import NDArray

from wheelrail.contact import solve_contact_force

_contact = numba.njit(cache=True)(solve_contact_force)


@numba.njit(cache=True)
def banded_solve(chol: NDArray[np.float64], rhs: NDArray[np.float64]) -> NDArray[np.float64]:
    """Solve ``UᵀU x = rhs`` with ``U`` in LAPACK upper band storage (``cholesky_banded``)."""
    u = chol.shape[0] - 1
    n = rhs.size
    y = rhs.copy()
    for j in range(n):  # Uᵀ y = rhs
        s = y[j]
        for i in range(max(0, j - u), j):
            s -= chol[u + i - j, j] * y[i]
        y[j] = s / chol[u, j]
    for i in range(n - 1, -1, -1):  # U x = y
        s = y[i]
        for j in range(i + 1, min(n, i + u + 1)):
            s -= chol[u + i - j, j] * y[j]
        y[i] = s / chol[u, i]
    return y


@numba.njit(cache=True)
def _csr_matvec(data: NDArray[np.float64], indices: NDArray[np.int32],
                indptr: NDArray[np.int32], x: NDArray[np.float64],
                out: NDArray[np.float64]) -> None:
    for i in range(out.size):
        s = 0.0
        for k in range(indptr[i], indptr[i + 1]):
            s += data[k] * x[indices[k]]
        out[i] += s


@numba.njit(cache=True)
def _node_columns(chol: NDArray[np.float64], w_dof: int) -> NDArray[np.float64]:
    """``K_eff⁻¹ [e_w, e_θ]`` of one rail node, shape ``(2, n_dof)``."""
    n = chol.shape[1]
    cols = np.zeros((2, n))
    for k in range(2):
        unit = np.zeros(n)
        unit[w_dof + k] = 1.0
        cols[k] = banded_solve(chol, unit)
    return cols


@numba.njit(cache=True)
def newmark_moving_contact(chol: NDArray[np.float64],
                           m_data: NDArray[np.float64], m_ind: NDArray[np.int32],
                           m_ptr: NDArray[np.int32],
                           c_data: NDArray[np.float64], c_ind: NDArray[np.int32],
                           c_ptr: NDArray[np.int32],
                           node_w_dof: NDArray[np.int64], elem: NDArray[np.int64],
                           shapes: NDArray[np.float64], local: NDArray[np.float64],
                           dr: NDArray[np.float64], ch: NDArray[np.float64], dt: float,
                           q0: float, m_w: float,
                           u: NDArray[np.float64], vel: NDArray[np.float64],
                           acc: NDArray[np.float64], acc_w: float,
                           Q: NDArray[np.float64], zw: NDArray[np.float64],
                           w: NDArray[np.float64]) -> None:
    """Steps ``1 .. n-1`` of the Newmark/Hertz recursion; fills ``Q``, ``zw``, ``w`` in place.

    ``u, vel, acc`` (track) and ``acc_w`` (wheel) are the state at step 0
    (the wheel velocity starts at 0); ``Q[0], zw[0], w[0]`` are given.
    """
    n_dof = u.size
    a0, a1, a2 = 4.0 / dt**2, 2.0 / dt, 4.0 / dt
    b_wheel = dt**2 / (4.0 * m_w)
    vel_w = 0.0
    p = np.empty(n_dof)
    r = np.empty(n_dof)
    rhs = np.empty(n_dof)
    g = np.empty(n_dof)
    cols = np.zeros((4, n_dof))  # K_eff^-1 columns of the loaded element's (w1, θ1, w2, θ2)
    small = np.zeros((4, 4))
    dofs = np.zeros(4, dtype=np.int64)
    current = -1
    for n in range(1, Q.size):
        e = elem[n]
        if e != current:
            if e == current + 1:
                cols[0:2] = cols[2:4]
            else:
                cols[0:2] = _node_columns(chol, node_w_dof[e])
            cols[2:4] = _node_columns(chol, node_w_dof[e + 1])
            for k in range(2):
                dofs[k] = node_w_dof[e] + k
                dofs[2 + k] = node_w_dof[e + 1] + k
            for i in range(4):
                for j in range(4):
                    small[i, j] = cols[j, dofs[i]]
            current = e
        for i in range(n_dof):
            p[i] = a0 * u[i] + a2 * vel[i] + acc[i]
            r[i] = a1 * u[i] + vel[i]
            rhs[i] = 0.0
        _csr_matvec(m_data, m_ind, m_ptr, p, rhs)
        _csr_matvec(c_data, c_ind, c_ptr, r, rhs)
        u_pred = banded_solve(chol, rhs)
        nv = shapes[n]
        w_pred = 0.0
        b_rail = local[n]
        for i in range(4):
            w_pred += nv[i] * u_pred[dofs[i]]
            for j in range(4):
                b_rail += nv[i] * small[i, j] * nv[j]
        z_pred = zw[n - 1] + dt * vel_w + 0.25 * dt**2 * acc_w + b_wheel * q0
        q = _contact(z_pred - w_pred - dr[n], b_wheel + b_rail, ch[n])
        for i in range(n_dof):
            g[i] = q * (nv[0] * cols[0, i] + nv[1] * cols[1, i]
                        + nv[2] * cols[2, i] + nv[3] * cols[3, i])
            u_new = u_pred[i] + g[i]
            acc_new = a0 * (u_new - u[i]) - a2 * vel[i] - acc[i]
            vel[i] += 0.5 * dt * (acc[i] + acc_new)
            u[i] = u_new
            acc[i] = acc_new
        acc_w_new = (q0 - q) / m_w
        vel_w += 0.5 * dt * (acc_w + acc_w_new)
        acc_w = acc_w_new
        Q[n] = q
        w[n] = w_pred + b_rail * q
        zw[n] = z_pred - b_wheel * q
