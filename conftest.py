"""The whole suite's session settings (this file is the root's, so every test file of the tree sees it).

The suite keeps evmdo's on-disk caches in a folder of its own, made for the session and removed after
it: the user's ``~/.cache/evmdo`` is neither read nor written, so a run is hermetic. The folder is made
once, by the process that starts the session (pytest alone, or xdist's controller), and handed to every
xdist worker, and from them to every CLI, study worker and Dask process a test starts, through
``EVMDO_CACHE_DIR`` in the environment: a warm-up one process computed is read by the others instead
of being computed again in each. Tests of the cache itself point ``EVMDO_CACHE_DIR`` elsewhere.
"""

from __future__ import annotations

import os
import shutil
import tempfile

import pytest

CACHE = "EVMDO_CACHE_DIR"
_SESSION_FOLDER = "_evmdo_session_cache"  # on the config that made the folder: (folder, the variable before)


def pytest_configure(config: pytest.Config) -> None:
    if hasattr(config, "workerinput"):  # an xdist worker: its controller's folder came with the environment
        return
    folder = tempfile.mkdtemp(prefix="evmdo-test-cache-")
    setattr(config, _SESSION_FOLDER, (folder, os.environ.get(CACHE)))
    os.environ[CACHE] = folder


def pytest_unconfigure(config: pytest.Config) -> None:
    made = getattr(config, _SESSION_FOLDER, None)
    if made is None:
        return
    folder, before = made
    shutil.rmtree(folder, ignore_errors=True)
    if before is None:  # the environment as it was before the session (pytest may run again in this process)
        os.environ.pop(CACHE, None)
    else:
        os.environ[CACHE] = before
