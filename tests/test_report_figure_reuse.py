"""The core's report figures drawn in a figure kept from another run's (``evmdo.plotting.reused_figure``:
a sweep's member reports, a report's speed difference of each event) are the fresh figure's files,
byte for byte; and a report's shared figures (``SharedSection``) are drawn by both processes and
listed in order, those of a child that died drawn here."""

from __future__ import annotations

import multiprocessing
import os
from types import SimpleNamespace

import numpy as np
import pytest

import evmdo.plotting as plotting
from evmdo.contracts import Trace
from evmdo.plotting import PlotJob
from evmdo.study import figures
from evmdo.study.report_parallel import SharedSection, build_sections

PARENT = os.getpid()
FORMATS = ("png", "svg")


def _rows(count: int, seed: int) -> list[dict]:
    scores = np.random.default_rng(seed).normal(300.0, 40.0, count)
    return [{"score": float(s), "feasible": bool(i % 7)} for i, s in enumerate(scores)]


def _results(scale: float):
    events = {e: {"score": p * scale} for e, p in (("acceleration", 60.0), ("skidpad", 45.0), ("autocross", 110.0),
                                                   ("endurance", 230.0), ("efficiency", 80.0))}
    return {"events": events, "total_score": sum(e["score"] for e in events.values())}


def _simulated(scale: float):
    distance = np.linspace(0.0, 1000.0 * scale, 400)
    def trace(speed): return Trace(distance_m=list(distance), speed_mps=list(speed))
    base = {"autocross": trace(15 + 5 * np.sin(distance / 40)), "endurance": trace(16 + 4 * np.cos(distance / 60))}
    optimum = {e: trace(np.asarray(t.speed_mps) * (1 + 0.05 * scale * np.sin(distance / 90))) for e, t in base.items()}
    return SimpleNamespace(traces=base), SimpleNamespace(traces=optimum)


def _draw(folder, scale: float, count: int) -> dict:
    paths = figures.convergence(_rows(count, int(10 * scale)), folder, FORMATS, title=f"run {scale}",
                                baseline_objective=280.0 * scale)
    paths += figures.score_bars(_results(1.0), _results(scale), folder, FORMATS)
    paths += figures.speed_differences(*_simulated(scale), folder, FORMATS)
    return {(path.stem, path.suffix): path.read_bytes() for path in paths}


def test_figures_kept_from_another_run_draw_the_fresh_figures_files(tmp_path, monkeypatch):
    monkeypatch.setattr(plotting, "_KEPT_FIGURES", {})
    before = _draw(tmp_path / "first", 1.3, 90)
    kept = dict(plotting._KEPT_FIGURES)
    reused = _draw(tmp_path / "reused", 0.8, 140)
    assert len(kept) == 3 and plotting._KEPT_FIGURES == kept  # the speed differences of both events in one
    monkeypatch.setattr(plotting, "REUSE_FIGURES", False)
    fresh = _draw(tmp_path / "fresh", 0.8, 140)
    assert set(reused) == set(fresh) == set(before) and len(fresh) == 8
    assert [name for name in fresh if reused[name] != fresh[name]] == []
    assert [name for name in fresh if before[name] == fresh[name]] == []  # the second run's data


class Context:
    def __init__(self, best):
        self.best = best

    def simulated(self):
        pass


def _job(name: str, cost: float, log: list, die_in_child: bool = False, started=None) -> PlotJob:
    def draw():
        if os.getpid() != PARENT:
            if started is not None:
                started.set()
            if die_in_child:
                os._exit(3)
        log.append(name)
        return [f"{name}@{'parent' if os.getpid() == PARENT else 'child'}"]
    return PlotJob(cost, draw)


def _shared(jobs):
    return SharedSection(lambda context: jobs, lambda context, written: ["figures", *written], "figures")


@pytest.mark.parametrize("die", [False, True])
def test_shared_figures_are_drawn_in_both_processes_and_listed_in_order(die):
    log: list[str] = []  # what this process drew (the child's list is its own copy)
    started = multiprocessing.get_context("fork").Event()  # the child has taken a figure
    jobs = [_job(f"f{i}", cost, log, die, started) for i, cost in enumerate((1.0, 3.0, 2.0, 0.5, 2.5, 1.5))]
    section = _shared(jobs)

    def first(context):  # this process's own section: done once the child has taken a figure
        assert started.wait(120)
        return ["first"]
    blocks = build_sections(Context(best={}), [first, section, lambda c: ["last"]], in_child=[section])
    assert blocks[0] == ["first"] and blocks[2] == ["last"] and blocks[1][0] == "figures"
    assert [entry.split("@")[0] for entry in blocks[1][1:]] == [f"f{i}" for i in range(6)]  # the jobs' order
    where = {entry.split("@")[1] for entry in blocks[1][1:]}
    assert where == {"parent"} if die else "child" in where
    assert sorted(log) == sorted(entry.split("@")[0] for entry in blocks[1][1:] if entry.endswith("@parent"))


def test_a_shared_section_is_drawn_here_in_order_without_a_fork():
    log: list[str] = []
    section = _shared([_job("a", 1.0, log), _job("b", 5.0, log)])
    assert section(Context(best={})) == ["figures", "a@parent", "b@parent"] and log == ["a", "b"]
    empty = SharedSection(lambda context: None, lambda context, written: ["never"], "empty")
    assert build_sections(Context(best={}), [empty], in_child=[empty]) == [[]]


def test_the_least_recently_drawn_kind_is_dropped_beyond_the_bound(monkeypatch):
    monkeypatch.setattr(plotting, "_KEPT_FIGURES", {})
    monkeypatch.setattr(plotting, "MAX_KEPT_FIGURES", 2)
    built: list[str] = []

    def kept(kind):
        return plotting.reused_figure(kind, lambda: built.append(kind) or kind)
    for kind in ("a", "b", "a", "c", "a", "b"):
        kept(kind)
    assert built == ["a", "b", "c", "b"] and list(plotting._KEPT_FIGURES) == ["a", "b"]  # b dropped for c, then built again
