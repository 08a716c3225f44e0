"""The report of one recorded study: ``report.md`` (Markdown tables and figures), ``report.html``
(the same, one self-contained file) and ``report.json``. Its sections are
:data:`evmdo.study.report_sections.SECTIONS`."""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from ..errors import RunError
from ..io import validation_message
from ..lifeline import frozen_heap
from ..plotting import DEFAULT_FORMATS, warm_up
from ..plugins import EvmdoPluginManager
from .config import StudyConfig
from .outcome import final_best
from .pareto import pareto_front
from .problem import VehicleAnalysis, baseline_assembly, build_problem
from .recorder import Recorder
from .report_context import SHOWN_FORMATS, ReportContext, report_formats
from .report_html import write_html
from .report_interactive import prepare_interactive
from .report_parallel import build_sections
from .report_sections import SECTIONS, optimum_figures_section
from .report_status import run_status, writable_output


def resimulate(config: StudyConfig, recorder: Recorder, manager: EvmdoPluginManager, best: dict):
    """Baseline and optimum simulated again with speed traces, for the figures, and the optimum's assembly."""
    simulator = manager.simulator(config.simulator)
    baseline_path = Path(recorder.meta("baseline_path"))
    baseline = simulator.simulate(baseline_assembly(config, baseline_path, manager), None, traces=True)
    coordinator = build_problem(config, manager, recorder.meta("fixed") or None, recorder.meta("coupling_start"))
    evaluation = coordinator.evaluate(best["variables"])
    analysis = coordinator.analysis
    assert isinstance(analysis, VehicleAnalysis), "a study's coordinator analyses vehicles"
    return baseline, analysis.resimulate(evaluation, traces=True), analysis.optimum_assembly(evaluation)


def _competition_line(record: dict | None) -> str:
    """Which competition the run was scored at, with its course files' SHA-256 (short)."""
    if not record:
        return ""
    files = record.get("track_files", {})
    courses = "; ".join(f"{event} `{Path(item['path']).name}` (sha256 {item['sha256'][:12]})" for event, item in files.items())
    return (f"Competition: {record['name']}, {record['endurance_laps']} endurance laps "
            f"({record['endurance_standing_laps']} standing); courses: {courses or 'as shipped'}.")


def recorded_study(recorder: Recorder) -> StudyConfig:
    """The study a run recorded, validated by this evmdo (a RunError naming the run where it cannot be read)."""
    try:
        return StudyConfig.model_validate(recorder.meta("config"))
    except ValidationError as error:
        raise RunError(f"{recorder.path}: the recorded study is not readable by this evmdo "
                       f"({validation_message(error)})") from None


def _best_so_far(config: StudyConfig, recorder: Recorder, manager: EvmdoPluginManager) -> dict[str, Any] | None:
    """The best feasible recorded design of a run that did not finish (killed, interrupted)."""
    if config.pareto:  # the knee of the front recorded so far
        pareto = pareto_front(config, recorder.rows())
        knee = None if pareto["knee"] is None else pareto["front"][pareto["knee"]]["evaluation_id"]
        row = None if knee is None else recorder.rows(f"WHERE id = {int(knee)}")[0]
    else:
        row = recorder.best()
    if row is None:
        return None
    coordinator = build_problem(config, manager, recorder.meta("fixed") or None, recorder.meta("coupling_start"))
    return final_best(config, coordinator, row, manager)


def write_run_report(run_dir: Path, manager: EvmdoPluginManager, output: Path | None = None,
                     formats: Sequence[str] = DEFAULT_FORMATS, *, fork: bool = True) -> Path:
    """Write one recorded study's ``report.md``, ``report.html`` and figures (in ``formats``) into
    ``output`` (default: ``run_dir``, which is only read); returns the Markdown file's path.

    ``fork=False`` builds every section in this process, for a caller that already keeps every core
    busy with reports (a sweep's member reports): a forked child there adds its start-up and
    copied pages to each report without making the whole any sooner."""
    run_dir = Path(run_dir)
    recorder = Recorder(run_dir, read_only=True)
    try:
        with frozen_heap():
            return _write(recorder, manager, writable_output(run_dir, output), report_formats(tuple(formats)), fork)
    finally:
        recorder.close()


def _context(recorder: Recorder, manager: EvmdoPluginManager, out: Path, formats: tuple[str, ...]) -> ReportContext:
    config = recorded_study(recorder)
    best, finished = recorder.meta("best"), recorder.meta("finished")
    if best is None and not (finished or {}).get("complete"):
        best = _best_so_far(config, recorder, manager)
    total, failed = recorder.counts()
    return ReportContext(config=config, recorder=recorder, manager=manager, out=out, formats=formats,
                         baseline=recorder.meta("baseline"), best=best, total=total,
                         failed=failed, finished=finished)


def _formats_line(formats: tuple[str, ...]) -> str:
    shown = next(f for f in SHOWN_FORMATS if f in formats)
    others = [f for f in formats if f != shown]
    return f"Every figure is also written beside this file as {', '.join(others)}." if others else ""


def _write(recorder: Recorder, manager: EvmdoPluginManager, out: Path, formats: tuple[str, ...], fork: bool) -> Path:
    context = _context(recorder, manager, out, formats)
    config = context.config
    objective = (", ".join(f"{o.sense} {o.name}" for o in config.objectives) + " (Pareto front; the optimum below is "
                 "its knee)" if config.objectives else ", ".join(f"{w:g} x {e}" for e, w in config.objective.items()))
    parts = [f"# Study `{config.name}`", config.description,
             run_status(context.finished, context.total, context.failed) + " Objective: " + objective + ".",
             _competition_line(recorder.meta("competition")), _formats_line(formats)]
    for blocks in build_sections(context, SECTIONS, in_child=[optimum_figures_section] if fork else []):
        parts += blocks
    path = out / "report.md"
    path.write_text("\n\n".join(p for p in parts if p) + "\n")
    write_html(path, title=f"evmdo study {config.name}", interactive=context.html_blocks)
    (out / "report.json").write_text(json.dumps({"baseline": context.baseline, "best": context.best,
                                                 "failed": recorder.failures()}, indent=1, default=str))
    return path


def prepare_report() -> None:
    """Load now what a process's first report would load on its way: plotly and its template (for
    report.html's interactive figures), matplotlib's Agg renderer and the fonts (a small figure
    drawn into memory). ``evmdo study --report``'s report process calls it while the study runs, and a
    sweep before it forks its member reports' processes, so that no report pays them on its way."""
    prepare_interactive()
    warm_up()
