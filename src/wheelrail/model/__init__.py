"""Parameter models of the wheel/track system (frozen, validated, SI units)."""

from wheelrail.model._params import (
    Ballast,
    Contact,
    Pad,
    Parameters,
    Rail,
    Sleeper,
    TrackModel,
    Wheel,
)

__all__ = ["Ballast", "Contact", "Pad", "Parameters", "Rail", "Sleeper", "TrackModel", "Wheel"]
