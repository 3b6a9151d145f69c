"""Contact tables for the time-domain solvers, and the corrugation geometry study (Fig. 2.2).

:func:`contact_tables` is the one entry point the Green's-function and
finite-element solvers use to get ``Δr(x)`` and ``C_H(x)`` on their grid of
wheel positions (physics.md §8–9: "tabulate once on a fine grid").
:func:`corrugation_geometry` evaluates the same quantities along a
sinusoidal corrugation for ``wheelrail geometry`` (seed paper Fig. 2.2b–c).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from wheelrail.contact._geometry import equivalent_roughness, rail_surface_curvature
from wheelrail.contact._hertz import contact_ellipse, hertz_constant, linearised_contact_stiffness
from wheelrail.contact._roughness import RoughnessProfile, SineRoughness
from wheelrail.errors import ParameterError, check_range

if TYPE_CHECKING:
    import xarray as xr

    from wheelrail.model import Parameters

FloatArray = NDArray[np.float64]

DEFAULT_POINTS_PER_WAVELENGTH = 2000
"""Grid of ``wheelrail geometry``: L/2000 resolves the 6.27 µm peak to < 1e-5 µm."""
MAX_POINTS_PER_WAVELENGTH = 1_000_000
"""Upper bound on the grid density (a larger grid is a typo, not a need)."""


def contact_tables(params: Parameters, profile: RoughnessProfile, x_wheel: ArrayLike, *,
                   wheel_radius: bool = True,
                   variable_hertz: bool = True) -> tuple[FloatArray, FloatArray]:
    """Equivalent roughness and Hertz constant at the wheel-centre positions.

    The time-domain solvers call this once for their grid of wheel positions
    ``x_n = V t_n`` and use the two tables in the contact law
    ``Q = C_H(x) <z_w - w - Δr(x)>^{3/2}`` (seed paper eq. 2.3,
    physics.md §2.5, §8, §9).

    Parameters
    ----------
    params : Parameters
        Wheel radius ``params.wheel.R`` and the contact model ``params.contact``.
    profile : RoughnessProfile
        Rail roughness (depression positive).
    x_wheel : array_like
        Wheel-centre positions [m].
    wheel_radius : bool, optional
        True (default): ``Δr`` is the equivalent roughness of a wheel of radius
        ``R`` (seed paper eq. 2.4), and ``C_H`` uses the rail curvature at the
        shifted contact point. False: ``Δr = r(x)`` (plain roughness, the
        "wheel radius ignored" case of seed paper Fig. 3.5) and the curvature
        is taken at ``x`` itself.
    variable_hertz : bool, optional
        True (default): ``C_H(x)`` follows the rail curvature (physics.md §9).
        False: ``C_H`` is the constant of a straight rail (``κ_r = 0``).
        An explicit ``params.contact.C_H`` always gives a constant.

    Returns
    -------
    delta_r : ndarray
        ``Δr(x_wheel)`` [m].
    c_h : ndarray
        ``C_H(x_wheel)`` [N/m^1.5].

    Raises
    ------
    InputDataError
        ``x_wheel`` outside a measured profile.
    ParameterError
        Non-finite positions, or (plain roughness with variable Hertz
        constant) a valley sharper than the wheel, ``r'' > 1/R``.
    """
    R = params.wheel.R
    x = np.asarray(x_wheel, dtype=float)
    if wheel_radius:
        eq = equivalent_roughness(profile, R, x)
        delta_r, kappa = eq.delta_r, eq.rail_curvature
    else:
        if x.size and not np.all(np.isfinite(x)):
            raise ParameterError(f"x_wheel must be finite m, got {x[~np.isfinite(x)][0]!r}")
        if x.size:
            profile.require_coverage(float(x.min()), float(x.max()))
        delta_r = profile.r(x)
        kappa = rail_surface_curvature(profile, x) if variable_hertz else np.zeros_like(x)
    if variable_hertz:
        c_h = hertz_constant(params.contact, R, kappa)
    else:
        c_h = np.full(x.shape, float(hertz_constant(params.contact, R, 0.0)))
    return np.asarray(delta_r, dtype=float), np.asarray(c_h, dtype=float)


def _assumptions(params: Parameters, radius: float, load: float) -> dict[str, Any]:
    """The physics.md §9 contact assumptions actually used (JSON-able)."""
    c = params.contact
    return {
        "wheel_radius_m": radius,
        "load_n": load,
        "young_modulus_pa": c.E,
        "poisson_ratio": c.nu,
        "rail_crown_radius_m": c.rail_crown_radius,
        "wheel_transverse_radius_m": (c.wheel_transverse_radius
                                      if c.wheel_transverse_radius is not None
                                      else "none (straight/conical tread, 1/R_wy = 0)"),
        "explicit_hertz_constant_n_per_m1p5": c.C_H if c.C_H is not None else "none",
        "rail_curvature_sign": "kappa_r = r''/(1+r'^2)^1.5 at the contact point, hill > 0",
    }


def corrugation_geometry(params: Parameters, wavelength: float, amplitude: float,
                         radius: float | None = None, load: float | None = None, *,
                         n_per_wavelength: int = DEFAULT_POINTS_PER_WAVELENGTH,
                         n_wavelengths: int = 2) -> xr.Dataset:
    """Wheel-radius filter and Hertz constant along a sinusoidal corrugation (seed paper Fig. 2.2).

    The corrugation is ``r = A sin(2πx/L)`` (depression positive): valley
    bottoms at ``x = L/4 + nL``, hill tops at ``x = 3L/4 + nL``.

    Parameters
    ----------
    params : Parameters
        Wheel and contact parameters (``params.wheel.R``, ``params.wheel.Q0``,
        ``params.contact``).
    wavelength : float
        Corrugation wavelength ``L`` [m], > 0.
    amplitude : float
        Corrugation amplitude ``A`` [m], >= 0.
    radius : float, optional
        Wheel radius [m]; default ``params.wheel.R``.
    load : float, optional
        Static load for the contact stiffness and ellipse [N]; default
        ``params.wheel.Q0``.
    n_per_wavelength : int, optional
        Grid points per wavelength, a multiple of 4 (so hills and valleys are
        grid points), 16 to 10⁶.
    n_wavelengths : int, optional
        Number of wavelengths covered (>= 1); the grid includes both ends.

    Returns
    -------
    xarray.Dataset
        Dimension ``position`` (coordinate ``x`` [m]); variables
        ``roughness``, ``equivalent_roughness``, ``contact_shift``,
        ``contact_angle``, ``contact_point``, ``rail_curvature``,
        ``hertz_constant``, ``contact_stiffness`` (at ``load``),
        ``contact_semi_axis_x`` and ``contact_semi_axis_y``; attributes with
        the inputs, the assumptions (``assumptions_json``) and provenance.
    """
    import json

    import xarray as xr

    from wheelrail.io import provenance

    profile = SineRoughness(wavelength, amplitude)
    R = params.wheel.R if radius is None else check_range("radius", radius, "m", gt=0.0)
    Q = params.wheel.Q0 if load is None else check_range("load", load, "N", gt=0.0)
    n = int(check_range("n_per_wavelength", n_per_wavelength, ge=16,
                        le=MAX_POINTS_PER_WAVELENGTH))
    if n != n_per_wavelength or n % 4:
        raise ParameterError(f"n_per_wavelength must be a multiple of 4, got {n_per_wavelength!r}")
    nw = int(check_range("n_wavelengths", n_wavelengths, ge=1, le=1000))
    x = np.arange(nw * n + 1) * (profile.wavelength / n)
    eq = equivalent_roughness(profile, R, x)
    c_h = hertz_constant(params.contact, R, eq.rail_curvature)
    ellipse = contact_ellipse(params.contact, R, Q, eq.rail_curvature)

    def var(data: FloatArray, units: str, long_name: str) -> tuple[str, FloatArray, dict[str, str]]:
        return ("position", np.asarray(data, dtype=float), {"units": units, "long_name": long_name})

    ds = xr.Dataset(
        {
            "roughness": var(profile.r(x), "m", "rail roughness r (depression positive)"),
            "equivalent_roughness": var(eq.delta_r, "m",
                                        "equivalent roughness Δr (wheel-radius filter)"),
            "contact_shift": var(eq.contact_shift, "m", "contact-point shift Δx = x - ξ*"),
            "contact_angle": var(eq.contact_angle, "rad", "contact angle ε"),
            "contact_point": var(eq.contact_point, "m", "contact point ξ*"),
            "rail_curvature": var(eq.rail_curvature, "1/m",
                                  "rail surface curvature at the contact point (hill > 0)"),
            "hertz_constant": var(c_h, "N/m^1.5", "Hertz constant C_H"),
            "contact_stiffness": var(linearised_contact_stiffness(c_h, Q), "N/m",
                                     f"linearised contact stiffness at Q = {Q:g} N"),
            "contact_semi_axis_x": var(ellipse.a, "m", "contact ellipse semi-axis along the rail"),
            "contact_semi_axis_y": var(ellipse.b, "m", "contact ellipse semi-axis across the rail"),
        },
        coords={"x": ("position", x, {"units": "m", "long_name": "wheel-centre position"})},
        attrs={
            **provenance(params, wavelength=profile.wavelength, amplitude=profile.amplitude,
                         radius=R, load=Q, n_per_wavelength=n, n_wavelengths=nw),
            "wavelength_m": profile.wavelength,
            "amplitude_m": profile.amplitude,
            "wheel_radius_m": R,
            "load_n": Q,
            "n_per_wavelength": n,
            "hertz_constant_straight_rail": float(hertz_constant(params.contact, R, 0.0)),
            "assumptions_json": json.dumps(_assumptions(params, R, Q)),
        },
    )
    return ds


def corrugation_summary(ds: xr.Dataset) -> dict[str, Any]:
    """Key figures of a :func:`corrugation_geometry` result (JSON-able).

    Returns the maximum of ``r - Δr`` (m and µm, and where), the largest
    contact shift and angle, ``C_H`` and the contact stiffness minimum,
    maximum, at the first valley bottom (``x = L/4``) and hill top
    (``x = 3L/4``) and on a straight rail, the small-slope estimate
    ``R A² k²/2`` (physics.md §8) and the contact assumptions.
    """
    import json

    L = float(ds.attrs["wavelength_m"])
    n = int(ds.attrs["n_per_wavelength"])
    i_valley, i_hill = n // 4, 3 * n // 4
    diff = (ds["roughness"] - ds["equivalent_roughness"]).values
    i_max = int(np.argmax(diff))
    x = ds["x"].values
    c_h = ds["hertz_constant"].values
    k_h = ds["contact_stiffness"].values
    A = float(ds.attrs["amplitude_m"])
    R = float(ds.attrs["wheel_radius_m"])
    Q = float(ds.attrs["load_n"])
    c_flat = float(ds.attrs["hertz_constant_straight_rail"])
    return {
        "wavelength_m": L,
        "amplitude_m": A,
        "wheel_radius_m": R,
        "load_n": Q,
        "grid_step_m": L / n,
        "max_roughness_minus_equivalent_m": float(diff[i_max]),
        "max_roughness_minus_equivalent_um": float(diff[i_max]) * 1e6,
        "small_slope_estimate_um": R * (A * 2.0 * math.pi / L) ** 2 / 2.0 * 1e6,
        "max_roughness_minus_equivalent_at_x_m": float(x[i_max]),
        "max_abs_contact_shift_m": float(np.max(np.abs(ds["contact_shift"].values))),
        "max_abs_contact_angle_rad": float(np.max(np.abs(ds["contact_angle"].values))),
        "valley_x_m": float(x[i_valley]),
        "hill_x_m": float(x[i_hill]),
        "hertz_constant_min_n_per_m1p5": float(np.min(c_h)),
        "hertz_constant_max_n_per_m1p5": float(np.max(c_h)),
        "hertz_constant_valley_n_per_m1p5": float(c_h[i_valley]),
        "hertz_constant_hill_n_per_m1p5": float(c_h[i_hill]),
        "contact_stiffness_valley_n_per_m": float(k_h[i_valley]),
        "contact_stiffness_hill_n_per_m": float(k_h[i_hill]),
        "contact_stiffness_min_n_per_m": float(np.min(k_h)),
        "contact_stiffness_max_n_per_m": float(np.max(k_h)),
        "hertz_constant_straight_rail_n_per_m1p5": c_flat,
        "contact_stiffness_straight_rail_n_per_m": float(linearised_contact_stiffness(c_flat, Q)),
        "assumptions": json.loads(ds.attrs["assumptions_json"]),
    }
