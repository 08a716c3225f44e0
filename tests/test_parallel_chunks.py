"""The isolated pool and the Dask executor send chunks of items: results in order, failures isolated.

A block of points goes to the workers as one chunk each (fewer round trips at a few
milliseconds per evaluation); a crash, a hang or an exception inside a chunk costs only the
item that was running, and the chunk's items that had not started run once, on a fresh worker.
"""

from __future__ import annotations

import os
import time
from collections import deque
from pathlib import Path

import pytest

from evmdo.study.parallel import Failure, IsolatedPool, chunk_sizes


def test_a_pool_hands_out_a_share_of_what_is_left():
    """Guided self-scheduling: few round trips for a long map, item by item at its end (a block of four)."""
    pool = IsolatedPool(len, 2)
    try:
        assert pool._chunks(deque(range(40)), 2) == [list(range(10)), list(range(10, 18))]
        assert pool._chunks(deque(range(4)), 2) == [[0], [1]]
        assert pool._chunks(deque(range(1)), 2) == [[0]]
    finally:
        pool.close()


def test_chunk_sizes_split_evenly_larger_first():
    assert chunk_sizes(4, 2) == [2, 2]
    assert chunk_sizes(5, 2) == [3, 2]
    assert chunk_sizes(1, 2) == [1]
    assert chunk_sizes(0, 2) == []
    assert chunk_sizes(7, 3) == [3, 2, 2]


class Faulty:
    """Doubles its item, logging each call to a file (the calls happen in forked workers); some items fail."""

    def __init__(self, log: Path, crash=(), hang=(), fail=(), sleep_s: float = 0.0):
        self.log, self.crash, self.hang, self.fail, self.sleep_s = log, set(crash), set(hang), set(fail), sleep_s

    def __call__(self, item: int) -> int:
        with self.log.open("a") as log:
            log.write(f"{item}\n")
        time.sleep(self.sleep_s * (item % 3))  # uneven costs
        if item in self.crash:
            os._exit(3)
        if item in self.hang:
            time.sleep(60)
        if item in self.fail:
            raise ValueError(f"item {item} fails")
        return 2 * item

    def calls(self) -> list[int]:
        return [int(line) for line in self.log.read_text().split()]


@pytest.mark.parametrize("workers", [1, 2, 3])
def test_results_come_back_in_item_order_and_each_item_runs_once(tmp_path, workers):
    function = Faulty(tmp_path / "calls.log", sleep_s=0.01)
    done = []
    pool = IsolatedPool(function, workers)
    try:
        results = pool.map(list(range(11)), lambda index, result: done.append((index, result)))
        again = pool.map([20, 21])  # the pool serves one map after another
    finally:
        pool.close()
    assert results == [2 * i for i in range(11)] and again == [40, 42]
    assert sorted(done) == [(i, 2 * i) for i in range(11)]  # every item reported once, as it finished
    assert sorted(function.calls()) == [*range(11), 20, 21]


@pytest.mark.parametrize("fault, reason", [
    ("crash", "evaluation process exited with code 3"),
    ("hang", "timed out after 1 s (evaluation process stopped)"),
    ("fail", "ValueError: item 5 fails at"),
])
def test_a_failure_inside_a_chunk_costs_only_that_item(tmp_path, fault, reason):
    """Two workers, sixteen items: item 5 sits inside the second worker's first chunk (items 4-6)."""
    function = Faulty(tmp_path / "calls.log", **{fault: [5]})
    pool = IsolatedPool(function, 2, timeout_s=1.0)
    try:
        chunks = pool._chunks(deque(range(16)), 2)
        results = pool.map(list(range(16)))
        after = pool.map([16, 17])  # a replaced worker serves the next map
    finally:
        pool.close()
    assert isinstance(results[5], Failure) and results[5].reason.startswith(reason), results[5]
    assert chunks == [[0, 1, 2, 3], [4, 5, 6]]
    assert [r for i, r in enumerate(results) if i != 5] == [2 * i for i in range(16) if i != 5] and after == [32, 34]
    assert sorted(function.calls()) == list(range(18))  # the chunk's later items ran once, on a fresh worker


def test_max_chunk_one_hands_items_out_one_at_a_time(tmp_path):
    """A sweep's members: an idle worker always takes the next one, so a long member blocks nothing."""
    function = Faulty(tmp_path / "calls.log")
    pool = IsolatedPool(function, 2, max_chunk=1)
    try:
        chunks = pool._chunks(deque(range(6)), 2)
        results = pool.map(list(range(6)))
    finally:
        pool.close()
    assert chunks == [[0], [1]] and results == [0, 2, 4, 6, 8, 10]


def test_dask_chunks_keep_order_and_isolate_a_raising_item(tmp_path):
    distributed = pytest.importorskip("distributed")
    from evmdo.study.dask_executor import DaskExecutor

    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False, dashboard_address=None) as cluster:
        executor = DaskExecutor(Faulty(tmp_path / "calls.log", fail=[3]), cluster.scheduler_address, timeout_s=30)
        try:
            done = []
            results = executor.map(list(range(7)), lambda index, result: done.append(index))
        finally:
            executor.close()
    assert isinstance(results[3], Failure) and results[3].reason.startswith("ValueError: item 3 fails at")
    assert [r for i, r in enumerate(results) if i != 3] == [0, 2, 4, 8, 10, 12]
    assert sorted(done) == list(range(7))
