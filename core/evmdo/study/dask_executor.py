"""Evaluations on a Dask distributed cluster (``evmdo study ... --scheduler tcp://HOST:PORT``).

The address is checked before anything connects; a scheduler that does not answer within the
study's ``scheduler_timeout_s`` is one error line; a scheduler lost during the study stops it
with everything finished recorded, so ``--resume`` continues once the cluster is back.

Like the local pool, a map sends a chunk of items per task (the block split evenly across the
cluster's threads): a task's scheduling costs more than a fast evaluation. A task answers each
item's exception as that item's failure; a task that fails as a whole (its worker died) or
outlives its chunk's timeout is split, and its items run again one per task, so only the item
that crashes or hangs is recorded as failed.
"""

from __future__ import annotations

import logging
import os
import queue
import socket
import time
from collections.abc import Callable, Sequence
from typing import Any
from urllib.parse import urlsplit

from ..errors import InputError, RunError
from ..lifeline import describe_exception
from .parallel import Failure, OnDone, chunk_sizes

SCHEMES = ("tcp", "tls", "ws", "wss", "ucx", "inproc")


def check_address(address: str) -> str:
    """``address`` as Dask expects it (``tcp://`` by default), or an :class:`InputError`."""
    full = address if "://" in address else f"tcp://{address}"
    try:
        parts = urlsplit(full)
        port = parts.port
    except ValueError as error:
        raise InputError(f"not a scheduler address ({error})", key="--scheduler", value=address) from None
    if parts.scheme not in SCHEMES:
        raise InputError(f"unknown scheme '{parts.scheme}' (use one of {', '.join(SCHEMES)})", key="--scheduler",
                         value=address)
    if parts.scheme != "inproc" and (not parts.hostname or port is None):
        raise InputError("expected SCHEME://HOST:PORT, e.g. tcp://10.0.0.5:8786", key="--scheduler", value=address)
    return full


def probe(address: str, timeout_s: float) -> None:
    """Fail with one line unless something listens at a TCP-based scheduler address (before any run is created)."""
    full = check_address(address)
    parts = urlsplit(full)
    if parts.scheme not in ("tcp", "tls", "ws", "wss") or parts.port is None:
        return  # in-process and UCX addresses are checked by connecting
    try:
        socket.create_connection((parts.hostname, parts.port), timeout=timeout_s).close()
    except TimeoutError:
        raise RunError(f"--scheduler {address}: no Dask scheduler answered within {timeout_s:g} s") from None
    except OSError as error:
        reason = (error.strerror or str(error) or type(error).__name__).lower()
        raise RunError(f"--scheduler {address}: no Dask scheduler there ({reason}); start one or check the address") from None


def _call_each(function: Callable, items: list) -> list:
    """Evaluate a chunk on a Dask worker: (True, result) or (False, why) per item."""
    replies = []
    for item in items:
        try:
            replies.append((True, function(item)))
        except Exception as error:  # that item's failure; the chunk goes on
            replies.append((False, describe_exception(error)))
    return replies


