"""A sweep's members evaluate in their own (isolated) process: the same results as through a forked
worker, and every failure a worker would answer is answered the same way, or ends only that member."""

import multiprocessing
import os
import signal
import time
from pathlib import Path

import pytest

from evmdo.study import inline, runner, sweep as sweep_module
from evmdo.study.config import load_study
from evmdo.study.inline import InlineExecutor
from evmdo.study.parallel import Failure
from evmdo.study.recorder import Recorder
from evmdo.study.runner import run_study
from evmdo.testing import blocked_plugin_manager
from evmdo_test_support import toy_vehicle
from evmdo_test_support.faulty_gear import misbehave

STUDY = Path(__file__).parent / "data" / "toy_study.yaml"
DESIGNS = {"role": "gear", "designs": [{"ratio": 11.0}, {"ratio": 14.0}, {"ratio": 12.0}], "labels": ["r11", "r14", "r12"]}


@pytest.fixture
def manager():
    return blocked_plugin_manager(toy_vehicle)


def _sweep(manager, run_dir: Path, budget: int = 25):
    config, baseline = load_study(STUDY, [f"budget={budget}"])
    config = config.model_validate({**config.model_dump(), "sweep": DESIGNS})
    return run_study(config, baseline, manager, run_dir, progress=False, workers=2)


def _recorded(run_dir: Path) -> dict[str, list]:
    return {label: [(r["point"], r["score"], r["feasible"], r["constraints"]) for r in Recorder(run_dir / label).rows()]
            for label in DESIGNS["labels"]}


def test_members_in_process_record_what_members_with_a_forked_worker_record(manager, tmp_path, monkeypatch):
    monkeypatch.setattr(sweep_module, "MEMBERS_EVALUATE_IN_PROCESS", False)
    forked = _sweep(manager, tmp_path / "forked")
    monkeypatch.setattr(sweep_module, "MEMBERS_EVALUATE_IN_PROCESS", True)
    inline_outcome = _sweep(manager, tmp_path / "inline")
    assert _recorded(tmp_path / "inline") == _recorded(tmp_path / "forked")  # the same points, in the same order
    assert [(m.name, m.best, m.evaluations) for m in inline_outcome.members] == \
        [(m.name, m.best, m.evaluations) for m in forked.members]


def test_a_member_that_crashes_in_process_is_that_members_failure(manager, tmp_path, monkeypatch):
    real = runner.build_problem

    def crashing(config, manager, fixed=None, *args, **kwargs):
        coordinator = real(config, manager, fixed, *args, **kwargs)
        if fixed and fixed["gear"]["ratio"] == 14.0:
            evaluate, calls = coordinator.evaluate, []

            def evaluate_then_crash(x):
                calls.append(1)
                if len(calls) == 5:  # the start point and a few more are recorded first
                    misbehave("segfault")
                return evaluate(x)
            coordinator.evaluate = evaluate_then_crash
        return coordinator
    monkeypatch.setattr(runner, "build_problem", crashing)  # forked members inherit it
    outcome = _sweep(manager, tmp_path / "sweep")
    assert list(outcome.failed_members) == ["r14"] and "SIGSEGV" in outcome.failed_members["r14"]
    assert sorted(m.name for m in outcome.members) == ["toy_study-r11", "toy_study-r12"]
    assert all(m.evaluations == 25 for m in outcome.members)
    crashed = Recorder(tmp_path / "sweep" / "r14", read_only=True)
    # what finished is kept; the crash's block (its point among them) stays in flight, none of it recorded
    assert crashed.counts() == (4, 0) and crashed.inflight() and not set(crashed.inflight()) & set(crashed.recorded())


def test_an_exception_is_the_items_failure_and_the_next_items_run():
    executor = InlineExecutor(lambda item: item if item != 2 else misbehave("raise"), timeout_s=5)
    done = []
    results = executor.map([1, 2, 3], lambda index, result: done.append(index))
    executor.close()
    assert results[0] == 1 and results[2] == 3 and done == [0, 1, 2]
    assert isinstance(results[1], Failure) and results[1].reason.startswith("RuntimeError: the faulty gear model failed")


def test_an_evaluation_past_its_timeout_is_stopped_and_answered_as_timed_out():
    def slow(item):
        if item == "hang":
            misbehave("hang")  # an hour's sleep: SIGALRM cuts it
        return item
    executor = InlineExecutor(slow, timeout_s=0.3)
    started = time.monotonic()
    results = executor.map(["hang", "next"])
    executor.close()
    assert time.monotonic() - started < 5
    assert results == [Failure("timed out after 0.3 s (evaluation stopped)"), "next"]
    assert signal.getsignal(signal.SIGALRM) is signal.SIG_DFL  # the handler it installed is gone


def _stuck_where_no_handler_runs(grace_s: float) -> None:
    inline.HARD_GRACE_S = grace_s
    executor = InlineExecutor(lambda item: signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGALRM}) or time.sleep(60),
                              timeout_s=0.2)
    executor.map([1])
    os._exit(0)  # not reached: the hard stop exits the process


def test_an_evaluation_the_soft_timeout_cannot_stop_ends_the_process_after_the_grace():
    process = multiprocessing.get_context("fork").Process(target=_stuck_where_no_handler_runs, args=(0.3,))
    started = time.monotonic()
    process.start()
    process.join(timeout=30)
    assert process.exitcode == 1 and time.monotonic() - started < 10


def test_keyboard_interrupt_stops_the_map():
    executor = InlineExecutor(lambda item: (_ for _ in ()).throw(KeyboardInterrupt), timeout_s=5)
    with pytest.raises(KeyboardInterrupt):
        executor.map([1])
    executor.close()
