"""``wheelrail geometry`` through Typer's CliRunner, main() and once as a real subprocess."""

from __future__ import annotations

import csv
import json
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from wheelrail.cli import app, main
from wheelrail.io import load_parameters, parameters_to_toml

COLUMNS = [
    "x_m",
    "roughness_m",
    "equivalent_roughness_m",
    "contact_shift_m",
    "contact_angle_rad",
    "hertz_constant_n_per_m1p5",
]
runner = CliRunner()


def _rows(path: Path) -> tuple[list[str], list[list[float]]]:
    with path.open() as f:
        reader = csv.reader(f)
        header = next(reader)
        return header, [[float(v) for v in row] for row in reader]


def test_writes_csv_summary_and_plots(tmp_path: Path) -> None:
    out = tmp_path / "geo"
    res = runner.invoke(app, ["geometry", "--wavelength", "0.06", "--amplitude", "50e-6",
                              "--out", str(out)])
    assert res.exit_code == 0, res.output
    header, rows = _rows(out / "geometry.csv")
    assert header == COLUMNS
    assert len(rows) == 2 * 2000 + 1  # two wavelengths at L/2000, both ends included
    assert rows[0][0] == 0.0
    assert rows[-1][0] == pytest.approx(0.12, rel=1e-9)
    summary = json.loads((out / "summary.json").read_text())
    assert summary["max_roughness_minus_equivalent_um"] == pytest.approx(6.27, abs=0.01)
    assert summary["max_roughness_minus_equivalent_m"] == pytest.approx(6.27e-6, abs=1e-8)
    assert (summary["hertz_constant_valley_n_per_m1p5"]
            > summary["hertz_constant_hill_n_per_m1p5"])
    assert summary["assumptions"]["poisson_ratio"] == 0.3
    for png in ("equivalent_roughness.png", "contact_stiffness.png"):
        assert (out / png).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "max(r - Δr)" in res.output
    assert "6.27" in res.output


def test_radius_load_and_track_options(tmp_path: Path) -> None:
    params = load_parameters()
    custom = params.model_copy(update={"contact": params.contact.model_copy(update={"C_H": 9e10})})
    track = tmp_path / "track.toml"
    track.write_text(parameters_to_toml(custom))
    out = tmp_path / "geo"
    res = runner.invoke(app, ["geometry", "--wavelength", "0.08", "--amplitude", "20e-6",
                              "--radius", "0.5", "--load", "80000", "--track", str(track),
                              "--out", str(out)])
    assert res.exit_code == 0, res.output
    _, rows = _rows(out / "geometry.csv")
    assert {r[5] for r in rows} == {9e10}  # explicit C_H: constant column
    summary = json.loads((out / "summary.json").read_text())
    assert summary["wheel_radius_m"] == 0.5
    assert summary["load_n"] == 80000.0
    assert summary["assumptions"]["explicit_hertz_constant_n_per_m1p5"] == 9e10


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["--wavelength", "0.06", "--amplitude", "-5e-5"], "amplitude must be >= 0 m"),
        (["--wavelength", "0", "--amplitude", "5e-5"], "wavelength must be > 0 m"),
        (["--wavelength", "nan", "--amplitude", "5e-5"], "wavelength must be a finite number"),
        (["--wavelength", "0.06", "--amplitude", "5e-5", "--radius", "-1"],
         "radius must be > 0 m"),
        (["--wavelength", "0.06", "--amplitude", "5e-5", "--load", "0"], "load must be > 0 N"),
    ],
)
def test_bad_input_exits_2_with_one_line(args: list[str], fragment: str, tmp_path: Path,
                                         monkeypatch: pytest.MonkeyPatch,
                                         capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setattr(sys, "argv", ["wheelrail", "geometry", *args, "--out", str(tmp_path)])
    with pytest.raises(SystemExit) as exc:
        main()
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1
    assert fragment in err
    assert "Traceback" not in err
    assert not (tmp_path / "geometry.csv").exists()


def test_bad_input_as_real_subprocess(tmp_path: Path) -> None:
    proc = subprocess.run(
        [sys.executable, "-c", "from wheelrail.cli import main; main()", "geometry",
         "--wavelength", "0.06", "--amplitude", "-1e-6", "--out", str(tmp_path)],
        capture_output=True, text=True, timeout=120, check=False)
    assert proc.returncode == 2
    assert proc.stderr.strip() == "wheelrail: error: amplitude must be >= 0 m, got -1e-06"
    assert "Traceback" not in proc.stderr
