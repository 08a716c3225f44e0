"""The study's critical path (issue 13, round six): the timeline diagnostic, the in-flight mark
written while the workers evaluate (that a pool run records what an in-process one does is
test_study_loop_encoded's), and the journal giving back only the heap it froze."""

import gc
import importlib
import json
import multiprocessing
import os
import signal
from pathlib import Path

import pytest

from evmdo import timeline
from evmdo.atc.nested import NestedATC
from evmdo.study.config import load_study
from evmdo.study.parallel import IsolatedPool
from evmdo.study.recorder import Recorder
from evmdo.study.runner import run_single
from evmdo.testing import blocked_plugin_manager
from evmdo_test_support import toy_vehicle
from evmdo_test_support.faulty_gear import misbehave

STUDY = Path(__file__).parent / "data" / "toy_study.yaml"


@pytest.fixture
def manager():
    return blocked_plugin_manager(toy_vehicle)


@pytest.fixture
def unfrozen():
    """A heap with nothing frozen before the test, and nothing left frozen after it (xdist shares the process)."""
    gc.unfreeze()
    yield
    gc.unfreeze()


@pytest.mark.parametrize("frozen_before", [False, True])
def test_the_journal_gives_back_only_a_heap_it_froze(manager, tmp_path, unfrozen, frozen_before):
    if frozen_before:  # as a caller's evmdo.lifeline.frozen_heap does
        gc.freeze()
    config, baseline = load_study(STUDY, ["budget=12"])
    run_single(config, baseline, manager, tmp_path / "run", progress=False, in_process=True)
    assert (gc.get_freeze_count() > 0) is frozen_before


def test_the_block_is_marked_in_flight_after_it_is_sent_and_before_any_result(manager, tmp_path, monkeypatch):
    order = []
    dispatch, start = IsolatedPool._dispatch, Recorder.start

    def dispatching(self, worker, chunk, items):
        order.append("sent")
        return dispatch(self, worker, chunk, items)

    def marking(self, points):
        order.append(f"marked {len(points)}")
        return start(self, points)

    record = Recorder.record_many

    def recording(self, finished, *args, **kwargs):
        order.append("recorded")
        return record(self, finished, *args, **kwargs)
    monkeypatch.setattr(IsolatedPool, "_dispatch", dispatching)
    monkeypatch.setattr(Recorder, "start", marking)
    monkeypatch.setattr(Recorder, "record_many", recording)
    config, baseline = load_study(STUDY, ["budget=16", "block_size=4"])
    outcome = run_single(config, baseline, manager, tmp_path / "run", progress=False, workers=2)
    assert outcome.evaluations == 16
    marks = [i for i, step in enumerate(order) if step.startswith("marked")]
    assert len(marks) >= 4, order
    for at in marks:  # each block: its first chunks went out just before the mark, its rows are written after it
        assert order[at - 1] == "sent"
        assert "recorded" in order[at + 1:]
    # the marks are taken off as the rows are written: nothing is left in flight
    assert Recorder(tmp_path / "run", read_only=True).inflight() == {}


def test_the_timeline_is_written_by_every_process_of_a_study_when_asked(manager, tmp_path, monkeypatch):
    path = tmp_path / "timeline.txt"
    monkeypatch.setenv("EVMDO_TIMELINE", str(path))
    importlib.reload(timeline)
    try:
        assert timeline.enabled()
        config, baseline = load_study(STUDY, ["budget=12", "block_size=4"])
        outcome = run_single(config, baseline, manager, tmp_path / "run", progress=False, workers=2)
    finally:
        os.close(timeline._FD)
        monkeypatch.delenv("EVMDO_TIMELINE")
        importlib.reload(timeline)
    assert not timeline.enabled()
    lines = [line.split() for line in path.read_text().splitlines()]
    assert all(len(fields) == 7 for fields in lines)
    roles = {fields[1] for fields in lines}
    assert {"evmdo-worker", "evmdo-nomad"} <= roles
    events = [fields[5] for fields in lines]
    evaluated = [int(fields[6]) for fields in lines if fields[5] == "worker.eval"]
    assert len(evaluated) == outcome.evaluations  # the probe's and every block's
    assert events.count("main.block") == events.count("main.answer") == events.count("nomad.send")
    for _, _, wall, cpu, runqueue, _, _ in lines:
        assert int(wall) > 0 and int(cpu) >= 0 and int(runqueue) >= 0


def test_no_timeline_is_written_unless_asked(tmp_path, monkeypatch):
    monkeypatch.delenv("EVMDO_TIMELINE", raising=False)
    importlib.reload(timeline)
    assert not timeline.enabled()
    timeline.stamp("anything")  # a no-op
    assert json.dumps(list(tmp_path.iterdir())) == "[]"


def test_a_run_evaluating_here_commits_once_per_single_point_block(manager, tmp_path, monkeypatch):
    writes = []
    record, start = Recorder.record_many, Recorder.start
    monkeypatch.setattr(Recorder, "record_many", lambda self, *a, **k: writes.append("rows") or record(self, *a, **k))
    monkeypatch.setattr(Recorder, "start", lambda self, *a, **k: writes.append("mark") or start(self, *a, **k))
    config, baseline = load_study(STUDY, ["budget=20", "block_size=1"])
    outcome = run_single(config, baseline, manager, tmp_path / "run", progress=False, in_process=True)
    assert outcome.evaluations == 20
    # each point's mark goes with the rows finished before it; the last row alone at the end
    assert writes == ["rows"] * 20
    recorder = Recorder(tmp_path / "run", read_only=True)
    assert recorder.counts() == (20, 0) and recorder.inflight() == {}


def test_a_crash_here_keeps_the_rows_its_block_finished_before_it(manager, tmp_path, monkeypatch):
    evaluate, calls = NestedATC.evaluate, []

    def crash_on_the_seventh(self, x):
        calls.append(1)
        if len(calls) == 7:  # the start point, a block of four, then the second block's second point
            misbehave("segfault")
        return evaluate(self, x)
    monkeypatch.setattr(NestedATC, "evaluate", crash_on_the_seventh)
    config, baseline = load_study(STUDY, ["budget=20", "block_size=4"])
    run = multiprocessing.get_context("fork").Process(target=run_single, args=(config, baseline, manager, tmp_path / "run"),
                                                      kwargs={"progress": False, "in_process": True})
    run.start()
    run.join()
    assert run.exitcode == -signal.SIGSEGV
    recorder = Recorder(tmp_path / "run", read_only=True)
    # the start point, the first block and the second block's first point are durable; the crash's point and the
    # rest of its block are in flight
    assert recorder.counts() == (6, 0)
    assert recorder.inflight() and not set(recorder.inflight()) & set(recorder.recorded())
