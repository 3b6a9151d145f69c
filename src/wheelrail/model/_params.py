"""Frozen, validated parameter models of the wheel/track system.

Every field is plain SI (float64); the unit is recorded in the field's
metadata (``json_schema_extra={"unit": ...}``) and is what a parameter file
may give with another prefix (``"240 MN/m"``). Symbols follow the seed paper
(§2-§3) and ``physics.md`` §2.4.
"""

from __future__ import annotations

import math
from enum import StrEnum
from typing import Any

from pydantic import BaseModel, ConfigDict, Field, model_validator

from wheelrail.errors import ParameterError


def _q(unit: str, description: str, *, gt: float | None = 0.0, ge: float | None = None,
       default: Any = ..., lt: float | None = None) -> Any:
    """A documented physical field: unit + paper symbol in the description."""
    kwargs: dict[str, Any] = {"description": f"{description} [{unit}]",
                              "json_schema_extra": {"unit": unit}}
    if ge is not None:
        kwargs["ge"] = ge
    elif gt is not None:
        kwargs["gt"] = gt
    if lt is not None:
        kwargs["lt"] = lt
    return Field(default, allow_inf_nan=False, **kwargs)


class _Frozen(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, validate_default=True)


class Rail(_Frozen):
    """UIC60 rail: Timoshenko beam (w, θ) plus bar (u); no loss factor."""

    m: float = _q("kg/m", "mass per unit length m (bending and bar inertia)")
    E: float = _q("Pa", "Young's modulus E")
    G: float = _q("Pa", "shear modulus G")
    kappa: float = _q("1", "shear coefficient κ", lt=1.0 + 1e-12)
    rho: float = _q("kg/m^3", "density ρ (rotary inertia ρI)")
    S: float = _q("m^2", "cross-section area S")
    I: float = _q("m^4", "second moment of area I")
    h: float = _q("m", "distance h from the neutral axis down to the rail foot", ge=0.0)

    @property
    def EI(self) -> float:
        """Bending stiffness EI [N m²]."""
        return self.E * self.I

    @property
    def ES(self) -> float:
        """Axial stiffness ES [N]."""
        return self.E * self.S

    @property
    def kGS(self) -> float:
        """Shear stiffness κGS [N]."""
        return self.kappa * self.G * self.S

    @property
    def rhoI(self) -> float:
        """Rotary inertia per length ρI [kg m]."""
        return self.rho * self.I


class Pad(_Frozen):
    """Rail pad: longitudinal, vertical and rotational Kelvin-Voigt elements.

    The rotational constants may be given directly or through the pad
    half-width ``c`` (seed paper: ``k_rα = k_rz c²/3``, ``c_rα = c_rz c²/3``).
    """

    k_rx: float = _q("N/m", "longitudinal stiffness k_rx")
    k_rz: float = _q("N/m", "vertical stiffness k_rz")
    c_rx: float = _q("N*s/m", "longitudinal damping c_rx", ge=0.0)
    c_rz: float = _q("N*s/m", "vertical damping c_rz", ge=0.0)
    k_ralpha: float | None = _q("N*m/rad", "rotational stiffness k_rα", ge=0.0, default=None)
    c_ralpha: float | None = _q("N*m*s/rad", "rotational damping c_rα", ge=0.0, default=None)
    half_width: float | None = _q(
        "m", "pad half-width c, gives k_rα = k_rz c²/3 and c_rα = c_rz c²/3", default=None)

    @model_validator(mode="after")
    def _rotational(self) -> Pad:
        for name in ("k_ralpha", "c_ralpha"):
            given = getattr(self, name)
            if given is None and self.half_width is None:
                raise ParameterError(
                    f"pad.{name} is missing: give pad.{name} or pad.half_width")
            if given is not None and self.half_width is not None:
                implied = (self.k_rz if name == "k_ralpha" else self.c_rz) \
                    * self.half_width ** 2 / 3.0
                if not math.isclose(given, implied, rel_tol=5e-3):
                    raise ParameterError(
                        f"pad.{name} = {given:g} contradicts pad.half_width = "
                        f"{self.half_width:g} m, which implies {implied:g}; give only one")
        return self

    @property
    def k_ra(self) -> float:
        """Resolved rotational stiffness k_rα [N m/rad]."""
        if self.k_ralpha is not None:
            return self.k_ralpha
        assert self.half_width is not None
        return self.k_rz * self.half_width ** 2 / 3.0

    @property
    def c_ra(self) -> float:
        """Resolved rotational damping c_rα [N m s/rad]."""
        if self.c_ralpha is not None:
            return self.c_ralpha
        assert self.half_width is not None
        return self.c_rz * self.half_width ** 2 / 3.0


class Sleeper(_Frozen):
    """Semi-sleeper: rigid body (x, z, α) and the support geometry."""

    M_s: float = _q("kg", "semi-sleeper mass M_s")
    J_s: float = _q("kg*m^2", "semi-sleeper mass moment of inertia J_s")
    d: float = _q("m", "sleeper bay (spacing) d")
    h1: float = _q("m", "distance h1 from sleeper centre of mass up to the pad seat", ge=0.0)
    h2: float = _q("m", "distance h2 from sleeper centre of mass down to the ballast face",
                   ge=0.0)


class Ballast(_Frozen):
    """Ballast under a semi-sleeper: longitudinal and vertical Kelvin-Voigt elements."""

    k_bx: float = _q("N/m", "longitudinal stiffness k_bx")
    k_bz: float = _q("N/m", "vertical stiffness k_bz")
    c_bx: float = _q("N*s/m", "longitudinal damping c_bx", ge=0.0)
    c_bz: float = _q("N*s/m", "vertical damping c_bz", ge=0.0)


class Wheel(_Frozen):
    """Rigid wheel with static load."""

    M_w: float = _q("kg", "wheel mass M_w")
    R: float = _q("m", "wheel rolling radius R")
    Q0: float = _q("N", "static wheel load Q0")


class Contact(_Frozen):
    """Hertz contact: material and transverse curvatures, or an explicit C_H.

    The seed paper does not state Poisson's ratio nor the transverse radii
    (S78 tread, UIC60 crown); these defaults are physics.md §9 assumptions.
    """

    E: float = _q("Pa", "Young's modulus of wheel and rail steel", default=210e9)
    nu: float = _q("1", "Poisson's ratio ν", default=0.3, ge=0.0, lt=0.5)
    rail_crown_radius: float = _q("m", "rail head transverse (crown) radius R_ry", default=0.30)
    wheel_transverse_radius: float | None = _q(
        "m", "wheel tread transverse radius R_wy (none: straight/conical tread)", default=None)
    C_H: float | None = _q("N/m^1.5", "explicit Hertz constant C_H (overrides the curvatures)",
                           default=None)


class Parameters(_Frozen):
    """The whole wheel/track system of the seed paper (§2, §3)."""

    name: str = Field("custom", description="a label for reports")
    rail: Rail
    pad: Pad
    sleeper: Sleeper
    ballast: Ballast
    wheel: Wheel
    contact: Contact = Contact()


class TrackModel(StrEnum):
    """Track models (physics.md §3.5)."""

    FULL = "full"
    """Timoshenko + bar + 3-DOF semi-sleepers (the seed paper's model)."""
    TIMO_VROT = "timo_vrot"
    """Timoshenko, pad vertical + rotational elements, no longitudinal d.o.f."""
    TIMO_V = "timo_v"
    """Timoshenko on vertical pad / sleeper mass / vertical ballast."""
    EULER_V = "euler_v"
    """Euler-Bernoulli on vertical pad / sleeper mass / vertical ballast."""
