"""The report's figures (matplotlib, Agg backend), saved in the formats the report asks for."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
from matplotlib.ticker import MaxNLocator

from ..contracts import EVENTS
from ..plotting import (
    BASELINE_COLOUR,
    DEFAULT_FORMATS,
    OPTIMUM_COLOUR,
    new_figure,
    pyplot,
    remove_artists,
    reused_figure,
    save_figure,
    tight_layout,
)

plt = pyplot()  # the house style from the first figure on (importing matplotlib.pyplot here would skip it)


def _convergence_figure(baseline: bool):
    """The convergence figure's fixed parts: the axes, the evaluations' and the best's lines, the baseline's."""
    figure, axis = new_figure(figsize=(7, 4))
    points, = axis.plot([], [], "o", ms=3, alpha=0.6, color=BASELINE_COLOUR, label="feasible evaluation")
    best_line, = axis.plot([], [], "-", lw=2, color=OPTIMUM_COLOUR, label="best feasible so far")
    baseline_line = axis.axhline(0.0, color="tab:orange", ls="--", lw=1.2) if baseline else None
    axis.xaxis.set_major_locator(MaxNLocator(integer=True))
    axis.set_xlabel("evaluation number")
    axis.set_ylabel("objective, points")
    axis.grid(alpha=0.3)
    return figure, axis, points, best_line, baseline_line, []


def convergence(rows: list[dict], directory: Path, formats: Sequence[str] = DEFAULT_FORMATS,
                title: str = "Convergence", baseline_objective: float | None = None) -> list[Path]:
    """Score of every evaluation, the best feasible score so far and, when given, the baseline's (one
    figure per process, its data replaced: :func:`evmdo.plotting.reused_figure`)."""
    scores = np.array([r["score"] if r["feasible"] and r["score"] is not None else np.nan for r in rows], dtype=float)
    best = np.fmax.accumulate(np.nan_to_num(scores, nan=-np.inf)) if scores.size else np.array([])
    evaluations = np.arange(1, scores.size + 1)
    figure, axis, points, best_line, baseline_line, notes = reused_figure(
        ("convergence", baseline_objective is not None), lambda: _convergence_figure(baseline_objective is not None))
    points.set_data(evaluations, scores)
    best_line.set_data(evaluations, np.where(np.isfinite(best), best, np.nan))
    if baseline_line is not None:
        baseline_line.set_ydata([baseline_objective, baseline_objective])
        baseline_line.set_label(f"baseline vehicle ({baseline_objective:.2f} points)")
    remove_artists(notes)  # the last run's
    axis.relim()
    axis.set_autoscaley_on(True)  # the last run's zoom is not this one's
    axis.autoscale_view()
    finite = best[np.isfinite(best)]
    if finite.size:  # zoom on the climb of the best; far-off points (e.g. an unfinished endurance) drop out
        low = min(finite[0], baseline_objective) if baseline_objective is not None else finite[0]
        span = max(finite[-1] - low, 1.0)
        axis.set_ylim(low - 0.5 * span, finite[-1] + 0.3 * span)
        notes.append(axis.annotate(f"best {finite[-1]:.2f} points", (evaluations[-1], finite[-1]), xytext=(-8, 8),
                                   textcoords="offset points", ha="right", color=OPTIMUM_COLOUR))
    infeasible = int(np.isnan(scores).sum())
    axis.set_title(title)
    notes.append(axis.text(0.01, 0.98, f"{scores.size} evaluations, {infeasible} infeasible or failed",
                           transform=axis.transAxes, va="top", fontsize=9, color="0.3"))
    axis.legend(loc="lower right")
    tight_layout(figure)
    return save_figure(figure, directory, "convergence", formats)


def _score_figure(events: tuple[str, ...]):
    """The score figure's fixed parts for one list of events: the axes, the bars (heights set by each call)."""
    positions = np.arange(len(events))
    figure, axis = new_figure(figsize=(7.5, 4.2))
    bars = [axis.bar(positions + offset, np.zeros(len(events)), 0.4, color=colour)
            for offset, colour in ((-0.2, BASELINE_COLOUR), (0.2, OPTIMUM_COLOUR))]
    axis.set_xticks(positions, events)
    axis.set_ylabel("points")
    axis.set_title("Points per event, baseline against optimum")
    axis.margins(y=0.12)
    axis.grid(axis="y", alpha=0.3)
    return figure, axis, bars, []


