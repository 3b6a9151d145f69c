"""Frequency-domain wheel/rail model: moving irregularity (physics.md §4, seed paper Fig. 3.1).

A roughness ``r e^{iωt}`` passes between a rigid wheel and the rail at a
fixed contact point. With the rail point receptance ``α_R`` at the contact
point, the wheel receptance ``α_W = −1/(M_w ω²)`` and the linearised contact
receptance ``α_H = 1/k_H``, ``k_H = 3/2 C_H^{2/3} Q0^{1/3}``::

    Q/r = −1/(α_R + α_W + α_H),   z_w/r = −α_W Q/r,   w/r = α_R Q/r.

The rail receptance comes from the infinite periodic track (default), the
finite track of the seed paper, or the finite-element cross-check solver.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any, Literal

import numpy as np
import xarray as xr
from numpy.typing import ArrayLike, NDArray

from wheelrail.contact import hertz_constant, linearised_contact_stiffness
from wheelrail.errors import ParameterError, check_range
from wheelrail.model import Parameters, TrackModel
from wheelrail.track._finite import finite_receptance
from wheelrail.track._periodic import MAX_GRID_POINTS, receptance

Method = Literal["infinite", "finite", "fe"]
METHODS: tuple[str, ...] = ("infinite", "finite", "fe")
"""Rail receptance methods: exact infinite track, finite track, finite elements."""

PINNED_PINNED_BAND_HZ = (700.0, 1500.0)
"""Band of the model-comparison plot around the first pinned-pinned resonance."""


def frequency_grid(fmin: float, fmax: float, df: float) -> NDArray[np.float64]:
    """Uniform frequency grid ``fmin, fmin + df, …`` up to ``fmax`` (included) [Hz].

    The size is checked against :data:`wheelrail.track.MAX_GRID_POINTS` before
    anything is allocated.

    Raises
    ------
    ParameterError
        ``fmin ≤ 0``, ``fmax ≤ fmin``, ``df ≤ 0``, a non-finite value, or too
        many points; the message names the argument, its value and the range.
    """
    lo = check_range("fmin", fmin, "Hz", gt=0.0)
    hi = check_range("fmax", fmax, "Hz", gt=lo)
    step = check_range("df", df, "Hz", gt=0.0)
    n = math.floor((hi - lo) / step * (1.0 + 1e-12)) + 1
    if n > MAX_GRID_POINTS:
        raise ParameterError(
            f"df must be >= {(hi - lo) / (MAX_GRID_POINTS - 1):.6g} Hz for fmin = {lo:g} Hz, "
            f"fmax = {hi:g} Hz (at most {MAX_GRID_POINTS} frequencies), got {df!r} "
            f"({n} frequencies)")
    return np.asarray(lo + step * np.arange(n), dtype=np.float64)


def contact_stiffness(params: Parameters) -> float:
    """Linearised Hertz contact stiffness ``k_H = 3/2 C_H^{2/3} Q0^{1/3}`` [N/m] (physics.md §4).

    ``C_H`` of the smooth rail (no longitudinal rail curvature) from
    :func:`wheelrail.contact.hertz_constant`, linearised at the static load ``Q0``.
    """
    c_h = hertz_constant(params.contact, params.wheel.R, 0.0)
    return float(linearised_contact_stiffness(c_h, params.wheel.Q0))


def rail_point_receptance(params: Parameters, frequencies_hz: ArrayLike, x: float,
                          model: TrackModel | str = TrackModel.FULL,
                          method: Method | str = "infinite", *,
                          n_bays: int = 40) -> NDArray[np.complex128]:
    """Vertical point receptance of the rail at ``x`` [m/N] by the chosen method.

    ``infinite``: :func:`wheelrail.track.receptance` (exact, physics.md §3.3);
    ``finite``: :func:`wheelrail.track.finite_receptance` with ``n_bays`` free
    ends (§3.4); ``fe``: ``wheelrail.fe.fe_receptance`` (§12). Shape (nf,).
    """
    if method == "infinite":
        return receptance(params, frequencies_hz, x, model=model)
    if method == "finite":
        return finite_receptance(params, frequencies_hz, x, model=model, n_bays=n_bays)
    if method == "fe":
        from wheelrail.fe import fe_receptance

        out = fe_receptance(params, frequencies_hz, x, x, model, n_bays=n_bays)
        return np.asarray(out, dtype=complex).reshape(-1)
    raise ParameterError(f"method must be one of {', '.join(METHODS)}, got {method!r}")


def _var(data: NDArray, dims: tuple[str, ...], units: str, long_name: str) -> xr.Variable:
    return xr.Variable(dims, data, attrs={"units": units, "long_name": long_name})


def frequency_response(params: Parameters, frequencies_hz: ArrayLike,
                       model: TrackModel | str = TrackModel.FULL,
                       method: Method | str = "infinite", *, n_bays: int = 40,
                       positions: Sequence[float] | None = None) -> xr.Dataset:
    """Receptances and moving-irregularity response of the wheel/rail system.

    The seed paper's Fig. 3.1 (physics.md §4): rail, wheel and contact
    receptances (Fig. 3.1a); wheel and rail displacement (3.1b) and contact
    force (3.1c) per unit roughness, for a contact point above a sleeper and
    at mid-span.

    Parameters
    ----------
    params : Parameters
        Track, wheel and contact parameters.
    frequencies_hz : array_like
        Frequencies [Hz], > 0 (see :func:`frequency_grid`).
    model : TrackModel or str
        Track model (physics.md §3.5).
    method : {"infinite", "finite", "fe"}
        How the rail receptance is computed (:func:`rail_point_receptance`).
    n_bays : int
        Bays of the finite / finite-element track (ignored by ``infinite``).
    positions : sequence of float, optional
        Contact-point abscissae [m] (sleepers at ``x = i d``); default
        ``(0, d/2)``, labelled ``sleeper`` and ``midspan``.

    Returns
    -------
    xarray.Dataset
        Dimensions ``frequency`` [Hz] and ``position`` (coordinates ``x`` [m]
        and ``label``). Variables (complex): ``rail_receptance`` α_R and
        ``wheel_receptance`` α_W, ``contact_receptance`` α_H [m/N];
        ``force_per_roughness`` Q/r [N/m]; ``wheel_per_roughness`` z_w/r and
        ``rail_per_roughness`` w/r [m/m]. Attributes: provenance, ``model``,
        ``method``, ``n_bays``, ``hertz_constant`` [N/m^1.5] and
        ``contact_stiffness`` [N/m].
    """
    model = TrackModel(model)
    if method not in METHODS:
        raise ParameterError(f"method must be one of {', '.join(METHODS)}, got {method!r}")
    f = np.atleast_1d(np.asarray(frequencies_hz, dtype=float))
    if f.ndim != 1 or f.size == 0 or f.size > MAX_GRID_POINTS:
        raise ParameterError(
            f"frequencies_hz must be a 1-D array of 1 to {MAX_GRID_POINTS} values, "
            f"got shape {f.shape}")
    for v in (f.min(), f.max()):
        check_range("frequencies_hz", v, "Hz", gt=0.0)
    d = params.sleeper.d
    if positions is None:
        xs = np.array([0.0, 0.5 * d])
        labels = ["sleeper", "midspan"]
    else:
        xs = np.array([check_range("positions", v, "m") for v in positions], dtype=float)
        if xs.size == 0:
            raise ParameterError("positions must hold at least one abscissa")
        labels = [f"x={v:g} m" for v in xs]

    omega = 2.0 * np.pi * f
    alpha_r = np.stack([rail_point_receptance(params, f, float(x), model, method, n_bays=n_bays)
                        for x in xs], axis=1)
    alpha_w = (-1.0 / (params.wheel.M_w * omega**2)).astype(complex)
    k_h = contact_stiffness(params)
    alpha_h = np.full(f.size, 1.0 / k_h, dtype=complex)
    q_r = -1.0 / (alpha_r + alpha_w[:, None] + alpha_h[:, None])
    fp = ("frequency", "position")
    from wheelrail.io import provenance

    attrs: dict[str, Any] = dict(provenance(params, model=str(model), method=method,
                                            n_bays=n_bays))
    attrs.update(model=str(model), method=str(method), n_bays=int(n_bays),
                 hertz_constant=float(hertz_constant(params.contact, params.wheel.R, 0.0)),
                 contact_stiffness=k_h,
                 title="wheel/rail receptances and moving-irregularity response "
                       "(physics.md §4, seed paper Fig. 3.1)")
    return xr.Dataset(
        {
            "rail_receptance": _var(alpha_r, fp, "m/N", "rail vertical point receptance α_R"),
            "wheel_receptance": _var(alpha_w, ("frequency",), "m/N",
                                     "wheel receptance α_W = −1/(M_w ω²)"),
            "contact_receptance": _var(alpha_h, ("frequency",), "m/N",
                                       "linearised contact receptance α_H = 1/k_H"),
            "force_per_roughness": _var(q_r, fp, "N/m", "contact force per roughness Q/r"),
            "wheel_per_roughness": _var(-alpha_w[:, None] * q_r, fp, "m/m",
                                        "wheel displacement per roughness z_w/r"),
            "rail_per_roughness": _var(alpha_r * q_r, fp, "m/m",
                                       "rail displacement per roughness w/r"),
        },
        coords={
            "frequency": ("frequency", f, {"units": "Hz", "long_name": "frequency"}),
            "x": ("position", xs, {"units": "m",
                                   "long_name": "contact-point abscissa (sleepers at x = i d)"}),
            "label": ("position", labels, {"long_name": "contact-point position"}),
        },
        attrs=attrs,
    )


def model_comparison(params: Parameters, frequencies_hz: ArrayLike, x: float | None = None,
                     method: Method | str = "infinite", *, n_bays: int = 40) -> xr.Dataset:
    """Rail point receptance of the four track models at one position (physics.md §3.5).

    Shows why models without longitudinal coupling overestimate the
    pinned-pinned peak at mid-span (default ``x = d/2``). Dataset with
    ``rail_receptance`` (model, frequency) [m/N], complex.
    """
    xm = 0.5 * params.sleeper.d if x is None else check_range("x", x, "m")
    f = np.atleast_1d(np.asarray(frequencies_hz, dtype=float))
    models = [str(m) for m in TrackModel]
    data = np.stack([rail_point_receptance(params, f, xm, m, method, n_bays=n_bays)
                     for m in models])
    from wheelrail.io import provenance

    return xr.Dataset(
        {"rail_receptance": _var(data, ("model", "frequency"), "m/N",
                                 f"rail vertical point receptance at x = {xm:g} m")},
        coords={"model": models,
                "frequency": ("frequency", f, {"units": "Hz", "long_name": "frequency"})},
        attrs={**provenance(params, x=xm, method=method, n_bays=n_bays), "x": xm,
               "method": str(method), "n_bays": int(n_bays)},
    )
