"""The core's contract suite, applied to the gear train."""

import evmdo_geartrain.plugin
from evmdo.testing import SubsystemContractSuite


class TestGeartrainContract(SubsystemContractSuite):
    plugin_module = evmdo_geartrain.plugin
    subsystem_name = "geartrain"
    role = "geartrain_front"


def test_a_cached_evaluation_comes_back_as_the_callers_own_copy():
    from evmdo_geartrain.subsystem import GeartrainSubsystem, owned_copy

    subsystem = GeartrainSubsystem()
    cached = subsystem.evaluate(subsystem.spec.baseline_design)
    copy = owned_copy(cached)
    assert copy == cached.model_copy(deep=True) and copy.model_fields_set == cached.model_fields_set
    copy.outputs["bending_damage_pct"].append(1.0)
    copy.design["n1"] = 99
    again = subsystem.evaluate(subsystem.spec.baseline_design)
    assert again == cached and again.design["n1"] != 99 and len(again.outputs["bending_damage_pct"]) == len(cached.outputs["bending_damage_pct"])