def score_bars(baseline: dict, best: dict, directory: Path, formats: Sequence[str] = DEFAULT_FORMATS) -> list[Path]:
    """Points of each event, baseline beside optimum, each bar labelled with its value (one figure per
    list of events and process, its data replaced: :func:`evmdo.plotting.reused_figure`)."""
    events = tuple(e for e in EVENTS if e in baseline["events"])
    figure, axis, bars, notes = reused_figure(("scores", events), lambda: _score_figure(events))
    remove_artists(notes)  # the last report's bar labels
    for container, result, label in zip(bars, (baseline, best), ("baseline", "optimum")):
        points = np.array([result["events"].get(e, {}).get("score", np.nan) for e in events], dtype=float)
        for bar, height in zip(container.patches, points):
            bar.set_height(height)
        container.datavalues = points
        container.set_label(f"{label} ({result['total_score']:.1f} total)")
        notes += axis.bar_label(container, fmt="%.1f", padding=2, fontsize=8)
    axis.relim()
    axis.autoscale_view()
    axis.legend(loc="upper left")
    tight_layout(figure)
    return save_figure(figure, directory, "scores", formats)


def _speed_difference_figure():
    """One speed-difference figure's fixed parts: axes, labels, grid, the zero line, the traces' lines."""
    figure, (top, bottom) = new_figure(nrows=2, ncols=1, figsize=(8, 5), sharex=True,
                                       gridspec_kw={"height_ratios": [2, 1]})
    baseline_line, = top.plot([], [], color=BASELINE_COLOUR, lw=2.6, alpha=0.6, label="baseline")
    optimum_line, = top.plot([], [], color=OPTIMUM_COLOUR, lw=1.1, label="optimum")
    top.set_ylabel("speed, km/h")
    top.legend(loc="lower right")
    top.grid(alpha=0.3)
    bottom.axhline(0, color="k", lw=0.5)
    bottom.set_ylabel("difference, km/h")
    bottom.set_xlabel("distance, m")
    return figure, top, bottom, baseline_line, optimum_line, []


def speed_differences(baseline, optimum, directory: Path, formats: Sequence[str] = DEFAULT_FORMATS) -> list[Path]:
    """Optimum minus baseline speed along each track, like the thesis's figures 5.1-5.4; the
    first file of each event comes first, then its other formats. The events' figures are one
    figure, its data replaced (:func:`evmdo.plotting.reused_figure`)."""
    written = []
    for event, base in (baseline.traces or {}).items():
        other = (optimum.traces or {}).get(event)
        if other is None or len(base.distance_m) < 2:
            continue
        if np.ptp(base.speed_mps) == 0 and np.ptp(other.speed_mps) == 0:  # a constant speed (the skid pad) is
            continue                                                        # a table row, not a trace
        distance = np.asarray(base.distance_m)
        difference = np.interp(distance, other.distance_m, other.speed_mps) - np.asarray(base.speed_mps)
        figure, top, bottom, baseline_line, optimum_line, fills = reused_figure("speed_difference", _speed_difference_figure)
        baseline_line.set_data(distance, np.asarray(base.speed_mps) * 3.6)
        optimum_line.set_data(np.asarray(other.distance_m), np.asarray(other.speed_mps) * 3.6)
        remove_artists(fills)  # the last event's
        top.relim()
        bottom.relim()  # the zero line's limits; the new fills add theirs
        fills[:] = [bottom.fill_between(distance, difference * 3.6, 0, where=difference >= 0, color="tab:green",
                                        alpha=0.6, label="optimum faster"),
                    bottom.fill_between(distance, difference * 3.6, 0, where=difference < 0, color="tab:red",
                                        alpha=0.6, label="optimum slower")]
        bottom.legend(loc="lower right", fontsize=8)
        top.set_title(f"{event}: speed along the course, optimum against baseline")
        top.autoscale_view()
        bottom.autoscale_view()
        tight_layout(figure)
        written += save_figure(figure, directory, f"speed_difference_{event}", formats)
    return written
