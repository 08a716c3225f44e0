"""Runs on a read-only disk: the report only reads them; a study that cannot write says so in one line.

Root ignores permission bits, so as root the commands run as the unprivileged user ``nobody``
(``setpriv``); the run is made read-only by ownership then, by ``chmod`` otherwise.
"""

from __future__ import annotations

import os
import shutil
import stat
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest

from evmdo_test_support.processes import ENV, one_error_line, snapshot

pytestmark = pytest.mark.reliability

DATA = Path(__file__).resolve().parents[1] / "data"
NOBODY = 65534


def _not_world_searchable(path: Path) -> Path | None:
    """The first folder on the way to ``path`` that other users cannot enter (a checkout in a private folder)."""
    for folder in [*reversed(path.resolve().parents), path.resolve()]:
        if not folder.stat().st_mode & stat.S_IXOTH:
            return folder
    return None


def _as_reader(*args: str, cwd: Path, writable: Path) -> subprocess.CompletedProcess:
    command = [sys.executable, "-m", "evmdo_test_support.cli", *args]
    if os.geteuid() == 0:
        if shutil.which("setpriv") is None:
            pytest.skip("running as root without setpriv: cannot take write permission away")
        hidden = _not_world_searchable(Path(sys.executable).parent)
        if hidden is not None:
            pytest.skip(f"the unprivileged user cannot reach this checkout: {hidden} is not world-searchable")
        command = ["setpriv", f"--reuid={NOBODY}", f"--regid={NOBODY}", "--clear-groups", *command]
    env = {**ENV, "MPLCONFIGDIR": str(writable / ".matplotlib"), "HOME": str(writable)}
    return subprocess.run(command, cwd=cwd, env=env, capture_output=True, text=True, timeout=120)


def _give_font_cache(config_dir: Path) -> None:
    """The reader's matplotlib folder with the font list this process uses, as a user who has drawn before
    has one: without it every reader process that imports matplotlib scans the system's fonts again."""
    import matplotlib
    from matplotlib import font_manager  # noqa: F401  (writes the list to the cache folder if it is not there)

    config_dir.mkdir()
    config_dir.chmod(0o777)
    for cached in Path(matplotlib.get_cachedir()).glob("fontlist-*.json"):
        shutil.copy(cached, config_dir / cached.name)
        (config_dir / cached.name).chmod(0o666)


@pytest.fixture
def read_only_run(toy_main):
    """A finished toy run in a folder the reader cannot write, and a folder it can."""
    base = Path(tempfile.mkdtemp(prefix="evmdo-ro-", dir="/tmp"))
    try:
        for name in ("toy_study.yaml", "toy_vehicle.yaml"):
            shutil.copy(DATA / name, base)
        code, _, err = toy_main("study", str(base / "toy_study.yaml"), "--no-progress", "--budget", "6",
                                "--run-dir", str(base / "run"))
        assert code == 0, err
        writable = base / "out"
        writable.mkdir()
        writable.chmod(0o777)
        _give_font_cache(writable / ".matplotlib")
        for path in [base, *base.rglob("*")]:
            if path == writable or writable in path.parents:
                continue
            mode = 0o555 if path.is_dir() else 0o444
            path.chmod(mode if os.geteuid() != 0 else mode | stat.S_IWUSR)  # root owns it: nobody cannot write
        base.chmod(0o755 if os.geteuid() == 0 else 0o555)
        yield base, writable
    finally:
        for path in [base, *base.rglob("*")]:
            path.chmod(0o755 if path.is_dir() else 0o644)
        shutil.rmtree(base)


def test_report_of_a_read_only_run(read_only_run):
    base, writable = read_only_run
    before = snapshot(base / "run")
    result = _as_reader("report", str(base / "run"), cwd=writable, writable=writable)
    line = one_error_line(result.stderr)
    assert result.returncode == 2 and "cannot write the report here" in line and "--output" in line
    result = _as_reader("report", str(base / "run"), "--output", str(writable / "report"), cwd=writable,
                        writable=writable)
    assert result.returncode == 0, result.stderr
    assert "## Scores, baseline against optimum" in (writable / "report" / "report.md").read_text()
    assert snapshot(base / "run") == before  # not a byte written, no -wal or -shm file created


def test_a_study_that_cannot_write_its_run(read_only_run):
    base, writable = read_only_run
    result = _as_reader("study", str(base / "toy_study.yaml"), "--no-progress", "--run-dir", str(base / "new"),
                        cwd=writable, writable=writable)
    assert result.returncode == 2 and "cannot create the run directory" in one_error_line(result.stderr)
    before = snapshot(base / "run")
    result = _as_reader("study", str(base / "toy_study.yaml"), "--no-progress", "--resume", "--budget", "9",
                        "--run-dir", str(base / "run"), cwd=writable, writable=writable)
    line = one_error_line(result.stderr)
    assert result.returncode == 2 and str(base / "run") in line
    assert snapshot(base / "run") == before
