"""Rows encoded where the evaluation ran (evmdo.study.encoded): the same rows as recording the evaluation
itself, the evaluation carried along only when it may be the run's best, a block in one transaction."""

import sqlite3
from pathlib import Path

import pytest

from evmdo.atc.nested import NestedATC
from evmdo.errors import RunError
from evmdo.study.config import load_study
from evmdo.study.encoded import EncodedEvaluation, EncodingEvaluator, encode
from evmdo.study.problem import build_problem, start_point
from evmdo.study.recorder import Recorder
from evmdo.study.runner import run_single
from evmdo.testing import blocked_plugin_manager
from evmdo_test_support import toy_vehicle

STUDY = Path(__file__).parent / "data" / "toy_study.yaml"
COLUMNS = "point, x, targets, responses, events, objective, constraints, feasible, score, wall_s, error, objectives"


@pytest.fixture
def manager():
    return blocked_plugin_manager(toy_vehicle)


@pytest.fixture
def coordinator(manager):
    config, _ = load_study(STUDY)
    return build_problem(config, manager)


def _rows(run_dir: Path) -> list[tuple]:
    return sqlite3.connect(run_dir / Recorder.FILE).execute(f"SELECT {COLUMNS} FROM evaluations ORDER BY id").fetchall()


def test_an_encoded_evaluation_writes_the_row_its_evaluation_writes(coordinator, tmp_path):
    config, _ = load_study(STUDY)
    good = coordinator.evaluate(start_point(config))
    bad = type(good)(**{**good.__dict__, "constraints": {**good.constraints, coordinator.constraint_names[0]: 2.5},
                        "objectives": [good.objective, 1.0]})  # infeasible, with several objectives
    failed = type(good).failed(good.x, "evaluation process killed by SIGSEGV")
    points = [[1.0, 2.0], [3.0, 4.0], [5.0, 6.0]]
    direct, encoded = Recorder(tmp_path / "direct"), Recorder(tmp_path / "encoded")
    for point, evaluation in zip(points, (good, bad, failed)):
        direct.record(point, evaluation, coordinator.constraint_names)
    encoded.record_many([(p, encode(e, keep=False)) for p, e in zip(points, (good, bad, failed))], coordinator.constraint_names)
    assert _rows(tmp_path / "direct") == _rows(tmp_path / "encoded")
    assert len(_rows(tmp_path / "direct")) == 3


def test_the_evaluation_goes_along_only_while_it_is_the_workers_best(coordinator):
    config, _ = load_study(STUDY)
    evaluations = iter([])
    worker = EncodingEvaluator(lambda x: next(evaluations))
    base = coordinator.evaluate(start_point(config))
    assert base.feasible
    worse, better = (type(base)(**{**base.__dict__, "objective": base.objective + d}) for d in (1.0, -1.0))
    infeasible = type(base)(**{**base.__dict__, "objective": base.objective - 5.0,
                               "constraints": {**base.constraints, coordinator.constraint_names[0]: 1.0}})
    evaluations = iter([base, worse, infeasible, better, base, better])
    answers = [worker({}) for _ in range(6)]
    assert all(isinstance(a, EncodedEvaluation) for a in answers)
    # the first, each improvement and each tie of the best so far carry the evaluation; the others only their row
    assert [a.evaluation is not None for a in answers] == [True, False, False, True, False, True]
    assert [a.feasible for a in answers] == [e.feasible for e in (base, worse, infeasible, better, base, better)]


def test_a_pool_run_records_what_an_in_process_run_records_and_keeps_its_best(manager, tmp_path, monkeypatch):
    here = []
    evaluate = NestedATC.evaluate
    monkeypatch.setattr(NestedATC, "evaluate", lambda self, x: here.append(x) or evaluate(self, x))
    config, baseline = load_study(STUDY, ["budget=24"])
    pool = run_single(config, baseline, manager, tmp_path / "pool", progress=False, workers=2)
    assert here == []  # all in the workers: the best came back with its row, it was not evaluated again here
    inline = run_single(config, baseline, manager, tmp_path / "inline", progress=False, in_process=True)
    # the same best design (its id is its place in the finishing order, which two workers may change)
    assert {**pool.best, "evaluation_id": 0} == {**inline.best, "evaluation_id": 0}
    by_point = {row[0]: row for row in _rows(tmp_path / "inline")}
    pool_rows = _rows(tmp_path / "pool")
    assert sorted(by_point) == sorted(row[0] for row in pool_rows)  # the same points; finishing order may differ
    for row in pool_rows:  # the same columns, but for wall times (and the subsystems' own, in responses)
        other = by_point[row[0]]
        assert row[:3] + row[4:9] + row[10:] == other[:3] + other[4:9] + other[10:]


def test_a_failed_block_write_records_none_of_it(coordinator, tmp_path):
    config, _ = load_study(STUDY)
    evaluation = coordinator.evaluate(start_point(config))
    recorder = Recorder(tmp_path / "run")
    recorder.start([[1.0], [2.0]])
    # the block's last statement fails inside SQLite (as a full disk would)
    recorder._db.execute("CREATE TRIGGER refuse BEFORE DELETE ON inflight WHEN OLD.point = '[2.0]'"
                         " BEGIN SELECT RAISE(ABORT, 'database or disk is full'); END")
    with pytest.raises(RunError, match="cannot record .*disk is full"):
        recorder.record_many([([1.0], evaluation), ([2.0], evaluation)], coordinator.constraint_names)
    assert recorder.counts() == (0, 0)  # neither row, though the first row's statements had run
    assert recorder.inflight() == {"[1.0]": 1, "[2.0]": 1}
    recorder._db.execute("DROP TRIGGER refuse")
    recorder.record_many([([1.0], evaluation), ([2.0], evaluation)], coordinator.constraint_names)
    assert recorder.counts() == (2, 0) and recorder.inflight() == {}
