"""The core's contract suite, applied to the gear train."""

import evmdo_geartrain.plugin
from evmdo.testing import SubsystemContractSuite


class TestGeartrainContract(SubsystemContractSuite):
    plugin_module = evmdo_geartrain.plugin
    subsystem_name = "geartrain"
    role = "geartrain_front"
