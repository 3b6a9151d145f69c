"""Receptance of the finite-element track from its ``K``, ``C``, ``M`` (physics.md §3)."""

from __future__ import annotations

import numpy as np
import scipy.sparse.linalg as sla
from numpy.typing import ArrayLike, NDArray

from wheelrail.errors import ParameterError, check_range
from wheelrail.fe._model import build_track
from wheelrail.model import Parameters, TrackModel

DEFAULT_RECEPTANCE_BAYS = 120
"""Default model length for :func:`fe_receptance` [bays]: 60 bays on each side of x = 0.

With free ends this is indistinguishable (< 0.01 %) from a 400-bay model at
the central sleeper and mid-span, pinned-pinned band included."""

DEFAULT_ELEMENTS_PER_BAY = 16
"""Default beam elements per sleeper bay (L_e = 37.5 mm for d = 0.6 m).

The exact-interpolation element is exact statically but its dynamic error is
O(L_e²) (the shear part of the deflection is interpolated linearly); with 16
elements the point receptance is within 0.6 % of the infinite-track one up to
2.4 kHz outside the pinned-pinned band (within 2.3 % at 2.7 kHz)."""


def fe_receptance(params: Parameters, frequencies_hz: ArrayLike, x_force: float,
                  x_response: ArrayLike | None = None, model: TrackModel | str = "full", *,
                  n_bays: int | None = None,
                  elements_per_bay: int | None = None) -> NDArray[np.complex128]:
    """Vertical receptance of the finite-element track [m/N] (e^{+iωt}, z down).

    Solves ``(K + iωC - ω²M) q = F`` for a unit vertical force at
    ``x_force``, consistently distributed with the beam shape functions, and
    interpolates ``w`` at ``x_response`` with the same functions plus the
    in-element clamped static compliance (physics.md §12), so that any point,
    not only nodes, gets the exact static local deflection.

    Parameters
    ----------
    params : Parameters
        Track parameters (physics.md §2.4).
    frequencies_hz : array_like
        Frequencies [Hz], >= 0.
    x_force : float
        Abscissa of the force [m]; sleepers at ``x = i d``, sleeper 0 in the
        middle of the model.
    x_response : float or array_like, optional
        Response abscissa(e) [m]; default ``x_force`` (point receptance).
    model : TrackModel or str
        ``full`` (default), ``timo_vrot``, ``timo_v``, ``euler_v`` (physics.md §3.5).
    n_bays : int, optional
        Model length [bays], even (default :data:`DEFAULT_RECEPTANCE_BAYS`).
    elements_per_bay : int, optional
        Even number of beam elements per bay (default
        :data:`DEFAULT_ELEMENTS_PER_BAY`).

    Returns
    -------
    ndarray of complex
        Shape ``(nf,)`` for a scalar (or omitted) ``x_response``, else ``(nf, nx)``.

    Raises
    ------
    ParameterError
        For negative/non-finite frequencies, an odd or too small ``n_bays``,
        or a position outside the model.
    """
    f = np.atleast_1d(np.asarray(frequencies_hz, dtype=float))
    if f.ndim != 1 or not np.all(np.isfinite(f)) or np.any(f < 0.0):
        raise ParameterError(
            f"frequencies_hz must be finite and >= 0 Hz, got {np.asarray(frequencies_hz)!r}")
    nb = DEFAULT_RECEPTANCE_BAYS if n_bays is None else int(n_bays)
    if nb < 2 or nb % 2:
        raise ParameterError(f"n_bays must be an even integer >= 2, got {n_bays}")
    epb = DEFAULT_ELEMENTS_PER_BAY if elements_per_bay is None else int(elements_per_bay)
    xf = check_range("x_force", x_force, "m")
    scalar = x_response is None or np.ndim(x_response) == 0
    xr = np.atleast_1d(np.asarray(xf if x_response is None else x_response, dtype=float))
    track = build_track(params, model, first_sleeper=-(nb // 2), n_bays=nb,
                        elements_per_bay=epb)
    dof_f, val_f = track.vertical_load(xf)
    loads = [track.vertical_load(float(x)) for x in xr]
    local = np.array([track.local_compliance(xf, float(x)) for x in xr])
    rhs = np.zeros(track.n_dof, dtype=complex)
    rhs[dof_f] = val_f
    out = np.empty((f.size, xr.size), dtype=complex)
    for i, fi in enumerate(f):
        omega = 2.0 * np.pi * fi
        dyn = (track.K + (1j * omega) * track.C - omega**2 * track.M).tocsc()
        q = sla.splu(dyn).solve(rhs)
        out[i] = [v @ q[d] for d, v in loads]
    out += local[None, :]
    return out[:, 0] if scalar else out
