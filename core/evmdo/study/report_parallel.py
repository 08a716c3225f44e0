"""A report's sections on two cores: the lap simulator's figures of the optimum shared with a forked child.

Rendering figures is most of a report's time, and the simulator's own figures (speed and
track map, g-g, energy and charge) are as slow as all the core's figures together. Once the
baseline and the optimum are simulated, a forked child builds the sections given to it while
this process builds every other section; the Markdown keeps the sections' order. A
:class:`SharedSection` among the child's (a section made of figures, each a separate
:class:`evmdo.plotting.PlotJob`) is shared instead: both processes take its figures, costliest
first, from one counter, this process once its own sections are built, so neither waits for the
other at the end. The child only draws and writes figure files (it does not touch the run's
database); if it fails in any way, what it did not send back is built here instead, so an error
surfaces as it would without the child.
"""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from ..lifeline import die_with_parent, name_process, quiet_child
from ..plotting import PlotJob
from .report_context import ReportContext

SectionBuilder = Callable[[ReportContext], list[str]]
CHILD_TIMEOUT_S = 300.0  # far beyond its figures' seconds: a child that takes longer is stuck, not slow


class SharedSection:
    """A section made of figures that two processes can draw: ``jobs(context)`` lists them (None: the
    section is left out), ``blocks(context, written)`` makes its Markdown from the files, in order.
    Called as a builder, it draws every figure here, in order."""

    def __init__(self, jobs: Callable[[ReportContext], list[PlotJob] | None],
                 blocks: Callable[[ReportContext, list[Path]], list[str]], name: str):
        self.jobs, self.blocks = jobs, blocks
        self.__name__ = name  # as a builder function's: what benchmarks and messages call it

    def __call__(self, context: ReportContext) -> list[str]:
        jobs = self.jobs(context)
        return [] if jobs is None else self.blocks(context, [path for job in jobs for path in job.draw()])


def _take(counter, order: list[tuple[int, int]], jobs: dict[int, list[PlotJob]], drawn: dict[tuple[int, int], list[Path]]):
    """Draw figures from the shared ``counter`` until none is left (the counter is the next one's rank)."""
    while True:
        with counter.get_lock():
            rank = counter.value
            counter.value += 1
        if rank >= len(order):
            return
        section, index = order[rank]
        drawn[(section, index)] = jobs[section][index].draw()


def _child(connection, parent_pid: int, builders: Sequence[SectionBuilder], context: ReportContext,
           counter, order, jobs) -> None:
    die_with_parent(parent_pid)
    name_process("evmdo-report")
    quiet_child()
    drawn: dict[tuple[int, int], list[Path]] = {}
    try:
        whole = [builder(context) for builder in builders]
        _take(counter, order, jobs, drawn)
        connection.send(("done", whole, drawn))
    except BaseException as error:  # noqa: BLE001 - the parent builds these sections itself and shows the error
        connection.send(("error", repr(error), drawn))
    finally:
        connection.close()
        os._exit(0)  # skip the parent's exit handlers, copied by the fork


def build_sections(context: ReportContext, builders: Sequence[SectionBuilder],
                   in_child: Sequence[SectionBuilder]) -> list[list[str]]:
    """Every builder's blocks, in order; those in ``in_child`` are built in a forked child (a
    :class:`SharedSection`'s figures shared between both) when the run has an optimum to draw."""
    forked = [b for b in builders if b in in_child] if context.best is not None and hasattr(os, "fork") else []
    if not forked:
        return [builder(context) for builder in builders]
    context.simulated()  # once, before the fork: both processes read it
    shared = [b for b in forked if isinstance(b, SharedSection)]
    whole = [b for b in forked if not isinstance(b, SharedSection)]
    jobs = {id(b): b.jobs(context) for b in shared}  # listed before the fork: both processes hold the same
    listed = {section: items for section, items in jobs.items() if items is not None}
    order = sorted(((section, index) for section, items in listed.items() for index in range(len(items))),
                   key=lambda key: -listed[key[0]][key[1]].cost)
    fork = multiprocessing.get_context("fork")
    counter = fork.Value("i", 0)
    parent, child = fork.Pipe(duplex=False)
    process = fork.Process(target=_child, args=(child, os.getpid(), whole, context, counter, order, listed), daemon=True)
    process.start()
    child.close()
    drawn: dict[tuple[int, int], list[Path]] = {}
    answer: tuple[Any, ...] = ("error", None, {})
    try:
        blocks = {id(b): b(context) for b in builders if b not in forked}
        _take(counter, order, listed, drawn)
        try:
            if parent.poll(CHILD_TIMEOUT_S):
                answer = parent.recv()
        except (EOFError, OSError):  # the child died
            pass
    finally:
        parent.close()
        process.join(timeout=1.0)
        if process.is_alive():  # stuck (e.g. a lock another thread held at the fork): its sections are built here
            process.kill()
            process.join()
    kind, payload, child_drawn = answer
    drawn.update(child_drawn or {})
    if kind == "done" and payload is not None:
        blocks.update({id(b): result for b, result in zip(whole, payload)})
    else:
        blocks.update({id(b): b(context) for b in whole})
    for section in shared:
        items = jobs[id(section)]
        if items is None:
            blocks[id(section)] = []
            continue
        written = [path for index, job in enumerate(items)  # what the child did not send back is drawn here
                   for path in (drawn[(id(section), index)] if (id(section), index) in drawn else job.draw())]
        blocks[id(section)] = section.blocks(context, written)
    return [blocks[id(b)] for b in builders]
