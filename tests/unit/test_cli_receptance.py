"""``wheelrail receptance``: files, columns, consistency with the library, bad input."""

from __future__ import annotations

import csv
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from wheelrail.cli import main
from wheelrail.cli.receptance import MOVING_IRREGULARITY_COLUMNS, RECEPTANCE_COLUMNS
from wheelrail.io import load_parameters
from wheelrail.track import frequency_response

CSV_RTOL = 1e-9
"""CSV is written with 10 significant digits."""

PNGS = ("receptances.png", "displacements.png", "contact_force.png", "model_comparison.png")


def _run(argv: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    old = sys.argv
    sys.argv = ["wheelrail", *argv]
    try:
        main()
        code = 0
    except SystemExit as exc:
        code = int(exc.code or 0)
    finally:
        sys.argv = old
    out = capsys.readouterr()
    return code, out.out, out.err


def _read(path: Path) -> tuple[list[str], np.ndarray]:
    with path.open() as fh:
        header = next(csv.reader(fh))
    return header, np.loadtxt(path, delimiter=",", skiprows=1)


def test_outputs(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "r"
    code, stdout, _ = _run(["receptance", "--fmin", "10", "--fmax", "1500", "--df", "10",
                            "--out", str(out)], capsys)
    assert code == 0
    header, data = _read(out / "receptance.csv")
    assert tuple(header) == RECEPTANCE_COLUMNS
    header2, data2 = _read(out / "moving_irregularity.csv")
    assert tuple(header2) == MOVING_IRREGULARITY_COLUMNS
    np.testing.assert_allclose(data[:, 0], np.arange(10.0, 1501.0, 10.0))
    ref = frequency_response(load_parameters(), data[:, 0])
    rail = ref["rail_receptance"].values
    np.testing.assert_allclose(data[:, 1] + 1j * data[:, 2], rail[:, 0], rtol=CSV_RTOL)
    np.testing.assert_allclose(data[:, 3] + 1j * data[:, 4], rail[:, 1], rtol=CSV_RTOL)
    np.testing.assert_allclose(data2[:, 1], np.abs(ref["force_per_roughness"].values[:, 0]),
                               rtol=CSV_RTOL)
    np.testing.assert_allclose(data2[:, 6], np.abs(ref["rail_per_roughness"].values[:, 1]),
                               rtol=CSV_RTOL)
    with xr.open_dataset(out / "receptance.nc", engine="h5netcdf") as nc:
        assert np.iscomplexobj(nc["rail_receptance"].values)
        assert nc["rail_receptance"].attrs["units"] == "m/N"
        assert "parameters_toml" in nc.attrs
        assert nc["model_comparison_receptance"].sizes["model"] == 4
    summary = json.loads((out / "summary.json").read_text())
    assert summary["model"] == "full" and summary["method"] == "infinite"
    kinds = {(e["position"], e["kind"]) for e in summary["features"]}
    assert ("midspan", "resonance") in kinds and ("sleeper", "crossing") in kinds
    for png in PNGS:
        assert (out / png).stat().st_size > 1000
    assert "resonance" in stdout and "midspan" in stdout


def test_finite_method(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "f"
    code, _, _ = _run(["receptance", "--method", "finite", "--bays", "10", "--model", "timo_v",
                       "--fmin", "100", "--fmax", "1000", "--df", "100", "--out", str(out)],
                      capsys)
    assert code == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["method"] == "finite" and summary["n_bays"] == 10
    assert summary["model"] == "timo_v"


@pytest.mark.parametrize(("args", "option"), [
    (["--fmin", "100", "--fmax", "50"], "fmax"),
    (["--fmin", "100", "--fmax", "100"], "fmax"),
    (["--df", "0"], "df"),
    (["--df", "-1"], "df"),
    (["--df", "3e-6"], "df"),  # 1e9 points: refused before allocating
    (["--fmin", "nan"], "fmin"),
    (["--fmax", "inf"], "fmax"),
    (["--model", "winkler"], "--model"),
    (["--method", "modal"], "--method"),
    (["--method", "finite", "--bays", "1"], "n_bays"),
])
def test_bad_input(tmp_path: Path, capsys: pytest.CaptureFixture[str], args: list[str],
                   option: str) -> None:
    code, _, err = _run(["receptance", *args, "--out", str(tmp_path / "x")], capsys)
    assert code == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and option in lines[0] and "Traceback" not in err
    assert not (tmp_path / "x").exists()


def test_subprocess_bad_grid(tmp_path: Path) -> None:
    """The installed console script: exit 2, one line, no traceback."""
    proc = subprocess.run(
        [sys.executable, "-m", "wheelrail", "receptance", "--df", "1e-6", "--fmax", "1000",
         "--out", str(tmp_path)], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2
    assert len(proc.stderr.strip().splitlines()) == 1 and "df" in proc.stderr


def test_plot_functions_draw_labelled_curves() -> None:
    import matplotlib.pyplot as plt

    from wheelrail.plot import (
        plot_displacement_ratios,
        plot_force_ratio,
        plot_model_comparison,
        plot_receptances,
    )
    from wheelrail.track import model_comparison

    p = load_parameters()
    f = np.arange(10.0, 1500.0, 50.0)
    ds = frequency_response(p, f)
    for fn, n_lines, unit in ((plot_receptances, 4, "[m/N]"),
                              (plot_displacement_ratios, 4, "[m/m]"),
                              (plot_force_ratio, 2, "[N/m]")):
        fig, ax = plt.subplots()
        assert fn(ds, ax=ax) is ax
        assert len(ax.get_lines()) == n_lines and unit in ax.get_ylabel()
        assert "[Hz]" in ax.get_xlabel()
        np.testing.assert_allclose(ax.get_lines()[0].get_xdata(), f)
        plt.close(fig)
    ax = plot_model_comparison(model_comparison(p, f[::5]))
    assert [t.get_text() for t in ax.get_legend().get_texts()] == \
        ["full", "timo_vrot", "timo_v", "euler_v"]
    plt.close(ax.figure)
