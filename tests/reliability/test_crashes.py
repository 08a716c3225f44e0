"""Crashes, hangs, kills and Ctrl-C during a study: nothing lost or repeated, no orphans, clear exits.

A crashing design is recorded as failed with the reason and the study goes on; a killed or
interrupted run resumes to exactly its budget with the same result as an uninterrupted one.
"""

from __future__ import annotations

import json
import os
import signal
import sqlite3

import pytest

from evmdo.study.recorder import Recorder
from evmdo_test_support.processes import alive, descendants, one_error_line, process_name, start_cli, wait_gone, wait_rows

pytestmark = pytest.mark.reliability

SLOW = {"EVMDO_TOY_SLEEP_S": "0.05"}  # each toy evaluation sleeps, so that a run can be hit midway


def rows_of(run_dir):
    return [(r["id"], r["point"], r["score"], r["error"]) for r in Recorder(run_dir, read_only=True).rows()]


@pytest.mark.parametrize("fault, reason", [
    ("segfault", "evaluation process killed by SIGSEGV"),
    ("hang", "timed out after 1 s (evaluation process stopped)"),
    ("exit", "evaluation process exited with code 3"),
    ("raise", "gear: RuntimeError: the faulty gear model failed on purpose at evmdo_test_support/faulty_gear.py:"),
])
def test_a_crashing_design_is_recorded_as_failed_and_the_study_goes_on(study_dir, toy_main, fault, reason):
    """One worker: the evaluation still runs in its own process, so this (the main) process survives."""
    earlier = descendants(os.getpid())  # e.g. multiprocessing's resource tracker, started by other tests
    code, out, err = toy_main("study", f"faulty_{fault}.yaml", "--json", "--no-progress", "--budget", "12",
                              "--set", "evaluation_timeout_s=1")
    assert code == 0, err
    result = json.loads(out)
    failed = [r for r in rows_of(study_dir / "runs" / "faulty" / "latest") if r[3] is not None]
    assert result["evaluations"] == 12 and result["failed_evaluations"] == len(failed) > 0
    assert all(r[3].startswith(reason) for r in failed), failed[0]
    assert result["best"] is not None and not 11.5 <= result["best"]["variables"]["ratio_target"] <= 12.5
    assert wait_gone(descendants(os.getpid()) - earlier, timeout=5) == set()  # no worker left behind, hung or not
    code, _, _ = toy_main("report", "runs/faulty")
    report = (study_dir / "runs" / "faulty" / "latest" / "report.md").read_text()
    assert code == 0 and "## Failed designs" in report
    assert all(f"| {r[0]} |" in report for r in failed)


def test_kill_9_of_the_main_process_leaves_no_orphans_and_resume_is_exact(study_dir, toy_main):
    run_dir = study_dir / "runs" / "toy_study" / "latest"
    process = start_cli("study", "toy_study.yaml", "--no-progress", "--workers", "2", cwd=study_dir, env=SLOW)
    assert wait_rows(run_dir, 12, process) >= 12
    helpers = descendants(process.pid)
    names = sorted(process_name(pid) for pid in helpers)
    assert names == ["evmdo-nomad", "evmdo-worker", "evmdo-worker"], names
    os.kill(process.pid, signal.SIGKILL)  # the main process only: its helpers must notice alone
    process.wait()
    assert wait_gone(helpers) == set(), "orphans survived the main process"
    before = rows_of(run_dir)
    assert 12 <= len(before) < 60

    code, _, _ = toy_main("report", str(run_dir))  # a killed run still has its best design
    report = (run_dir / "report.md").read_text()
    assert code == 0 and "Unfinished run" in report and "No feasible design" not in report
    assert "## Scores, baseline against optimum" in report

    code, out, err = toy_main("study", "toy_study.yaml", "--resume", "--json", "--no-progress")
    assert code == 0, err
    resumed = json.loads(out)
    after = rows_of(run_dir)
    assert after[:len(before)] == before  # nothing finished was lost or changed
    assert len({r[1] for r in after}) == len(after) == 60  # nothing evaluated twice, exactly the budget
    assert resumed["replayed_evaluations"] == len(before)
    code, out, _ = toy_main("study", "toy_study.yaml", "--json", "--no-progress", "--run-dir", "fresh")
    fresh = json.loads(out)
    assert fresh["best"]["variables"] == resumed["best"]["variables"]
    assert sorted(r[1:] for r in rows_of(study_dir / "fresh")) == sorted(r[1:] for r in after)


