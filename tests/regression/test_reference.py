"""Regression against stored outputs (tests/regression/make_reference.py made them)."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

import numpy as np
import pytest

HERE = Path(__file__).parent
REGRESSION_RTOL = 1e-6
"""Same code, same machine class: only BLAS summation order may differ (≪ 1e-6)."""


def _generator():  # type: ignore[no-untyped-def]
    spec = importlib.util.spec_from_file_location("make_reference", HERE / "make_reference.py")
    assert spec and spec.loader
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.mark.slow
def test_results_unchanged(green_cache):
    stored = json.loads((HERE / "data" / "reference.json").read_text())
    now = _generator().compute(cache=green_cache)
    for a, b in zip(now["simulations"], stored["simulations"], strict=True):
        for key in ("mean_force_n", "max_force_n", "min_force_n", "effective_force_n"):
            assert a[key] == pytest.approx(b[key], rel=REGRESSION_RTOL), (a["speed"], key)
        assert a["contact_loss_fraction"] == b["contact_loss_fraction"]
        np.testing.assert_allclose(a["top_harmonics"], b["top_harmonics"], rtol=REGRESSION_RTOL)
    for pos in ("sleeper", "midspan"):
        np.testing.assert_allclose(now["receptance"][pos], stored["receptance"][pos],
                                   rtol=REGRESSION_RTOL, atol=1e-18)
