"""``evmdo study --report``: the report's process, forked once the baseline is scored (evmdo.cli.report_ahead).

It writes the same report as ``evmdo report RUN_DIR``; when it fails the main process writes the
report itself, so the result or the error is the one it would be without it; and it never outlives
the command.
"""

from __future__ import annotations

import json
import multiprocessing
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from evmdo import plugins
from evmdo.cli.report_ahead import ReportAhead
from evmdo.errors import InputError
from evmdo.study import report as report_module
from evmdo.testing import blocked_plugin_manager
from evmdo_test_support import toy_vehicle
from evmdo_test_support.in_process import in_process_cli

TESTS = Path(__file__).resolve().parent
STUDY = ("study", "toy_study.yaml", "--no-progress", "--json", "--report", "--run-dir")


@pytest.fixture
def toy(tmp_path: Path, monkeypatch, capsys):
    """``evmdo ARGS`` in this process, in a folder with the toy study (budget 8) and the toy plugins."""
    shutil.copy(TESTS / "data" / "toy_vehicle.yaml", tmp_path)
    (tmp_path / "toy_study.yaml").write_text((TESTS / "data" / "toy_study.yaml").read_text().replace("budget: 60", "budget: 8"))
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(plugins, "_default", blocked_plugin_manager(toy_vehicle))
    return in_process_cli(capsys)


def _writers(monkeypatch, log: Path, fail_in_child: bool = False, error: Exception | None = None) -> None:
    """Wrap write_report: each call appends its process id to ``log`` (and may fail as asked)."""
    original, test_pid = report_module.write_report, os.getpid()

    def write_report(*args, **kwargs):
        with open(log, "a") as handle:
            handle.write(f"{os.getpid()}\n")
        if error is not None or (fail_in_child and os.getpid() != test_pid):
            raise error or RuntimeError("the report's process failed")
        return original(*args, **kwargs)
    monkeypatch.setattr(report_module, "write_report", write_report)


def test_the_forked_process_writes_the_report_evmdo_report_writes(toy, tmp_path, monkeypatch):
    log = tmp_path / "writers.txt"
    _writers(monkeypatch, log)
    code, out, err = toy(*STUDY, "run")
    assert code == 0, err
    assert [int(pid) for pid in log.read_text().split()] != [os.getpid()]  # not written by this process
    assert json.loads(out)["report"] == str(Path("run") / "report.md")
    first = {name: (tmp_path / "run" / name).read_text() for name in ("report.md", "report.html")}
    assert toy("report", "run")[0] == 0  # the same run's report, written again here
    assert {name: (tmp_path / "run" / name).read_text() for name in first} == first
    assert multiprocessing.active_children() == []


def test_a_failed_report_process_leaves_the_report_to_the_main_process(toy, tmp_path, monkeypatch):
    log = tmp_path / "writers.txt"
    _writers(monkeypatch, log, fail_in_child=True)
    code, out, err = toy(*STUDY, "run")
    assert code == 0, err
    writers = [int(pid) for pid in log.read_text().split()]
    assert len(writers) == 2 and writers[0] != os.getpid() and writers[1] == os.getpid()
    assert (tmp_path / "run" / "report.md").is_file() and (tmp_path / "run" / "report.html").is_file()


def test_a_report_error_reads_as_it_would_without_the_process(toy, tmp_path, monkeypatch):
    error = InputError("no figure format 'tiff'", key="--format")
    _writers(monkeypatch, tmp_path / "writers.txt", error=error)
    code, out, err = toy(*STUDY, "run")
    assert code == 2 and out == ""
    assert err.strip().splitlines() == [f"evmdo: error: {error}"]  # once: the main process's own
    assert multiprocessing.active_children() == []


def test_an_unused_report_process_is_stopped():
    with ReportAhead(blocked_plugin_manager(toy_vehicle)) as ahead:
        ahead.start()
        assert len(multiprocessing.active_children()) == 1
    assert multiprocessing.active_children() == []
    disabled = ReportAhead(blocked_plugin_manager(toy_vehicle), enabled=False)
    disabled.start()
    assert multiprocessing.active_children() == []


def test_the_main_process_imports_no_plotting_library(tmp_path):
    """The point of the process: matplotlib is imported there, not on the main process's critical path."""
    shutil.copy(TESTS / "data" / "toy_vehicle.yaml", tmp_path)
    (tmp_path / "toy_study.yaml").write_text((TESTS / "data" / "toy_study.yaml").read_text().replace("budget: 60", "budget: 8"))
    probe = ("import sys\n"
             "from evmdo import plugins\n"
             "from evmdo.cli.main import main\n"
             "from evmdo.testing import blocked_plugin_manager\n"
             "from evmdo_test_support import toy_vehicle\n"
             "plugins._default = blocked_plugin_manager(toy_vehicle)\n"
             f"code = main({list(STUDY) + ['run']!r})\n"
             "print('matplotlib' in sys.modules, code)")
    env = {**os.environ, "PYTHONPATH": str(TESTS) + os.pathsep + os.environ.get("PYTHONPATH", "")}
    done = subprocess.run([sys.executable, "-c", probe], cwd=tmp_path, env=env, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip().splitlines()[-1] == "False 0"
    assert (tmp_path / "run" / "report.md").is_file()
