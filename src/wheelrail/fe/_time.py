"""Implicit time integration of the finite-element track under a moving wheel.

Newmark average acceleration (β = 1/4, γ = 1/2; unconditionally stable, no
numerical damping) for the track ``M q̈ + C q̇ + K q = Q_n N(x_n)`` and for the
wheel ``M_w z̈_w = Q0 - Q`` (physics.md §2.5). ``K_eff = K + (2/Δt) C +
(4/Δt²) M`` is factorised once. The track being linear, the end-of-step
state is affine in the unknown contact force:

    q_n = q_pred + Q_n g_n,    g_n = K_eff⁻¹ N(x_n),

so the rail displacement under the wheel is ``w_n = a_n + b_n Q_n`` with
``b_n = N(x_n)ᵀ g_n + c_loc(x_n)``. ``c_loc`` is the static deflection of the
loaded element segment clamped at its nodes, added in series (physics.md
§12): the shape-function interpolation alone misses it, and the wheel then
feels a stiffness varying at the element-passing frequency ``V/L_e``. The
wheel displacement is affine in ``Q_n`` too, and each step reduces to the
scalar Hertz equation ``Q = C_H <δ0 - bQ>^{3/2}`` solved by
:func:`wheelrail.contact.solve_contact_force`.

Cost per step: one banded Cholesky solve (the predictor), two sparse products
and a few vector operations, all in one numba loop (:mod:`wheelrail.fe._kernel`;
:func:`reference_moving_contact` is its plain-numpy twin); ``g_n`` is a
combination of the 4 columns of ``K_eff⁻¹`` of the loaded element's nodal
d.o.f., computed once per node as the wheel reaches it.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import scipy.linalg as la
import scipy.sparse as sp
from numpy.typing import ArrayLike, NDArray

from wheelrail.contact import hertz_force, solve_contact_force
from wheelrail.errors import ParameterError, check_range
from wheelrail.fe._element import clamped_point_compliance
from wheelrail.fe._model import FETrack, build_track, upper_banded
from wheelrail.model import Parameters, TrackModel

DEFAULT_TIME_ELEMENTS_PER_BAY = 8
"""Default beam elements per bay of the time integration (L_e = 75 mm for d = 0.6 m).

Measured change of the effective contact force against finer meshes: 0.01 % at
29 m/s (8 vs 16 and 32 elements per bay), 0.5 % at 60 m/s (8 vs 24), see
tests/validation/test_fe_moving_load.py. The residual element-passing line (physics.md
§12) left after the in-series local correction is ~15 N at 29 m/s and ~70 N at
60 m/s (it grows like V² and does not shrink with L_e, it only moves to V/L_e)."""

END_BAYS = 40
"""Bays of track between the wheel's run and each free end when the model is sized automatically.

