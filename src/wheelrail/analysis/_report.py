"""``reproduce``: every figure of the seed paper, with the paper's numbers beside ours.

Two parts (the figure builders are in :mod:`wheelrail.analysis._figures`):

* the **report engine** — :class:`Comparison` (a quoted number, range or
  statement of the paper against the computed value), :class:`FigureResult`
  and :class:`Report`, which writes ``report.md`` and a self-contained
  ``report.html`` (images base64-embedded);
* the **registry** of figure builders (:data:`FIGURES`, filled with
  :func:`figure_builder`) and :func:`reproduce`, which runs them;
"""

from __future__ import annotations

import base64
import html
import math
import time
import traceback
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

import numpy as np

from wheelrail.errors import ParameterError

if TYPE_CHECKING:
    from concurrent.futures import Executor

    from matplotlib.axes import Axes

    from wheelrail.green import GreenCache
    from wheelrail.model import Parameters
    from wheelrail.solve import Simulation

Paper = float | tuple[float | None, float | None] | str | None
"""What the paper says: a number, a range ``(low, high)`` (None: open), a statement, or
None (nothing quoted)."""

Status = Literal["ok", "failed", "unavailable"]


# =========================================================================== report engine


def _fmt(value: float, digits: int = 4) -> str:
    if not math.isfinite(value):
        return str(value)
    return f"{value:.{digits}g}"


@dataclass(frozen=True)
class Comparison:
    """One row of a figure's table: the paper's value, ours, and the difference.

    Attributes
    ----------
    quantity : str
        What is compared.
    paper : float, (low, high), str or None
        The seed paper's number, range (bounds may be None), statement, or None.
    computed : float, str or None
        Our value (None: could not be determined).
    unit : str
        Unit of ``paper`` and ``computed`` when numeric.
    tolerance : float, optional
        Accepted ``|computed − paper|`` (physics.md §10 suggestion) for a number.
    note : str
        How the value was obtained.
    """

    quantity: str
    paper: Paper
    computed: float | str | None
    unit: str = ""
    tolerance: float | None = None
    note: str = ""

    def _num(self) -> float | None:
        c = self.computed
        return float(c) if isinstance(c, int | float) and math.isfinite(c) else None

    @property
    def difference(self) -> float | None:
        """``computed − paper`` (number), distance outside the range (0 inside), else None."""
        c = self._num()
        if c is None:
            return None
        if isinstance(self.paper, int | float):
            return c - float(self.paper)
        if isinstance(self.paper, tuple):
            lo, hi = self.paper
            if lo is not None and c < lo:
                return c - lo
            if hi is not None and c > hi:
                return c - hi
            return 0.0
        return None

    @property
    def agrees(self) -> bool | None:
        """True/False when the paper gives a range, or a number with a tolerance; else None."""
        diff = self.difference
        if diff is None:
            return None
        if isinstance(self.paper, tuple):
            return diff == 0.0
        if self.tolerance is not None:
            return abs(diff) <= self.tolerance
        return None

    def cells(self) -> tuple[str, str, str, str, str]:
        """(quantity, paper, computed, difference, verdict) as text."""
        u = f" {self.unit}" if self.unit else ""
        if self.paper is None:
            paper = "—"
        elif isinstance(self.paper, tuple):
            lo, hi = self.paper
            paper = (f"{_fmt(lo)}–{_fmt(hi)}{u}" if lo is not None and hi is not None
                     else f"> {_fmt(lo)}{u}" if lo is not None
                     else f"< {_fmt(hi)}{u}" if hi is not None else "any")
        elif isinstance(self.paper, str):
            paper = self.paper
        else:
            paper = f"{_fmt(self.paper)}{u}" + (f" ± {_fmt(self.tolerance)}"
                                                 if self.tolerance is not None else "")
        if self.computed is None:
            computed = "not found"
        elif isinstance(self.computed, str):
            computed = self.computed
        else:
            computed = f"{_fmt(float(self.computed))}{u}"
        diff = self.difference
        if diff is None:
            difference = "—"
        elif isinstance(self.paper, tuple):
            difference = "inside" if diff == 0.0 else f"{diff:+.3g}{u} outside"
        else:
            rel = f" ({diff / float(self.paper):+.1%})" if self.paper else ""
            difference = f"{diff:+.3g}{u}{rel}"
        verdict = {True: "✓", False: "✗", None: ""}[self.agrees]
        return self.quantity, paper, computed, difference, verdict


