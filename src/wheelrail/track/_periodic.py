"""Exact receptance of the infinite periodic track (Floquet waves, physics.md §3.2–3.3).

Between supports the rail (Timoshenko beam + bar) obeys ``s' = A(ω) s`` for
the state ``s = [u, w, θ, N, T, M]``; a support adds the point transfer matrix
``P = [[I, 0], [K_s, I]]``. The transfer matrix of one cell from ``0⁺`` to
``d⁺``, ``T_c = P exp(A d)``, has eigenvalue pairs ``λ, 1/λ``: the waves with
``|λ| < 1`` are those admissible to the right of a load, the others to the
left. A unit vertical load is a jump of the shear force; the amplitudes of the
waves on each side follow from one 6×6 solve. No truncation, no end
reflections. Reduced models use the 4×4 bending state ``[w, θ, T, M]``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg
from numpy.typing import ArrayLike, NDArray

from wheelrail.errors import ParameterError, check_range
from wheelrail.model import Parameters, TrackModel
from wheelrail.track._support import support_stiffness

MAX_GRID_POINTS = 1_000_000
"""Largest frequency grid accepted by the frequency-domain functions (memory guard)."""


def state_layout(model: TrackModel) -> tuple[int, int]:
    """(state size, index of the vertical displacement w) for a model."""
    return (6, 1) if model is TrackModel.FULL else (4, 0)


def free_rail_matrix(params: Parameters, omega: NDArray, model: TrackModel) -> NDArray:
    """State matrix ``A(ω)`` of the free rail (physics.md §3.2), shape (nf, n, n).

    Full model, state ``[u, w, θ, N, T, M]``::

        u' = N/ES, w' = θ + T/κGS, θ' = M/EI,
        N' = −ω²m u, T' = −ω²m w, M' = −ω²ρI θ − T.

    Reduced models drop ``u, N``; ``euler_v`` is the limit ``κGS → ∞, ρI → 0``.
    """
    r = params.rail
    w2 = np.asarray(omega, dtype=float) ** 2
    euler = model is TrackModel.EULER_V
    inv_kgs = 0.0 if euler else 1.0 / r.kGS
    rho_i = 0.0 if euler else r.rhoI
    nf = w2.size
    if model is TrackModel.FULL:
        A = np.zeros((nf, 6, 6), dtype=complex)
        A[:, 0, 3] = 1.0 / r.ES
        A[:, 3, 0] = -w2 * r.m
        iw, ith, iT, iM = 1, 2, 4, 5
    else:
        A = np.zeros((nf, 4, 4), dtype=complex)
        iw, ith, iT, iM = 0, 1, 2, 3
    A[:, iw, ith] = 1.0
    A[:, iw, iT] = inv_kgs
    A[:, ith, iM] = 1.0 / r.EI
    A[:, iT, iw] = -w2 * r.m
    A[:, iM, ith] = -w2 * rho_i
    A[:, iM, iT] = -1.0
    return A


def point_matrix(params: Parameters, omega: NDArray, model: TrackModel) -> NDArray:
    """Support point transfer matrix ``P = [[I, 0], [K_s, I]]``, shape (nf, n, n)."""
    K = support_stiffness(params, omega, model)
    n, _ = state_layout(model)
    if model is not TrackModel.FULL:
        K = K[:, 1:, 1:]  # (w, θ) block
    half = n // 2
    P = np.tile(np.eye(n, dtype=complex), (K.shape[0], 1, 1))
    P[:, half:, :half] = K
    return P


@dataclass(frozen=True)
class FloquetWaves:
    """Free waves of the infinite periodic track at a set of frequencies.

    Attributes
    ----------
    omega : ndarray (nf,)
        Circular frequencies [rad/s].
    model : TrackModel
    A : ndarray (nf, n, n)
        Free-rail state matrix.
    P : ndarray (nf, n, n)
        Support point transfer matrix.
    lam : ndarray (nf, n)
        Cell eigenvalues (propagation factors per bay); the first ``n/2`` have
        ``|λ| < 1`` (right-going / decaying to the right).
    phi : ndarray (nf, n, n)
        Wave states at ``0⁺`` (just right of a support), columns ordered as ``lam``.
    d : float
        Sleeper bay [m].
    """

    omega: NDArray
    model: TrackModel
    A: NDArray
    P: NDArray
    lam: NDArray
    phi: NDArray
    d: float

    @property
    def n(self) -> int:
        """State size (6 full, 4 reduced)."""
        return self.A.shape[-1]

    def transfer(self, y: ArrayLike) -> NDArray:
        """Free-rail transfer matrices ``exp(A y)``; shape (nf, ny, n, n) for ``y`` in [0, d]."""
        y = np.atleast_1d(np.asarray(y, dtype=float))
        Ay = self.A[:, None] * y[None, :, None, None]
        return scipy.linalg.expm(Ay.reshape(-1, self.n, self.n)).reshape(Ay.shape)


def floquet_waves(params: Parameters, omega: ArrayLike,
                  model: TrackModel | str = TrackModel.FULL) -> FloquetWaves:
    """Eigen-decomposition of the cell transfer matrix ``P exp(A d)`` (physics.md §3.3)."""
    model = TrackModel(model)
    w = np.atleast_1d(np.asarray(omega, dtype=float))
    A = free_rail_matrix(params, w, model)
    P = point_matrix(params, w, model)
    d = params.sleeper.d
    Tc = P @ scipy.linalg.expm(A * d)
    lam, phi = np.linalg.eig(Tc)
    order = np.argsort(np.abs(lam), axis=1)
    lam = np.take_along_axis(lam, order, axis=1)
    phi = np.take_along_axis(phi, order[:, None, :], axis=2)
    half = A.shape[-1] // 2
    mag = np.abs(lam)
    if np.any(mag[:, half - 1] >= 1.0) or np.any(mag[:, half] <= 1.0):
        raise ParameterError(
            "the track has an undamped travelling wave at some frequency (|λ| = 1); "
            "give the pads or the ballast some damping")
    return FloquetWaves(w, model, A, P, lam, phi, d)


def source_amplitudes(waves: FloquetWaves, xi: ArrayLike) -> tuple[NDArray, NDArray]:
    """Wave amplitudes for a unit downward vertical load at ``ξ`` in [0, d).

    Solves ``Φ_R(ξ) a − Φ_L(ξ) b = [0, …, −1 (shear), …]`` (physics.md §3.3)
    with ``Φ(ξ) = exp(A ξ) Φ(0⁺)``. Returns ``a`` (right) and ``b`` (left),
    each of shape (nf, nξ, n/2).
    """
    n = waves.n
    half = n // 2
    T = waves.transfer(xi)  # (nf, nxi, n, n)
    Phi = T @ waves.phi[:, None]
    M = np.concatenate([Phi[..., :half], -Phi[..., half:]], axis=-1)
    rhs = np.zeros(n, dtype=complex)
    rhs[half + (1 if n == 6 else 0)] = -1.0  # jump of the shear force T
    ab = np.linalg.solve(M, np.broadcast_to(rhs, M.shape[:-1])[..., None])[..., 0]
    return ab[..., :half], ab[..., half:]


def _check_grid(frequencies_hz: ArrayLike) -> NDArray:
    f = np.atleast_1d(np.asarray(frequencies_hz, dtype=float))
    if f.ndim != 1 or f.size == 0:
        raise ParameterError("frequencies must be a non-empty 1-D array")
    if f.size > MAX_GRID_POINTS:
        raise ParameterError(
            f"frequency grid has {f.size} points; at most {MAX_GRID_POINTS} are allowed")
    if not np.all(np.isfinite(f)) or np.any(f <= 0.0):
        bad = f[~(np.isfinite(f) & (f > 0.0))][0]
        raise ParameterError(f"frequencies must be finite and > 0 Hz, got {bad!r}")
    return f


def receptance(params: Parameters, frequencies_hz: ArrayLike, x_force: float,
               x_response: ArrayLike | float | None = None,
               model: TrackModel | str = TrackModel.FULL) -> NDArray[np.complex128]:
    """Vertical receptance of the infinite periodic track (physics.md §3.3).

    Parameters
    ----------
    params : Parameters
        Track parameters (sleepers at ``x = i d``).
    frequencies_hz : array_like
        Frequencies [Hz], > 0.
    x_force : float
        Position [m] of the unit vertical (downward) harmonic force.
    x_response : float or array_like, optional
        Response positions [m]; default: the force position (point receptance).
    model : TrackModel or str
        ``full`` (seed paper), ``timo_vrot``, ``timo_v`` or ``euler_v``.

    Returns
    -------
    ndarray, complex
        Vertical displacement per unit force [m/N]; shape (nf,) for a scalar
        (or absent) ``x_response``, (nf, nx) for an array. With ``e^{+iωt}``
        a dissipative point receptance has ``Im α ≤ 0``.
    """
    model = TrackModel(model)
    f = _check_grid(frequencies_hz)
    xf = check_range("x_force", x_force, "m")
    scalar = x_response is None or np.ndim(x_response) == 0
    xr = np.atleast_1d(np.asarray(xf if x_response is None else x_response, dtype=float))
    if not np.all(np.isfinite(xr)):
        raise ParameterError("x_response must be finite")
    d = params.sleeper.d
    waves = floquet_waves(params, 2.0 * np.pi * f, model)
    cell = np.floor(xf / d)
    xi = xf - cell * d
    a, b = source_amplitudes(waves, [xi])
    a, b = a[:, 0], b[:, 0]
    X = xr - cell * d
    n_cell = np.floor(X / d)
    y = X - n_cell * d
    _, iw = state_layout(model)
    Ty = waves.transfer(y)[:, :, iw, :]  # (nf, nx, n): w-row of exp(A y)
    Wy = np.einsum("fxn,fnm->fxm", Ty, waves.phi)  # w of each wave at y, (nf, nx, n)
    right = X >= xi
    powers = waves.lam[:, None, :] ** n_cell[None, :, None]
    amp = np.where(right[None, :, None],
                   np.concatenate([a, np.zeros_like(b)], axis=-1)[:, None, :],
                   np.concatenate([np.zeros_like(a), b], axis=-1)[:, None, :])
    out = np.sum(amp * powers * Wy, axis=-1)
    return out[:, 0] if scalar else out
