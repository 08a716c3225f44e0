"""The report's figures (matplotlib, Agg backend)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..contracts import EVENTS  # noqa: E402


def convergence(rows: list[dict], path: Path) -> Path:
    """Score of every evaluation and the best feasible score so far."""
    scores = [r["score"] if r["feasible"] and r["score"] is not None else np.nan for r in rows]
    best = np.fmax.accumulate(np.nan_to_num(scores, nan=-np.inf)) if scores else np.array([])
    figure, axis = plt.subplots(figsize=(7, 4))
    axis.plot(range(1, len(scores) + 1), scores, ".", ms=3, alpha=0.4, label="feasible evaluation")
    axis.plot(range(1, len(best) + 1), np.where(np.isfinite(best), best, np.nan), "-", lw=2, label="best so far")
    finite = best[np.isfinite(best)]
    if finite.size:  # zoom on the climb of the best; far-off points (e.g. an unfinished endurance) drop out
        span = max(finite[-1] - finite[0], 1.0)
        axis.set_ylim(finite[0] - 0.5 * span, finite[-1] + 0.2 * span)
    axis.set_xlabel("evaluation")
    axis.set_ylabel("objective points")
    axis.legend(loc="lower right")
    axis.grid(alpha=0.3)
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)
    return path


def score_bars(baseline: dict, best: dict, path: Path) -> Path:
    events = [e for e in EVENTS if e in baseline["events"]]
    positions = np.arange(len(events))
    figure, axis = plt.subplots(figsize=(7, 4))
    axis.bar(positions - 0.2, [baseline["events"][e]["score"] for e in events], 0.4, label="baseline")
    axis.bar(positions + 0.2, [best["events"][e]["score"] for e in events], 0.4, label="optimum")
    axis.set_xticks(positions, events)
    axis.set_ylabel("points")
    axis.legend()
    axis.grid(axis="y", alpha=0.3)
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)
    return path


def speed_differences(baseline, optimum, directory: Path) -> list[Path]:
    """Optimum minus baseline speed along each track, like the thesis's figures 5.1-5.4."""
    written = []
    for event, base in (baseline.traces or {}).items():
        other = (optimum.traces or {}).get(event)
        if other is None or len(base.distance_m) < 2:
            continue
        distance = np.asarray(base.distance_m)
        difference = np.interp(distance, other.distance_m, other.speed_mps) - np.asarray(base.speed_mps)
        figure, (top, bottom) = plt.subplots(2, 1, figsize=(8, 5), sharex=True)
        top.plot(distance, np.asarray(base.speed_mps) * 3.6, label="baseline")
        top.plot(other.distance_m, np.asarray(other.speed_mps) * 3.6, label="optimum")
        top.set_ylabel("speed, km/h")
        top.legend()
        bottom.plot(distance, difference * 3.6, color="tab:red")
        bottom.axhline(0, color="k", lw=0.5)
        bottom.set_ylabel("optimum - baseline, km/h")
        bottom.set_xlabel("distance, m")
        top.set_title(event)
        figure.tight_layout()
        path = directory / f"speed_difference_{event}.png"
        figure.savefig(path, dpi=110)
        plt.close(figure)
        written.append(path)
    return written
