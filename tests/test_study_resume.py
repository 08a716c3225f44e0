"""Resume after kill -9: nothing finished is lost and recorded points are not evaluated again."""

import os
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

from evmdo.study.config import load_study
from evmdo.study.recorder import Recorder
from evmdo.study.runner import run_study
from evmdo.testing import blocked_plugin_manager
from evmdo_test_support import toy_vehicle

TESTS = Path(__file__).parent
STUDY = TESTS / "data" / "toy_study.yaml"


def _rows(run_dir: Path) -> int:
    try:
        with sqlite3.connect(run_dir / "run.sqlite") as db:
            return db.execute("SELECT COUNT(*) FROM evaluations").fetchone()[0]
    except sqlite3.OperationalError:
        return 0


def test_resume_after_kill_9_replays_and_matches_an_uninterrupted_run(tmp_path):
    killed_dir = tmp_path / "killed"
    env = {**os.environ, "EVMDO_TOY_SLEEP_S": "0.05", "PYTHONPATH": str(TESTS) + os.pathsep + os.environ.get("PYTHONPATH", "")}
    process = subprocess.Popen([sys.executable, "-m", "evmdo_test_support.run_toy_study", str(STUDY), str(killed_dir), "new"],
                               env=env, start_new_session=True)
    deadline = time.time() + 60
    while _rows(killed_dir) < 15 and time.time() < deadline and process.poll() is None:
        time.sleep(0.05)
    os.killpg(process.pid, signal.SIGKILL)  # the run and its NOMAD child die at once
    process.wait()
    before = Recorder(killed_dir).rows()
    assert 15 <= len(before) < 60, "the run should have been killed midway"

    config, baseline = load_study(STUDY)
    manager = blocked_plugin_manager(toy_vehicle)
    resumed = run_study(config, baseline, manager, killed_dir, resume=True, progress=False)
    after = Recorder(killed_dir).rows()
    assert [(r["id"], r["point"], r["score"]) for r in after[:len(before)]] == \
           [(r["id"], r["point"], r["score"]) for r in before]  # nothing finished was lost or changed
    assert resumed.replayed == len(before)  # recorded points were answered from the record
    assert len({r["point"] for r in after}) == len(after) == config.budget  # and never evaluated twice

    fresh = run_study(config, baseline, manager, tmp_path / "fresh", progress=False)
    assert resumed.best["variables"] == fresh.best["variables"]
    assert [r["point"] for r in Recorder(tmp_path / "fresh").rows()] == [r["point"] for r in after]