def test_kill_9_of_a_worker_fails_its_point_only(study_dir):
    """A busy worker's point is recorded as failed (an idle one is replaced before it gets a point)."""
    run_dir = study_dir / "runs" / "toy_study" / "latest"
    process = start_cli("study", "toy_study.yaml", "--no-progress", "--json", "--workers", "2", "--budget", "16",
                        cwd=study_dir, env={"EVMDO_TOY_SLEEP_S": "0.2"}, stdout=-1)  # 10 points (1 s) left at the kill
    wait_rows(run_dir, 6, process)
    worker = next(pid for pid in sorted(descendants(process.pid)) if process_name(pid) == "evmdo-worker")
    os.kill(worker, signal.SIGKILL)
    out, err = process.communicate(timeout=120)
    assert process.returncode == 0, err
    result = json.loads(out)
    failed = [r for r in rows_of(run_dir) if r[3] is not None]
    assert result["evaluations"] == 16 and result["failed_evaluations"] == len(failed) <= 1
    assert all(r[3] == "evaluation process killed by SIGKILL" for r in failed)


def test_ctrl_c_stops_cleanly_and_resume_finishes_the_same_study(study_dir, toy_main):
    run_dir = study_dir / "runs" / "toy_study" / "latest"
    process = start_cli("study", "toy_study.yaml", "--no-progress", "--json", "--workers", "2", cwd=study_dir,
                        env=SLOW, stdout=-1)
    wait_rows(run_dir, 10, process)
    helpers = descendants(process.pid)
    os.killpg(process.pid, signal.SIGINT)  # as a terminal sends it: to the whole process group
    out, err = process.communicate(timeout=60)
    assert process.returncode == 130
    assert err == "evmdo: interrupted; resume with --resume\n" and out == ""  # stdout stays JSON-clean: empty
    assert wait_gone(helpers) == set()
    before = rows_of(run_dir)
    with sqlite3.connect(run_dir / "run.sqlite") as db:
        finished = json.loads(db.execute("SELECT value FROM meta WHERE key = 'finished'").fetchone()[0])
        assert db.execute("SELECT COUNT(*) FROM inflight").fetchone()[0] == 0
    assert finished["complete"] is False and "interrupted" in finished["stop_reason"]
    code, out, _ = toy_main("study", "toy_study.yaml", "--resume", "--json", "--no-progress")
    after = rows_of(run_dir)
    assert code == 0 and after[:len(before)] == before and len({r[1] for r in after}) == len(after) == 60


def test_a_point_in_flight_when_two_runs_died_is_not_tried_again(study_dir, toy_main):
    code, _, _ = toy_main("study", "toy_study.yaml", "--no-progress", "--budget", "6", "--run-dir", "probe")
    points = [r[1] for r in rows_of(study_dir / "probe")]
    code, _, _ = toy_main("study", "toy_study.yaml", "--no-progress", "--budget", "1")
    poison = points[3]
    with sqlite3.connect(study_dir / "runs" / "toy_study" / "latest" / "run.sqlite") as db:  # as two kill -9 would leave it
        db.execute("INSERT INTO inflight VALUES (?, 2)", (poison,))
    code, out, err = toy_main("study", "toy_study.yaml", "--resume", "--json", "--no-progress", "--budget", "6")
    assert code == 0, err
    failed = {r[1]: r[3] for r in rows_of(study_dir / "runs" / "toy_study" / "latest") if r[3] is not None}
    assert failed == {poison: "in flight when 2 runs died; not retried"}


