"""The ``evmdo study`` and ``evmdo report`` commands."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .. import timeline
from ..cli.format import change, quantity
from ..cli.report_ahead import ReportAhead
from ..cli.util import sourced, table
from ..competition import track_overrides
from ..errors import InputError
from ..plotting import parse_formats
from ..plugins import EvmdoPluginManager
from ..runs.layout import LATEST, latest_run, new_run_dir, resolve_run, study_root
from .config import load_study
from .runner import run_study
from .setup_sheet import setup_sheet_text


def render_outcome(result: dict) -> str:
    baseline, best = result["baseline"], result["best"]
    rows = []
    for event in ("acceleration", "skidpad", "autocross", "endurance", "efficiency"):
        base = baseline["events"].get(event, {}).get("score")
        opt = best["events"].get(event, {}).get("score") if best else None
        rows.append([event, f"{base:.2f}" if base is not None else "-", f"{opt:.2f}" if opt is not None else "-",
                     change(opt - base) if None not in (base, opt) else ""])
    total_best = best["total_score"] if best else None
    rows.append(["total", f"{baseline['total_score']:.2f}", f"{total_best:.2f}" if best else "-",
                 change(total_best - baseline['total_score']) if best else ""])
    recorded = " (recorded; nothing was run now)" if result.get("already_finished") else ""
    lines = [f"study {result['study']}: {result['evaluations']} evaluations "
             f"({result['failed_evaluations']} failed, {result['replayed_evaluations']} replayed) "
             f"in {result['wall_s']:.1f} s{recorded} -> {result['run_dir']}",
             table(rows, ["event", "baseline", "optimum", "change"])]
    if result.get("pareto") is not None:
        lines += _front_lines(result)
    if best:
        label = "knee variables: " if result.get("pareto") is not None else "optimal variables: "
        lines.append(label + ", ".join(f"{k}={quantity(k, v)}" for k, v in best["variables"].items()))
    lines += setup_sheet_text(best)
    if result.get("report"):
        lines.append(f"report written to {result['report']} and {result['report_html']}")
    return "\n".join(lines)


def _number(value) -> str:
    return f"{value:.4g}" if isinstance(value, float) else str(value)


def _front_lines(result: dict) -> list[str]:
    front, knee = result["pareto"], result["pareto_knee"]
    if not front:
        return ["Pareto front: no feasible design"]
    names, variables = list(front[0]["objectives"]), list(front[0]["variables"])
    shown = sorted(set(range(0, len(front), max(1, len(front) // 10))) | {len(front) - 1, knee})
    rows = [[("knee" if i == knee else str(i)), *(_number(front[i]["objectives"][n]) for n in names),
             *(_number(front[i]["variables"][v]) for v in variables)] for i in shown]
    return [f"Pareto front: {len(front)} non-dominated designs (knee = the optimum columns above)",
            table(rows, ["point", *names, *variables])]


def _overrides(args: argparse.Namespace) -> dict:
    """What the command line changed, for the run's provenance."""
    chosen = {"set": list(args.overrides), "track": list(args.tracks), "budget": args.budget, "workers": args.workers,
              "scheduler": args.scheduler, "run_dir": str(args.run_dir) if args.run_dir else None,
              "resume": args.resume, "force": args.force, "overwrite": args.overwrite}
    return {key: value for key, value in chosen.items() if value not in (None, False, [])}


def _run_dir_to_resume(args: argparse.Namespace, name: str) -> Path:
    if args.run_dir is not None:
        return Path(args.run_dir)
    folder = study_root(name)
    latest = latest_run(folder)
    if latest is None:
        raise InputError(f"no run of study '{name}' to resume ({folder / LATEST} not found); pass --run-dir",
                         key="--resume")
    return latest


def run_study_command(args: argparse.Namespace, manager: EvmdoPluginManager):
    overrides = list(args.overrides)
    if args.budget is not None:
        if args.budget < 1:
            raise InputError("must be at least 1", key="--budget", value=args.budget)
        overrides.append(f"budget={args.budget}")
    if args.workers is not None and args.workers < 1:
        raise InputError("must be at least 1", key="--workers", value=args.workers)
    overrides += track_overrides(args.tracks)
    if args.force and not args.resume:
        raise InputError("only makes sense with --resume", key="--force")
    formats = parse_formats(args.formats)
    if args.overwrite and (args.resume or args.run_dir is None):
        raise InputError("replaces the run in --run-dir (a new run gets a new directory anyway); not with --resume",
                         key="--overwrite")
    config, baseline = load_study(args.study_file, overrides)
    if args.scheduler is not None:  # before any run directory exists: a dead cluster leaves nothing behind
        from .dask_executor import probe
        probe(args.scheduler, config.scheduler_timeout_s)
    study_file = str(args.study_file)
    with ReportAhead(manager, enabled=args.report and args.scheduler is None) as ahead:
        def run(run_dir: Path):
            return sourced(study_file, lambda: run_study(config, baseline, manager, run_dir, resume=args.resume,
                                                         force=args.force, workers=args.workers, scheduler=args.scheduler,
                                                         progress=not args.no_progress, source=study_file,
                                                         overwrite=args.overwrite, overrides=_overrides(args),
                                                         before_workers=ahead.start))
        if args.resume:
            run_dir = _run_dir_to_resume(args, config.name)
            outcome = run(run_dir)
        elif args.run_dir is not None:
            run_dir = Path(args.run_dir)
            outcome = run(run_dir)
        else:
            with new_run_dir(study_root(config.name)) as run_dir:
                outcome = run(run_dir)
        result = outcome.as_json()
        if outcome.already_finished:
            print(f"evmdo: {run_dir} already finished ({outcome.stop_reason}); nothing to do: the recorded result follows "
                  "(pass a larger --budget to continue it)", file=sys.stderr)
        if args.report:
            timeline.stamp("cli.report")
            report = ahead.write(run_dir, formats)
            timeline.stamp("cli.reported")
            result["report"] = str(report)
            result["report_html"] = str(report.with_suffix(".html"))
    if outcome.failed_members:
        print(f"evmdo: warning: {len(outcome.failed_members)} member studies failed: "
              + "; ".join(f"{k}: {v}" for k, v in outcome.failed_members.items())[:300], file=sys.stderr)
    return result, render_outcome


def run_report_command(args: argparse.Namespace, manager: EvmdoPluginManager):
    from .report import write_report
    formats = parse_formats(args.formats)
    path = write_report(resolve_run(args.run_dir), manager, args.output, formats)
    figures = sorted(str(p) for f in formats for p in path.parent.rglob(f"*.{f}"))
    return {"report": str(path), "html": str(path.with_suffix(".html")), "figures": figures}, render_report


def render_report(result: dict) -> str:
    """Where the report went: its two files and its figures' folder."""
    folders = sorted({str(Path(p).parent) for p in result["figures"]})
    return (f"report written to {result['report']} and {result['html']}\n"
            f"{len(result['figures'])} figure files in {', '.join(folders) or 'no folder'}")
