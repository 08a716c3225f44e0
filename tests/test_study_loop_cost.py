"""The study loop's own cost (issue 13): the best point is not evaluated again, full garbage
collections skip the long-lived heap without changing anything, and rows are written by the
models' own JSON serializers with the same contents as ``json.dumps`` gave."""

import gc
import json
import math
import weakref
from pathlib import Path

import pytest

from evmdo.atc.nested import NestedATC
from evmdo.lifeline import FreezeSchedule
from evmdo.optimize.nomad import nomad_minimize, while_nomad_searches
from evmdo.study.config import load_study
from evmdo.study.outcome import final_best
from evmdo.study.parallel import IsolatedPool
from evmdo.study.problem import build_problem, start_point
from evmdo.study.recorder import Recorder
from evmdo.study.runner import run_single
from evmdo.testing import blocked_plugin_manager
from evmdo_test_support import toy_vehicle

STUDY = Path(__file__).parent / "data" / "toy_study.yaml"


@pytest.fixture
def manager():
    return blocked_plugin_manager(toy_vehicle)


@pytest.fixture
def counted(monkeypatch):
    """Evaluations made in this process (forked workers count in their own copies)."""
    calls = []
    evaluate = NestedATC.evaluate

    def counting(self, x):
        calls.append(dict(x))
        return evaluate(self, x)
    monkeypatch.setattr(NestedATC, "evaluate", counting)
    return calls


def test_the_final_best_is_the_recorded_evaluation_not_a_new_one(manager, counted, tmp_path):
    config, baseline = load_study(STUDY, ["budget=24"])
    outcome = run_single(config, baseline, manager, tmp_path / "pool", progress=False, workers=1)
    assert counted == []  # every evaluation ran in the worker, and the best was not evaluated again here
    inline = run_single(config, baseline, manager, tmp_path / "inline", progress=False, in_process=True)
    assert len(counted) == inline.evaluations == 24  # evaluated here: exactly the budget, no 25th for the best
    assert inline.best == outcome.best
    # what evaluating the best point again gives (as a resumed run or a report of an unfinished run does)
    recorder = Recorder(tmp_path / "pool", read_only=True)
    again = final_best(config, build_problem(config, manager), recorder.best(), manager)
    assert len(counted) == 25
    assert again == outcome.best == recorder.meta("best")


def test_the_best_of_an_earlier_session_is_evaluated_again_on_resume(manager, counted, tmp_path):
    config, baseline = load_study(STUDY, ["budget=24"])
    first = run_single(config, baseline, manager, tmp_path / "run", progress=False, in_process=True)
    longer, _ = load_study(STUDY, ["budget=26"])
    resumed = run_single(longer, baseline, manager, tmp_path / "run", progress=False, in_process=True, resume=True)
    kept = resumed.best["evaluation_id"] > 24  # the best is one of the two new points: kept in memory
    assert len(counted) == 24 + 2 + (0 if kept else 1)
    if not kept:
        assert resumed.best == first.best


def test_freezing_the_heap_changes_no_result_and_later_garbage_is_still_collected():
    schedule = FreezeSchedule()
    for _ in range(5):
        schedule.item_done()
    assert schedule.freezes == 3  # after items 1, 2 and 4
    assert gc.get_freeze_count() > 0

    class Node:
        pass
    cycle = Node()
    cycle.self = cycle  # garbage only a collection can free
    alive = weakref.ref(cycle)
    del cycle
    gc.collect()
    assert alive() is None
    gc.unfreeze()
    assert gc.get_freeze_count() == 0


def _in_worker(x: float) -> tuple[float, bool]:
    return math.sqrt(x) * 3.0, gc.get_freeze_count() > 0


def test_pool_workers_freeze_their_heap_and_answer_the_same():
    pool = IsolatedPool(_in_worker, workers=2)
    try:
        answers = pool.map([float(k) for k in range(40)])
    finally:
        pool.close()
    assert [a for a, _ in answers] == [math.sqrt(float(k)) * 3.0 for k in range(40)]
    assert all(frozen for _, frozen in answers)


def test_a_study_gives_its_frozen_heap_back(manager, tmp_path):
    before = gc.get_freeze_count()
    config, baseline = load_study(STUDY, ["budget=20"])
    run_single(config, baseline, manager, tmp_path / "run", progress=False, in_process=True)
    assert gc.get_freeze_count() == before == 0


def test_rows_read_back_as_json_dumps_wrote_them(manager, tmp_path):
    config, _ = load_study(STUDY)
    coordinator = build_problem(config, manager)
    evaluation = coordinator.evaluate(start_point(config))
    [(role, response)] = evaluation.responses.items()
    odd = response.model_copy(update={"outputs": {**response.outputs, "unbounded": math.inf, "lost": -math.inf},
                                      "design": {**response.design, "label": "Übersetzung"}})
    evaluation.responses = {role: odd}
    recorder = Recorder(tmp_path / "run")
    recorder.record([1.0, 2.0], evaluation, coordinator.constraint_names)
    [row] = recorder.rows()
    recorder.close()
    old = {"targets": json.dumps({k: t.model_dump(mode="json") for k, t in evaluation.targets.items()}),
           "responses": json.dumps({k: r.model_dump(mode="json") for k, r in evaluation.responses.items()}),
           "events": json.dumps(evaluation.details.model_dump(exclude={"traces", "energy_per_lap_Wh"}))}
    for column, text in old.items():
        assert row[column] == json.loads(text), column
    assert row["responses"][role]["outputs"]["unbounded"] == math.inf


def test_each_blocks_rows_are_written_before_the_next_block_runs(manager, tmp_path, monkeypatch):
    """Rows are written while NOMAD searches (not as each result arrives), yet never later than that."""
    written_at_start = []
    start = Recorder.start

    def checking(self, points):
        written_at_start.append((self.counts()[0], len(points)))
        return start(self, points)
    monkeypatch.setattr(Recorder, "start", checking)
    config, baseline = load_study(STUDY, ["budget=30"])
    outcome = run_single(config, baseline, manager, tmp_path / "run", progress=False, workers=2)
    started = 0
    for written, block in written_at_start:
        # every point started before is written, and the start point (probed before the run, found in the first block)
        assert written == started + 1
        started += block
    assert Recorder(tmp_path / "run").counts() == (outcome.evaluations, 0) == (30, 0)


def test_only_the_outermost_nomad_run_calls_the_work_while_it_searches():
    calls = []

    def nested(point):
        inner = nomad_minimize(lambda p: ((p[0] - point[0]) ** 2, []), [0.0], [-1.0], [1.0], budget=5)
        return (point[0] - 0.3) ** 2 + inner.f_best, []
    with while_nomad_searches(lambda: calls.append(1)):
        result = nomad_minimize(None, [0.0], [-1.0], [1.0], budget=8, block_size=2,
                                batch=lambda points: [nested(p) for p in points])
    assert result.evaluations == 8
    assert 4 <= len(calls) <= 8  # once per block of the outer run, none for the inner runs' 5 points each


def test_the_installed_versions_are_read_once_per_process_and_each_caller_gets_its_own(monkeypatch):
    from importlib import metadata

    from evmdo.runs import capture

    capture._distributions.cache_clear()
    reads = []
    entry_points = metadata.entry_points
    monkeypatch.setattr(metadata, "entry_points", lambda **kw: reads.append(kw) or entry_points(**kw))
    first = capture.distributions()
    first["evmdo"] = "changed by the caller"
    second = capture.distributions()
    assert len(reads) == 1 and second["evmdo"] != "changed by the caller"
    assert {"evmdo-aero", "evmdo-lapsim"} <= set(second)
