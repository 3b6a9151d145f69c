"""Parameter models and parameter files: presets, units, and one-line errors."""

from __future__ import annotations

import copy
import math
import tomllib
from importlib import resources

import pytest

from wheelrail.errors import ConfigError, ParameterError
from wheelrail.io import load_parameters, parameters_from_dict, parameters_to_toml


def _preset_dict() -> dict:
    text = resources.files("wheelrail.presets").joinpath("seed-paper.toml").read_text()
    return tomllib.loads(text)


def test_seed_paper_values(params):
    # Seed paper §3 and physics.md §2.4 (derived values).
    assert params.pad.k_ra == pytest.approx(512e3)
    assert params.pad.c_ra == pytest.approx(119.04)
    assert params.rail.EI == pytest.approx(6.4155e6)
    assert params.rail.kGS == pytest.approx(2.4854e8, rel=1e-4)
    assert params.rail.rhoI == pytest.approx(0.23982, rel=1e-4)
    assert params.wheel.Q0 == 100e3


def test_toml_round_trip(params, tmp_path):
    f = tmp_path / "track.toml"
    f.write_text(parameters_to_toml(params))
    again = load_parameters(f)
    assert again == params


@pytest.mark.parametrize(
    ("section", "key", "value", "match"),
    [
        ("pad", "k_rz", "-240 MN/m", r"pad\.k_rz must be > 0.0 N/m, got -240000000"),
        ("pad", "foo", 1.0, r"unknown key pad\.'foo'"),
        ("pad", "k_rz", "55.8 kN*s/m", r"pad\.k_rz = '55.8 kN\*s/m' has units of"),
        ("rail", "E", math.nan, r"rail\.E"),
        ("wheel", "M_w", "750 blorbs", r"wheel\.M_w: cannot read"),
    ],
)
def test_bad_values_give_one_line(section, key, value, match):
    data = copy.deepcopy(_preset_dict())
    data[section][key] = value
    with pytest.raises((ParameterError, ConfigError), match=match) as info:
        parameters_from_dict(data)
    assert "\n" not in str(info.value)


def test_unknown_section_and_conflicting_pad():
    data = copy.deepcopy(_preset_dict())
    data["bogie"] = {}
    with pytest.raises(ConfigError, match="unknown key 'bogie'"):
        parameters_from_dict(data)
    data = copy.deepcopy(_preset_dict())
    data["pad"]["k_ralpha"] = "1 kN*m/rad"
    with pytest.raises(ParameterError, match=r"contradicts pad\.half_width"):
        parameters_from_dict(data)


def test_models_are_frozen(params):
    with pytest.raises(ValueError, match="frozen"):
        params.pad.k_rz = 1.0  # type: ignore[misc]
    changed = params.model_copy(update={"name": "x"})
    assert changed.name == "x" and params.name == "seed-paper"
