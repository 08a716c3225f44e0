"""pytest plugin shipped with evmdo: fixtures for plugin authors (loaded automatically)."""

import pytest

from .suite import blocked_plugin_manager


@pytest.fixture
def evmdo_plugin_manager():
    """A plugin manager with entry-point discovery blocked: register what the test needs."""
    return blocked_plugin_manager()
