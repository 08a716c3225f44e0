"""The exact optimizer against brute force, the cache, infeasible targets, options, and NOMAD."""

import numpy as np
import pytest

from evmdo.contracts import Targets
from evmdo.errors import InputError
from evmdo_geartrain.candidates import candidate_table
from evmdo_geartrain.exact import FaceWidthMemo, fill_face_widths
from evmdo_geartrain.model import durability_context
from evmdo_geartrain.options import GearTrainOptions
from evmdo_geartrain.subsystem import GeartrainSubsystem


@pytest.fixture(scope="module")
def subsystem():
    return GeartrainSubsystem()


def test_exact_matches_brute_force_over_the_window(subsystem):
    target, slack = 13.14, 0.5
    options = GearTrainOptions()
    table = candidate_table(options.planets, options.max_outer_diameter_in)
    rows = np.flatnonzero(np.abs(table.gear_ratio - target) <= slack)
    memo = FaceWidthMemo.empty(len(table))
    fill_face_widths(table, memo, rows, durability_context(options))
    per_fw = table.mass_per_fw_kg_per_in(rows)
    masses = per_fw[0] * memo.fw1_in[rows] + per_fw[1] * memo.fw2_in[rows]
    response = subsystem.optimize(Targets(values={"gear_ratio_target": target}))
    assert response.feasible
    assert response.outputs["mass_kg"] == pytest.approx(np.nanmin(masses), rel=1e-6)
    assert response.evaluations < rows.size  # the bound prunes most tooth sets


def test_optimum_is_durable_and_on_a_root_or_bound(subsystem):
    response = subsystem.optimize(Targets(values={"gear_ratio_target": 14.29}))
    damages = response.outputs["bending_damage_pct"] + response.outputs["surface_damage_pct"]
    assert max(damages) <= 100.0
    dp1, dp2 = response.design["dp1"], response.design["dp2"]
    stage1 = max(damages[0], damages[1], damages[4])
    stage2 = max(damages[2], damages[3], damages[5])
    assert response.design["fw1_in"] == pytest.approx(8 / dp1) or stage1 == pytest.approx(100.0, rel=1e-5)
    assert response.design["fw2_in"] == pytest.approx(8 / dp2) or stage2 == pytest.approx(100.0, rel=1e-5)
    assert response.outputs["mass_kg"] < 1.74  # lighter than the thesis's autocross design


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
