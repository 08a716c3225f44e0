"""What a report no longer pays for: the rows' JSON where only scores are read, full garbage collections
of the heap it found, and a forked figure child where every core is busy with reports already."""

from __future__ import annotations

import gc
import weakref

import pytest

from evmdo.lifeline import frozen_heap
from evmdo.study import figures, report_parallel, report_run, report_sweep
from evmdo.study.recorder import Recorder
from evmdo.study.report import write_report
from evmdo.study.report_run import write_run_report
from evmdo_test_support.report_pages import recorded_toy_run, toy_manager


@pytest.fixture(scope="module")
def toy_run(tmp_path_factory):
    return recorded_toy_run(tmp_path_factory.mktemp("toy") / "run")


def test_the_recorded_scores_are_the_rows_scores(toy_run):
    recorder = Recorder(toy_run, read_only=True)
    try:
        rows, scores = recorder.rows(), recorder.scores()
    finally:
        recorder.close()
    assert len(scores) == len(rows) > 20
    assert scores == [{"score": row["score"], "feasible": row["feasible"]} for row in rows]


def test_the_convergence_figure_from_the_scores_is_the_one_from_the_rows(toy_run, tmp_path):
    recorder = Recorder(toy_run, read_only=True)
    try:
        rows, scores = recorder.rows(), recorder.scores()
    finally:
        recorder.close()
    figures.convergence(rows, tmp_path / "first", baseline_objective=-300.0)  # a process's first figure differs
    [from_rows] = figures.convergence(rows, tmp_path / "rows", baseline_objective=-300.0)
    [from_scores] = figures.convergence(scores, tmp_path / "scores", baseline_objective=-300.0)
    assert from_rows.read_bytes() == from_scores.read_bytes()


def test_a_report_without_a_front_parses_no_rows(toy_run, tmp_path, monkeypatch):
    parsed = []
    rows = Recorder.rows

    def counting(self, where=""):
        parsed.append(where)
        return rows(self, where)

    monkeypatch.setattr(Recorder, "rows", counting)
    text = write_report(toy_run, toy_manager(), tmp_path / "report").read_text()
    assert "## Convergence" in text and "![convergence](convergence.png)" in text
    assert "" not in parsed  # only the failures' and the best row's WHERE queries


def test_the_heap_is_frozen_for_the_report_and_given_back(toy_run, tmp_path, monkeypatch):
    assert gc.get_freeze_count() == 0
    seen = []
    write = report_run._write

    def watching(*args):
        seen.append(gc.get_freeze_count())
        return write(*args)

    monkeypatch.setattr(report_run, "_write", watching)
    write_run_report(toy_run, toy_manager(), tmp_path / "report")
    assert seen and seen[0] > 0 and gc.get_freeze_count() == 0


def test_garbage_made_in_a_frozen_heap_is_still_collected():
    class Node:
        pass

    with frozen_heap():
        node = Node()
        node.itself = node  # a cycle: only the collector frees it
        alive = weakref.ref(node)
        del node
        gc.collect()
        assert alive() is None and gc.get_freeze_count() > 0
    assert gc.get_freeze_count() == 0


def test_a_heap_frozen_before_stays_frozen():
    gc.freeze()
    try:
        before = gc.get_freeze_count()
        with frozen_heap():
            pass
        assert gc.get_freeze_count() >= before > 0
    finally:
        gc.unfreeze()


def test_without_fork_no_child_is_forked_and_the_report_is_the_same(toy_run, tmp_path, monkeypatch):
    forked = write_run_report(toy_run, toy_manager(), tmp_path / "forked")

    def no_fork(method):
        raise AssertionError(f"a {method} context was asked for")

    monkeypatch.setattr(report_parallel.multiprocessing, "get_context", no_fork)
    alone = write_run_report(toy_run, toy_manager(), tmp_path / "alone", fork=False)
    assert alone.read_text() == forked.read_text()
    assert alone.with_suffix(".html").read_bytes() == forked.with_suffix(".html").read_bytes()
    assert sorted(p.name for p in alone.parent.rglob("*.png")) == sorted(p.name for p in forked.parent.rglob("*.png"))


def test_a_sweeps_member_reports_on_every_core_fork_no_figure_child(tmp_path, monkeypatch):
    calls = []

    class SerialPool:  # the pool's processes, here: what each member's report is asked to do
        def __init__(self, function, processes, max_chunk):
            self.function = function

        def map(self, jobs):
            return [self.function(job) for job in jobs]

        def close(self):
            pass

    monkeypatch.setattr(report_sweep, "IsolatedPool", SerialPool)
    monkeypatch.setattr(report_sweep.os, "cpu_count", lambda: 2)
    monkeypatch.setattr(report_sweep, "write_run_report",
                        lambda run, manager, output, formats, fork=True: calls.append((run, fork)) or run)
    report_sweep._member_reports([(tmp_path / "a", None), (tmp_path / "b", None)], toy_manager(), ("png",))
    assert calls == [(tmp_path / "a", False), (tmp_path / "b", False)]
    calls.clear()
    report_sweep._member_reports([(tmp_path / "alone", None)], toy_manager(), ("png",))
    assert calls == [(tmp_path / "alone", True)]  # one member: its figure child is the second core's work


FIRST_FIGURES = r"""
import sys
from pathlib import Path
from evmdo.study import figures
rows = [{"score": 300.0 + i, "feasible": i % 3 != 0} for i in range(40)]
out = Path(sys.argv[1])
for name in ("first", "second"):
    figures.convergence(rows, out / name, baseline_objective=310.0)
from evmdo.plotting import RASTER_DPI, pyplot
figure, axis = pyplot().subplots(figsize=(7, 4))
print(figure.dpi == RASTER_DPI, axis.spines["top"].get_visible())
"""


def test_a_processs_first_figure_is_drawn_in_the_house_style(tmp_path):
    """The drawing modules take pyplot from evmdo.plotting: the first figure of a process is the second's
    file (before, it had the top and right spines the house style hides), laid out at the files' dpi."""
    import subprocess
    import sys

    done = subprocess.run([sys.executable, "-c", FIRST_FIGURES, str(tmp_path)], capture_output=True, text=True, check=True)
    assert done.stdout.split() == ["True", "False"]
    first, second = (tmp_path / name / "convergence.png" for name in ("first", "second"))
    assert first.read_bytes() == second.read_bytes()
