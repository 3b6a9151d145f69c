"""Parameter files: TOML with units in, frozen :class:`Parameters` out.

Units are handled here only (pint is imported at load time); inside the
package every quantity is plain SI float64.
"""

from __future__ import annotations

import tomllib
from functools import cache
from importlib import resources
from pathlib import Path
from typing import Any

from pydantic import BaseModel, ValidationError

from wheelrail.errors import ConfigError, ParameterError
from wheelrail.model import Parameters

PRESETS = ("seed-paper",)
"""Names of the built-in parameter sets (TOML files in ``wheelrail/presets``)."""


@cache
def _ureg() -> Any:
    import pint

    return pint.UnitRegistry()


def _section_model(section: str) -> type[BaseModel]:
    field = Parameters.model_fields[section]
    ann = field.annotation
    assert isinstance(ann, type) and issubclass(ann, BaseModel)
    return ann


def _unit_of(model: type[BaseModel], key: str) -> str | None:
    extra = model.model_fields[key].json_schema_extra
    return extra.get("unit") if isinstance(extra, dict) else None  # type: ignore[return-value]


def to_si(value: Any, unit: str, where: str) -> Any:
    """Convert ``value`` (number or ``"240 MN/m"``) to a float in ``unit``.

    A bare number is taken as already in SI. A string is parsed by pint and
    must have the dimension of ``unit``; otherwise :class:`ConfigError`
    names ``where``.
    """
    if not isinstance(value, str):
        return value
    ureg = _ureg()
    try:
        q = ureg.Quantity(value)
    except Exception as exc:  # pint raises several unrelated types
        raise ConfigError(f"{where}: cannot read {value!r} as a quantity ({exc})") from None
    target = ureg.Quantity(1.0, unit) if unit != "1" else ureg.Quantity(1.0)
    if q.dimensionality != target.dimensionality:
        raise ConfigError(
            f"{where} = {value!r} has units of {q.dimensionality}, expected {unit} "
            f"({target.dimensionality})")
    return float(q.to(target.units).magnitude)


def _convert(data: dict[str, Any]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for section, body in data.items():
        if section not in Parameters.model_fields:
            raise ConfigError(
                f"unknown key {section!r} in parameter file; allowed: "
                f"{', '.join(Parameters.model_fields)}")
        if section == "name":
            out[section] = body
            continue
        if not isinstance(body, dict):
            raise ConfigError(f"[{section}] must be a table, got {body!r}")
        model = _section_model(section)
        conv: dict[str, Any] = {}
        for key, value in body.items():
            if key not in model.model_fields:
                raise ConfigError(
                    f"unknown key {section}.{key!r}; allowed: {', '.join(model.model_fields)}")
            unit = _unit_of(model, key)
            conv[key] = to_si(value, unit, f"{section}.{key}") if unit else value
        out[section] = conv
    return out


def _format_validation(exc: ValidationError) -> str:
    err = exc.errors()[0]
    loc = ".".join(str(p) for p in err["loc"])
    ctx = err.get("ctx") or {}
    unit = ""
    if len(err["loc"]) == 2 and err["loc"][0] in Parameters.model_fields:
        u = _unit_of(_section_model(str(err["loc"][0])), str(err["loc"][1]))
        unit = f" {u}" if u and u != "1" else ""
    if "error" in ctx and isinstance(ctx["error"], ParameterError):
        return str(ctx["error"])
    for op, key in ((">", "gt"), (">=", "ge"), ("<", "lt"), ("<=", "le")):
        if key in ctx:
            return f"{loc} must be {op} {ctx[key]}{unit}, got {err.get('input')!r}"
    if err["type"] == "missing":
        return f"{loc} is missing"
    if err["type"] == "extra_forbidden":
        return f"unknown key {loc!r}"
    return f"{loc}: {err['msg']}, got {err.get('input')!r}"


def parameters_from_dict(data: dict[str, Any]) -> Parameters:
    """Build validated :class:`Parameters` from a nested dict (units allowed)."""
    try:
        return Parameters.model_validate(_convert(data))
    except ValidationError as exc:
        raise ParameterError(_format_validation(exc)) from None


def load_parameters(path: str | Path | None = None, preset: str = "seed-paper") -> Parameters:
    """Read a parameter file, or the built-in ``preset`` if ``path`` is None."""
    if path is None:
        if preset not in PRESETS:
            raise ConfigError(f"unknown preset {preset!r}; available: {', '.join(PRESETS)}")
        text = resources.files("wheelrail.presets").joinpath(f"{preset}.toml").read_text()
        where = f"preset {preset}"
    else:
        p = Path(path)
        if not p.is_file():
            raise ConfigError(f"parameter file {str(p)!r} does not exist")
        text = p.read_text()
        where = str(p)
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"{where}: not valid TOML ({exc})") from None
    return parameters_from_dict(data)


def parameters_to_toml(params: Parameters) -> str:
    """The full, resolved parameter set as TOML with SI units spelled out."""
    import tomli_w

    doc: dict[str, Any] = {"name": params.name}
    for section in Parameters.model_fields:
        if section == "name":
            continue
        model = _section_model(section)
        body = getattr(params, section)
        table: dict[str, Any] = {}
        for key in model.model_fields:
            value = getattr(body, key)
            if value is None:
                continue
            unit = _unit_of(model, key)
            table[key] = value if unit in (None, "1") else f"{value!r} {unit}"
        doc[section] = table
    header = ("# wheelrail parameter file (SI units; any value may use other units, "
              "e.g. \"240 MN/m\")\n")
    return header + tomli_w.dumps(doc)
