"""The exact optimizer against brute force, the cache, infeasible targets, options, and NOMAD."""

import numpy as np
import pytest

from evmdo.contracts import Targets
from evmdo.errors import InputError
from evmdo_geartrain.candidates import candidate_table
from evmdo_geartrain.mass import axle_mass_kg
from evmdo_geartrain.model import analyse
from evmdo_geartrain.options import GearTrainOptions
from evmdo_geartrain.subsystem import GeartrainSubsystem


@pytest.fixture(scope="module")
def subsystem():
    return GeartrainSubsystem()


OPTION_SETS = {
    "thesis": GearTrainOptions.thesis().model_dump(),
    "defaults": {},
    "heavy margins, strict 8/DP": {"overload_factor": 1.5, "reliability_factor": 1.25, "bending_safety_factor": 1.3,
                                   "contact_safety_factor": 1.2, "face_width_rule_tolerance_in": 0.0},
    "grade-1 steel, wide tolerance": {"material": "AISI9310_carburized_grade1", "face_width_rule_tolerance_in": 0.02},
}


def brute_force_lightest(target: float, slack: float, options: GearTrainOptions) -> float:
    """Lightest durable design of the ratio window, by bisection on model.analyse for every tooth set.

    Independent of the branch and bound, its mass bound and its root finder: each stage's damage
    constraints depend on its own face width only, so each stage's lightest durable width is
    found by its own bisection, and one analyse call judges both stages' trial widths at once.
    (Bisecting each stage with the other at its widest gave the same masses, bit for bit, on these
    four option sets at five ratio windows, at twice the analyse calls.)
    """
    table = candidate_table(options.planets, options.max_outer_diameter_in)
    rows = np.flatnonzero(np.abs(table.gear_ratio - target) <= slack)
    design = table.rows(rows)
    dp1, dp2, n1, n3 = design["dp1"], design["dp2"], design["n1"], design["n3"]
    tolerance = options.face_width_rule_tolerance_in
    lower = [8.0 / dp1 - tolerance, 8.0 / dp2 - tolerance]
    upper = [np.minimum(1.5, 2.0 * n1 / dp1), np.minimum(1.5, 2.0 * n3 / dp2)]
    names = [("bending_damage_gear1_pct", "bending_damage_gear2_pct", "surface_damage_stage1_pct"),
             ("bending_damage_gear3_pct", "bending_damage_gear4_pct", "surface_damage_stage2_pct")]

    def durable(widths: list[np.ndarray]) -> list[np.ndarray]:
        """Per stage, whether it is durable at its width of ``widths``."""
        _, g = analyse({**design, "fw1_in": widths[0], "fw2_in": widths[1]}, options)
        return [np.all([g[name] <= 0.0 for name in names[stage]], axis=0) for stage in (0, 1)]

    low, high = [width.copy() for width in lower], [width.copy() for width in upper]
    for _ in range(40):  # 1.5 in / 2^40: far below the optimizer's own tolerance
        middle = [0.5 * (a + b) for a, b in zip(low, high)]
        ok = durable(middle)
        low = [np.where(o, a, m) for o, a, m in zip(ok, low, middle)]
        high = [np.where(o, m, b) for o, m, b in zip(ok, middle, high)]
    at_lower, at_upper = durable(lower), durable(upper)
    lightest = [np.where(at_upper[s], np.where(at_lower[s], lower[s], high[s]), np.nan) for s in (0, 1)]
    mass = axle_mass_kg(design["n1"], design["n2"], n3, design["n4"], dp1, dp2, lightest[0], lightest[1],
                        options.planets)
    return float(np.nanmin(mass))


@pytest.mark.parametrize("name", OPTION_SETS)
def test_exact_matches_brute_force_under_every_option_set(subsystem, name):
    target, slack = 13.14, 0.08  # a few hundred tooth sets
    options = GearTrainOptions.model_validate({**OPTION_SETS[name], "ratio_slack": slack})
    response = subsystem.optimize(Targets(values={"gear_ratio_target": target}, options=options.model_dump()))
    assert response.feasible
    assert response.outputs["mass_kg"] == pytest.approx(brute_force_lightest(target, slack, options), rel=1e-6)


