"""Receptance of a finite discretely supported track by direct dynamic-stiffness assembly.

The seed paper computed its receptances on a 40-bay track model (physics.md
§3.4). This module builds that finite track independently of the Floquet
solution of :mod:`wheelrail.track._periodic`: the rail is cut into exact
two-node span elements (Timoshenko beam + bar, no rail damping), each with its
own exact dynamic stiffness, and the condensed support stiffness
``K_s(ω)`` (physics.md §3.1) is added at every sleeper node. The global
system ``K(ω) q = F`` is banded (nodes ordered along ``x``) and is solved per
frequency with LAPACK's banded LU with partial pivoting.

Element dynamic stiffness
-------------------------
Bending (state ``[w, θ, T, M]``, physics.md §3.2)::

    w' = θ + T/κGS,  θ' = M/EI,  T' = −ω² m w,  M' = −ω² ρI θ − T.

The span's transfer matrix ``exp(A L)`` is evaluated in dimensionless
variables (``w/L``, ``θ``, ``T L²/EI``, ``M L/EI`` over ``ξ = x/L``) so that all
entries of the exponent are of order one, then partitioned
``[[T11, T12], [T21, T22]]`` (displacements, section forces). The forces the
nodes exert on the element are ``−[T, M](0)`` at the left node and
``+[T, M](L)`` at the right node, which gives::

    K = [[ T12⁻¹ T11,             −T12⁻¹       ],
         [ T21 − T22 T12⁻¹ T11,    T22 T12⁻¹    ]].

Bar (``u``, ``N = ES u'``), closed form with ``k = ω √(m/ES)``::

    K = ES k / sin(kL) · [[cos kL, −1], [−1, cos kL]].

``euler_v`` is the limit ``κGS → ∞, ρI → 0``.
"""

from __future__ import annotations

import itertools
from typing import Literal

import numpy as np
import scipy.linalg
from numpy.typing import ArrayLike, NDArray

from wheelrail.errors import ParameterError, check_range
from wheelrail.model import Parameters, TrackModel
from wheelrail.track._support import support_stiffness

MAX_FINITE_BAYS = 5000
"""Largest number of bays accepted by :func:`finite_receptance` (memory guard)."""

_ELEMENT_WAVELENGTH_FRACTION = 0.4
"""Longest element as a fraction of the shortest free-rail bending wavelength.

An exact element is singular at the clamped-clamped resonances of the span
(first one at ``L ≈ 0.75 λ``); keeping ``L ≤ 0.4 λ`` keeps ``T12`` well
conditioned at every frequency of the grid."""

_NODE_MERGE = 1e-6
"""Positions closer than this fraction of the bay are one node (a shorter exact element
would be ill-conditioned; the receptance changes by ~1e-6 relative over 1e-6 d)."""

_CHUNK = 128
"""Frequencies assembled at once (bounds the memory of the band storage)."""


def _rail_constants(params: Parameters, model: TrackModel) -> tuple[float, float, float, float]:
    """(EI, 1/κGS, m, ρI) of the bending model (Euler: ``1/κGS = ρI = 0``)."""
    r = params.rail
    if model is TrackModel.EULER_V:
        return r.EI, 0.0, r.m, 0.0
    return r.EI, 1.0 / r.kGS, r.m, r.rhoI


