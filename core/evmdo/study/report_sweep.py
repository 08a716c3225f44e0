"""Report of a sweep: one study per fixed design, ranked, with each member's own report (written on every core)."""

from __future__ import annotations

import functools
import json
import os
from collections.abc import Sequence
from pathlib import Path

from ..contracts import EVENTS
from ..errors import RunError, shorten
from ..io import read_text
from ..plotting import DEFAULT_FORMATS
from ..plugins import EvmdoPluginManager
from .markdown import fmt as _fmt, table as _table
from .parallel import Failure, IsolatedPool
from .recorder import Recorder
from .report_html import write_html
from .report_run import prepare_report, write_run_report
from .report_status import writable_output


def read_sweep(run_dir: Path) -> list[str]:
    """The member labels of a sweep (each member's run is ``run_dir/label``)."""
    path = run_dir / "sweep.json"
    try:
        sweep = json.loads(read_text(path, "JSON"))
    except ValueError as error:
        raise RunError(f"{path}: not a sweep record ({shorten(error)})") from None
    labels = sweep.get("labels") if isinstance(sweep, dict) else None
    if not isinstance(labels, list) or not all(isinstance(label, str) and label and "/" not in label
                                               for label in labels):
        raise RunError(f"{path}: not a sweep record (expected a list of member labels under 'labels')")
    return labels


def _member_reports(jobs: list[tuple[Path, Path | None]], manager: EvmdoPluginManager, formats: Sequence[str]) -> None:
    """Each member's report (run directory, output), on every core: one forked process per core, each writing
    member reports one after the other (it pays matplotlib's imports and the simulator's trace kernel once)
    and each report whole in its process (every core is busy already: a report's own figure child would
    only add its start-up and copied pages, about a fifth of a member report's CPU).

    A member whose report fails in its process is written again here, so its error surfaces as it would
    without the processes."""
    def report(job: tuple[Path, Path | None], fork: bool = True) -> Path:
        return write_run_report(job[0], manager, job[1], formats, fork=fork)

    processes = min(len(jobs), os.cpu_count() or 1)
    if processes < 2:
        for job in jobs:
            report(job)
        return
    prepare_report()  # matplotlib, plotly and the fonts loaded once, before the fork
    pool = IsolatedPool(functools.partial(report, fork=False), processes, max_chunk=1)
    try:
        written = pool.map(jobs)
    finally:
        pool.close()
    for job, result in zip(jobs, written):
        if isinstance(result, Failure):
            report(job)


def write_sweep_report(run_dir: Path, manager: EvmdoPluginManager, output: Path | None = None, top: int = 10,
                       formats: Sequence[str] = DEFAULT_FORMATS) -> Path:
    """Write the sweep's ``report.md`` and ``report.html`` (and every member's) into ``output`` (default:
    ``run_dir``); returns the Markdown file's path."""
    labels = read_sweep(run_dir)
    out = writable_output(run_dir, output)
    members = []
    for label in labels:
        member_dir = run_dir / label
        if not Recorder.exists(member_dir):
            continue
        recorder = Recorder(member_dir, read_only=True)
        best, fixed = recorder.meta("best"), recorder.meta("fixed")
        recorder.close()
        if best is not None:
            members.append((label, member_dir, best, fixed))
    _member_reports([(d, out / label if output is not None else None) for label, d, _, _ in members], manager, formats)
    members.sort(key=lambda m: -m[2]["total_score"])
    events = [e for e in EVENTS if members and e in members[0][2]["events"]]
    score_rows = [[label] + [best["events"][e]["score"] for e in events] + [best["total_score"]]
                  for label, _, best, _ in members[:top]]
    variable_names = list(members[0][2]["variables"]) if members else []
    variable_rows = [[label] + [best["variables"][v] for v in variable_names] for label, _, best, _ in members[:top]]
    design_rows = [[label, ", ".join(f"{k}={_fmt(v)}" for k, v in next(iter(fixed.values())).items())]
                   for label, _, _, fixed in members[:top]]
    parts = [f"# Sweep `{run_dir.name}`: {len(members)} member studies", "## Top designs by total score",
             _table(["design"] + events + ["total"], score_rows),
             "## Their optimal variables", _table(["design"] + variable_names, variable_rows),
             "## The swept designs", _table(["design", "fixed design"], design_rows),
             "Each member's own report: " + ", ".join(f"[{label}]({Path(d).name}/report.md)" for label, d, _, _ in members)]
    path = out / "report.md"
    path.write_text("\n\n".join(parts) + "\n")
    write_html(path, title=f"evmdo sweep {run_dir.name}")
    return path