@dataclass
class FigureResult:
    """What one builder produced (or why it did not)."""

    key: str
    title: str
    status: Status
    images: list[Path] = field(default_factory=list)
    data: list[Path] = field(default_factory=list)
    comparisons: list[Comparison] = field(default_factory=list)
    message: str = ""
    wall_time_s: float = 0.0


@dataclass(frozen=True)
class FigureOutput:
    """What a builder returns: images and data files written, and its comparisons."""

    images: list[Path]
    data: list[Path]
    comparisons: list[Comparison]
    message: str = ""


_CSS = """body{font-family:system-ui,sans-serif;max-width:1400px;margin:2em auto;padding:0 1em;
color:#222}h1{font-size:1.6em}h2{margin-top:2em;border-bottom:1px solid #ccc}
.fig{display:flex;gap:1.5em;align-items:flex-start;flex-wrap:wrap}.imgs{flex:1 1 560px}
.imgs img{max-width:100%;display:block;margin-bottom:.5em}.tab{flex:1 1 480px}
table{border-collapse:collapse;font-size:.9em}td,th{border:1px solid #ccc;padding:.3em .5em;
vertical-align:top}th{background:#f3f3f3}.ok{color:#070}.bad{color:#b00}.note{color:#666;
font-size:.85em}.status-failed,.status-unavailable{background:#fee;padding:.5em}"""