def bending_element_stiffness(params: Parameters, omega: ArrayLike, length: float,
                              model: TrackModel | str = TrackModel.FULL) -> NDArray:
    """Exact dynamic stiffness of a free rail span in bending.

    Parameters
    ----------
    params : Parameters
        Rail section (``EI``, ``κGS``, ``m``, ``ρI``; physics.md §2.2).
    omega : array_like
        Circular frequencies [rad/s].
    length : float
        Span length L [m], > 0.
    model : TrackModel or str
        ``euler_v`` uses the Euler–Bernoulli limit, every other model Timoshenko.

    Returns
    -------
    ndarray, shape (nf, 4, 4), complex
        Nodal forces ``(F_w, F_θ)`` at the left and right node [N, N m] per
        nodal displacement ``(w, θ)`` [m, rad], DOF order ``w0, θ0, wL, θL``.
    """
    model = TrackModel(model)
    L = check_range("length", length, "m", gt=0.0)
    w2 = np.atleast_1d(np.asarray(omega, dtype=float)) ** 2
    EI, inv_kgs, m, rho_i = _rail_constants(params, model)
    # Dimensionless exponent over ξ = x/L for [w/L, θ, T L²/EI, M L/EI].
    A = np.zeros((w2.size, 4, 4))
    A[:, 0, 1] = 1.0
    A[:, 0, 2] = EI * inv_kgs / L**2
    A[:, 1, 3] = 1.0
    A[:, 2, 0] = -w2 * m * L**4 / EI
    A[:, 3, 1] = -w2 * rho_i * L**2 / EI
    A[:, 3, 2] = -1.0
    T = scipy.linalg.expm(A)
    T11, T12, T21, T22 = T[:, :2, :2], T[:, :2, 2:], T[:, 2:, :2], T[:, 2:, 2:]
    T12inv = np.linalg.inv(T12)
    Kh = np.empty((w2.size, 4, 4))
    Kh[:, :2, :2] = T12inv @ T11
    Kh[:, :2, 2:] = -T12inv
    Kh[:, 2:, :2] = T21 - T22 @ T12inv @ T11
    Kh[:, 2:, 2:] = T22 @ T12inv
    # Back to SI: forces (EI/L², EI/L), displacements (L, 1).
    force_scale = np.array([EI / L**2, EI / L, EI / L**2, EI / L])
    disp_scale = np.array([L, 1.0, L, 1.0])
    K = Kh * force_scale[None, :, None] / disp_scale[None, None, :]
    return 0.5 * (K + np.swapaxes(K, 1, 2)).astype(complex)


def bar_element_stiffness(params: Parameters, omega: ArrayLike, length: float) -> NDArray:
    """Exact dynamic stiffness of a free rail span as a bar (longitudinal ``u``).

    ``K = ES k / sin(kL) [[cos kL, −1], [−1, cos kL]]``, ``k = ω √(m/ES)``
    (physics.md §3.2, bar inertia ``m``). Shape (nf, 2, 2) [N/m].
    """
    L = check_range("length", length, "m", gt=0.0)
    r = params.rail
    kl = np.atleast_1d(np.asarray(omega, dtype=float)) * np.sqrt(r.m / r.ES) * L
    scale = r.ES / L / np.sinc(kl / np.pi)  # ES k / sin(kL), finite at k = 0
    K = np.empty((kl.size, 2, 2), dtype=complex)
    K[:, 0, 0] = K[:, 1, 1] = scale * np.cos(kl)
    K[:, 0, 1] = K[:, 1, 0] = -scale
    return K


def element_stiffness(params: Parameters, omega: ArrayLike, length: float,
                      model: TrackModel | str = TrackModel.FULL) -> NDArray:
    """Exact two-node rail span element over the model's nodal DOFs.

    ``full``: (u, w, θ) per node, 6×6 (bar and bending uncoupled inside the
    span); reduced models: (w, θ) per node, 4×4. Shape (nf, 6|4, 6|4).
    """
    model = TrackModel(model)
    Kb = bending_element_stiffness(params, omega, length, model)
    if model is not TrackModel.FULL:
        return Kb
    Ku = bar_element_stiffness(params, omega, length)
    K = np.zeros((Kb.shape[0], 6, 6), dtype=complex)
    bend = np.array([1, 2, 4, 5])
    axial = np.array([0, 3])
    K[:, bend[:, None], bend[None, :]] = Kb
    K[:, axial[:, None], axial[None, :]] = Ku
    return K


def _max_element_length(params: Parameters, omega_max: float, model: TrackModel) -> float:
    """Longest element keeping every span below its first clamped-clamped resonance."""
    EI, inv_kgs, m, rho_i = _rail_constants(params, model)
    w2 = omega_max**2
    # Largest k² of the Timoshenko dispersion relation
    # EI k⁴ − ω²(ρI + EI m/κGS) k² − ω² m (1 − ω² ρI/κGS) = 0.
    b = w2 * (rho_i + EI * m * inv_kgs)
    c = w2 * m * (1.0 - w2 * rho_i * inv_kgs)
    k2 = (b + np.sqrt(b * b + 4.0 * EI * c)) / (2.0 * EI)
    k_bar = np.sqrt(w2 * params.rail.m / params.rail.ES)
    k = max(np.sqrt(max(k2, 0.0)), k_bar)
    return np.inf if k == 0.0 else _ELEMENT_WAVELENGTH_FRACTION * 2.0 * np.pi / k


