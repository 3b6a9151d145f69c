"""``wheelrail reproduce --quick`` end to end, as CI runs it (issue 5: ≤ 3 min here)."""

from __future__ import annotations

import re
import subprocess
import sys
import time

import pytest

pytestmark = pytest.mark.slow

QUICK_BUDGET_S = 180.0
"""Issue 5: the quick reproduction finishes in at most 3 minutes on this 2-core machine."""


def test_reproduce_quick(tmp_path):
    out = tmp_path / "rep"
    t = time.perf_counter()
    proc = subprocess.run(
        [sys.executable, "-m", "wheelrail", "reproduce", "--quick", "--quiet", "--out", str(out),
         "--cache-dir", str(tmp_path / "cache")], capture_output=True, text=True)
    elapsed = time.perf_counter() - t
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert elapsed < QUICK_BUDGET_S
    md = (out / "report.md").read_text()
    html = (out / "report.html").read_text()
    for fig in ("2.2", "3.1", "3.2", "3.3", "3.4", "3.5", "3.6", "3.7"):
        assert f"Fig. {fig}" in md
    for image in re.findall(r"!\[[^\]]*\]\(([^)]+\.png)\)", md):
        assert (out / image).is_file(), image
    assert "data:image/png;base64," in html
    # The main parametric resonance of Fig. 3.3 (T1) is found even on the coarse grid.
    row = next(line for line in md.splitlines() if "main parametric resonance speed" in line)
    assert "✓" in row
