"""``wheelrail sweep`` and the sweep plots (the simulation replaced by the fake)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import test_sweep_fake as fake
from typer.testing import CliRunner

import wheelrail.analysis._sweep as sweep_module
from wheelrail.analysis import CSV_COLUMNS, run_sweep, sweep_cases
from wheelrail.cli import app
from wheelrail.io import load_parameters
from wheelrail.plot import plot_effective_force_vs_speed, plot_force_vs_amplitude


@pytest.mark.parametrize(("args", "message"), [
    (["--speeds", "8:80"], "--speeds: cannot read '8:80'"),
    (["--speeds", "8:80:0"], "step must be > 0"),
    (["--speeds", "10", "--amplitudes", "0:1e-4:1e-5"], "must be given together"),
    (["--speeds", "10", "--workers", "2", "--scheduler", "tcp://127.0.0.1:1"], "--workers"),
])
def test_bad_arguments_are_one_line_and_exit_2(tmp_path: Path, args: list[str],
                                               message: str) -> None:
    proc = subprocess.run([sys.executable, "-m", "wheelrail", "sweep", *args, "--out",
                           str(tmp_path)], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2
    assert proc.stderr.startswith("wheelrail: error: ") and message in proc.stderr
    assert "Traceback" not in proc.stderr and len(proc.stderr.splitlines()) == 1


def test_speed_sweep_writes_table_and_plot(tmp_path: Path,
                                           monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(sweep_module, "run_case", fake.fake_run_case)
    result = CliRunner().invoke(app, ["sweep", "--speeds", "12:17:1,29", "--workers", "2",
                                      "--no-cache", "--quiet", "--out", str(tmp_path)])
    assert result.exit_code == 0, result.output
    assert "local maxima" in result.output and "14.50 m/s" in result.output  # fake bump
    table = np.loadtxt(tmp_path / "sweep.csv", delimiter=",", skiprows=1)
    assert table[:, 0].tolist() == [12, 13, 14, 15, 16, 17, 29]
    assert np.isnan(table[:, 1]).all() and (table[:, 2] == 0).all()  # smooth-rail convention
    assert (tmp_path / "sweep_speed.png").stat().st_size > 0


def test_amplitude_sweep_plot(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(sweep_module, "run_case", fake.fake_run_case)
    result = CliRunner().invoke(app, ["sweep", "--speeds", "64", "--amplitudes",
                                      "0:40e-6:10e-6", "--wavelength", "0.06", "--workers",
                                      "1", "--quiet", "--no-cache", "--out", str(tmp_path)])
    assert result.exit_code == 0, result.output
    assert "contact loss onset" in result.output
    header = (tmp_path / "sweep.csv").read_text().splitlines()[0]
    assert header == ",".join(CSV_COLUMNS)
    assert (tmp_path / "sweep_amplitude.png").is_file()


def test_plots_have_labelled_axes_and_the_data(tmp_path: Path,
                                               monkeypatch: pytest.MonkeyPatch) -> None:
    from concurrent.futures import ThreadPoolExecutor

    monkeypatch.setattr(sweep_module, "run_case", fake.fake_run_case)
    params = load_parameters()
    with ThreadPoolExecutor(2) as ex:
        speeds = run_sweep(params, sweep_cases(np.arange(20.0, 38.0, 1.0)),
                           out_dir=tmp_path / "v", executor=ex, progress=False)
        amps = run_sweep(params, sweep_cases([64.0], np.arange(0, 200e-6, 20e-6), 0.06),
                         out_dir=tmp_path / "a", executor=ex, progress=False)
    ax = plot_effective_force_vs_speed(speeds)
    assert ax.get_xlabel() == "speed V [m/s]" and "[kN]" in ax.get_ylabel()
    line = ax.get_lines()[0]
    np.testing.assert_allclose(line.get_ydata(), speeds["effective_force_n"].values / 1e3)
    assert any("29." in t.get_text() for t in ax.texts)  # the maximum is labelled
    ax = plot_force_vs_amplitude(amps)
    assert ax.get_xlabel() == "corrugation amplitude [µm]" and "[kN]" in ax.get_ylabel()
    assert len(ax.get_lines()) == 4  # max, effective, min and the contact-loss onset
    assert any("contact loss" in t.get_text() for t in ax.texts)
    with pytest.raises(ValueError, match="choose one with speed_m_s"):
        plot_force_vs_amplitude(speeds)
