"""The reproduction report engine on synthetic data, and the registry/driver."""

from __future__ import annotations

import base64
import math
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest
import test_sweep_fake as fake

import wheelrail.analysis._report as report_module
import wheelrail.analysis._sweep as sweep_module
from wheelrail.analysis import Comparison, FigureResult, Report, reproduce
from wheelrail.analysis._report import FigureOutput
from wheelrail.errors import ParameterError
from wheelrail.io import load_parameters

PARAMS = load_parameters()


def test_number_with_tolerance() -> None:
    c = Comparison("peak", 73.0, 74.5, "Hz", tolerance=3.0)
    assert c.difference == pytest.approx(1.5) and c.agrees is True
    _, paper, computed, diff, verdict = c.cells()
    assert (paper, computed, verdict) == ("73 Hz ± 3", "74.5 Hz", "✓")
    assert diff.startswith("+1.5 Hz (+2.1%")
    assert Comparison("peak", 73.0, 80.0, "Hz", tolerance=3.0).agrees is False
    assert Comparison("ratio", 1.56, 1.4).agrees is None  # no tolerance: no verdict


def test_ranges_open_and_closed() -> None:
    inside = Comparison("speed", (28.0, 30.0), 28.8, "m/s")
    assert inside.difference == 0.0 and inside.agrees and inside.cells()[3] == "inside"
    below = Comparison("speed", (28.0, 30.0), 27.5, "m/s")
    assert below.difference == pytest.approx(-0.5) and below.agrees is False
    assert "outside" in below.cells()[3]
    assert Comparison("ratio", (1.0, None), 1.2).cells()[1] == "> 1"
    assert Comparison("amp", (None, 70.0), 80.0, "µm").difference == pytest.approx(10.0)


def test_statements_and_missing_values() -> None:
    c = Comparison("wheel/rail", "≪ 1", 0.08)
    assert c.difference is None and c.agrees is None and c.cells()[1:4] == ("≪ 1", "0.08", "—")
    missing = Comparison("1/3 sub-harmonic", 10.0, None, "m/s")
    assert missing.cells()[2] == "not found" and missing.agrees is None
    assert Comparison("x", 1.0, math.nan).difference is None
    assert Comparison("value", None, 5.0, "N").cells()[1] == "—"


def tiny_png(path: Path) -> Path:
    from matplotlib.figure import Figure

    fig = Figure(figsize=(1, 1))
    fig.add_subplot().plot([0, 1], [0, 1])
    fig.savefig(path, format="png", dpi=20)
    return path


def test_markdown_and_self_contained_html(tmp_path: Path) -> None:
    png = tiny_png(tmp_path / "fig3_3.png")
    data = tmp_path / "data" / "fig3_3.csv"
    figs = [
        FigureResult("3.3", "Effective force", "ok", [png], [data],
                     [Comparison("peak | speed", (28.0, 30.0), 28.8, "m/s", note="a|b")],
                     message="37 speeds"),
        FigureResult("3.5", "Wheel radius", "failed", message="ValueError: broken <here>"),
    ]
    rep = Report(out_dir=tmp_path, figures=figs, quick=True, parameters_name="seed-paper")
    md_path, html_path = rep.write()
    md = md_path.read_text()
    assert "![Fig. 3.3](fig3_3.png)" in md  # relative path
    assert "| peak \\| speed | 28–30 m/s | 28.8 m/s | inside | ✓ | a\\|b |" in md
    assert "[fig3_3.csv](data/fig3_3.csv)" in md and "37 speeds" in md
    assert "**failed**: ValueError: broken <here>" in md
    page = html_path.read_text()
    assert base64.b64encode(png.read_bytes()).decode() in page
    assert "src='fig3_3.png'" not in page and "broken &lt;here&gt;" in page
    assert page.count("<img") == 1 and not rep.ok


def test_reproduce_runs_builders_and_records_failures(tmp_path: Path,
                                                       monkeypatch: pytest.MonkeyPatch) -> None:
    def good(ctx: report_module.BuildContext) -> FigureOutput:
        return FigureOutput([tiny_png(ctx.out_dir / "good.png")],
                            [ctx.table("good", {"a": [1.0, 2.0]})],
                            [Comparison("one", 1.0, 1.0, tolerance=0.1)])

    def broken(ctx: report_module.BuildContext) -> FigureOutput:
        raise ValueError("no luck")

    def missing(ctx: report_module.BuildContext) -> FigureOutput:
        raise ImportError("cannot import name 'moving_irregularity'")

    monkeypatch.setattr(report_module, "FIGURES", {"1": ("good", good), "2": ("broken", broken),
                                                   "3": ("missing", missing)})
    rep = reproduce(PARAMS, tmp_path, progress=False)
    assert [f.status for f in rep.figures] == ["ok", "failed", "unavailable"]
    assert rep.figures[1].message == "ValueError: no luck"
    assert (tmp_path / "report.md").is_file() and (tmp_path / "report.html").is_file()
    assert (tmp_path / "data" / "good.csv").read_text().splitlines() == ["a", "1", "2"]
    with pytest.raises(ParameterError, match=r"unknown figure.*9\.9"):
        reproduce(PARAMS, tmp_path, figures=["9.9"], progress=False)


def test_every_paper_figure_has_a_builder() -> None:
    assert list(report_module.FIGURES) == ["2.2", "3.1", "3.2", "3.3", "3.4", "3.5", "3.6",
                                           "3.7"]


def test_fig_3_3_builder_finds_the_resonances_of_a_known_curve(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """With the fake sweep (bumps at 10, 14.5, 29 m/s) the quick 2 m/s grid finds them."""
    monkeypatch.setattr(sweep_module, "run_case", fake.fake_run_case)
    with ThreadPoolExecutor(2) as ex:
        rep = reproduce(PARAMS, tmp_path, quick=True, executor=ex, figures=["3.3"],
                        progress=False)
    (fig,) = rep.figures
    assert fig.status == "ok", fig.message
    found = {c.quantity: c.computed for c in fig.comparisons}
    # identification, not refinement accuracy (tested in test_sweep_core): the maximum found
    # must be within one grid step (2 m/s) of its bump; the bumps are >= 4.5 m/s apart
    peak_tol = 2.0
    assert found["main parametric resonance speed"] == pytest.approx(29.0, abs=peak_tol)
    assert found["1/2 sub-harmonic resonance speed"] == pytest.approx(14.5, abs=peak_tol)
    assert found["1/3 sub-harmonic resonance speed"] == pytest.approx(10.0, abs=peak_tol)
    assert (tmp_path / "fig3_3.png").is_file()
    assert (tmp_path / "sweeps" / "fig3_3" / "sweep.csv").is_file()
