"""The core's contract suite, run on the accumulator plugin."""

import evmdo_accumulator.plugin
from evmdo.testing import SubsystemContractSuite


class TestAccumulatorContract(SubsystemContractSuite):
    plugin_module = evmdo_accumulator.plugin
    subsystem_name = "accumulator"
    role = "accumulator"
