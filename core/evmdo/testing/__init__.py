"""The contract test kit for subsystem plugins.

A plugin's whole contract test is a few lines::

    from evmdo.testing import SubsystemContractSuite
    import evmdo_accumulator.plugin

    class TestAccumulatorContract(SubsystemContractSuite):
        plugin_module = evmdo_accumulator.plugin
        subsystem_name = "accumulator"

The suite builds a plugin manager with entry-point discovery blocked, registers only the
plugin under test, and checks every contract the core relies on.
"""

from .suite import SubsystemContractSuite, blocked_plugin_manager

__all__ = ["SubsystemContractSuite", "blocked_plugin_manager"]