At 40 bays from the load the point receptance differs from that of a 400-bay
model by < 0.2 % even in the pinned-pinned band (tests/validation/test_fe_receptance.py)."""

MIN_END_BAYS = 10
"""Smallest number of bays accepted between the run and an end when ``n_bays`` is given."""

_UNIFORM_TOL = 1e-6
"""Relative tolerance on ``x_wheel[n] - x_wheel[0] - n*speed*dt`` (in units of one step)."""


def _size_model(x_min: float, x_max: float, d: float, n_bays: int | None) -> tuple[int, int]:
    """First sleeper index and number of bays containing ``[x_min, x_max]`` plus margins."""
    i_lo = math.floor(x_min / d)
    i_hi = max(math.ceil(x_max / d), i_lo + 1)
    run = i_hi - i_lo
    if n_bays is None:
        return i_lo - END_BAYS, run + 2 * END_BAYS
    nb = int(n_bays)
    if nb < run + 2 * MIN_END_BAYS:
        raise ParameterError(
            f"n_bays must be >= {run + 2 * MIN_END_BAYS} to hold the wheel's run of {run} "
            f"bays ({x_min:g} to {x_max:g} m) with {MIN_END_BAYS} bays beyond each end, "
            f"got {n_bays}")
    return i_lo - (nb - run) // 2, nb


def _load_tables(track: FETrack, x: NDArray[np.float64]
                 ) -> tuple[NDArray[np.int64], NDArray[np.float64], NDArray[np.float64]]:
    """Per step: loaded element, its 4 ``w`` shape values, in-series local compliance."""
    s = (x - track.x_start) / track.element_length
    elem = np.clip(np.floor(s).astype(np.int64), 0, track.n_bays * track.elements_per_bay - 1)
    xi = np.clip(s - elem, 0.0, 1.0)
    shapes = track.element.shape_w(xi)
    local = clamped_point_compliance(track.element.section, track.element_length, xi)
    return elem, shapes, local


def fe_time_history(params: Parameters, speed: float, x_wheel: ArrayLike, delta_r: ArrayLike,
                    c_h: ArrayLike, dt: float, *, start: str = "static",
                    model: TrackModel | str = "full", n_bays: int | None = None,
                    elements_per_bay: int | None = None
                    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Moving wheel on the finite-element track, Hertz contact with loss (physics.md §2, §7, §12).

    Parameters
    ----------
    params : Parameters
        Track and wheel parameters.
    speed : float
        Wheel speed V [m/s], > 0.
    x_wheel : array_like
        Wheel-centre positions [m], uniform: ``x_wheel[n] = x_wheel[0] + n V Δt``
        (sleepers at ``i d``). The rail displacement is sampled there
        (physics.md §2.5).
    delta_r : array_like
        Equivalent roughness under the wheel [m] (depression +) at each step.
    c_h : array_like
        Hertz constant [N/m^1.5] at each step, > 0.
    dt : float
        Time step Δt [s], > 0.
    start : {"static", "rest"}
        ``"static"``: static equilibrium under ``Q0`` at ``x_wheel[0]`` (wheel at
        ``w + Δr + (Q0/C_H)^{2/3}``, zero velocities); ``"rest"``: zero
        initial conditions, ``Q0`` applied suddenly to the wheel.
    model : TrackModel or str
        Track model (physics.md §3.5).
    n_bays : int, optional
        Model length [bays]; default: the run plus :data:`END_BAYS` bays on
        each side. A given value must leave :data:`MIN_END_BAYS` on each side.
    elements_per_bay : int, optional
        Even number of beam elements per bay (default
        :data:`DEFAULT_TIME_ELEMENTS_PER_BAY`).

    Returns
    -------
    Q : ndarray
        Contact force [N] (compression +).
    z_w : ndarray
        Wheel displacement [m, down +].
    w : ndarray
        Rail displacement under the wheel [m, down +].

    Raises
    ------
    ParameterError
        For non-positive speed, time step or Hertz constant, mismatched or
        non-uniform inputs, an unknown ``start``, or a too short ``n_bays``.
    """
    v = check_range("speed", speed, "m/s", gt=0.0)
    step = check_range("dt", dt, "s", gt=0.0)
    x = np.asarray(x_wheel, dtype=float)
    dr = np.asarray(delta_r, dtype=float)
    ch = np.asarray(c_h, dtype=float)
    if x.ndim != 1 or x.size < 1 or dr.shape != x.shape or ch.shape != x.shape:
        raise ParameterError(
            f"x_wheel, delta_r and c_h must be 1-D arrays of one length, got shapes "
            f"{x.shape}, {dr.shape}, {ch.shape}")
    if not (np.all(np.isfinite(x)) and np.all(np.isfinite(dr)) and np.all(np.isfinite(ch))):
        raise ParameterError("x_wheel, delta_r and c_h must be finite")
    if np.any(ch <= 0.0):
        raise ParameterError(f"c_h must be > 0 N/m^1.5, got min {ch.min():g}")
    dx = v * step
    drift = np.abs(x - x[0] - dx * np.arange(x.size)).max()
    if drift > _UNIFORM_TOL * dx * max(x.size, 1):
        raise ParameterError(
            f"x_wheel must be uniform with step speed*dt = {dx:g} m, deviates by {drift:g} m")
    if start not in ("static", "rest"):
        raise ParameterError(f"start must be 'static' or 'rest', got {start!r}")
    epb = DEFAULT_TIME_ELEMENTS_PER_BAY if elements_per_bay is None else int(elements_per_bay)
    d = params.sleeper.d
    first, nb = _size_model(float(x.min()), float(x.max()), d, n_bays)
    track = build_track(params, model, first_sleeper=first, n_bays=nb, elements_per_bay=epb)
    return _integrate(track, params, x, dr, ch, step, start)


def _initial_state(track: FETrack, params: Parameters, x: NDArray[np.float64],
                   dr: NDArray[np.float64], ch: NDArray[np.float64], start: str,
                   shapes: NDArray[np.float64], local: NDArray[np.float64],
                   dofs0: NDArray[np.int64]
                   ) -> tuple[NDArray[np.float64], NDArray[np.float64], float,
                              tuple[float, float, float]]:
    """Track displacement and acceleration, wheel acceleration and ``(Q, z_w, w)`` at step 0."""
    q0, m_w = params.wheel.Q0, params.wheel.M_w
    f0 = np.zeros(track.n_dof)
    f0[dofs0] = shapes[0]
    if start == "static":
        u = _solve_spd(track.K, f0 * q0)
        w0 = float(shapes[0] @ u[dofs0] + local[0] * q0)
        return u, np.zeros(track.n_dof), 0.0, (q0, w0 + dr[0] + (q0 / ch[0]) ** (2.0 / 3.0), w0)
    qs = hertz_force(-dr[0], ch[0])
    acc = _solve_spd(track.M, f0 * qs)
    return np.zeros(track.n_dof), acc, (q0 - qs) / m_w, (qs, 0.0, float(local[0] * qs))


