"""The grouped exhaustive solver returns the reference's optimum: every design compared, same answer.

The reference (:func:`solve_exhaustive_reference`) is the definition of problem 4.6's optimum over
the tabulated space; the fast path must give the same index, objective and feasible count for
feasible and infeasible targets, under the default rules, the thesis reading and the relaxed limits.
"""

import numpy as np
import pytest

from evmdo.contracts import Targets
from evmdo.protocol import LocalProblem
from evmdo_accumulator.design_space import design_space
from evmdo_accumulator.exhaustive import solve_exhaustive, solve_exhaustive_reference
from evmdo_accumulator.problem import AccumulatorOptions
from evmdo_accumulator.subsystem import AccumulatorSubsystem
from evmdo_accumulator.target_groups import target_groups

SUBSYSTEM = AccumulatorSubsystem()
OPTION_SETS = {"rules on": {}, "thesis": AccumulatorOptions.thesis().model_dump(),
               "relaxed": AccumulatorOptions.relaxed(rules="none").model_dump()}


def random_targets(rng: np.random.Generator) -> dict[str, float]:
    values = {"voltage_target_V": float(rng.choice([600.0, rng.uniform(250.0, 620.0)])),
              "energy_target_Wh": float(rng.uniform(2500.0, 9000.0)), "min_charge_power_W": float(rng.uniform(0.0, 120000.0))}
    if rng.random() < 0.2:
        del values["min_charge_power_W"]
    return values


@pytest.mark.parametrize("label", list(OPTION_SETS))
def test_the_optimum_is_the_reference_optimum_for_random_targets(label):
    rng = np.random.default_rng(sorted(OPTION_SETS).index(label))
    space, outcomes = design_space(SUBSYSTEM.cells), set()
    for _ in range(40):
        problem = LocalProblem(SUBSYSTEM, Targets(values=random_targets(rng), options=OPTION_SETS[label]))
        fast, reference = solve_exhaustive(space, problem), solve_exhaustive_reference(space, problem)
        assert fast == reference, problem.values
        outcomes.add(bool(reference.feasible_count))
    assert outcomes == {True, False}  # both branches were exercised


def test_targets_met_exactly_at_their_slack_and_equal_violations_tie_as_in_the_reference():
    space = design_space(SUBSYSTEM.cells)
    design = SUBSYSTEM.evaluate({"cell": "TP6000", "n_parallel": 2, "n_bundles_width": 3, "n_bundles_length": 8,
                                 "n_modules_width": 2, "n_modules_length": 3}, options=AccumulatorOptions.thesis())
    edges = [{"voltage_target_V": design.outputs["voltage_V"] - 15.0, "energy_target_Wh": design.outputs["energy_Wh"] + 100.0},
             {"voltage_target_V": 600.0, "energy_target_Wh": 20000.0},  # nothing reaches it: least violation
             {"voltage_target_V": 990.0, "energy_target_Wh": 6000.0, "min_charge_power_W": 2e5}]
    for values in edges:
        problem = LocalProblem(SUBSYSTEM, Targets(values=values, options=OPTION_SETS["thesis"]))
        assert solve_exhaustive(space, problem) == solve_exhaustive_reference(space, problem), values


def test_priced_targets_take_the_reference_path_and_agree_with_it():
    space = design_space(SUBSYSTEM.cells)
    targets = Targets(values={"voltage_target_V": 600.0, "energy_target_Wh": 6500.0}, multipliers={"energy_target_Wh": 0.01},
                      weights={"energy_target_Wh": 0.002}, options=OPTION_SETS["thesis"])
    problem = LocalProblem(SUBSYSTEM, targets)
    assert solve_exhaustive(space, problem) == solve_exhaustive_reference(space, problem)


def test_groups_hold_designs_of_equal_targeted_outputs():
    space = design_space(SUBSYSTEM.cells)
    names = ("charge_power_W", "energy_Wh", "voltage_V")
    groups = target_groups(space.outputs, names)
    assert groups.count < space.size // 10  # what makes a call cheap
    assert sorted(groups.members.tolist()) == list(range(space.size))
    for name in names:
        assert np.array_equal(groups.outputs[name][groups.group_of], space.outputs[name])


def test_small_group_chunks_give_the_same_optimum(monkeypatch):
    """Many chunks scanned before the least violation is certain: the stopping rule must not cut a tie."""
    import evmdo_accumulator.exhaustive as exhaustive

    monkeypatch.setattr(exhaustive, "GROUP_CHUNK", 37)
    rng, space = np.random.default_rng(7), design_space(SUBSYSTEM.cells)
    for _ in range(20):
        problem = LocalProblem(SUBSYSTEM, Targets(values=random_targets(rng), options=OPTION_SETS["rules on"]))
        assert solve_exhaustive(space, problem) == solve_exhaustive_reference(space, problem), problem.values
