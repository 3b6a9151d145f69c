"""The Typer application and the options every command shares.

Each command lives in its own module (``cli/<command>.py``), is a thin layer
over a documented library function, and imports heavy modules inside its body
so that ``wheelrail --help`` stays fast.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from wheelrail.model import Parameters

app = typer.Typer(
    name="wheelrail",
    help="Vertical dynamics of a railway wheel on a discretely supported rail (SI units).",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,  # keep unit brackets such as [m/s] in help texts
)


@app.callback()
def _root() -> None:
    """Vertical dynamics of a railway wheel on a discretely supported rail (SI units)."""

TrackOption = Annotated[
    Path | None,
    typer.Option("--track", help="Parameter file (TOML, units allowed); default: the seed-paper "
                 "preset. `wheelrail params` prints one to copy and edit."),
]
OutOption = Annotated[Path, typer.Option("--out", help="Output directory (created if missing).")]


def load_track(track: Path | None) -> Parameters:
    """Parameters from ``--track FILE`` or the built-in seed-paper preset."""
    from wheelrail.io import load_parameters

    return load_parameters(track)
