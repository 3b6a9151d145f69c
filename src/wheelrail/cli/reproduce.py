"""``wheelrail reproduce``: every figure of the seed paper, with report.md and report.html.

A thin layer over :func:`wheelrail.analysis.reproduce`. The sweeps inside are
resumable: an interrupted run started again reuses the finished points.
"""

from __future__ import annotations

import sys
from contextlib import ExitStack
from pathlib import Path
from typing import Annotated

import typer

from wheelrail.cli._app import (
    CacheDirOption,
    NoCacheOption,
    QuietOption,
    TrackOption,
    app,
    load_track,
    make_cache,
)
from wheelrail.errors import ParameterError


@app.command()
def reproduce(
    out: Annotated[Path, typer.Option(
        "--out", help="Output directory (created if missing).")] = Path("wheelrail-reproduce"),
    quick: Annotated[bool, typer.Option(
        "--quick", help="Coarser sweeps (speeds every 2 m/s, amplitudes every 10 µm).")
    ] = False,
    track: TrackOption = None,
    figures: Annotated[str | None, typer.Option(
        "--figures", help="Comma list of figures to build (default all): "
        "2.2,3.1,3.2,3.3,3.4,3.5,3.6,3.7.")] = None,
    workers: Annotated[int | None, typer.Option(
        "--workers", help="Local worker processes for the sweeps (default: all cores).")
    ] = None,
    scheduler: Annotated[str | None, typer.Option(
        "--scheduler", help="Run the sweeps on the Dask cluster at this address.")] = None,
    cache_dir: CacheDirOption = None,
    no_cache: NoCacheOption = False,
    quiet: QuietOption = False,
) -> None:
    """Regenerate the paper's figures (PNG + data) and report.md / report.html.

    Exit status 1 if any figure could not be built (the report says why).
    """
    from wheelrail.analysis import SweepInterrupted
    from wheelrail.analysis import reproduce as run
    from wheelrail.analysis._sweep import process_pool
    from wheelrail.cli.sweep import scheduler_executor

    if workers is not None and scheduler is not None:
        raise ParameterError("--workers is for the local pool; with --scheduler the cluster's "
                             "workers are used")
    cache = make_cache(cache_dir, no_cache)
    params = load_track(track)
    keys = None if figures is None else [k.strip() for k in figures.split(",") if k.strip()]
    try:
        with ExitStack() as stack:
            if scheduler is not None:
                executor = stack.enter_context(scheduler_executor(scheduler))
            else:  # one pool for all the sweeps of the run
                executor = stack.enter_context(process_pool(workers))
            report = run(params, out, quick=quick, executor=executor,
                         cache=cache, figures=keys,
                         progress=not quiet)
    except SweepInterrupted as exc:
        print(f"wheelrail: {exc}", file=sys.stderr)
        raise typer.Exit(130) from None
    for f in report.figures:
        verdicts = [c.agrees for c in f.comparisons]
        tally = (f"{verdicts.count(True)} ✓ {verdicts.count(False)} ✗"
                 if any(v is not None for v in verdicts) else "")
        typer.echo(f"Fig. {f.key:4} {f.status:11} {f.wall_time_s:6.1f} s  {tally}"
                   + (f"  {f.message}" if f.status != "ok" else ""))
    typer.echo(f"wrote {out / 'report.md'} and {out / 'report.html'}")
    if not report.ok:
        raise typer.Exit(1)
