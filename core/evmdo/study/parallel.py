"""Where system evaluations run: in process, in a local process pool, or on a Dask cluster."""

from __future__ import annotations

import multiprocessing
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from typing import Any

_WORKER_STATE: dict[str, Any] = {}


def _install(function: Callable) -> None:
    # Two workers with multi-threaded BLAS each oversubscribe the cores: on the 2-core reference
    # machine that turned a 1.85x speed-up into a 0.86x slow-down. The models' matrices are small.
    from threadpoolctl import threadpool_limits

    _WORKER_STATE["blas_limit"] = threadpool_limits(limits=1)
    _WORKER_STATE["function"] = function


def _call_installed(item):
    return _WORKER_STATE["function"](item)


class InlineExecutor:
    """Evaluates one item after the other in this process."""

    workers = 1

    def __init__(self, function: Callable):
        self.function = function

    def map(self, items: Sequence) -> list:
        return [self.function(item) for item in items]

    def close(self) -> None:
        pass


class LocalPoolExecutor:
    """A pool of forked worker processes that inherit ``function`` (no pickling of models)."""

    def __init__(self, function: Callable, workers: int):
        self.workers = workers
        self._pool = ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("fork"),
                                         initializer=_install, initargs=(function,))

    def map(self, items: Sequence) -> list:
        return list(self._pool.map(_call_installed, items))

    def close(self) -> None:
        self._pool.shutdown(wait=True, cancel_futures=True)


def _call_with(function: Callable, item):
    return function(item)


class DaskExecutor:
    """Evaluates on a Dask distributed cluster (``--scheduler tcp://HOST:PORT``)."""

    def __init__(self, function: Callable, scheduler: str):
        from distributed import Client

        self._client = Client(scheduler, set_as_default=False)
        self.workers = max(1, sum(self._client.nthreads().values()))
        [self._function] = self._client.scatter([function], broadcast=True, hash=False)

    def map(self, items: Sequence) -> list:
        futures = self._client.map(_call_with, [self._function] * len(items), list(items), pure=False)
        return self._client.gather(futures)

    def close(self) -> None:
        self._client.close()


def make_executor(function: Callable, workers: int = 1, scheduler: str | None = None):
    if scheduler:
        return DaskExecutor(function, scheduler)
    if workers > 1:
        return LocalPoolExecutor(function, workers)
    return InlineExecutor(function)
