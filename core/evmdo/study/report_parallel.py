"""A report's sections on two cores: the lap simulator's figures of the optimum in a forked child.

Rendering figures is most of a report's time, and the simulator's own figures (speed and
track map, g-g, energy and charge) are as slow as all the core's figures together. Once the
baseline and the optimum are simulated, a forked child draws those while this process builds
every other section; the Markdown keeps the sections' order. The child only draws and writes
figure files (it does not touch the run's database); if it fails in any way, its sections are
built here instead, so an error surfaces as it would without the child.
"""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Callable, Sequence

from ..lifeline import die_with_parent, name_process, quiet_child
from .report_context import ReportContext

SectionBuilder = Callable[[ReportContext], list[str]]
CHILD_TIMEOUT_S = 300.0  # far beyond its figures' seconds: a child that takes longer is stuck, not slow


def _child(connection, parent_pid: int, builders: Sequence[SectionBuilder], context: ReportContext) -> None:
    die_with_parent(parent_pid)
    name_process("evmdo-report")
    quiet_child()
    try:
        connection.send(("done", [builder(context) for builder in builders]))
    except BaseException as error:  # noqa: BLE001 - the parent builds these sections itself and shows the error
        connection.send(("error", repr(error)))
    finally:
        connection.close()
        os._exit(0)  # skip the parent's exit handlers, copied by the fork


def build_sections(context: ReportContext, builders: Sequence[SectionBuilder],
                   in_child: Sequence[SectionBuilder]) -> list[list[str]]:
    """Every builder's blocks, in order; those in ``in_child`` are built in a forked child when the
    run has an optimum to draw."""
    forked = [b for b in builders if b in in_child] if context.best is not None and hasattr(os, "fork") else []
    if not forked:
        return [builder(context) for builder in builders]
    context.simulated()  # once, before the fork: both processes read it
    fork = multiprocessing.get_context("fork")
    parent, child = fork.Pipe(duplex=False)
    process = fork.Process(target=_child, args=(child, os.getpid(), forked, context), daemon=True)
    process.start()
    child.close()
    try:
        blocks = {id(b): b(context) for b in builders if b not in forked}
        try:
            kind, payload = parent.recv() if parent.poll(CHILD_TIMEOUT_S) else ("error", None)
        except (EOFError, OSError):  # the child died
            kind, payload = "error", None
    finally:
        parent.close()
        process.join(timeout=1.0)
        if process.is_alive():  # stuck (e.g. a lock another thread held at the fork): its sections are built here
            process.kill()
            process.join()
    if kind == "done" and payload is not None:
        blocks.update({id(b): result for b, result in zip(forked, payload)})
    else:
        blocks.update({id(b): b(context) for b in forked})
    return [blocks[id(b)] for b in builders]
