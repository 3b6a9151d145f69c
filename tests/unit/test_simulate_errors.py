"""Bad input to the time-domain simulation: one clear error, nothing written."""

from __future__ import annotations

import subprocess
import sys

import pytest

from wheelrail.contact import MeasuredRoughness
from wheelrail.errors import InputDataError, ParameterError
from wheelrail.solve import critical_speed, simulate


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"speed": -3.0}, r"speed must be > 0 m/s, got -3"),
        ({"speed": 0.0}, r"speed must be > 0 m/s"),
        ({"speed": 400.0}, r"below the track's critical speed"),
        ({"speed": 8.0, "step": 1e-3}, r"step 1 mm is too coarse at 8 m/s"),
        ({"speed": 29.0, "step": 0.7e-3}, r"step must divide"),
        ({"speed": 29.0, "bays": 3}, r"bays must be an integer >= 7"),
        ({"speed": 29.0, "memory": 0.07}, r"memory must be < 1/\(2 df\)"),
        ({"speed": 29.0, "solver": "magic"}, r"solver must be"),
    ],
)
def test_bad_runs(params, kwargs, match):
    speed = kwargs.pop("speed")
    with pytest.raises(ParameterError, match=match):
        simulate(params, speed, **kwargs)


def test_critical_speed_estimate(params):
    # Winkler beam, pad and ballast in series, rail + sleeper mass: ~377 m/s for the seed track.
    assert 300.0 < critical_speed(params) < 450.0


def test_profile_shorter_than_run(params):
    short = MeasuredRoughness([0.0, 0.5, 1.0, 1.5, 2.0], [0.0, 1e-6, 0.0, -1e-6, 0.0])
    with pytest.raises(InputDataError, match="covers"):
        simulate(params, 29.0, roughness=short)


def test_cli_bad_speed_exit_2_and_no_output(tmp_path):
    out = tmp_path / "run"
    proc = subprocess.run([sys.executable, "-m", "wheelrail", "simulate", "--speed", "-5",
                           "--out", str(out), "--no-cache"], capture_output=True, text=True)
    assert proc.returncode == 2
    assert proc.stderr.strip().count("\n") == 0
    assert "speed must be > 0 m/s" in proc.stderr and "Traceback" not in proc.stderr
    assert not (out / "summary.json").exists()
