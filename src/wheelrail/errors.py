"""Exceptions raised by wheelrail.

All of them subclass a built-in so that callers can catch ``ValueError`` as
usual; the CLI turns any :class:`WheelrailError` into a one-line message and
exit status 2.
"""

from __future__ import annotations


class WheelrailError(Exception):
    """Base class of every error wheelrail raises on purpose."""


class ParameterError(WheelrailError, ValueError):
    """A parameter is outside its allowed range, or inconsistent with another."""


class ConfigError(WheelrailError, ValueError):
    """A parameter file cannot be read: unknown key, wrong unit, bad syntax."""


class InputDataError(WheelrailError, ValueError):
    """A data file given by the user (e.g. a roughness profile) is unusable."""


def check_range(
    name: str,
    value: float,
    unit: str = "",
    *,
    gt: float | None = None,
    ge: float | None = None,
    lt: float | None = None,
    le: float | None = None,
) -> float:
    """Return ``value`` as float or raise :class:`ParameterError` naming it.

    The message has the form ``"speed must be > 0 m/s, got -3"``.
    """
    v = float(value)
    u = f" {unit}" if unit else ""
    if v != v or v in (float("inf"), float("-inf")):
        raise ParameterError(f"{name} must be a finite number{u}, got {value!r}")
    conds = [
        (gt, v > (gt if gt is not None else 0.0), ">"),
        (ge, v >= (ge if ge is not None else 0.0), ">="),
        (lt, v < (lt if lt is not None else 0.0), "<"),
        (le, v <= (le if le is not None else 0.0), "<="),
    ]
    for bound, ok, op in conds:
        if bound is not None and not ok:
            raise ParameterError(f"{name} must be {op} {bound:g}{u}, got {value!r}")
    return v
