"""The Typer application and the options every command shares.

Each command lives in its own module (``cli/<command>.py``), is a thin layer
over a documented library function, and imports heavy modules inside its body
so that ``wheelrail --help`` stays fast.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from wheelrail.model import Parameters

if TYPE_CHECKING:
    from wheelrail.green import GreenCache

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

CacheDirOption = Annotated[
    Path | None, typer.Option("--cache-dir", help="Green-matrix cache folder (default: the "
                              "platform's user cache folder).")]
NoCacheOption = Annotated[bool, typer.Option("--no-cache", help="Neither read nor write the "
                                             "Green-matrix cache.")]
NoStaticCorrectionOption = Annotated[bool, typer.Option(
    "--no-static-correction", help="The seed paper's plain truncated Green functions "
    "(no quasi-static compliance above fmax).")]
QuietOption = Annotated[bool, typer.Option("--quiet", help="No progress output.")]


def make_cache(cache_dir: Path | None, no_cache: bool) -> GreenCache | None:
    """The Green-matrix cache the options describe (None with --no-cache)."""
    from wheelrail.errors import ParameterError
    from wheelrail.green import GreenCache

    if no_cache and cache_dir is not None:
        raise ParameterError("--cache-dir and --no-cache exclude each other")
    return None if no_cache else GreenCache(cache_dir)