@dataclass
class Report:
    """The reproduction report: one :class:`FigureResult` per paper figure group."""

    out_dir: Path
    figures: list[FigureResult]
    quick: bool
    parameters_name: str
    created: str = field(
        default_factory=lambda: datetime.now(UTC).isoformat(timespec="seconds"))

    @property
    def ok(self) -> bool:
        """True if every figure was built."""
        return all(f.status == "ok" for f in self.figures)

    def _rel(self, path: Path) -> str:
        try:
            return path.resolve().relative_to(self.out_dir.resolve()).as_posix()
        except ValueError:
            return str(path)

    def _header(self) -> tuple[str, str]:
        from wheelrail import __version__

        mode = "quick (coarser sweeps)" if self.quick else "full"
        return ("Reproduction of the seed paper's figures",
                f"wheelrail {__version__}, parameters `{self.parameters_name}`, {mode} run, "
                f"{self.created}. Paper values from physics.md §10; ✓/✗ where the paper gives "
                "a range or a number with a tolerance.")

    def markdown(self) -> str:
        """The report as Markdown (images referenced by relative path)."""
        title, sub = self._header()
        lines = [f"# {title}", "", sub, ""]
        lines += ["| figure | status | time [s] |", "|---|---|---|"]
        lines += [f"| {f.key} {f.title} | {f.status} | {f.wall_time_s:.1f} |"
                  for f in self.figures]
        for f in self.figures:
            lines += ["", f"## Fig. {f.key} — {f.title}", ""]
            if f.status != "ok":
                lines += [f"**{f.status}**: {f.message}", ""]
            lines += [f"![Fig. {f.key}]({self._rel(p)})" for p in f.images]
            if f.comparisons:
                lines += ["", "| quantity | paper | computed | difference | | how |",
                          "|---|---|---|---|---|---|"]
                for c in f.comparisons:
                    cells = [x.replace("|", "\\|") for x in (*c.cells(), c.note)]
                    lines.append("| " + " | ".join(cells) + " |")
            if f.data:
                lines += ["", "Data: " + ", ".join(f"[{p.name}]({self._rel(p)})"
                                                    for p in f.data)]
            if f.status == "ok" and f.message:
                lines += ["", f.message]
        return "\n".join(lines) + "\n"

    def html(self) -> str:
        """The report as one self-contained HTML page (images embedded as base64)."""
        title, sub = self._header()
        e = html.escape
        parts = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{e(title)}</title>"
                 f"<style>{_CSS}</style></head><body><h1>{e(title)}</h1><p>{e(sub)}</p>",
                 "<table><tr><th>figure</th><th>status</th><th>time [s]</th></tr>"]
        for f in self.figures:
            parts.append(f"<tr><td><a href='#fig{e(f.key)}'>{e(f.key)} {e(f.title)}</a></td>"
                         f"<td>{e(f.status)}</td><td>{f.wall_time_s:.1f}</td></tr>")
        parts.append("</table>")
        for f in self.figures:
            parts.append(f"<h2 id='fig{e(f.key)}'>Fig. {e(f.key)} — {e(f.title)}</h2>")
            if f.status != "ok":
                parts.append(f"<p class='status-{f.status}'><b>{e(f.status)}</b>: "
                             f"{e(f.message)}</p>")
            parts.append("<div class='fig'><div class='imgs'>")
            for p in f.images:
                if p.is_file():
                    b64 = base64.b64encode(p.read_bytes()).decode()
                    parts.append(f"<img alt='{e(p.name)}' src='data:image/png;base64,{b64}'>")
            parts.append("</div><div class='tab'>")
            if f.comparisons:
                parts.append("<table><tr><th>quantity</th><th>paper</th><th>computed</th>"
                             "<th>difference</th><th></th></tr>")
                for c in f.comparisons:
                    q, pv, cv, dv, verdict = c.cells()
                    cls = {"✓": "ok", "✗": "bad"}.get(verdict, "")
                    note = f"<div class='note'>{e(c.note)}</div>" if c.note else ""
                    parts.append(f"<tr><td>{e(q)}{note}</td><td>{e(pv)}</td><td>{e(cv)}</td>"
                                 f"<td>{e(dv)}</td><td class='{cls}'>{e(verdict)}</td></tr>")
                parts.append("</table>")
            if f.data:
                parts.append("<p class='note'>Data: "
                             + ", ".join(e(self._rel(p)) for p in f.data) + "</p>")
            if f.status == "ok" and f.message:
                parts.append(f"<p class='note'>{e(f.message)}</p>")
            parts.append("</div></div>")
        parts.append("</body></html>")
        return "\n".join(parts) + "\n"

    def write(self) -> tuple[Path, Path]:
        """Write ``report.md`` and ``report.html`` into :attr:`out_dir`; return their paths."""
        from wheelrail.io import write_text

        md, page = self.out_dir / "report.md", self.out_dir / "report.html"
        write_text(md, self.markdown())
        write_text(page, self.html())
        return md, page


# =========================================================================== registry


@dataclass
class BuildContext:
    """What a figure builder gets: inputs, output folder, and shared helpers."""

    params: Parameters
    out_dir: Path
    quick: bool
    executor: Executor | None
    cache: GreenCache | None
    progress: bool
    _simulations: dict[tuple[Any, ...], Simulation] = field(default_factory=dict)

    def simulate(self, speed_m_s: float, corrugation: tuple[float, float] | None = None,
                 **options: Any) -> Simulation:
        """:func:`wheelrail.solve.simulate`, memoised within the run (3.4 and 3.5 share one)."""
        from wheelrail.solve import simulate

        key = (speed_m_s, corrugation, tuple(sorted(options.items())))
        if key not in self._simulations:
            roughness = None
            if corrugation is not None:
                from wheelrail.contact import SineRoughness

                roughness = SineRoughness(*corrugation)
            self._simulations[key] = simulate(self.params, speed_m_s, roughness=roughness,
                                              cache=self.cache, **options)
        return self._simulations[key]

    def save(self, ax: Axes, name: str) -> Path:
        """Save a plot as ``<out_dir>/<name>.png``."""
        from wheelrail.plot import save_figure

        return save_figure(ax, self.out_dir / f"{name}.png")

    def table(self, name: str, columns: dict[str, Any]) -> Path:
        """Write ``<out_dir>/data/<name>.csv`` from equal-length columns."""
        from wheelrail.io import write_csv

        path = self.out_dir / "data" / f"{name}.csv"
        write_csv(path, {k: np.asarray(v, dtype=float) for k, v in columns.items()})
        return path


