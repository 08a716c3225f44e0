"""The suite's own cache folder (the root conftest.py): evmdo's caches go to a folder of the session, not ~/.cache."""

import os
from pathlib import Path

from evmdo_geartrain.warm_cache import cache_folder


def test_the_session_keeps_its_caches_outside_the_users_home():
    folder = Path(os.environ["EVMDO_CACHE_DIR"])
    assert folder.is_dir() and folder.name.startswith("evmdo-test-cache-")
    assert not folder.resolve().is_relative_to(Path.home().resolve() / ".cache")
    assert cache_folder() == folder / "geartrain"  # what this process, and every process it starts, uses

