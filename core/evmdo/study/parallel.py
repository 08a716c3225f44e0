"""Where system evaluations run: a pool of forked worker processes, or a Dask cluster.

Every evaluation runs outside the main process, one worker process even for one worker, so a
design that crashes its model (a segfault, ``os._exit``, a hang) costs that evaluation only:
the worker is replaced, the evaluation is answered with a :class:`Failure` saying why, and
the study goes on. The main process keeps NOMAD's conversation and the recorder.

A map hands each idle worker a chunk of the items in one message (guided self-scheduling: a
share of what is left, so a long map takes few round trips and its end still balances item by
item). The worker answers item by item, so each result is
recorded as soon as it exists and a crash or hang costs only the item that was running; the
chunk's items it had not started go back to the queue, to a fresh worker.
"""

from __future__ import annotations

import multiprocessing
import os
import time
from collections import deque
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from multiprocessing.connection import wait
from typing import Any

from .. import timeline
from ..lifeline import FreezeSchedule, describe_exception, die_with_parent, exit_reason, freeze_heap, name_process, quiet_child, stopping

OnDone = Callable[[int, Any], None]
"""Called with (item index, result or Failure) as each item finishes, in completion order."""


@dataclass(frozen=True)
class Failure:
    """An item that produced no result: the worker crashed or hung, or the function raised."""

    reason: str


def _worker(connection, parent_pid: int, function: Callable, inherited: list) -> None:
    die_with_parent(parent_pid)
    name_process("evmdo-worker")
    timeline.stamp("worker.start")
    quiet_child()
    for other in inherited:  # the other workers' pipe ends, copied by the fork
        other.close()
    # Two workers with multi-threaded BLAS each oversubscribe the cores: on the 2-core reference
    # machine that turned a 1.85x speed-up into a 0.86x slow-down. The models' matrices are small.
    from threadpoolctl import threadpool_limits

    threadpool_limits(limits=1)
    freeze_heap()  # what the fork copied lives as long as the worker: full collections need not scan it
    timeline.stamp("worker.ready")
    try:
        _serve(connection, function)
    except KeyboardInterrupt:  # SIGTERM between items
        pass
    os._exit(0)  # skip the parent's exit handlers, copied by the fork


NOT_STARTED = None
"""A reply's status for a chunk item the worker did not start (it was asked to stop): the item goes back to the queue."""


def _serve(connection, function: Callable) -> None:
    stop = False
    heap = FreezeSchedule()  # what the first items build (caches, warm-up tables) is frozen too
    while not stop:
        try:
            message = connection.recv()
        except (EOFError, OSError):
            break
        if message is None or stopping():
            break
        timeline.stamp("worker.recv", len(message))
        for position, (index, item) in enumerate(message):  # a chunk: answered item by item
            if stop or stopping():  # asked to stop: the rest of the chunk goes back to the parent's queue
                for later, _ in message[position:]:
                    connection.send((later, NOT_STARTED, "not started"))
                return
            timeline.stamp("worker.eval", index)
            try:
                reply = (index, True, function(item))
            except KeyboardInterrupt:  # SIGTERM (see evmdo.lifeline.quiet_child): answer, then stop
                reply, stop = (index, False, "evaluation process stopped by SIGTERM"), True
            except BaseException as error:  # anything a model raises is that item's failure
                reply = (index, False, describe_exception(error))
            timeline.stamp("worker.done", index)
            try:
                connection.send(reply)
            except (EOFError, OSError):  # the parent is gone or stopped listening
                return
            except Exception as error:  # e.g. a result that does not pickle
                connection.send((index, False, f"result could not be returned: {describe_exception(error)}"))
            heap.item_done()  # after the reply: the parent does not wait for it
        stop = stop or stopping()


class _Worker:
    def __init__(self, context, function: Callable, others: list[_Worker]):
        self.connection, child = context.Pipe(duplex=True)
        inherited = [w.connection for w in others]
        self.process = context.Process(target=_worker, args=(child, os.getpid(), function, inherited), daemon=False)
        self.process.start()
        child.close()
        self.outstanding: deque[int] = deque()  # the chunk's items not answered yet; the first one is running
        self.deadline = 0.0

    def stop(self, grace_s: float = 0.0) -> None:
        """Stop the worker: at once, or after asking it (SIGTERM) and waiting up to ``grace_s``."""
        if self.process.is_alive():
            if grace_s > 0:
                self.process.terminate()
                self.process.join(timeout=grace_s)
            if self.process.is_alive():
                self.process.kill()
        self.process.join()
        self.connection.close()