def test_resume_refuses_a_different_study_unless_forced(study_dir, toy_main):
    code, _, _ = toy_main("study", "toy_study.yaml", "--no-progress", "--budget", "5")
    narrower = ("variables=[{name: ratio_target, lower: 5, upper: 19, start: 10},"
                " {name: power_W, lower: 10000, upper: 80000, start: 60000, unit: W}]")
    for change, section in ((["--set", narrower], "variables"), (["--set", "objective={acceleration: 1}"], "objective"),
                            (["--set", "seed=2"], "seed")):
        code, _, err = toy_main("study", "toy_study.yaml", "--resume", "--no-progress", "--budget", "8", *change)
        line = one_error_line(err)
        assert code == 2 and f"differs from the recorded run in {section}" in line and "--force" in line
    assert len(rows_of(study_dir / "runs" / "toy_study" / "latest")) == 5  # refused: nothing evaluated
    code, _, err = toy_main("study", "toy_study.yaml", "--resume", "--force", "--no-progress", "--budget", "8",
                            "--set", "seed=2")
    assert code == 0, err
    recorder = Recorder(study_dir / "runs" / "toy_study" / "latest", read_only=True)
    assert [entry["changed"] for entry in recorder.meta("forced_resumes")] == [["seed"]]
    code, _, err = toy_main("study", "toy_study.yaml", "--resume", "--no-progress", "--budget", "9", "--set", "seed=2")
    assert code == 0, err  # the forced fingerprint is the run's from now on
    code, _, _ = toy_main("study", "toy_study.yaml", "--resume", "--no-progress", "--budget", "10", "--workers", "2")
    assert code == 2  # seed back to 1: a different problem again


def test_a_larger_budget_or_other_workers_resume_the_same_study(study_dir, toy_main):
    code, _, _ = toy_main("study", "toy_study.yaml", "--no-progress", "--budget", "5")
    code, out, err = toy_main("study", "toy_study.yaml", "--resume", "--json", "--no-progress", "--budget", "9",
                              "--workers", "2", "--set", "evaluation_timeout_s=30")
    assert code == 0, err
    assert json.loads(out)["evaluations"] == 9


def test_no_helper_outlives_a_study(study_dir, toy_main):
    earlier = descendants(os.getpid())
    code, _, _ = toy_main("study", "toy_study.yaml", "--no-progress", "--budget", "9", "--workers", "2")
    assert code == 0 and alive(descendants(os.getpid()) - earlier) == set()


def test_ctrl_c_of_a_sweep_stops_every_member_cleanly(study_dir, toy_main):
    (study_dir / "sweep.yaml").write_text("extends: toy_study.yaml\nname: toysweep\nbudget: 30\nsweep: {role: gear, "
                                          "designs: [{ratio: 11.0}, {ratio: 14.0}], labels: [r11, r14]}\n")
    process = start_cli("study", "sweep.yaml", "--no-progress", "--json", "--workers", "2", cwd=study_dir, env=SLOW,
                        stdout=-1)
    wait_rows(study_dir / "runs" / "toysweep" / "latest" / "r14", 5, process)
    helpers = descendants(process.pid)
    os.killpg(process.pid, signal.SIGINT)
    out, err = process.communicate(timeout=60)
    assert process.returncode == 130 and err == "evmdo: interrupted; resume with --resume\n" and out == ""
    assert wait_gone(helpers) == set()
    for member in ("r11", "r14"):
        recorder = Recorder(study_dir / "runs" / "toysweep" / "latest" / member, read_only=True)
        assert "interrupted" in recorder.meta("finished")["stop_reason"]  # each member recorded that it stopped
    code, out, err = toy_main("study", "sweep.yaml", "--resume", "--json", "--no-progress", "--workers", "2")
    assert code == 0, err
    assert [m["evaluations"] for m in json.loads(out)["members"]] == [30, 30]
