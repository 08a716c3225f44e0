"""A pytest plugin that books each test file's CPU and wall time: ``-p evmdo_test_support.file_cost``.

With ``EVMDO_TEST_COST=PATH`` set, every test process (each xdist worker) appends one JSON line per
test item to PATH: the file, the item's wall time, and its CPU time, this process's own plus that of
the children it has waited for (``RUSAGE_CHILDREN``: study workers, NOMAD children, CLI and Dask
processes). Setup and teardown are inside the item, so a module fixture's cost lands on the item that
ran it. ``python -m evmdo_test_support.file_cost PATH`` sums the lines per file, largest first.
Under shared load CPU is the steadier measure (wall time waits for other processes).
"""

from __future__ import annotations

import json
import os
import resource
import sys
import time
from collections import defaultdict
from collections.abc import Generator
from pathlib import Path

import pytest

ENVIRONMENT = "EVMDO_TEST_COST"
_forks = [0]  # forks made by this process (study workers, NOMAD children, figure children)
os.register_at_fork(after_in_parent=lambda: _forks.__setitem__(0, _forks[0] + 1))


def cpu_seconds() -> tuple[float, float]:
    """User + system CPU of this process, and of its reaped children."""
    own = resource.getrusage(resource.RUSAGE_SELF)
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime, children.ru_utime + children.ru_stime


def resident_megabytes() -> float:
    """This process's resident memory (what a fork of it copies the page tables of)."""
    with open("/proc/self/statm", encoding="ascii") as statm:
        return int(statm.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_protocol(item: pytest.Item, nextitem: pytest.Item | None) -> Generator[None, None, None]:
    target = os.environ.get(ENVIRONMENT)
    if not target:
        yield
        return
    wall, (own, children), forks = time.perf_counter(), cpu_seconds(), _forks[0]
    yield
    own_after, children_after = cpu_seconds()
    line = {"file": item.nodeid.split("::", 1)[0], "test": item.nodeid, "wall": time.perf_counter() - wall,
            "cpu": own_after - own + children_after - children, "children_cpu": children_after - children,
            "worker": os.environ.get("PYTEST_XDIST_WORKER", "main"), "rss_mb": resident_megabytes(),
            "forks": _forks[0] - forks}
    with open(target, "a", encoding="utf-8") as stream:
        stream.write(json.dumps(line) + "\n")


def per_file(path: Path) -> dict[str, dict[str, float]]:
    """Wall, CPU and item count per file from a cost file."""
    totals: dict[str, dict[str, float]] = defaultdict(lambda: {"wall": 0.0, "cpu": 0.0, "items": 0})
    for text in path.read_text(encoding="utf-8").splitlines():
        line = json.loads(text)
        total = totals[line["file"]]
        total["wall"] += line["wall"]
        total["cpu"] += line["cpu"]
        total["items"] += 1
    return dict(totals)


def main(arguments: list[str]) -> None:
    totals = per_file(Path(arguments[0]))
    for name, total in sorted(totals.items(), key=lambda entry: -entry[1]["cpu"]):
        print(f"{total['cpu']:7.2f} {total['wall']:7.2f} {int(total['items']):5d}  {name}")
    print(f"{sum(t['cpu'] for t in totals.values()):7.2f} {sum(t['wall'] for t in totals.values()):7.2f}  total (cpu, wall)")


if __name__ == "__main__":
    main(sys.argv[1:])
