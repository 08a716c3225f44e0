"""Run directories: a new timestamped run each time, `latest`, --overwrite, --resume, an unreachable scheduler."""

from __future__ import annotations

import json
import os
import socket
import sqlite3

import pytest

from evmdo.runs.layout import latest_run, point_latest, remove_run
from evmdo_test_support.processes import snapshot

STUDY = ("study", "toy_study.yaml", "--no-progress", "--json")


def _runs(folder):
    return sorted(p.name for p in (folder / "runs" / "toy_study").iterdir() if p.name != "latest")


def test_every_run_gets_a_new_timestamped_directory_and_latest_follows(toy_folder, toy):
    first = json.loads(toy(*STUDY)[1])
    second = json.loads(toy(*STUDY)[1])  # a second run just works
    assert first["run_dir"] != second["run_dir"] and len(_runs(toy_folder)) == 2
    pointer = toy_folder / "runs" / "toy_study" / "latest"
    assert pointer.is_symlink() and os.readlink(pointer) == os.path.basename(second["run_dir"])
    assert latest_run(toy_folder / "runs" / "toy_study").name == os.path.basename(second["run_dir"])
    assert (pointer / "run.sqlite").is_file()


def test_latest_falls_back_to_a_text_file_where_symlinks_fail(tmp_path, monkeypatch):
    (tmp_path / "2026-01-01T000000Z").mkdir()

    def no_symlinks(*_args, **_kwargs):
        raise OSError("symlinks are not supported here")
    monkeypatch.setattr("pathlib.Path.symlink_to", no_symlinks)
    point_latest(tmp_path, tmp_path / "2026-01-01T000000Z")
    assert (tmp_path / "latest").read_text().strip() == "2026-01-01T000000Z"
    assert latest_run(tmp_path) == tmp_path / "2026-01-01T000000Z"


def test_bad_input_leaves_no_run_directory_and_keeps_latest(toy_folder, toy):
    toy(*STUDY)
    before = snapshot(toy_folder)
    code, out, err = toy(*STUDY, "--set", "variables=[]")
    assert code == 2 and out == "" and len(err.strip().splitlines()) == 1
    assert snapshot(toy_folder) == before and len(_runs(toy_folder)) == 1


def test_an_unreachable_scheduler_is_one_line_exit_2_and_leaves_nothing(toy_folder, toy):
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    code, out, err = toy(*STUDY, "--scheduler", f"tcp://127.0.0.1:{port}")
    assert code == 2 and out == "" and len(err.strip().splitlines()) == 1
    assert "no Dask scheduler there" in err
    assert not (toy_folder / "runs").exists()


def test_resume_of_a_finished_run_is_a_no_op_that_says_so(toy_folder, toy):
    first = json.loads(toy(*STUDY)[1])
    run_dir = toy_folder / first["run_dir"]
    with sqlite3.connect(run_dir / "run.sqlite") as db:
        rows = db.execute("SELECT COUNT(*) FROM evaluations").fetchone()[0]
    before = snapshot(run_dir)
    code, out, err = toy(*STUDY, "--resume")  # of latest
    again = json.loads(out)
    assert code == 0 and "already finished" in err and "nothing to do" in err
    assert again["already_finished"] is True and again["replayed_evaluations"] == 0
    assert again["wall_s"] == first["wall_s"]  # the study's recorded time, not a replay's
    assert again["best"] == first["best"] and again["evaluations"] == rows
    assert snapshot(run_dir) == before  # nothing was written


def test_resume_with_a_larger_budget_continues_the_finished_run(toy_folder, toy):
    first = json.loads(toy(*STUDY)[1])
    code, out, err = toy(*STUDY, "--resume", "--budget", "12")
    assert code == 0, err
    resumed = json.loads(out)
    assert resumed["run_dir"].endswith(os.path.basename(first["run_dir"]))
    assert resumed["evaluations"] == 12 and resumed["replayed_evaluations"] == 8 and "already_finished" not in resumed


def test_resume_without_a_run_is_one_line(toy_folder, toy):
    code, _, err = toy(*STUDY, "--resume")
    assert code == 2 and "no run of study 'toy_study' to resume" in err


