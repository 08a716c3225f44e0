"""The study runner on the toy vehicle: optimum, recording, parallel and distributed evaluation."""

from pathlib import Path

import pytest

from evmdo.study.config import load_study
from evmdo.study.recorder import Recorder
from evmdo.study.runner import run_study
from evmdo.testing import blocked_plugin_manager
from evmdo_test_support import toy_vehicle

STUDY = Path(__file__).parent / "data" / "toy_study.yaml"
BEST_RATIO, BEST_POWER = 11.9, 10_000.0
BEST_TOTAL = 100 - 0.01 - 0.2 * BEST_RATIO + 300 - BEST_POWER / 2000


@pytest.fixture
def manager():
    return blocked_plugin_manager(toy_vehicle)


def test_study_finds_the_analytic_optimum_and_records_every_evaluation(manager, tmp_path):
    config, baseline = load_study(STUDY, ["budget=120"])
    outcome = run_study(config, baseline, manager, tmp_path / "run", progress=False)
    assert outcome.best["variables"]["ratio_target"] == pytest.approx(BEST_RATIO, abs=0.05)
    assert outcome.best["variables"]["power_W"] == pytest.approx(BEST_POWER, rel=1e-3)
    assert outcome.best["total_score"] == pytest.approx(BEST_TOTAL, abs=0.05)
    assert outcome.best["total_score"] > outcome.baseline["total_score"]
    recorder = Recorder(tmp_path / "run")
    assert recorder.counts() == (outcome.evaluations, 0) and outcome.evaluations == 120
    assert recorder.meta("best")["evaluation_id"] >= 1


def test_unbuildable_targets_are_infeasible_evaluations(manager, tmp_path):
    config, baseline = load_study(STUDY)
    config = config.model_copy(update={"variables": [config.variables[0].model_copy(update={"lower": 16.0, "start": 17.0}),
                                                      config.variables[1]], "budget": 20})
    outcome = run_study(config, baseline, manager, tmp_path / "run", progress=False)
    assert outcome.best is None  # every ratio target above 15 is unbuildable
    rows = Recorder(tmp_path / "run").rows()
    assert all(not row["feasible"] for row in rows)


def test_an_existing_run_is_never_overwritten(manager, tmp_path):
    config, baseline = load_study(STUDY, ["budget=5"])
    run_study(config, baseline, manager, tmp_path / "run", progress=False)
    with pytest.raises(ValueError, match="--resume"):
        run_study(config, baseline, manager, tmp_path / "run", progress=False)


def test_the_worker_count_never_changes_the_result(manager, tmp_path):
    config, baseline = load_study(STUDY, ["budget=61"])  # not a multiple of the block size
    serial = run_study(config, baseline, manager, tmp_path / "one", progress=False, workers=1)
    parallel = run_study(config, baseline, manager, tmp_path / "two", progress=False, workers=2)
    assert parallel.best["variables"] == serial.best["variables"]
    # the same points and results (recorded in the order they finish), exactly the budget
    rows = [sorted((r["point"], r["score"]) for r in Recorder(tmp_path / run).rows()) for run in ("one", "two")]
    assert rows[0] == rows[1] and len(rows[0]) == 61


def test_dask_local_cluster_on_loopback(manager, tmp_path):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                  dashboard_address=None) as cluster:
        config, baseline = load_study(STUDY, ["budget=30"])
        outcome = run_study(config, baseline, manager, tmp_path / "dask", progress=False, scheduler=cluster.scheduler_address)
    assert outcome.evaluations == 30 and outcome.best is not None


def test_sweep_runs_one_study_per_design(manager, tmp_path):
    config, baseline = load_study(STUDY, ["budget=20"])
    sweep = {"role": "gear", "designs": [{"ratio": 11.0}, {"ratio": 14.0}], "labels": ["r11", "r14"]}
    config = config.model_validate({**config.model_dump(), "sweep": sweep})
    outcome = run_study(config, baseline, manager, tmp_path / "sweep", progress=False, workers=2)
    assert [m.name for m in outcome.members] == ["toy_study-r11", "toy_study-r14"]  # ranked: 11 beats 14
    assert (tmp_path / "sweep" / "r14" / "run.sqlite").is_file()


def test_a_sweep_scores_its_baseline_once_for_every_member(manager, tmp_path, monkeypatch):
    """The baseline depends on no swept design: the sweep scores it before its members fork."""
    from evmdo.study import runner, sweep as sweep_module

    calls = []
    real = sweep_module.evaluate_baseline
    monkeypatch.setattr(sweep_module, "evaluate_baseline", lambda *a, **k: calls.append(1) or real(*a, **k))
    monkeypatch.setattr(runner, "evaluate_baseline", lambda *a, **k: pytest.fail("a member scored the baseline again"))
    config, baseline = load_study(STUDY, ["budget=8"])
    designs = {"role": "gear", "designs": [{"ratio": 11.0}, {"ratio": 14.0}, {"ratio": 12.0}]}
    config = config.model_validate({**config.model_dump(), "sweep": designs})
    outcome = run_study(config, baseline, manager, tmp_path / "sweep", progress=False, workers=2)
    assert calls == [1] and not outcome.failed_members and len(outcome.members) == 3
    assert all(m.baseline == outcome.baseline for m in outcome.members)