def _check_positions(name: str, x: ArrayLike, x_lo: float, x_hi: float) -> NDArray:
    arr = np.atleast_1d(np.asarray(x, dtype=float))
    if arr.ndim != 1 or arr.size == 0:
        raise ParameterError(f"{name} must be a number or a 1-D array of positions")
    for v in arr:
        check_range(name, v, "m", gt=x_lo, lt=x_hi)
    return arr


def _nodes(support_x: NDArray, extra: NDArray, d: float, l_max: float) -> NDArray:
    """Sorted node abscissae: supports, mid-spans, extra points, subdivisions."""
    pts = np.sort(np.concatenate([support_x, 0.5 * (support_x[:-1] + support_x[1:]), extra]))
    keep = np.concatenate([[True], np.diff(pts) > _NODE_MERGE * d])
    pts = pts[keep]
    out = [pts[:1]]
    for a, b in itertools.pairwise(pts):
        n_sub = max(1, int(np.ceil((b - a) / l_max)))
        out.append(np.linspace(a, b, n_sub + 1)[1:])
    return np.concatenate(out)


def finite_receptance(params: Parameters, frequencies_hz: ArrayLike, x_force: float,
                      x_response: ArrayLike | float | None = None,
                      model: TrackModel | str = TrackModel.FULL, *, n_bays: int = 40,
                      ends: Literal["free", "pinned"] = "free") -> NDArray[np.complex128]:
    """Vertical receptance of a finite track of ``n_bays`` bays (physics.md §3.4).

    Accuracy note: a force or response point closer than about 1e-3 d to a
    support or mid-span node makes a very short exact element, which is
    ill-conditioned (at 1e-5 d the result loses ~1e-6 relative accuracy);
    points within 1e-6 d are merged with the node.

    The rail runs from the first to the last of the ``n_bays + 1`` sleepers,
    which stand at ``x = i d`` for ``i = −⌊n_bays/2⌋ … n_bays − ⌊n_bays/2⌋``:
    the central sleeper is at ``x = 0``, so positions are those of the
    infinite track (:func:`wheelrail.track.receptance`) near the model's
    centre. Exact span elements (module docstring) between nodes at every
    sleeper, every mid-span, the force and the response points; the condensed
    support stiffness :func:`wheelrail.track.support_stiffness` at every
    sleeper node.

    Parameters
    ----------
    params : Parameters
        Track parameters.
    frequencies_hz : array_like
        Frequencies [Hz], > 0.
    x_force : float
        Position [m] of the unit vertical (downward) harmonic force, strictly
        inside the rail.
    x_response : float or array_like, optional
        Response positions [m]; default: the force position (point receptance).
    model : TrackModel or str
        ``full``, ``timo_vrot``, ``timo_v`` or ``euler_v`` (physics.md §3.5).
    n_bays : int
        Number of sleeper bays, 2 … :data:`MAX_FINITE_BAYS` (seed paper: 40).
    ends : {"free", "pinned"}
        Rail ends free, or with the vertical displacement held (``w = 0``).

    Returns
    -------
    ndarray, complex
        Vertical displacement per unit force [m/N]: shape (nf,) for a scalar
        (or absent) ``x_response``, (nf, nx) for an array.
    """
    model = TrackModel(model)
    if ends not in ("free", "pinned"):
        raise ParameterError(f"ends must be 'free' or 'pinned', got {ends!r}")
    n_bays_f = check_range("n_bays", n_bays, "", ge=2, le=MAX_FINITE_BAYS)
    if n_bays_f != int(n_bays_f):
        raise ParameterError(f"n_bays must be an integer, got {n_bays!r}")
    nb = int(n_bays_f)
    f = np.atleast_1d(np.asarray(frequencies_hz, dtype=float))
    if f.ndim != 1 or f.size == 0:
        raise ParameterError("frequencies_hz must be a non-empty 1-D array")
    for v in (f.min(), f.max()):
        check_range("frequencies_hz", v, "Hz", gt=0.0)
    d = params.sleeper.d
    support_x = d * np.arange(-(nb // 2), nb - nb // 2 + 1, dtype=float)
    x_lo, x_hi = support_x[0], support_x[-1]
    xf = _check_positions("x_force", x_force, x_lo, x_hi)
    if xf.size != 1:
        raise ParameterError("x_force must be a single position")
    scalar = x_response is None or np.ndim(x_response) == 0
    xr = xf if x_response is None else _check_positions("x_response", x_response, x_lo, x_hi)

    omega = 2.0 * np.pi * f
    nodes = _nodes(support_x, np.concatenate([xf, xr]),
                   d, _max_element_length(params, float(omega.max()), model))

    def node_of(x: NDArray) -> NDArray:
        return np.abs(nodes[None, :] - x[:, None]).argmin(axis=1)

    full = model is TrackModel.FULL
    ndof = 3 if full else 2
    iw = 1 if full else 0
    sup = node_of(support_x)
    rhs = np.zeros(nodes.size * ndof, dtype=complex)
    rhs[node_of(xf)[0] * ndof + iw] = 1.0
    resp = node_of(xr) * ndof + iw
    pinned = (0, nodes.size - 1) if ends == "pinned" else ()
    out = np.empty((f.size, resp.size), dtype=complex)
    for start in range(0, f.size, _CHUNK):
        sl = slice(start, start + _CHUNK)
        ab = _assemble(params, omega[sl], model, nodes, sup, pinned, d)
        u = (ab.shape[1] - 1) // 2
        for k in range(ab.shape[0]):
            q = scipy.linalg.solve_banded((u, u), ab[k], rhs, check_finite=False)
            out[start + k] = q[resp]
    return out[:, 0] if scalar else out


def _assemble(params: Parameters, omega: NDArray, model: TrackModel, nodes: NDArray,
              sup: NDArray, pinned: tuple[int, ...], d: float) -> NDArray:
    """Global dynamic stiffness in LAPACK band storage, shape (nf, 2u+1, n_dof).

    Nodes ordered along ``x``, DOFs node by node; half bandwidth ``u = 2 ndof − 1``.
    ``sup``: support node indices; ``pinned``: nodes whose ``w`` is held.
    """
    full = model is TrackModel.FULL
    ndof = 3 if full else 2
    n_tot = nodes.size * ndof
    u = 2 * ndof - 1
    nf = omega.size
    ab = np.zeros((nf, 2 * u + 1, n_tot), dtype=complex)

    def add_blocks(first_dof: NDArray, blocks: NDArray) -> None:
        """Add ``blocks`` (nf, s, s) at global DOFs first_dof[e] + 0..s-1 for every e."""
        loc = np.arange(blocks.shape[-1])
        rows = first_dof[:, None, None] + loc[None, :, None]
        cols = first_dof[:, None, None] + loc[None, None, :]
        rows, cols = np.broadcast_arrays(rows, cols)
        ab[:, u + rows - cols, cols] += blocks[:, None]

    # Span elements grouped by length; even and odd elements apart so that no
    # global entry is indexed twice in one fancy-indexed addition.
    lengths = np.diff(nodes)
    keys = np.round(lengths / (_NODE_MERGE * d)).astype(np.int64)
    for key in np.unique(keys):
        idx = np.flatnonzero(keys == key)
        Ke = element_stiffness(params, omega, float(lengths[idx].mean()), model)
        for parity in (0, 1):
            sel = idx[idx % 2 == parity]
            if sel.size:
                add_blocks(sel * ndof, Ke)

    Ks = support_stiffness(params, omega, model)
    add_blocks(sup * ndof, Ks if full else Ks[:, 1:, 1:])

    iw = 1 if full else 0
    for node in pinned:
        g = node * ndof + iw
        for j in range(max(0, g - u), min(n_tot, g + u + 1)):
            ab[:, u + g - j, j] = 0.0  # row g
            ab[:, u + j - g, g] = 0.0  # column g
        ab[:, u, g] = 1.0
    return ab
