"""Wheel/rail contact: Hertz law with loss, Hertz constant, wheel-radius geometry."""

from wheelrail.contact._geometry import (
    EquivalentRoughness,
    equivalent_roughness,
    rail_surface_curvature,
)
from wheelrail.contact._hertz import (
    ContactEllipse,
    contact_ellipse,
    contact_modulus,
    hertz_constant,
    linearised_contact_stiffness,
)
from wheelrail.contact._law import hertz_force, solve_contact_force
from wheelrail.contact._roughness import (
    MeasuredRoughness,
    RoughnessProfile,
    SineRoughness,
    SmoothRail,
    load_roughness_csv,
)
from wheelrail.contact._tables import contact_tables, corrugation_geometry, corrugation_summary

__all__ = [
    "ContactEllipse",
    "EquivalentRoughness",
    "MeasuredRoughness",
    "RoughnessProfile",
    "SineRoughness",
    "SmoothRail",
    "contact_ellipse",
    "contact_modulus",
    "contact_tables",
    "corrugation_geometry",
    "corrugation_summary",
    "equivalent_roughness",
    "hertz_constant",
    "hertz_force",
    "linearised_contact_stiffness",
    "load_roughness_csv",
    "rail_surface_curvature",
    "solve_contact_force",
]
