"""The sections of a study report, in order: ``SECTIONS``, a list of section builders.

A builder is ``builder(context: ReportContext) -> list[str]`` (Markdown blocks; ``[]`` leaves the
section out). To add a section, write a builder in your own module and either put it into
``SECTIONS`` below, where it belongs in the reading order, or, from code that runs before the
report (a plugin, a script), call :func:`add_section`. ``report.md`` and ``report.html`` are
both made from the builders' Markdown, so a section added here is in both; a figure is a file
the builder writes into ``context.out`` (``evmdo.plotting.save_figure`` with
``context.formats``) and links with ``context.figures(paths)``.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from ..plotting import PlotJob
from ..subsystem import LapSimulator
from . import figures
from .margins import baseline_outputs, margin_section
from .markdown import table as _table
from .pareto import front_section
from .reference import comparison_section
from .report_context import ReportContext
from .report_interactive import interactive_section
from .report_parallel import SharedSection
from .report_provenance import provenance_section
from .report_results import (
    active_bounds,
    active_constraints,
    coupling_section,
    events_rows,
    lap_rows,
    subsystem_lines,
)
from .report_status import failed_designs
from .setup_sheet import setup_sheet_section

SectionBuilder = Callable[[ReportContext], list[str]]


def convergence_section(context: ReportContext) -> list[str]:
    if context.config.pareto:  # a front has no single best-so-far (its section shows every evaluation)
        return []
    events = context.baseline.get("events", {})
    baseline_objective = (sum(weight * events[e]["score"] for e, weight in context.config.objective.items())
                          if all(e in events for e in context.config.objective) else None)
    written = figures.convergence(context.scores, context.out, context.formats, title=f"Convergence: {context.config.name}",
                                  baseline_objective=baseline_objective)
    return ["## Convergence", *context.figures(written)] + ([] if context.best else ["No feasible design was found."])


def scores_section(context: ReportContext) -> list[str]:
    if context.best is None:
        return []
    written = figures.score_bars(context.baseline, context.best, context.out, context.formats)
    return ["## Scores, baseline against optimum",
            _table(["event", "baseline", "optimum", "change"], events_rows(context.baseline, context.best)),
            *context.figures(written)]


def variables_section(context: ReportContext) -> list[str]:
    if context.best is None:
        return []
    config, baseline = context.config, context.baseline
    bounds = {v.name: (v.lower, v.upper) for v in config.variables}
    return ["## Optimal variables",
            _table(["variable", "baseline", "optimum", "lower", "upper"],
                   [[k + (" (fixed)" if k in config.fix else ""), baseline["variables"][k], v, *bounds[k]]
                    for k, v in context.best["variables"].items()])]


def subsystems_section(context: ReportContext) -> list[str]:
    if context.best is None:
        return []
    return ["## Subsystem designs", *subsystem_lines(context.best), *coupling_section(context.config, context.best)]


def margins_section(context: ReportContext) -> list[str]:
    if context.best is None:
        return []
    config, recorder = context.config, context.recorder
    margins, breached = margin_section(
        config, context.manager, baseline_outputs(config, Path(recorder.meta("baseline_path")), context.manager),
        {role: d["outputs"] for role, d in context.best["subsystems"].items()})
    return [f"## Margins, baseline against optimum ({breached} out of margin at the optimum)", margins]


def laps_section(context: ReportContext) -> list[str]:
    if context.best is None:
        return []
    return ["## Lap outputs and energy",
            _table(["event", "quantity", "baseline", "optimum"], lap_rows(context.baseline, context.best))]


def speed_section(context: ReportContext) -> list[str]:
    if context.best is None:
        return []
    baseline, optimum = context.simulated()
    return ["## Speed differences", *context.figures(figures.speed_differences(baseline, optimum, context.out,
                                                                                context.formats))]


def _optimum_figure_jobs(context: ReportContext) -> list[PlotJob] | None:
    """The lap simulator's figures of the optimum as jobs: its own list (``plot_jobs``, same arguments as
    ``write_plots``) when it has one, else one job, ``write_plots``; None when it draws none."""
    if context.best is None:
        return None
    simulator = context.manager.simulator(context.config.simulator)
    _, optimum = context.simulated()
    directory, assembly = context.out / "optimum", context.optimum_assembly()
    plot_jobs = getattr(simulator, "plot_jobs", None)
    if callable(plot_jobs):
        return list(plot_jobs(assembly, optimum, directory, formats=context.formats))
    if type(simulator).write_plots is LapSimulator.write_plots:
        return None

    def write_plots() -> list[Path]:
        try:
            return list(simulator.write_plots(assembly, optimum, directory, formats=context.formats))
        except NotImplementedError:
            return []
    return [PlotJob(1.0, write_plots)]


def _optimum_figure_blocks(context: ReportContext, written: list[Path]) -> list[str]:
    if not written:  # a simulator that drew nothing
        return []
    simulator = context.manager.simulator(context.config.simulator)
    return [f"## The optimum on track ({simulator.name})", *context.figures(written)]


#: The lap simulator's own figures of the optimum (speed and track map, g-g, energy and charge); a
#: report with a figure child draws them in both processes (:mod:`evmdo.study.report_parallel`)
optimum_figures_section = SharedSection(_optimum_figure_jobs, _optimum_figure_blocks, "optimum_figures_section")


def active_section(context: ReportContext) -> list[str]:
    if context.best is None:
        return []
    return ["## Active bounds and constraints at the optimum",
            "\n".join(f"- {line}" for line in active_bounds(context.config, context.best["variables"]))
            or "No variable is on a bound.",
            "\n".join(f"- {line}" for line in active_constraints(context.best["subsystems"]))
            or "No subsystem constraint is active."]


def reference_section(context: ReportContext) -> list[str]:
    if context.best is None or not context.config.reference:
        return []
    return comparison_section(context.config.reference, context.baseline, context.best)


def failed_section(context: ReportContext) -> list[str]:
    return failed_designs(context.recorder.failures())


SECTIONS: list[SectionBuilder] = [
    front_section, convergence_section, scores_section, variables_section, setup_sheet_section, subsystems_section,
    margins_section, laps_section, speed_section, optimum_figures_section, interactive_section, active_section,
    reference_section, provenance_section, failed_section,
]


def add_section(builder: SectionBuilder, *, after: SectionBuilder | None = None) -> None:
    """Add ``builder`` to every study report from now on: after ``after`` (default: before the failed
    designs, which close the report). Adding the same builder twice keeps one."""
    if builder in SECTIONS:
        return
    anchor = SECTIONS.index(after) + 1 if after is not None else SECTIONS.index(failed_section)
    SECTIONS.insert(anchor, builder)


__all__ = ["SECTIONS", "ReportContext", "SectionBuilder", "add_section"]
