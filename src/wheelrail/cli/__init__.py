"""Command-line interface: ``wheelrail <command>``; see ``wheelrail --help``."""

from __future__ import annotations

import sys

from wheelrail.cli import geometry, params, receptance, reproduce, simulate, sweep  # noqa: F401
from wheelrail.cli._app import app
from wheelrail.errors import WheelrailError


def main() -> None:
    """Console entry point: run the app; a :class:`WheelrailError` is one line, exit 2."""
    try:
        app()
    except WheelrailError as exc:
        print(f"wheelrail: error: {exc}", file=sys.stderr)
        sys.exit(2)


__all__ = ["app", "main"]
