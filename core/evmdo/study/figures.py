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
    reset_layout,
    reused_figure,
    save_figure,
)

plt = pyplot()  # the house style from the first figure on (importing matplotlib.pyplot here would skip it)


def convergence(rows: list[dict], directory: Path, formats: Sequence[str] = DEFAULT_FORMATS,
                title: str = "Convergence", baseline_objective: float | None = None) -> list[Path]:
    """Score of every evaluation, the best feasible score so far and, when given, the baseline's."""
    scores = np.array([r["score"] if r["feasible"] and r["score"] is not None else np.nan for r in rows], dtype=float)
    best = np.fmax.accumulate(np.nan_to_num(scores, nan=-np.inf)) if scores.size else np.array([])
    evaluations = np.arange(1, scores.size + 1)
    figure, axis = plt.subplots(figsize=(7, 4))
    axis.plot(evaluations, scores, "o", ms=3, alpha=0.6, color=BASELINE_COLOUR, label="feasible evaluation")
    axis.plot(evaluations, np.where(np.isfinite(best), best, np.nan), "-", lw=2, color=OPTIMUM_COLOUR,
              label="best feasible so far")
    if baseline_objective is not None:
        axis.axhline(baseline_objective, color="tab:orange", ls="--", lw=1.2,
                     label=f"baseline vehicle ({baseline_objective:.2f} points)")
    finite = best[np.isfinite(best)]
    if finite.size:  # zoom on the climb of the best; far-off points (e.g. an unfinished endurance) drop out
        low = min(finite[0], baseline_objective) if baseline_objective is not None else finite[0]
        span = max(finite[-1] - low, 1.0)
        axis.set_ylim(low - 0.5 * span, finite[-1] + 0.3 * span)
        axis.annotate(f"best {finite[-1]:.2f} points", (evaluations[-1], finite[-1]), xytext=(-8, 8),
                      textcoords="offset points", ha="right", color=OPTIMUM_COLOUR)
    infeasible = int(np.isnan(scores).sum())
    axis.set_title(title)
    axis.text(0.01, 0.98, f"{scores.size} evaluations, {infeasible} infeasible or failed", transform=axis.transAxes,
              va="top", fontsize=9, color="0.3")
    axis.xaxis.set_major_locator(MaxNLocator(integer=True))
    axis.set_xlabel("evaluation number")
    axis.set_ylabel("objective, points")
    axis.legend(loc="lower right")
    axis.grid(alpha=0.3)
    figure.tight_layout()
    return save_figure(figure, directory, "convergence", formats)


def score_bars(baseline: dict, best: dict, directory: Path, formats: Sequence[str] = DEFAULT_FORMATS) -> list[Path]:
    """Points of each event, baseline beside optimum, each bar labelled with its value."""
    events = [e for e in EVENTS if e in baseline["events"]]
    positions = np.arange(len(events))
    figure, axis = plt.subplots(figsize=(7.5, 4.2))
    for offset, result, label, colour in ((-0.2, baseline, "baseline", BASELINE_COLOUR),
                                          (0.2, best, "optimum", OPTIMUM_COLOUR)):
        points = [result["events"].get(e, {}).get("score", np.nan) for e in events]
        bars = axis.bar(positions + offset, points, 0.4, label=f"{label} ({result['total_score']:.1f} total)",
                        color=colour)
        axis.bar_label(bars, fmt="%.1f", padding=2, fontsize=8)
    axis.set_xticks(positions, events)
    axis.set_ylabel("points")
    axis.set_title("Points per event, baseline against optimum")
    axis.margins(y=0.12)
    axis.legend(loc="upper left")
    axis.grid(axis="y", alpha=0.3)
    figure.tight_layout()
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
        for fill in fills:  # the last event's
            fill.remove()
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
        reset_layout(figure)
        figure.tight_layout()
        written += save_figure(figure, directory, f"speed_difference_{event}", formats)
    return written