def chunk_sizes(items: int, workers: int) -> list[int]:
    """``items`` split as evenly as possible over at most ``workers`` chunks, larger chunks first."""
    count = max(1, min(items, workers))
    return [items // count + (1 if k < items % count else 0) for k in range(count)] if items else []


class IsolatedPool:
    """Forked workers that inherit ``function`` (no pickling of models), one chunk of items each at a time.

    An item still running after ``timeout_s`` is stopped (its worker killed and replaced) and
    answered with a :class:`Failure`, as is an item whose worker dies; the rest of its chunk is
    evaluated by a fresh worker. ``max_chunk`` caps the items per message (1 for long items,
    such as a sweep's member studies, so that an idle worker always takes the next one).
    """

    def __init__(self, function: Callable, workers: int, timeout_s: float | None = None, stop_grace_s: float = 0.0,
                 max_chunk: int | None = None):
        self.workers = workers
        self.timeout_s = timeout_s
        self.stop_grace_s = stop_grace_s
        self.max_chunk = max_chunk
        self._function = function
        self._context = multiprocessing.get_context("fork")
        self._pool: list[_Worker] = []
        for _ in range(workers):
            self._pool.append(_Worker(self._context, function, self._pool))

    def _replace(self, worker: _Worker) -> _Worker:
        worker.stop()
        others = [w for w in self._pool if w is not worker]
        fresh = self._pool[self._pool.index(worker)] = _Worker(self._context, self._function, others)
        return fresh

    def _dispatch(self, worker: _Worker, chunk: list[int], items: Sequence) -> _Worker:
        """Send the items of ``chunk`` to ``worker`` in one message; one that died while idle is replaced first."""
        message = [(index, items[index]) for index in chunk]
        timeline.stamp("main.send", len(chunk))  # before: the woken worker may run first
        for attempt in range(2):
            try:
                worker.connection.send(message)
                break
            except OSError:
                if attempt:
                    raise
                worker = self._replace(worker)
        worker.outstanding = deque(chunk)
        worker.deadline = time.monotonic() + (self.timeout_s or float("inf"))
        return worker

    def _chunks(self, queue: deque, idle: int) -> list[list[int]]:
        """The next chunk for each of ``idle`` workers: guided self-scheduling, a share of what is left.

        Each chunk is the queue's length over twice the workers (at least one item), so a long map
        takes few round trips while its end still balances item by item: a block of four NOMAD
        points on two workers goes out one item at a time, as a worker that the machine's other
        load slows down must not hold back items that an idle worker could take.
        """
        chunks = []
        for _ in range(idle):
            if not queue:
                break
            size = min(-(-len(queue) // (2 * len(self._pool))), self.max_chunk or len(queue))
            chunks.append([queue.popleft() for _ in range(size)])
        return chunks

    def map(self, items: Sequence, on_done: OnDone | None = None, on_dispatched: Callable[[], None] | None = None) -> list:
        """Evaluate ``items``; ``on_done`` is called as each finishes, ``on_dispatched`` once the first chunks are
        sent (work that must precede every result but need not delay the workers, e.g. a block's in-flight mark)."""
        results: list = [None] * len(items)
        queue = deque(range(len(items)))
        busy: list[_Worker] = []

        arrived: list[int] = []  # finished since the last dispatch: their on_done runs once the idle workers have work

        def finish(index: int, result) -> None:
            results[index] = result
            arrived.append(index)

        def report() -> None:
            while arrived:
                index = arrived.pop(0)
                if on_done is not None:
                    on_done(index, results[index])

        def lose(worker: _Worker, reason: str) -> None:
            """The worker's running item failed; the items it had not started go back to the queue."""
            busy.remove(worker)
            lost = worker.outstanding.popleft()
            queue.extendleft(reversed(worker.outstanding))
            self._replace(worker)
            finish(lost, Failure(reason))

        while queue or busy:
            idle = [w for w in self._pool if w not in busy]
            if queue and idle:
                for worker, chunk in zip(idle, self._chunks(queue, len(idle))):
                    busy.append(self._dispatch(worker, chunk, items))
            if on_dispatched is not None:
                on_dispatched()
                on_dispatched = None
            report()  # (recording a result takes about half a millisecond: an idle worker must not wait for it)
            if not busy:
                break
            soonest = min(w.deadline for w in busy)
            timeout = None if soonest == float("inf") else max(0.0, soonest - time.monotonic())
            ready = wait([w.connection for w in busy], timeout=timeout)
            for worker in list(busy):
                if worker.connection in ready:
                    try:
                        index, ok, payload = worker.connection.recv()
                        timeline.stamp("main.result", index)
                    except (EOFError, OSError):  # the worker died mid-item
                        worker.process.join(timeout=5)
                        lose(worker, f"evaluation process {exit_reason(worker.process.exitcode)}")
                        continue
                    worker.outstanding.remove(index)
                    if ok is NOT_STARTED:
                        queue.appendleft(index)
                    else:
                        finish(index, payload if ok else Failure(payload))
                    if worker.outstanding:  # the next item of its chunk starts now
                        worker.deadline = time.monotonic() + (self.timeout_s or float("inf"))
                    else:
                        busy.remove(worker)
                elif time.monotonic() >= worker.deadline:
                    lose(worker, f"timed out after {self.timeout_s:g} s (evaluation process stopped)")
        report()
        return results

    def close(self) -> None:
        """Stop the workers (an interrupted study does not wait for running items beyond the grace)."""
        for worker in self._pool:  # all at once: the grace, or the exits of killed workers, run in parallel
            if worker.process.is_alive():
                (worker.process.terminate if self.stop_grace_s > 0 else worker.process.kill)()
        for worker in self._pool:
            worker.stop(self.stop_grace_s)
        self._pool = []


def make_executor(function: Callable, workers: int = 1, scheduler: str | None = None, *,
                  timeout_s: float | None = None, scheduler_timeout_s: float = 30.0, stop_grace_s: float = 0.0,
                  max_chunk: int | None = None):
    """A Dask executor for ``scheduler``, else a pool of ``workers`` isolated local processes;
    ``max_chunk`` caps the items one worker (a Dask task) is given at once."""
    if scheduler:
        from .dask_executor import DaskExecutor
        return DaskExecutor(function, scheduler, timeout_s=timeout_s, scheduler_timeout_s=scheduler_timeout_s,
                            max_chunk=max_chunk)
    return IsolatedPool(function, workers, timeout_s=timeout_s, stop_grace_s=stop_grace_s, max_chunk=max_chunk)