def test_an_explicit_run_dir_refuses_a_recorded_run_and_overwrite_replaces_it(toy_folder, toy):
    assert toy(*STUDY, "--run-dir", "mine", "--budget", "5")[0] == 0
    code, _, err = toy(*STUDY, "--run-dir", "mine")
    assert code == 2 and "--overwrite" in err and "--resume" in err
    (toy_folder / "mine" / "notes.txt").write_text("the team's own notes")
    code, out, err = toy(*STUDY, "--run-dir", "mine", "--overwrite")
    assert code == 0, err
    assert json.loads(out)["evaluations"] == 8 and json.loads(out)["replayed_evaluations"] == 0
    assert (toy_folder / "mine" / "notes.txt").read_text() == "the team's own notes"


def test_overwrite_of_a_run_dir_that_does_not_exist_yet_just_runs(toy_folder, toy):
    code, out, err = toy(*STUDY, "--run-dir", "new", "--overwrite", "--budget", "5")
    assert code == 0, err  # was: "file not found", after the start point was evaluated
    assert json.loads(out)["evaluations"] == 5 and (toy_folder / "new" / "run.sqlite").is_file()


def test_overwrite_refuses_what_is_not_an_evmdo_run(toy_folder, toy):
    (toy_folder / "other").mkdir()
    (toy_folder / "other" / "run.sqlite").write_bytes(b"someone else's database" * 50)
    before = snapshot(toy_folder)
    code, _, err = toy(*STUDY, "--run-dir", "other", "--overwrite")
    assert code == 2 and "not an evmdo run database" in err
    assert snapshot(toy_folder) == before
    code, _, err = toy(*STUDY, "--overwrite")
    assert code == 2 and "--overwrite" in err  # the default is a new directory: nothing to overwrite


def test_overwrite_deletes_only_what_evmdo_wrote(toy_folder, toy):
    assert toy(*STUDY, "--run-dir", "mine", "--report", "--format", "png,svg")[0] == 0
    run = toy_folder / "mine"
    (run / "photo.png").write_bytes(b"not a figure the report links")
    (run / "data").mkdir()
    (run / "data" / "keep.csv").write_text("1,2\n")
    (run / "optimum").mkdir()  # the simulator's lap figures go into a folder the report links
    (run / "optimum" / "lap.png").write_bytes(b"png")
    (run / "optimum" / "lap.pdf").write_bytes(b"pdf")
    (run / "notes").mkdir()
    (run / "notes" / "mine.png").write_bytes(b"a user's own figure in a folder of their own")
    with open(run / "report.md", "a") as report:
        report.write("\n![lap](optimum/lap.png) [elsewhere](../../outside.png) [web](https://example.org/x.png)\n")
    (toy_folder / "outside.png").write_bytes(b"outside the run")
    removed = {str(p.relative_to(run)) for p in remove_run(run)}
    assert {"run.sqlite", "report.md", "report.html", "convergence.png", "convergence.svg", "optimum/lap.png",
            "optimum/lap.pdf"} <= removed
    assert sorted(p.name for p in run.iterdir()) == ["data", "notes", "photo.png"]
    assert (toy_folder / "outside.png").is_file() and (run / "notes" / "mine.png").is_file()


def test_a_sweep_gets_a_timestamped_directory_and_reads_back(toy_folder, toy, tmp_path):
    (toy_folder / "sweep.yaml").write_text("extends: toy_study.yaml\nname: toysweep\nbudget: 5\nsweep: {role: gear, "
                                           "designs: [{ratio: 11.0}, {ratio: 14.0}], labels: [r11, r14]}\n")
    sweep = ("study", "sweep.yaml", "--no-progress", "--json", "--workers", "2")
    code, out, err = toy(*sweep)
    assert code == 0, err
    first = json.loads(out)
    latest = toy_folder / "runs" / "toysweep" / "latest"
    assert os.readlink(latest) == os.path.basename(first["run_dir"]) and (latest / "r14" / "run.sqlite").is_file()
    code, out, err = toy(*sweep, "--resume")
    again = json.loads(out)
    assert code == 0 and "already finished" in err and again["already_finished"] and again["wall_s"] == first["wall_s"]
    code, out, _ = toy("runs", "show", "runs/toysweep", "--json")
    shown = json.loads(out)
    assert shown["study"] == "toysweep" and shown["evaluations"] == 10 and len(shown["members"]) == 2
    assert shown["wall_s"] == pytest.approx(first["wall_s"], abs=1e-3)
    code, _, err = toy("runs", "export", "runs/toysweep", "--csv", str(tmp_path / "sweep.csv"))
    lines = (tmp_path / "sweep.csv").read_text().splitlines()
    assert code == 0 and lines[0].startswith("member,id,") and len(lines) == 11
    assert {line.split(",")[0] for line in lines[1:]} == {"r11", "r14"}
