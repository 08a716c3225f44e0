"""`evmdo report` of a recorded run: its sections, and report.html with every table and figure of report.md,
self-contained; figures in every format asked for."""

from pathlib import Path

import pytest

from evmdo.errors import InputError
from evmdo.plotting import parse_formats
from evmdo.study import report_sections
from evmdo.study.report_html import markdown_to_html
from evmdo_test_support.report_pages import markdown_census, page_census, toy_report


@pytest.fixture(scope="module")
def report(tmp_path_factory) -> Path:
    """The toy study (budget 40) and its report in every format, for the tests that read them."""
    return toy_report(tmp_path_factory.mktemp("run"), formats=("png", "svg", "pdf"), budget=40)


def test_report_of_a_run(report):
    text = report.read_text()
    for heading in ("Scores, baseline against optimum", "Optimal variables", "Subsystem designs",
                    "Lap outputs and energy", "Speed differences", "Active bounds"):
        assert heading in text
    assert "## Against" not in text  # the study names no reference: the core knows no published results
    assert "`power_W`" in text and "lower bound" in text  # the efficiency gain drives power to its bound
    margins = text.split("## Margins")[1].split("##")[0]
    assert "(1 out of margin at the optimum)" in margins
    row = next(line for line in margins.splitlines() if "`ratio_headroom`" in line)
    assert row.count("OUT OF MARGIN") == 1 and "| 5 |" in row  # baseline keeps it, the optimum does not
    for figure in ("convergence.png", "scores.png", "speed_difference_acceleration.png"):
        assert (report.parent / figure).stat().st_size > 1000


def test_the_page_holds_every_table_and_figure_of_the_markdown(report):
    tables, figures = markdown_census(report.read_text())
    census = page_census(report.with_suffix(".html").read_text())
    assert tables >= 5 and len(figures) >= 3  # scores, variables, margins, laps, provenance; convergence, scores, speed
    assert census.tables == tables
    assert census.figures == figures
    assert all(source.startswith("data:image/svg+xml;base64,") for source in census.image_sources)  # SVG preferred


def test_the_page_fetches_nothing(report):
    page = report.with_suffix(".html").read_text()
    census = page_census(page)
    assert census.outside == []
    assert len(census.image_sources) == len(census.figures)
    assert "<script src" not in page


def test_interactive_figures_are_inlined(report):
    pytest.importorskip("plotly", reason="plotly (a dependency of evmdo) is not installed: re-run scripts/install.sh")
    page = report.with_suffix(".html").read_text()
    assert page.count('class="interactive"') >= 2 and "Plotly.newPlot" in page  # plotly.js inlined above them
    assert "Zoomable versions" in report.read_text() and "Zoomable versions" not in page  # replaced by the figures


def test_every_figure_is_written_in_every_format(report):
    _, figures = markdown_census(report.read_text())
    for name in figures:
        for suffix in (".png", ".svg", ".pdf"):
            path = report.parent / f"{name}{suffix}"
            assert path.stat().st_size > 1000, path
    assert "also written beside this file as svg, pdf" in report.read_text()


def test_a_pdf_only_report_still_shows_its_figures(tmp_path):
    report = toy_report(tmp_path, formats=("pdf",), budget=8)
    census = page_census(report.with_suffix(".html").read_text())
    assert census.figures and all(source.startswith("data:image/png;base64,") for source in census.image_sources)
    assert (tmp_path / "convergence.pdf").is_file()


def test_a_section_builder_plugs_into_both_files(tmp_path):
    def setup_sheet(context):
        return ["## Setup sheet", "| event | camber |\n|---|---|\n| skidpad | -2.5 |"]

    report_sections.add_section(setup_sheet, after=report_sections.scores_section)
    try:
        report = toy_report(tmp_path, budget=8)
    finally:
        report_sections.SECTIONS.remove(setup_sheet)
    text = report.read_text()
    assert text.index("## Scores") < text.index("## Setup sheet") < text.index("## Optimal variables")
    assert "<td>skidpad</td>" in report.with_suffix(".html").read_text()


def test_a_missing_figure_is_said_on_the_page(tmp_path):
    page = markdown_to_html("# T\n\n![lost](lost.png)\n", tmp_path, "t")
    assert 'class="figure missing"' in page and "figure not written" in page


@pytest.mark.parametrize("raw, expected", [(None, ("png",)), ("svg", ("svg",)), (" PNG, pdf,png ", ("png", "pdf"))])
def test_formats_are_parsed(raw, expected):
    assert parse_formats(raw) == expected


def test_an_unknown_format_is_an_input_error():
    with pytest.raises(InputError, match=r"--format.*'jpeg' in 'png,jpeg'"):
        parse_formats("png,jpeg")


def test_a_run_modules_provenance_is_shown_as_tables(tmp_path, monkeypatch):
    """The record of ``evmdo.runs.provenance`` (its documented format) as summary, versions, files, sessions."""
    import sys
    import types

    record = {"format": "evmdo-provenance/1", "started_utc": "2026-12-16T09:00:00Z", "command": "evmdo study s.yaml",
              "overrides": {"set": ["budget=8"]}, "seed": 3, "budget": 8,
              "versions": {"python": "3.11.7", "distributions": {"evmdo": "0.2.0"}, "libraries": {"numpy": "2.4.6"}},
              "plugins": {"subsystems.gear": "0.1.0"},
              "inputs": [{"kind": "study", "key": "study_file", "path": "/x/s.yaml", "sha256": "ab" * 32, "bytes": 120}],
              "data_files": [{"kind": "shipped", "key": "lapsim:tire", "path": "/p/tire.yaml", "sha256": "cd" * 32,
                              "bytes": 900}],
              "machine": {"cores": 2}, "sessions": [{"started_utc": "a", "ended_utc": None, "overrides": {}}],
              "times": {"wall_s": 12.5, "cpu_s": 20.25, "sessions": 1, "note": "n"}}
    module = types.ModuleType("evmdo.runs")
    module.provenance = lambda run_dir: record  # type: ignore[attr-defined]
    monkeypatch.setitem(sys.modules, "evmdo.runs", module)
    text = toy_report(tmp_path, budget=8).read_text()
    section = text[text.index("## Provenance"):]
    assert "| command | evmdo study s.yaml |" in section and "| cpu_s | 20.25 |" in section
    assert "| machine | cores=2 |" in section
    assert "| numpy | libraries | 2.4.6 |" in section and "| subsystems.gear | plugin in use | 0.1.0 |" in section
    assert "| shipped | `lapsim:tire` | tire.yaml | cdcdcdcdcdcdcdcd | 900 |" in section
    assert "| a | killed |" in section


def test_an_unreadable_provenance_falls_back_to_the_runs_record(tmp_path, monkeypatch):
    import sys
    import types

    def unreadable(run_dir):
        raise RuntimeError("no such run")

    module = types.ModuleType("evmdo.runs")
    module.provenance = unreadable  # type: ignore[attr-defined]
    monkeypatch.setitem(sys.modules, "evmdo.runs", module)
    with pytest.warns(UserWarning, match="no such run"):
        text = toy_report(tmp_path, budget=8).read_text()
    assert "| seed | 1 |" in text[text.index("## Provenance"):]
