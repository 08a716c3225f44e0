"""``evmdo study --report``: the report written by a process forked before the study, its figures' libraries imported.

Importing the report's modules (matplotlib, about 0.5 s of CPU) used to happen after the study, on
its critical path. The report's process is forked once the baseline is scored, so it inherits every
model and the lap simulator's loaded kernels; it imports the report's modules while the workers
start and loads what a first report loads on its way (``evmdo.study.report.prepare_report``:
plotly, the Agg renderer, the fonts), then waits. When the study ends it writes the report
from the run directory, as ``evmdo report RUN_DIR`` does, and its heap is the small one of before the study. If it fails in any
way (it died, it raised, it hangs), the main process writes the report itself, so an error reads as
it would without this process. Local runs only: a Dask client's threads are not forked.
"""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Sequence
from multiprocessing.connection import Connection
from multiprocessing.process import BaseProcess
from pathlib import Path

from ..lifeline import die_with_parent, name_process, quiet_child
from ..plugins import EvmdoPluginManager

#: How long the main process waits for the report before writing it itself: a stuck process, not a slow one.
REPORT_TIMEOUT_S = 300.0


def _serve(connection: Connection, parent_pid: int, manager: EvmdoPluginManager) -> None:
    die_with_parent(parent_pid)
    name_process("evmdo-report")
    quiet_child()
    try:
        from ..study.report import prepare_report, write_report  # what this process is for: imported while the study runs

        prepare_report()  # and what a first report loads on its way (plotly, Agg, fonts)
        run_dir, formats = connection.recv()
        connection.send(("done", str(write_report(Path(run_dir), manager, formats=formats))))
    except BaseException:  # noqa: BLE001 - the main process writes the report itself and shows the error
        try:
            connection.send(("error", None))
        except OSError:  # the main process is gone or stopped waiting
            pass
    finally:
        connection.close()
        os._exit(0)  # skip the parent's exit handlers, copied by the fork


class ReportAhead:
    """The report's process of one ``evmdo study --report``: :meth:`start` forks it, :meth:`write` uses it.

    A context manager: leaving it stops a process that was not used (the study failed or was
    interrupted). Disabled, or never started (a sweep, a finished run resumed), :meth:`write`
    writes the report in this process.
    """

    def __init__(self, manager: EvmdoPluginManager, enabled: bool = True):
        self.manager = manager
        self.enabled = enabled and hasattr(os, "fork")
        self._process: BaseProcess | None = None
        self._connection: Connection | None = None

    def __enter__(self) -> ReportAhead:
        return self

    def __exit__(self, *exc_info) -> None:
        self.close()

    def start(self) -> None:
        """Fork the report's process (once); it imports the report's modules at once."""
        if not self.enabled or self._process is not None:
            return
        fork = multiprocessing.get_context("fork")
        self._connection, child = fork.Pipe()
        self._process = fork.Process(target=_serve, args=(child, os.getpid(), self.manager), name="evmdo-report")
        self._process.start()
        child.close()

    def write(self, run_dir: Path, formats: Sequence[str]) -> Path:
        """The report of ``run_dir`` (its Markdown file's path), written by the process if it can, else here."""
        answer = self._ask(run_dir, formats)
        if answer is not None:
            return answer
        from ..study.report import write_report

        return write_report(run_dir, self.manager, formats=formats)

    def _ask(self, run_dir: Path, formats: Sequence[str]) -> Path | None:
        if self._connection is None or self._process is None:
            return None
        answer = None
        try:
            self._connection.send((str(run_dir), list(formats)))
            if self._connection.poll(REPORT_TIMEOUT_S):
                answer = self._connection.recv()
                self._process.join(timeout=5.0)  # it exits once it has answered
        except (EOFError, OSError):  # it died
            answer = None
        self.close()
        return Path(answer[1]) if answer is not None and answer[0] == "done" else None

    def close(self) -> None:
        """Stop the process if it still runs."""
        if self._connection is not None:
            self._connection.close()
            self._connection = None
        if self._process is not None:
            if self._process.is_alive():
                self._process.kill()
            self._process.join()
            self._process = None
