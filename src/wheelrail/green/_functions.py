"""Time-domain Green functions of the rail and the track Green matrix (physics.md §5–6).

``g(x, x', t)`` is the vertical rail displacement at ``x`` due to a unit
vertical impulse at ``x'`` at ``t = 0``: the inverse Fourier transform of the
receptance, computed by the seed paper's recipe (§3: 0–2872 Hz at 8 Hz) with
the sine form of the trapezoidal rule,
``g(t) = −(2/π) Σ_f w_f Δω Im α(ω_f) sin(ω_f t)``, which gives ``g(0) = 0``.

For a contact point moving at speed ``V`` with sample step ``Δx = V Δt`` the
track is periodic over one bay (``N_d = d/Δx`` source positions) and
self-damped (memory ``K = T_m/Δt`` steps), so the whole moving-load
convolution needs only the ``N_d × (K+1)`` matrix
``G[p, k] = g(x_p + kΔx, x_p, kΔt)``.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
import scipy.linalg
from numpy.typing import ArrayLike, NDArray

from wheelrail.errors import ParameterError, check_range
from wheelrail.model import Parameters, TrackModel
from wheelrail.track import FloquetWaves, floquet_waves, receptance
from wheelrail.track._periodic import state_layout

DEFAULT_DF = 8.0
"""Frequency step of the inverse transform [Hz] (seed paper §3)."""
DEFAULT_FMAX = 2872.0
"""Upper integration limit [Hz]: the second pinned-pinned frequency (seed paper §3)."""
DEFAULT_MEMORY = 0.050
"""Memory length T_m [s] of the track Green matrix (physics.md §5.3)."""
DECAY_WARN_FRACTION = 0.01
"""Warn when |G| in the last 10 % of the memory exceeds this fraction of its peak (§5.3)."""


class GreenTruncationWarning(UserWarning):
    """The Green matrix was cut before the Green functions decayed: results may be wrong."""


def frequency_grid(df: float = DEFAULT_DF, fmax: float = DEFAULT_FMAX) -> tuple[NDArray, NDArray]:
    """Positive frequencies ``df, 2df, …, fmax`` [Hz] and trapezoid weights × Δω [rad/s].

    The ``f = 0`` node of the trapezoidal rule is dropped: in the sine form its
    term is ``Im α(0) sin(0) = 0``.
    """
    check_range("df", df, "Hz", gt=0.0)
    check_range("fmax", fmax, "Hz", gt=0.0)
    n = round(fmax / df)
    if n < 2 or abs(n * df - fmax) > 1e-9 * fmax:
        raise ParameterError(f"fmax must be a multiple of df >= 2 df, got fmax={fmax:g} Hz, "
                             f"df={df:g} Hz")
    if n > 100_000:
        raise ParameterError(f"fmax/df must be <= 100000, got {n}")
    f = df * np.arange(1, n + 1)
    w = np.full(n, 2.0 * np.pi * df)
    w[-1] *= 0.5
    return f, w


def check_memory(memory: float, df: float) -> float:
    """Memory must be > 0 and below half the period ``1/df`` of the sampled Green function."""
    check_range("memory", memory, "s", gt=0.0)
    limit = 0.5 / df
    if memory >= limit:
        raise ParameterError(
            f"memory must be < 1/(2 df) = {limit * 1e3:g} ms for df = {df:g} Hz "
            f"(the sampled Green function repeats), got {memory * 1e3:g} ms")
    return memory


def green_function(params: Parameters, x_force: float, x_response: float, times: ArrayLike, *,
                   df: float = DEFAULT_DF, fmax: float = DEFAULT_FMAX,
                   model: TrackModel | str = TrackModel.FULL) -> NDArray:
    """Rail Green function ``g(x_response, x_force, t)`` [m/(N s)] (physics.md §5).

    Vertical displacement per unit vertical impulse [N s], by the sine-form
    trapezoidal inverse transform of :func:`wheelrail.track.receptance`.
    Usable for ``0 ≤ t < 1/(2 df)``.
    """
    f, wt = frequency_grid(df, fmax)
    t = np.asarray(times, dtype=float)
    alpha = receptance(params, f, x_force, x_response, model)
    s = np.sin(2.0 * np.pi * np.multiply.outer(t, f))
    return -(2.0 / np.pi) * (s @ (wt * alpha.imag))


@dataclass(frozen=True)
class GreenMatrix:
    """Track Green matrix for a contact point moving at constant speed (physics.md §6).

    Attributes
    ----------
    S : ndarray (N_d, K+1)
        Receiver-indexed weights [m/N]: the rail displacement under the wheel
        when it is at bay position ``q`` is ``Σ_k S[q, k] Q_{n−k}``, with
        ``S[q, 0] = Δt² G_q'(0)/12`` and ``S[q, k] = Δt · G_q(kΔt)`` for ``k ≥ 1``,
        where ``G_q(τ) = g(x_q, x_q − Vτ, τ)``: the trapezoidal rule (``G_q(0) = 0``)
        plus its Euler–Maclaurin end correction ``−Δt²/12 [h']_0^T`` for
        ``h(τ) = G_q(τ) Q(t − τ)``, which makes the convolution second-order
        accurate in Δt (``h'(0) = G_q'(0) Q(t)``; ``h'(T) ≈ 0`` by self-damping).
    speed : float
        V [m/s].
    step : float
        Δx [m]; ``N_d Δx = d``.
    dt : float
        Δt = Δx/V [s].
    memory : float
        T_m = K Δt [s].
    tail_fraction : float
        max |g| over the last 10 % of the memory / max |g| (decay check).
    static_correction : bool
        Whether ``S[:, 0]`` includes the residual (above-fmax) static compliance.
    """

    S: NDArray
    speed: float
    step: float
    dt: float
    memory: float
    tail_fraction: float
    static_correction: bool = True

    @property
    def n_per_bay(self) -> int:
        """N_d, samples per sleeper bay."""
        return int(self.S.shape[0])

    @property
    def n_memory(self) -> int:
        """K, memory length in steps."""
        return int(self.S.shape[1] - 1)


def samples_per_bay(d: float, step: float) -> int:
    """N_d = d/Δx, which must be an integer (physics.md §6)."""
    check_range("step", step, "m", gt=0.0)
    n = round(d / step)
    if n < 4 or abs(n * step - d) > 1e-9 * d:
        raise ParameterError(
            f"step must divide the sleeper bay d = {d:g} m into an integer number (>= 4) of "
            f"samples, got step = {step * 1e3:g} mm")
    return n


_ROW_BLOCK = 128
"""Source positions per block of the Green-matrix product (limits wasted receiver columns)."""


def _bay_fields(waves: FloquetWaves, Nd: int, dx: float, model: TrackModel
                ) -> tuple[NDArray, NDArray]:
    """Source amplitudes and right-wave displacements at the ``N_d`` samples of one bay.

    For a unit load at ``ξ = jΔx`` the wave amplitudes solve
    ``exp(Aξ) B₀ [a; b] = r`` with ``B₀ = [Φ_R(0⁺), −Φ_L(0⁺)]``, i.e.
    ``[a; b] = B₀⁻¹ exp(−Aξ) r``; the vertical displacement of right wave ``i``
    at ``y = jΔx`` is ``e_wᵀ exp(Ay) φ_i``. Both follow from recurrences with
    ``exp(±AΔx)`` (vectors only, no per-position solve).

    Returns ``a`` (nf, N_d, n/2) and ``W`` (nf, N_d, n/2).
    """
    n = waves.n
    half = n // 2
    _, iw = state_layout(model)
    nf = waves.omega.size
    fwd = scipy.linalg.expm(waves.A * dx)
    back = np.linalg.inv(fwd)
    B0 = np.concatenate([waves.phi[..., :half], -waves.phi[..., half:]], axis=-1)
    C = np.linalg.inv(B0)[:, :half, :]  # rows giving the right-wave amplitudes
    # Columns j = 0..B-1 by single steps, then whole blocks of B by exp(∓A BΔx).
    B = max(1, int(np.sqrt(Nd)))
    u = np.zeros((nf, n, Nd), dtype=complex)  # exp(-A jΔx) r, column j
    u[:, half + (1 if n == 6 else 0), 0] = -1.0  # unit jump of the shear force
    r = np.zeros((nf, Nd, n), dtype=complex)  # e_wᵀ exp(A jΔx), row j
    r[:, 0, iw] = 1.0
    for j in range(1, min(B, Nd)):
        u[:, :, j] = (back @ u[:, :, j - 1, None])[..., 0]
        r[:, j] = (r[:, j - 1, None, :] @ fwd)[:, 0]
    back_b = np.linalg.matrix_power(back, B)
    fwd_b = np.linalg.matrix_power(fwd, B)
    for j0 in range(B, Nd, B):
        j1 = min(Nd, j0 + B)
        u[:, :, j0:j1] = back_b @ u[:, :, j0 - B:j1 - B]
        r[:, j0:j1] = r[:, j0 - B:j1 - B] @ fwd_b
    a = np.einsum("fin,fnj->fji", C, u)
    W = r @ waves.phi[..., :half]
    return a, W


STATIC_FREQUENCY_HZ = 1e-3
"""Frequency [Hz] standing for 0 in the static receptance (the Floquet solve needs ω > 0)."""


def _static_point_receptance(params: Parameters, Nd: int, dx: float,
                             model: TrackModel) -> NDArray:
    """Static point receptance α(x_q, x_q, 0) [m/N] at the N_d samples of one bay."""
    waves = floquet_waves(params, [2.0 * np.pi * STATIC_FREQUENCY_HZ], model)
    a, W = _bay_fields(waves, Nd, dx, model)
    return np.einsum("fpi,fpi->fp", a, W)[0].real


def track_green_matrix(params: Parameters, speed: float, step: float, *,
                       memory: float = DEFAULT_MEMORY, df: float = DEFAULT_DF,
                       fmax: float = DEFAULT_FMAX,
                       model: TrackModel | str = TrackModel.FULL,
                       static_correction: bool = True) -> GreenMatrix:
    """Build the track Green matrix for speed ``V`` and sample step ``Δx`` (physics.md §6).

    Uses the infinite-track Floquet solution: for every frequency one eigen
    solve, the wave shapes inside one bay by repeated application of
    ``exp(A Δx)``, one 6×6 solve per source position, and then the inverse
    transform for all (source, lag) pairs as one real matrix product, using
    ``sin ω(m−p)Δt = sin ωmΔt cos ωpΔt − cos ωmΔt sin ωpΔt`` to separate the
    source index ``p`` from the receiver index ``m = p + k``.

    With ``static_correction`` (default) the compliance that the truncated
    transform misses — the receptance above ``fmax``, ≈ 1.1 % above a sleeper
    and 1.3 % at mid-span for the seed track, and more of the difference
    between the two that drives the parametric excitation — is added as an
    instantaneous (quasi-static) term, the residual-compliance correction of
    modal superposition: ``S[q, 0] += α(x_q, x_q, 0) − ∫_0^{T_m} g(x_q, x_q, t) dt``,
    with the integral of the sine sum in closed form. A slow load then feels
    the exact static track. ``static_correction=False`` is the seed paper's
    plain recipe.

    Warns (:class:`GreenTruncationWarning`) when the Green functions have not
    decayed within the memory.
    """
    model = TrackModel(model)
    V = check_range("speed", speed, "m/s", gt=0.0)
    d = params.sleeper.d
    Nd = samples_per_bay(d, step)
    dx = d / Nd
    dt = dx / V
    check_memory(memory, df)
    K = int(np.ceil(memory / dt))
    f, wt = frequency_grid(df, fmax)
    omega = 2.0 * np.pi * f
    waves = floquet_waves(params, omega, model)
    a, W = _bay_fields(waves, Nd, dx, model)
    # G_q'(0) = ∂g(x_q, x_q, t)/∂t at t = 0 (∂g/∂x' vanishes there since g(·, ·, 0) = 0).
    point = np.einsum("fpi,fpi->fp", a, W)  # α(x_q, x_q, ω), (nf, Nd)
    slope0 = -(2.0 / np.pi) * ((wt * omega) @ point.imag)
    # Right-going wave displacement at receiver samples m = p + k (m // Nd bays further on):
    # psi[f, m, i] = λ_i^(m // Nd) W[f, m mod Nd, i].
    half = waves.n // 2
    M = Nd + K
    n_bays = -(-M // Nd)
    lam_pow = waves.lam[:, :half, None] ** np.arange(n_bays)[None, None, :]  # (nf, half, bays)
    Wt = np.swapaxes(W, 1, 2)  # (nf, half, Nd)
    psi = (lam_pow[:, :, :, None] * Wt[:, :, None, :]).reshape(omega.size, half, -1)[..., :M]
    tp = np.arange(Nd) * dt
    tm = np.arange(M) * dt
    # sin ω(m−p)Δt = sin ωmΔt cos ωpΔt − cos ωmΔt sin ωpΔt, so that
    # Σ_f,i Im(a ψ) sin ω(m−p)Δt = Im(L @ R) with L = [a cos, −a sin], R = [ψ sin; ψ cos];
    # Im(L @ R) = Re L @ Im R + Im L @ Re R is one real product [Re L, Im L] @ [Im R; Re R].
    cp, sp = np.cos(np.outer(omega, tp)), np.sin(np.outer(omega, tp))  # (nf, Nd)
    L = np.empty((Nd, 4, omega.size, half))
    at = np.swapaxes(a, 0, 1)  # (Nd, nf, half)
    L[:, 0] = at.real * cp.T[:, :, None]
    L[:, 1] = -at.real * sp.T[:, :, None]
    L[:, 2] = at.imag * cp.T[:, :, None]
    L[:, 3] = -at.imag * sp.T[:, :, None]
    Lr = L.reshape(Nd, -1)
    sm = wt[:, None] * np.sin(np.outer(omega, tm))  # (nf, M)
    cm = wt[:, None] * np.cos(np.outer(omega, tm))
    R = np.empty((4, omega.size, half, M))
    psi_im, psi_re = np.ascontiguousarray(psi.imag), np.ascontiguousarray(psi.real)
    np.multiply(psi_im, sm[:, None, :], out=R[0])
    np.multiply(psi_im, cm[:, None, :], out=R[1])
    np.multiply(psi_re, sm[:, None, :], out=R[2])
    np.multiply(psi_re, cm[:, None, :], out=R[3])
    Rr = R.reshape(-1, M)
    del psi
    G = np.empty((Nd, K + 1))
    for p0 in range(0, Nd, _ROW_BLOCK):
        p1 = min(Nd, p0 + _ROW_BLOCK)
        block = Lr[p0:p1] @ Rr[:, p0:p1 + K]
        # G[p, k] = block[p - p0, p - p0 + k]: a strided view of the band of the block.
        s0, s1 = block.strides
        G[p0:p1] = np.lib.stride_tricks.as_strided(block, shape=(p1 - p0, K + 1),
                                                   strides=(s0 + s1, s1), writeable=False)
    G *= -2.0 / np.pi
    G[:, 0] = 0.0
    peak = np.max(np.abs(G))
    tail = np.max(np.abs(G[:, int(0.9 * K):]))
    tail_fraction = float(tail / peak) if peak > 0 else 0.0
    if tail_fraction > DECAY_WARN_FRACTION:
        warnings.warn(
            f"track Green matrix cut at memory = {memory * 1e3:g} ms before the Green "
            f"functions decayed (tail {tail_fraction:.1%} of peak); increase memory",
            GreenTruncationWarning, stacklevel=2)
    # Receiver-indexed: S[q, k] = G[(q - k) mod Nd, k] * dt.
    q = np.arange(Nd)
    k = np.arange(K + 1)
    S = G[(q[:, None] - k[None, :]) % Nd, k[None, :]] * dt
    S[:, 0] = dt**2 * slope0 / 12.0
    if static_correction:
        T = K * dt
        truncated = (2.0 / np.pi) * ((wt * (1.0 - np.cos(omega * T)) / omega) @ -point.imag)
        S[:, 0] += _static_point_receptance(params, Nd, dx, model) - truncated
    return GreenMatrix(S=np.ascontiguousarray(S), speed=V, step=dx, dt=dt,
                       memory=K * dt, tail_fraction=tail_fraction,
                       static_correction=bool(static_correction))
