"""The aero subsystem honours the core's contracts (the core's suite, subclassed)."""

import evmdo_aero.plugin
from evmdo.testing import SubsystemContractSuite


class TestAeroContract(SubsystemContractSuite):
    plugin_module = evmdo_aero.plugin
    subsystem_name = "aero"
    role = "aero"