class DaskExecutor:
    """At most one chunk per worker thread in flight, so the timeout (per item, times the chunk's items) measures run time."""

    def __init__(self, function: Callable, scheduler: str, timeout_s: float | None = None,
                 scheduler_timeout_s: float = 30.0, max_chunk: int | None = None):
        from distributed import Client

        self.address = check_address(scheduler)
        self.timeout_s, self.scheduler_timeout_s = timeout_s, scheduler_timeout_s
        self.max_chunk = max_chunk
        if not os.environ.get("EVMDO_DEBUG"):  # its reconnection tracebacks are not the user's business
            for name in [n for n in logging.root.manager.loggerDict if n.startswith("distributed")]:
                logging.getLogger(name).setLevel(logging.CRITICAL + 1)
        try:
            self._client = Client(self.address, timeout=scheduler_timeout_s, set_as_default=False)
        except (OSError, TimeoutError) as error:
            raise RunError(f"--scheduler {scheduler}: no Dask scheduler answered within "
                           f"{scheduler_timeout_s:g} s ({error})") from None
        self._raw_function = function
        self._scatter()

    def _scatter(self) -> None:
        self.workers = max(1, sum(self._client.nthreads().values()))
        [self._function] = self._client.scatter([self._raw_function], broadcast=True, hash=False)

    def _lost(self) -> RunError:
        return RunError(f"lost the Dask scheduler at {self.address} (no answer for {self.scheduler_timeout_s:g} s); "
                        "the finished evaluations are recorded: resume with --resume")

    def _submit(self, items: Sequence, chunk: tuple[int, ...], done: queue.Queue):
        future = self._client.submit(_call_each, self._function, [items[i] for i in chunk], pure=False)
        future.add_done_callback(lambda _, chunk=chunk: done.put(chunk))
        return future

    def _chunks(self, fresh: list[int], alone: list[tuple[int, ...]], free: int) -> list[tuple[int, ...]]:
        """Up to ``free`` chunks: first those to run as they are (``alone``), then ``fresh`` split evenly."""
        free = max(0, free)  # the cluster may have lost threads since the chunks in flight went out
        chunks = alone[:free]
        del alone[:free]
        start = 0
        for size in chunk_sizes(len(fresh), self.workers)[:free - len(chunks)]:
            size = min(size, self.max_chunk or size)
            chunks.append(tuple(fresh[start:start + size]))
            start += size
        del fresh[:start]
        return chunks

    def map(self, items: Sequence, on_done: OnDone | None = None) -> list:
        results: list = [None] * len(items)
        fresh = list(range(len(items)))
        alone: list[tuple[int, ...]] = []  # chunks to run as they are: a cancelled one, or a failed chunk's items one by one
        running: dict[tuple[int, ...], tuple[Any, float]] = {}  # a chunk's Dask future and when it was submitted
        done: queue.Queue = queue.Queue()

        def finish(index: int, result) -> None:
            results[index] = result
            if on_done is not None:
                on_done(index, result)

        while fresh or alone or running:
            for chunk in self._chunks(fresh, alone, self.workers - len(running)):
                running[chunk] = (self._submit(items, chunk, done), time.monotonic())
            try:
                chunk = done.get(timeout=0.25)
            except queue.Empty:
                self._expire(running, alone, finish)
                continue
            if chunk not in running:
                continue
            future, _ = running.pop(chunk)
            if future.status == "finished":
                for index, (ok, payload) in zip(chunk, future.result()):
                    finish(index, payload if ok else Failure(payload))
            elif future.status == "cancelled":  # the scheduler went away, or restarted
                self._wait_for_scheduler()
                alone.insert(0, chunk)
            elif len(chunk) > 1:  # the task failed as a whole (its worker died): its items again, one per task
                alone[:0] = [(i,) for i in chunk]
            else:
                finish(chunk[0], Failure(describe_exception(future.exception())))
        return results

    def _expire(self, running: dict, alone: list, finish: Callable) -> None:
        if self._client.status != "running":
            self._wait_for_scheduler()
        for chunk, (future, started) in list(running.items()):
            if self.timeout_s is not None and time.monotonic() - started > self.timeout_s * len(chunk):
                running.pop(chunk)
                future.cancel()
                if len(chunk) > 1:  # which item hangs: each again, alone
                    alone[:0] = [(i,) for i in chunk]
                else:
                    finish(chunk[0], Failure(f"timed out after {self.timeout_s:g} s on the Dask cluster"))

    def _wait_for_scheduler(self) -> None:
        deadline = time.monotonic() + self.scheduler_timeout_s
        while self._client.status != "running":
            if time.monotonic() > deadline or self._client.status in ("closed", "closing"):
                raise self._lost()
            time.sleep(0.25)
        try:  # a restarted scheduler has forgotten the function
            self._scatter()
        except Exception:
            raise self._lost() from None

    def close(self) -> None:
        try:
            self._client.close(timeout=min(5.0, self.scheduler_timeout_s))
        except Exception:  # a lost scheduler: nothing to close cleanly
            pass
