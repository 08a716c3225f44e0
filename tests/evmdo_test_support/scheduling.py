"""A pytest plugin (``-p evmdo_test_support.scheduling`` in scripts/test.sh): the longest test files first.

``bash scripts/test.sh`` hands whole files to two xdist workers (``--dist loadfile``: a file's
module-scoped fixtures, e.g. a recorded study, then run once). xdist's default queue puts the files
with the most tests first, which leaves a long file of few tests for the end, where one worker runs
it alone. Longest first (tests/data/slow_test_files.txt, measured) lets the short files even out the
end instead. The order within a file, and every test, stay as collected.
"""

from __future__ import annotations

from pathlib import Path

import pytest

SLOW_FILES = Path(__file__).resolve().parents[1] / "data" / "slow_test_files.txt"


def slow_files() -> list[str]:
    """The listed files, longest first (paths relative to the repository root)."""
    lines = SLOW_FILES.read_text(encoding="utf-8").splitlines()
    return [line.strip() for line in lines if line.strip() and not line.startswith("#")]


def pytest_configure(config: pytest.Config) -> None:
    if hasattr(config.option, "loadscopereorder"):  # xdist's controller: keep the order collected below
        config.option.loadscopereorder = False


def pytest_collection_modifyitems(session: pytest.Session, config: pytest.Config, items: list[pytest.Item]) -> None:
    rank = {path: index for index, path in enumerate(slow_files())}
    items.sort(key=lambda item: rank.get(item.nodeid.split("::", 1)[0], len(rank)))  # stable: a file's order kept
