"""``wheelrail simulate`` through Typer's CliRunner: files, columns and keys (issue 3)."""

from __future__ import annotations

import csv
import json

from typer.testing import CliRunner

from wheelrail.cli import app

COLUMNS = ["time_s", "position_m", "contact_force_n", "wheel_displacement_m",
           "rail_displacement_m", "equivalent_roughness_m"]
KEYS = ["speed_m_s", "mean_force_n", "max_force_n", "min_force_n", "effective_force_n",
        "contact_loss_fraction", "period_s", "harmonics"]


def test_simulate_writes_the_contract(tmp_path):
    out = tmp_path / "run"
    args = ["simulate", "--speed", "40", "--bays", "8", "--step", "3", "--out", str(out),
            "--cache-dir", str(tmp_path / "cache"), "--roughness", "sine",
            "--wavelength", "0.06", "--amplitude", "10e-6"]
    first = CliRunner().invoke(app, args)
    assert first.exit_code == 0, first.output
    with open(out / "timeseries.csv") as fh:
        header = next(csv.reader(fh))
    assert header[: len(COLUMNS)] == COLUMNS
    summary = json.loads((out / "summary.json").read_text())
    assert all(k in summary for k in KEYS)
    assert summary["cache_hit"] is False
    h = summary["harmonics"]
    assert h == sorted(h, key=lambda e: e["frequency_hz"]) and set(h[0]) == {"frequency_hz",
                                                                             "amplitude_n"}
    for name in ("simulation.nc", "displacements.png", "contact_force.png", "spectrum.png"):
        assert (out / name).stat().st_size > 0
    second = CliRunner().invoke(app, args)
    assert second.exit_code == 0
    assert json.loads((out / "summary.json").read_text())["cache_hit"] is True


def test_sine_needs_wavelength(tmp_path):
    from wheelrail.errors import ParameterError

    res = CliRunner().invoke(app, ["simulate", "--speed", "40", "--out", str(tmp_path),
                                   "--roughness", "sine", "--no-cache"])
    assert isinstance(res.exception, ParameterError)
    assert "--wavelength and --amplitude" in str(res.exception)
