"""``wheelrail params``: print a full parameter file to copy and edit."""

from __future__ import annotations

from typing import Annotated

import typer

from wheelrail.cli._app import TrackOption, app, load_track


@app.command()
def params(
    preset: Annotated[str, typer.Option(help="Built-in parameter set.")] = "seed-paper",
    track: TrackOption = None,
) -> None:
    """Print the full, resolved parameter set as TOML (SI units)."""
    from wheelrail.io import load_parameters, parameters_to_toml

    p = load_track(track) if track is not None else load_parameters(preset=preset)
    typer.echo(parameters_to_toml(p), nl=False)
