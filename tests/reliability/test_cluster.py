"""Dask: an unreachable scheduler is one line and leaves nothing; a lost one stops the study resumably."""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import time

import pytest

from evmdo.study.recorder import Recorder
from evmdo_test_support.processes import ENV, cli, descendants, one_error_line, start_cli, wait_gone, wait_rows

pytest.importorskip("distributed")
pytestmark = pytest.mark.reliability


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def test_an_unreachable_scheduler_is_one_line_and_leaves_nothing(study_dir):
    result = cli("study", "toy_study.yaml", "--no-progress", "--scheduler", f"tcp://127.0.0.1:{free_port()}",
                 "--set", "scheduler_timeout_s=1", cwd=study_dir)
    line = one_error_line(result.stderr)
    assert result.returncode == 2 and "no Dask scheduler there (connection refused)" in line
    assert not (study_dir / "runs").exists()


def _cluster(port: int, env: dict) -> list[subprocess.Popen]:
    common = dict(env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    scheduler = subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_scheduler", "--host", "127.0.0.1",
                                  "--port", str(port), "--no-dashboard"], **common)
    worker = subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_worker", f"tcp://127.0.0.1:{port}",
                               "--nworkers", "1", "--nthreads", "2", "--no-dashboard"], **common)
    return [scheduler, worker]


def wait_listening(port: int, process: subprocess.Popen, timeout: float = 60.0) -> None:
    """Until the scheduler accepts connections: its start (a Python process importing distributed) can take
    longer than the study's scheduler timeout on a loaded machine, and the test is about losing it, not finding it."""
    deadline = time.time() + timeout
    while time.time() < deadline and process.poll() is None:
        try:
            socket.create_connection(("127.0.0.1", port), timeout=1.0).close()
            return
        except OSError:
            time.sleep(0.1)
    raise AssertionError(f"the Dask scheduler on port {port} did not start within {timeout:g} s (exit code {process.poll()})")


def test_a_lost_scheduler_stops_the_study_resumably(study_dir, toy_main):
    port, env = free_port(), {**ENV, "EVMDO_TOY_SLEEP_S": "0.05"}
    cluster = _cluster(port, env)
    try:
        wait_listening(port, cluster[0])
        run_dir = study_dir / "runs" / "toy_study" / "latest"
        study = start_cli("study", "toy_study.yaml", "--no-progress", "--json", "--scheduler", f"tcp://127.0.0.1:{port}",
                          "--set", "scheduler_timeout_s=3", cwd=study_dir, env=env, stdout=-1)
        assert wait_rows(run_dir, 8, study, timeout=90) >= 8, study.stderr.read() if study.poll() is not None else ""
        helpers = descendants(study.pid)
        os.killpg(cluster[0].pid, signal.SIGKILL)
        lost = time.time()
        out, err = study.communicate(timeout=60)
        assert time.time() - lost < 20  # detected within the timeout (and the connection's own)
        line = one_error_line(err)
        assert study.returncode == 2 and "lost the Dask scheduler" in line and "--resume" in line and out == ""
        assert wait_gone(helpers) == set()
    finally:
        for process in cluster:
            os.killpg(process.pid, signal.SIGKILL)
            process.wait()
    before = [r["point"] for r in Recorder(run_dir, read_only=True).rows()]
    code, out, err = toy_main("study", "toy_study.yaml", "--resume", "--json", "--no-progress")  # locally, this time
    after = [r["point"] for r in Recorder(run_dir, read_only=True).rows()]
    assert code == 0, err
    assert after[:len(before)] == before and len(set(after)) == len(after) == json.loads(out)["evaluations"] == 60