def test_margins_and_tolerance_move_the_optimum_the_right_way(subsystem):
    masses = {name: subsystem.optimize(Targets(values={"gear_ratio_target": 13.14}, options=options)).outputs["mass_kg"]
              for name, options in OPTION_SETS.items()}
    assert masses["thesis"] < masses["defaults"] < masses["heavy margins, strict 8/DP"]


@pytest.mark.parametrize("options", [{}, GearTrainOptions.thesis().model_dump()], ids=["defaults", "thesis"])
def test_optimum_is_durable_and_on_a_root_or_bound(subsystem, options):
    response = subsystem.optimize(Targets(values={"gear_ratio_target": 14.29}, options=options))
    g = response.constraints  # damage at the required safety factors, minus 100 %
    assert response.feasible and max(v for k, v in g.items() if "damage" in k) <= 0.0
    tolerance = GearTrainOptions().face_width_rule_tolerance_in
    dp1, dp2 = response.design["dp1"], response.design["dp2"]
    stage1 = max(g["bending_damage_gear1_pct"], g["bending_damage_gear2_pct"], g["surface_damage_stage1_pct"])
    stage2 = max(g["bending_damage_gear3_pct"], g["bending_damage_gear4_pct"], g["surface_damage_stage2_pct"])
    assert response.design["fw1_in"] == pytest.approx(8 / dp1 - tolerance) or stage1 == pytest.approx(0.0, abs=1e-3)
    assert response.design["fw2_in"] == pytest.approx(8 / dp2 - tolerance) or stage2 == pytest.approx(0.0, abs=1e-3)
    assert response.outputs["mass_kg"] < 1.74  # lighter than the thesis's autocross design, margins or not


def test_repeated_targets_come_from_the_cache(subsystem):
    targets = Targets(values={"gear_ratio_target": 12.0})
    first, second = subsystem.optimize(targets), subsystem.optimize(targets)
    assert second.status == "cached" and first.status == "optimized"
    assert second.design == first.design


def test_impossible_target_gives_the_closest_durable_design(subsystem):
    response = subsystem.optimize(Targets(values={"gear_ratio_target": 50.0}))
    assert not response.feasible
    assert set(response.constraint_violations) == {"gear_ratio_below_target_window"}
    table = candidate_table(3, 5.5)
    assert response.outputs["gear_ratio"] == pytest.approx(table.gear_ratio.max())


def test_slack_and_diameter_options_are_honoured(subsystem):
    tight = subsystem.optimize(Targets(values={"gear_ratio_target": 13.0}, options={"ratio_slack": 0.05}))
    assert abs(tight.outputs["gear_ratio"] - 13.0) <= 0.05
    small = subsystem.optimize(Targets(values={"gear_ratio_target": 13.0}, options={"max_outer_diameter_in": 3.5}))
    assert small.feasible and small.outputs["outer_diameter_in"] <= 3.5


def test_bad_options_name_the_key(subsystem):
    with pytest.raises(InputError, match="ratio_slack"):
        subsystem.optimize(Targets(values={"gear_ratio_target": 13.0}, options={"ratio_slack": -1}))
    with pytest.raises(InputError, match="no_such_option"):
        subsystem.optimize(Targets(values={"gear_ratio_target": 13.0}, options={"no_such_option": 1}))
    with pytest.raises(InputError, match="solver"):
        subsystem.optimize(Targets(values={"gear_ratio_target": 13.0}, solver="simplex"))


def test_augmented_lagrangian_targets_trade_mass_for_consistency(subsystem):
    loose = subsystem.optimize(Targets(values={"gear_ratio_target": 13.0}, weights={"gear_ratio_target": 0.01}))
    tight = subsystem.optimize(Targets(values={"gear_ratio_target": 13.0}, weights={"gear_ratio_target": 10.0}))
    assert abs(tight.outputs["gear_ratio"] - 13.0) <= abs(loose.outputs["gear_ratio"] - 13.0)
    assert tight.feasible and "gear_ratio_above_target_window" not in tight.constraint_violations


def test_nomad_runs_reproducibly_and_keeps_the_start_feasible(subsystem):
    targets = Targets(values={"gear_ratio_target": 13.947}, solver="nomad", budget=40, seed=3)
    first = subsystem.optimize(targets)
    again = GeartrainSubsystem().optimize(targets)
    assert first.solver == "nomad" and first.feasible
    assert first.design == again.design
    assert first.outputs["mass_kg"] <= 4.872  # never worse than the baseline it starts from
