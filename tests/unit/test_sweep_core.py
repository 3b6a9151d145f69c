"""The sweep engine with a cheap fake case function: keys, points, resume, failures.

The fake (``test_sweep_fake.fake_run_case``) replaces only the simulation;
point files, resumption, executors and table assembly are the production code.
"""

from __future__ import annotations

import json
import math
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest
import test_sweep_fake as fake
import xarray as xr

import wheelrail.analysis._sweep as sweep_module
from wheelrail.analysis import (
    CSV_COLUMNS,
    SweepCase,
    SweepError,
    SweepInterrupted,
    case_key,
    contact_loss_onset,
    find_local_maxima,
    harmonic_amplitudes,
    run_sweep,
    summary_row,
    sweep_cases,
)
from wheelrail.errors import ParameterError
from wheelrail.io import load_parameters

EXACT = 1e-12
"""Relative tolerance for results that are exact up to round-off."""

PARAMS = load_parameters()


@pytest.fixture
def fake_log(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> Path:
    """Install the fake case function; return the file that logs each computation."""
    log = tmp_path / "computed.log"
    monkeypatch.setattr(sweep_module, "run_case", fake.fake_run_case)
    monkeypatch.setenv("WHEELRAIL_FAKE_LOG", str(log))
    return log


def n_computed(log: Path) -> int:
    return len(log.read_text().splitlines()) if log.exists() else 0


# --------------------------------------------------------------------------- rows


def test_harmonics_missing_line_is_nan() -> None:
    lines = [{"frequency_hz": 50.0, "amplitude_n": 7.0}, {"frequency_hz": 100.0,
                                                          "amplitude_n": 3.0}]
    assert harmonic_amplitudes(lines, 50.0)[:2] == [7.0, 3.0]
    assert math.isnan(harmonic_amplitudes(lines, 50.0)[2])  # 150 Hz not in the spectrum
    assert all(math.isnan(a) for a in harmonic_amplitudes(lines, 40.0))  # none at k*40 Hz
    assert all(math.isnan(a) for a in harmonic_amplitudes([], 40.0))


def test_smooth_row_conventions() -> None:
    case = SweepCase(20.0)
    summary = fake.fake_summary(case, 0.6, 1e5)
    summary["period_s"] = None  # no exact period found by the steady-state analysis
    row = summary_row(summary, case, 0.6)
    assert math.isnan(row["wavelength_m"]) and row["amplitude_m"] == 0.0
    assert math.isnan(row["period_s"])
    assert set(CSV_COLUMNS) <= set(row)


# --------------------------------------------------------------------------- keys


def test_case_key_is_stable_and_sensitive() -> None:
    base = case_key(PARAMS, SweepCase(29.0), {"bays": 20, "start": "static"})
    assert base == case_key(PARAMS, SweepCase(29.0), {"start": "static", "bays": 20})
    assert len(base) == 24 and int(base, 16) >= 0
    others = {
        case_key(PARAMS, SweepCase(29.5), {"bays": 20, "start": "static"}),
        case_key(PARAMS, SweepCase(29.0, 0.06, 0.0), {"bays": 20, "start": "static"}),
        case_key(PARAMS, SweepCase(29.0), {"bays": 21, "start": "static"}),
        case_key(PARAMS.model_copy(update={"wheel": PARAMS.wheel.model_copy(
            update={"M_w": 751.0})}), SweepCase(29.0), {"bays": 20, "start": "static"}),
    }
    assert base not in others and len(others) == 4


def test_unknown_simulate_option_is_an_error() -> None:
    with pytest.raises(ParameterError, match=r"unknown simulate option.*roughness"):
        case_key(PARAMS, SweepCase(29.0), {"roughness": None})


# --------------------------------------------------------------------------- analysis


def test_parabolic_refinement_is_exact_for_a_parabola_on_a_nonuniform_grid() -> None:
    x = np.array([6.0, 1.0, 2.5, 3.1, 4.0])  # unsorted and non-uniform
    y = 7.0 - 2.0 * (x - 3.3) ** 2
    (m,) = find_local_maxima(x, y)
    assert m.x == pytest.approx(3.3, rel=EXACT) and m.y == pytest.approx(7.0, rel=EXACT)
    assert m.x_sample == 3.1


def test_local_maxima_of_a_sampled_cosine() -> None:
    """Peaks of cos(x) at 2π and 4π on a 0.3 grid; the refined error is O(h⁴)-small."""
    h = 0.3
    x = np.arange(0.0, 14.0, h)
    maxima = find_local_maxima(x, np.cos(x))
    assert [round(m.x / (2 * np.pi)) for m in maxima] == [1, 2]  # x = 0 is an end point
    # parabola through 3 samples of cos near its peak: |x error| <= h³/12 (Taylor bound)
    for m in maxima:
        assert abs(m.x - 2 * np.pi * round(m.x / (2 * np.pi))) <= h**3 / 12


def test_local_maxima_prominence_filter_and_nan() -> None:
    x = np.arange(10.0)
    y = np.array([0, 5, 0, 1, 0.9, 1.0, 0, np.nan, 3, 0], dtype=float)
    assert [m.index for m in find_local_maxima(x, y)] == [1, 3, 5, 7]  # index in kept samples
    assert [m.x_sample for m in find_local_maxima(x, y, min_prominence=2.0)] == [1.0, 8.0]
    assert find_local_maxima([1.0, 2.0], [1.0, 0.0]) == []


def test_contact_loss_onset_of_a_piecewise_linear_minimum() -> None:
    """min Q = max(0, Q0 − s a): loss starts at Q0/s = 62.5 µm, between grid points."""
    q0, slope = 1e5, 1.6e9
    a = np.arange(0.0, 100e-6 + 1e-12, 5e-6)
    q_min = np.maximum(0.0, q0 - slope * a)
    loss = np.where(q_min > 0, 0.0, 0.05)
    assert contact_loss_onset(a, q_min, loss) == pytest.approx(q0 / slope, rel=1e-9)
    assert contact_loss_onset(a[:5], q_min[:5], loss[:5]) is None
    assert contact_loss_onset(a[13:], q_min[13:], loss[13:]) == a[13]  # lost from the start


# --------------------------------------------------------------------------- sweep


def test_sweep_writes_table_points_and_netcdf(fake_log: Path, tmp_path: Path) -> None:
    cases = sweep_cases([10.0, 20.0], [0.0, 20e-6], 0.08)
    with ThreadPoolExecutor(2) as ex:
        ds = run_sweep(PARAMS, cases, out_dir=tmp_path / "out", executor=ex, progress=False)
    out = tmp_path / "out"
    header = (out / "sweep.csv").read_text().splitlines()[0]
    assert header == ",".join(CSV_COLUMNS)
    table = np.loadtxt(out / "sweep.csv", delimiter=",", skiprows=1)
    assert table.shape == (4, len(CSV_COLUMNS))
    assert table[:, 0].tolist() == [10.0, 10.0, 20.0, 20.0]
    assert table[:, 2].tolist() == [0.0, 20e-6, 0.0, 20e-6]
    np.testing.assert_array_equal(table[:, CSV_COLUMNS.index("harmonic2_n")], 200.0)
    eff = [fake.fake_effective_force(v, a) for v, a in table[:, [0, 2]]]
    np.testing.assert_allclose(table[:, CSV_COLUMNS.index("effective_force_n")], eff, rtol=1e-9)
    assert len(list((out / "points").glob("*.json"))) == 4 and n_computed(fake_log) == 4
    with xr.open_dataset(out / "sweep.nc", engine="h5netcdf") as nc:
        assert nc["effective_force_n"].attrs["units"] == "N"
        assert "RMS" in nc["effective_force_n"].attrs["long_name"]
        assert nc["speed_m_s"].attrs["units"] == "m/s"
        assert "parameters_toml" in nc.attrs and "wheelrail_version" in nc.attrs
        np.testing.assert_array_equal(nc["effective_force_n"].values,
                                      ds["effective_force_n"].values)


def test_resume_recomputes_only_missing_points(fake_log: Path, tmp_path: Path) -> None:
    cases = sweep_cases(np.arange(8.0, 12.0, 0.5))
    out = tmp_path / "out"
    with ThreadPoolExecutor(2) as ex:
        run_sweep(PARAMS, cases, out_dir=out, executor=ex, progress=False)
        first = (out / "sweep.csv").read_text()
        assert n_computed(fake_log) == 8
        run_sweep(PARAMS, cases, out_dir=out, executor=ex, progress=False)
        assert n_computed(fake_log) == 8  # nothing recomputed
        victim = sorted((out / "points").glob("*.json"))[3]
        victim.unlink()
        (out / "points" / "garbage.json").write_text("{")  # not a key of this sweep: ignored
        run_sweep(PARAMS, cases, out_dir=out, executor=ex, progress=False)
        assert n_computed(fake_log) == 9  # only the deleted one
        assert (out / "sweep.csv").read_text() == first


def test_a_corrupt_point_file_is_recomputed(fake_log: Path, tmp_path: Path,
                                            capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "out"
    cases = [SweepCase(15.0)]
    with ThreadPoolExecutor(1) as ex:
        run_sweep(PARAMS, cases, out_dir=out, executor=ex, progress=False)
        (point,) = (out / "points").glob("*.json")
        point.write_text(point.read_text()[:40])
        run_sweep(PARAMS, cases, out_dir=out, executor=ex, progress=False)
    assert n_computed(fake_log) == 2
    assert "unreadable point file" in capsys.readouterr().err
    assert json.loads(point.read_text())["case"]["speed_m_s"] == 15.0


def test_failed_cases_keep_the_others_and_say_how_to_resume(
        fake_log: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("WHEELRAIL_FAKE_FAIL_SPEED", "9")
    cases = sweep_cases([8.0, 9.0, 10.0])
    with ThreadPoolExecutor(2) as ex, pytest.raises(SweepError) as err:
        run_sweep(PARAMS, cases, out_dir=tmp_path, executor=ex, progress=False)
    assert "1 of 3 cases failed" in str(err.value) and "V=9 m/s" in str(err.value)
    assert "fake failure" in str(err.value) and "again" in str(err.value)
    assert len(list((tmp_path / "points").glob("*.json"))) == 2
    monkeypatch.delenv("WHEELRAIL_FAKE_FAIL_SPEED")
    with ThreadPoolExecutor(2) as ex:
        run_sweep(PARAMS, cases, out_dir=tmp_path, executor=ex, progress=False)
    assert n_computed(fake_log) == 3


def test_interrupt_keeps_finished_points(fake_log: Path, tmp_path: Path,
                                         monkeypatch: pytest.MonkeyPatch) -> None:
    """Ctrl-C while waiting: the points finished so far stay, the message says how to resume."""
    real = sweep_module.as_completed

    def interrupted_after_two(futures):  # type: ignore[no-untyped-def]
        for i, fut in enumerate(real(futures)):
            if i == 2:
                raise KeyboardInterrupt
            yield fut

    monkeypatch.setattr(sweep_module, "as_completed", interrupted_after_two)
    with ThreadPoolExecutor(1) as ex, pytest.raises(SweepInterrupted) as err:
        run_sweep(PARAMS, sweep_cases([8.0, 9.0, 10.0, 11.0]), out_dir=tmp_path,
                  executor=ex, progress=False)
    assert "2 finished points are kept" in str(err.value)
    assert isinstance(err.value, KeyboardInterrupt)
    assert len(list((tmp_path / "points").glob("*.json"))) == 2


def test_dead_worker_process_is_survived(fake_log: Path, tmp_path: Path,
                                         monkeypatch: pytest.MonkeyPatch,
                                         capsys: pytest.CaptureFixture[str]) -> None:
    """A worker killed mid-sweep (BrokenProcessPool): resubmitted on a fresh pool."""
    monkeypatch.setenv("WHEELRAIL_FAKE_CRASH", str(tmp_path / "crashed"))
    cases = sweep_cases([11.0, 12.0, fake.CRASH_SPEED, 14.0, 15.0])
    ds = run_sweep(PARAMS, cases, out_dir=tmp_path / "out", workers=2, progress=True)
    assert (tmp_path / "crashed").exists()
    assert "a worker died; resubmitting" in capsys.readouterr().err
    np.testing.assert_array_equal(ds["speed_m_s"].values, [11, 12, 13, 14, 15])
    assert np.all(np.isfinite(ds["effective_force_n"].values))
    # every case computed (one in flight on the dead pool may have run twice)
    speeds = [float(line.split()[0]) for line in fake_log.read_text().splitlines()]
    assert sorted(set(speeds)) == [11.0, 12.0, 13.0, 14.0, 15.0]


def test_repeated_worker_death_gives_up(fake_log: Path, tmp_path: Path,
                                        monkeypatch: pytest.MonkeyPatch) -> None:
    def always_dies(params, case, options, cache=None):  # type: ignore[no-untyped-def]
        raise sweep_module.BrokenProcessPool("worker died")

    monkeypatch.setattr(sweep_module, "run_case", always_dies)
    with ThreadPoolExecutor(1) as ex, pytest.raises(SweepError, match="workers died 3 times"):
        run_sweep(PARAMS, [SweepCase(10.0)], out_dir=tmp_path, executor=ex, progress=False,
                  max_restarts=2)