Builder = Callable[[BuildContext], FigureOutput]
FIGURES: dict[str, tuple[str, Builder]] = {}
"""Registered figure builders: key (``"3.3"``) → (title, builder), in paper order."""


def figure_builder(key: str, title: str) -> Callable[[Builder], Builder]:
    """Register ``builder`` for the paper figure(s) ``key`` (decorator)."""

    def register(builder: Builder) -> Builder:
        FIGURES[key] = (title, builder)
        return builder

    return register


def reproduce(params: Parameters, out_dir: str | Path, quick: bool = False,
              executor: Executor | None = None, *, cache: GreenCache | None = None,
              figures: Sequence[str] | None = None, progress: bool = True) -> Report:
    """Regenerate the seed paper's figures with the paper-vs-computed report.

    Parameters
    ----------
    params : Parameters
        Track and wheel (the seed-paper preset reproduces the paper).
    out_dir : path
        Output folder: ``fig*.png``, ``data/*.csv`` (the data behind each
        figure), ``sweeps/`` (resumable sweep folders), ``report.md`` and
        ``report.html``.
    quick : bool
        Coarser sweeps (speeds every 2 m/s, amplitudes every 10 µm).
    executor : Executor, optional
        Where the sweeps run (default: a local process pool).
    cache : GreenCache, optional
        Green-matrix cache (None: no caching; the CLI passes the default one).
    figures : sequence of str, optional
        Keys of :data:`FIGURES` to build (default: all).
    progress : bool
        Report progress on stderr.

    Returns
    -------
    Report
        Also written to ``report.md`` / ``report.html``. A builder that
        raises is recorded as ``failed`` (``unavailable`` for an ImportError,
        i.e. a library part not installed) and the others still run.
    """
    import sys

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    keys = list(FIGURES) if figures is None else list(figures)
    unknown = [k for k in keys if k not in FIGURES]
    if unknown:
        raise ParameterError(f"unknown figure(s) {', '.join(unknown)}; available: "
                             f"{', '.join(FIGURES)}")
    ctx = BuildContext(params=params, out_dir=out, quick=quick, executor=executor, cache=cache,
                       progress=progress)
    results = []
    for key in keys:
        title, builder = FIGURES[key]
        if progress:
            print(f"reproduce: Fig. {key} {title} ...", file=sys.stderr)
        t0 = time.perf_counter()
        try:
            got = builder(ctx)
            res = FigureResult(key, title, "ok", got.images, got.data, got.comparisons,
                               got.message)
        except ImportError as exc:
            res = FigureResult(key, title, "unavailable", message=f"{exc}")
        except Exception as exc:
            detail = traceback.format_exception_only(exc)[-1].strip()
            res = FigureResult(key, title, "failed", message=detail)
        res.wall_time_s = time.perf_counter() - t0
        if progress:
            print(f"reproduce: Fig. {key}: {res.status} ({res.wall_time_s:.1f} s)"
                  + (f": {res.message}" if res.status != "ok" else ""), file=sys.stderr)
        results.append(res)
    report = Report(out_dir=out, figures=results, quick=quick, parameters_name=params.name)
    report.write()
    return report