def _solve_spd(matrix: sp.spmatrix, rhs: NDArray[np.float64]) -> NDArray[np.float64]:
    """Solve with a symmetric positive definite banded sparse matrix."""
    factor = la.cholesky_banded(upper_banded(matrix), check_finite=False)
    return la.cho_solve_banded((factor, False), rhs, check_finite=False)


def _integrate(track: FETrack, params: Parameters, x: NDArray[np.float64],
               dr: NDArray[np.float64], ch: NDArray[np.float64], dt: float,
               start: str, *, kernel: Callable[..., None] | None = None
               ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Set up the Newmark recursion and run ``kernel`` (default: the numba one)."""
    if kernel is None:
        from wheelrail.fe._kernel import newmark_moving_contact

        kernel = newmark_moving_contact
    K, C, M = track.K, track.C, track.M
    a0, a1 = 4.0 / dt**2, 2.0 / dt
    # K_eff is symmetric positive definite and banded: one banded Cholesky factorisation
    chol = la.cholesky_banded(upper_banded(K + a1 * C + a0 * M), check_finite=False)
    elem, shapes, local = _load_tables(track, x)
    node_w = track.w_dof(np.arange(track.n_bays * track.elements_per_bay + 1)).astype(np.int64)
    dofs0 = np.array([node_w[elem[0]], node_w[elem[0]] + 1,
                      node_w[elem[0] + 1], node_w[elem[0] + 1] + 1])
    u, acc, acc_w, first = _initial_state(track, params, x, dr, ch, start, shapes, local, dofs0)
    Q, zw, w = np.empty(x.size), np.empty(x.size), np.empty(x.size)
    Q[0], zw[0], w[0] = first
    Mr, Cr = M.tocsr(), C.tocsr()
    kernel(chol, Mr.data, Mr.indices, Mr.indptr, Cr.data, Cr.indices, Cr.indptr,
           node_w, elem, shapes, local, dr, ch, dt, params.wheel.Q0, params.wheel.M_w,
           u, np.zeros(track.n_dof), acc, acc_w, Q, zw, w)
    return Q, zw, w


def reference_moving_contact(chol: NDArray[np.float64],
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
    """Plain numpy/scipy twin of :func:`wheelrail.fe._kernel.newmark_moving_contact`.

    Same signature and arithmetic, written with whole-vector operations; a
    unit test holds the two equal to 1e-12 (STYLE habit 13).
    """
    n_dof = u.size
    Mr = sp.csr_matrix((m_data, m_ind, m_ptr), shape=(n_dof, n_dof))
    Cr = sp.csr_matrix((c_data, c_ind, c_ptr), shape=(n_dof, n_dof))
    a0, a1, a2 = 4.0 / dt**2, 2.0 / dt, 4.0 / dt
    b_wheel = dt**2 / (4.0 * m_w)

    def solve(rhs: NDArray[np.float64]) -> NDArray[np.float64]:
        return la.cho_solve_banded((chol, False), rhs, check_finite=False)

    vel_w = 0.0
    current = -1
    cols = np.zeros((n_dof, 4))
    dofs = np.zeros(4, dtype=np.int64)
    for n in range(1, Q.size):
        e = int(elem[n])
        if e != current:
            dofs = np.array([node_w_dof[e], node_w_dof[e] + 1,
                             node_w_dof[e + 1], node_w_dof[e + 1] + 1])
            unit = np.zeros((n_dof, 4))
            unit[dofs, np.arange(4)] = 1.0
            cols = solve(unit)
            current = e
        nv = shapes[n]
        u_pred = solve(Mr @ (a0 * u + a2 * vel + acc) + Cr @ (a1 * u + vel))
        w_pred = nv @ u_pred[dofs]
        b_rail = nv @ cols[dofs] @ nv + local[n]
        z_pred = zw[n - 1] + dt * vel_w + 0.25 * dt**2 * acc_w + b_wheel * q0
        q = solve_contact_force(z_pred - w_pred - dr[n], b_wheel + b_rail, float(ch[n]))
        u_new = u_pred + cols @ (q * nv)
        acc_new = a0 * (u_new - u) - a2 * vel - acc
        vel += 0.5 * dt * (acc + acc_new)
        u[:] = u_new
        acc[:] = acc_new
        acc_w_new = (q0 - q) / m_w
        vel_w += 0.5 * dt * (acc_w + acc_w_new)
        acc_w = acc_w_new
        Q[n] = q
        w[n] = w_pred + b_rail * q
        zw[n] = z_pred - b_wheel * q
