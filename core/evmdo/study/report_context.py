"""What every section of a study report reads: the recorded run, the study, where figures go.

A section builder is a function ``builder(context: ReportContext) -> list[str]`` returning
Markdown blocks (headings, paragraphs, tables, ``![name](file.png)`` figures); an empty list
leaves the section out. The report's sections are the list ``SECTIONS`` of
:mod:`evmdo.study.report_sections`; see there how to add one.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..plotting import DEFAULT_FORMATS
from ..plugins import EvmdoPluginManager
from .config import StudyConfig
from .recorder import Recorder

# The format a Markdown viewer shows, in order of preference; the others are linked.
SHOWN_FORMATS = ("png", "svg")


@dataclass
class ReportContext:
    """One recorded study being reported: its record, its study, the output folder and formats."""

    config: StudyConfig
    recorder: Recorder
    manager: EvmdoPluginManager
    out: Path
    formats: tuple[str, ...] = DEFAULT_FORMATS
    baseline: dict[str, Any] = field(default_factory=dict)
    best: dict[str, Any] | None = None
    total: int = 0
    failed: int = 0
    finished: dict[str, Any] | None = None
    html_blocks: list[str] = field(default_factory=list)  # HTML report.html puts in place of the interactive section's paragraph
    _simulated: tuple[Any, Any, Any] | None = None
    _rows: list[dict[str, Any]] | None = None
    _scores: list[dict[str, Any]] | None = None

    @property
    def rows(self) -> list[dict[str, Any]]:
        """Every recorded evaluation, in order (read on first use: parsing a long run's rows is a fifth of
        a second, which the sections reading them pay beside the forked figures, not before the fork)."""
        if self._rows is None:
            self._rows = self.recorder.rows()
        return self._rows

    @rows.setter
    def rows(self, rows: list[dict[str, Any]]) -> None:
        self._rows = rows

    @property
    def scores(self) -> list[dict[str, Any]]:
        """``score`` and ``feasible`` of every recorded evaluation, in order (the rows' when they are
        parsed already, else read alone: a tenth of the rows' time)."""
        if self._rows is not None:
            return self._rows
        if self._scores is None:
            self._scores = self.recorder.scores()
        return self._scores

    def _simulate(self) -> tuple[Any, Any, Any]:
        if self._simulated is None:
            from .report_run import resimulate

            assert self.best is not None, "only a run with a feasible design has an optimum to simulate"
            self._simulated = resimulate(self.config, self.recorder, self.manager, self.best)
        return self._simulated

    def simulated(self) -> tuple[Any, Any]:
        """Baseline and optimum simulated again with speed traces (once, on first use)."""
        baseline, optimum, _ = self._simulate()
        return baseline, optimum

    def optimum_assembly(self) -> Any:
        """The optimum's vehicle assembly, as the simulator saw it."""
        return self._simulate()[2]

    def figures(self, written: list[Path]) -> list[str]:
        """Markdown for figures written in several formats: each figure once, in the format a Markdown
        viewer shows (the report says once which other formats lie beside it)."""
        by_stem: dict[str, list[Path]] = {}
        for path in written:
            by_stem.setdefault(path.stem, []).append(path)
        blocks = []
        for stem, paths in by_stem.items():
            relative = [path.relative_to(self.out).as_posix() if path.is_relative_to(self.out) else str(path)
                        for path in paths]
            shown = next((r for f in SHOWN_FORMATS for r in relative if r.endswith(f".{f}")), None)
            blocks.append(f"![{stem}]({shown})" if shown else f"[{stem}]({relative[0]})")
        return blocks


def report_formats(formats: tuple[str, ...]) -> tuple[str, ...]:
    """The formats a report writes: those asked for, with PNG added when none of them can be shown
    inline (report.html inlines SVG or PNG; a PDF-only request still gets a page with figures)."""
    return formats if any(f in SHOWN_FORMATS for f in formats) else ("png", *formats)
