"""Importing the library stays light (STYLE.md habit 1)."""

from __future__ import annotations

import subprocess
import sys

HEAVY = ("matplotlib", "typer", "dask", "distributed", "numba")


def test_import_wheelrail_is_light():
    code = ("import sys, wheelrail, wheelrail.track, wheelrail.green, wheelrail.solve, "
            "wheelrail.contact, wheelrail.io; "
            f"print([m for m in {HEAVY!r} if m in sys.modules])")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout.strip()
    assert out == "[]"
