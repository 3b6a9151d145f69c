"""Wheel/rail contact: Hertz law with loss, Hertz constant, wheel-radius geometry."""

from wheelrail.contact._law import hertz_force, solve_contact_force

__all__ = ["hertz_force", "solve_contact_force"]
