"""Discrete support: rail pad, semi-sleeper and ballast (physics.md §2.3, §3.1).

The support at each sleeper is condensed to a 3×3 dynamic stiffness over the
rail degrees of freedom (u, w, θ) at the rail neutral axis. The pad's
longitudinal element acts at the rail foot (lever arm ``h``) and at the
sleeper's top face (lever arm ``h1``); the ballast's longitudinal element at
the sleeper's bottom face (lever arm ``h2``). This is what couples bending and
longitudinal dynamics (seed paper §2).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from wheelrail.model import Parameters, TrackModel

# Degree-of-freedom order of the support system: rail (u, w, θ), sleeper (x, z, α).
_RAIL = (0, 1, 2)
_SLEEPER = (3, 4, 5)


def _elements(params: Parameters, model: TrackModel) -> list[tuple[float, float, NDArray]]:
    """(stiffness, damping, strain vector) of each Kelvin-Voigt element of the model."""
    pad, bal = params.pad, params.ballast
    h, h1, h2 = params.rail.h, params.sleeper.h1, params.sleeper.h2
    e_x = np.array([1.0, 0.0, -h, -1.0, 0.0, -h1])
    e_z = np.array([0.0, 1.0, 0.0, 0.0, -1.0, 0.0])
    e_a = np.array([0.0, 0.0, 1.0, 0.0, 0.0, -1.0])
    e_bx = np.array([0.0, 0.0, 0.0, 1.0, 0.0, -h2])
    e_bz = np.array([0.0, 0.0, 0.0, 0.0, 1.0, 0.0])
    vertical = [(pad.k_rz, pad.c_rz, e_z), (bal.k_bz, bal.c_bz, e_bz)]
    if model is TrackModel.FULL:
        return [*vertical, (pad.k_rx, pad.c_rx, e_x), (pad.k_ra, pad.c_ra, e_a),
                (bal.k_bx, bal.c_bx, e_bx)]
    if model is TrackModel.TIMO_VROT:
        return [*vertical, (pad.k_ra, pad.c_ra, e_a)]
    return vertical


def active_dofs(model: TrackModel | str) -> tuple[tuple[int, ...], tuple[int, ...]]:
    """Rail DOFs (of u, w, θ = 0, 1, 2) and sleeper DOFs (x, z, α = 3, 4, 5) the model has."""
    model = TrackModel(model)
    if model is TrackModel.FULL:
        return _RAIL, _SLEEPER
    if model is TrackModel.TIMO_VROT:
        return (1, 2), (4, 5)
    return (1,), (4,)


def support_dynamic_matrix(params: Parameters, omega: ArrayLike,
                           model: TrackModel | str = TrackModel.FULL) -> NDArray[np.complex128]:
    """Uncondensed 6×6 dynamic stiffness D(ω) of one support (physics.md §3.1).

    ``D = Σ_e (k_e + iωc_e) e_e e_eᵀ − ω² diag(0, 0, 0, M_s, M_s, J_s)`` over
    (u, w, θ, x_i, z_i, α_i). Shape ``(nf, 6, 6)``.
    """
    model = TrackModel(model)
    w = np.atleast_1d(np.asarray(omega, dtype=float))
    D = np.zeros((w.size, 6, 6), dtype=complex)
    for k, c, e in _elements(params, model):
        D += (k + 1j * w * c)[:, None, None] * np.outer(e, e)[None]
    sl = params.sleeper
    for dof, mass in zip(_SLEEPER, (sl.M_s, sl.M_s, sl.J_s), strict=True):
        D[:, dof, dof] -= w**2 * mass
    return D


def support_stiffness(params: Parameters, omega: ArrayLike,
                      model: TrackModel | str = TrackModel.FULL) -> NDArray[np.complex128]:
    """Condensed dynamic stiffness of one support over the rail DOFs (u, w, θ).

    ``K_s = D_rr − D_rs D_ss⁻¹ D_sr`` (physics.md §3.1): the rail feels the
    generalised force ``−K_s q(s_i)`` at each support. Rows and columns of the
    rail DOFs a reduced model does not have are zero.

    Parameters
    ----------
    params : Parameters
        Track parameters.
    omega : array_like
        Circular frequencies [rad/s], ≥ 0.
    model : TrackModel or str
        ``full``, ``timo_vrot``, ``timo_v`` or ``euler_v``.

    Returns
    -------
    ndarray, shape (nf, 3, 3), complex
        [N/m, N/rad, N m/rad] entries over (u, w, θ).
    """
    model = TrackModel(model)
    D = support_dynamic_matrix(params, omega, model)
    rail, sleeper = active_dofs(model)
    r, s = np.array(rail), np.array(sleeper)
    Drr = D[:, r[:, None], r[None, :]]
    Drs = D[:, r[:, None], s[None, :]]
    Dss = D[:, s[:, None], s[None, :]]
    cond = Drr - Drs @ np.linalg.solve(Dss, np.swapaxes(Drs, 1, 2))
    K = np.zeros((D.shape[0], 3, 3), dtype=complex)
    K[:, r[:, None], r[None, :]] = cond
    return K
