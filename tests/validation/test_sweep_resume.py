"""A sweep process killed half-way (SIGKILL of its process group) resumes loss-free.

The subprocess is the real ``wheelrail sweep`` CLI with its process pool,
started through ``tests/unit/test_sweep_fake.py`` so that each case is a
cheap deterministic fake (0.3 s) instead of a simulation: what is tested is
the sweep machinery, which is the production code.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

import wheelrail.analysis._sweep as sweep_module
from wheelrail.analysis import parse_values, run_sweep, sweep_cases
from wheelrail.io import load_parameters

FAKE = Path(__file__).parents[1] / "unit" / "test_sweep_fake.py"
SPEEDS = "8:19.5:0.5"
N_POINTS = 24
DELAY_S = 0.3
"""Per-case time of the fake: long enough to kill the sweep half-way, short for CI."""
STARTUP_TIMEOUT_S = 90.0
"""Generous bound for the first points to appear on a loaded 2-core machine."""

sys.path.insert(0, str(FAKE.parent))
import test_sweep_fake as fake  # noqa: E402


def start(out: Path, log: Path) -> subprocess.Popen[bytes]:
    env = {**os.environ, "WHEELRAIL_FAKE_LOG": str(log), "WHEELRAIL_FAKE_DELAY": str(DELAY_S)}
    return subprocess.Popen(
        [sys.executable, str(FAKE), "sweep", "--speeds", SPEEDS, "--workers", "2",
         "--no-cache", "--out", str(out)],
        env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True)


def wait_for_points(proc: subprocess.Popen[bytes], points: Path, n: int) -> None:
    deadline = time.monotonic() + STARTUP_TIMEOUT_S
    while len(list(points.glob("*.json"))) < n:
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() < deadline, "the sweep produced no points in time"
        time.sleep(0.05)


def snapshot(points: Path) -> dict[str, tuple[int, str]]:
    return {p.name: (p.stat().st_mtime_ns, p.read_text()) for p in points.glob("*.json")}


def computed(log: Path) -> list[float]:
    return [float(line.split()[0]) for line in log.read_text().splitlines()]


@pytest.mark.slow
def test_sigkill_then_rerun_gives_the_same_table_without_recomputing(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    out, log = tmp_path / "out", tmp_path / "computed.log"
    proc = start(out, log)
    wait_for_points(proc, out / "points", 4)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    kept = snapshot(out / "points")
    n_log_at_kill = len(computed(log))
    assert 4 <= len(kept) < N_POINTS, "the kill did not land half-way"
    assert not (out / "sweep.csv").exists()

    proc = start(out, log)
    _, stderr = proc.communicate(timeout=120)
    assert proc.returncode == 0, stderr.decode()
    assert f"{len(kept)} already done, {N_POINTS - len(kept)} to compute" in stderr.decode()
    after = snapshot(out / "points")
    assert len(after) == N_POINTS
    assert all(after[name] == kept[name] for name in kept), "finished points were rewritten"
    rerun = computed(log)[n_log_at_kill:]
    assert len(rerun) == N_POINTS - len(kept)  # exactly the missing ones
    kept_speeds = {float(v) for v in parse_values(SPEEDS)} - set(rerun)
    assert len(kept_speeds) == len(kept)

    # the same table as an uninterrupted sweep (in-process, same fake, no delay)
    monkeypatch.setattr(sweep_module, "run_case", fake.fake_run_case)
    monkeypatch.delenv("WHEELRAIL_FAKE_LOG", raising=False)
    with ThreadPoolExecutor(2) as ex:
        run_sweep(load_parameters(), sweep_cases(parse_values(SPEEDS)), out_dir=tmp_path / "ref",
                  executor=ex, progress=False,
                  simulate_options={"wheel_radius": True, "variable_hertz": True})
    assert (out / "sweep.csv").read_text() == (tmp_path / "ref" / "sweep.csv").read_text()


@pytest.mark.slow
def test_ctrl_c_keeps_points_and_says_how_to_resume(tmp_path: Path) -> None:
    out, log = tmp_path / "out", tmp_path / "computed.log"
    proc = start(out, log)
    wait_for_points(proc, out / "points", 2)
    os.killpg(proc.pid, signal.SIGINT)  # what a terminal's Ctrl-C does
    _, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 130, stderr.decode()
    assert "run the same sweep again" in stderr.decode()
    assert "Traceback" not in stderr.decode()
    assert len(list((out / "points").glob("*.json"))) >= 2
