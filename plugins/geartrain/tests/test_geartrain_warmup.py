"""The per-process warm-up: after it, every window of its slack is a masked look-up with the old answers."""

from __future__ import annotations

import numpy as np
import pytest

from evmdo.contracts import Targets
from evmdo_geartrain.exact import FaceWidthMemo, branch_and_bound
from evmdo_geartrain.model import durability_context
from evmdo_geartrain.options import GearTrainOptions
from evmdo_geartrain.subsystem import WARM_AFTER_CALLS, GeartrainSubsystem, _table
from evmdo_geartrain.warmup import MAX_ROWS, warm_windows, window_optima


@pytest.mark.parametrize("options", [GearTrainOptions.thesis(), GearTrainOptions()], ids=["thesis", "defaults"])
def test_after_the_warm_up_windows_give_the_same_answers_and_analyse_nothing_more(options):
    table, context = _table(options), durability_context(options)
    warmed, reference = FaceWidthMemo.empty(len(table)), FaceWidthMemo.empty(len(table))
    slack = 0.5
    assert warm_windows(table, warmed, context, slack, (5.0, 20.0))
    analysed = int(np.count_nonzero(~np.isnan(warmed.mass_kg)))
    complete = analysed < MAX_ROWS  # the defaults' margins widen the frontier past the cap: the rest is lazy
    assert 0 < analysed <= MAX_ROWS and (complete or options != GearTrainOptions.thesis())
    for target in np.random.default_rng(11).uniform(5.0, 20.0, 150):
        rows = table.window_rows(float(target), slack)
        after = branch_and_bound(table, warmed, rows, context)
        assert not complete or np.count_nonzero(~np.isnan(warmed.mass_kg)) == analysed, target  # nothing new analysed
        expected = branch_and_bound(table, reference, rows, context)  # lazily, from an empty memo
        assert (after.row, after.fw1_in, after.fw2_in) == (expected.row, expected.fw1_in, expected.fw2_in), target


def test_tiny_slacks_are_not_warmed_up():
    options = GearTrainOptions.thesis()
    table = _table(options)
    assert not warm_windows(table, FaceWidthMemo.empty(len(table)), durability_context(options), 1e-3)


def test_evaluations_seeded_by_the_warm_up_equal_one_design_at_a_time():
    options = GearTrainOptions.thesis(ratio_slack=0.4).model_dump()
    warmed = GeartrainSubsystem()
    responses = [warmed.optimize(Targets(values={"gear_ratio_target": 6.0 + 0.9 * k}, options=options))
                 for k in range(WARM_AFTER_CALLS + 4)]
    seeded = warmed.__dict__["_evaluations"]
    assert len(seeded) > WARM_AFTER_CALLS  # the windows' optima were evaluated at the warm-up
    fresh = GeartrainSubsystem()
    for (design, parsed), evaluation in list(seeded._entries.items())[::3]:
        assert fresh.evaluate(dict(design), options=parsed) == evaluation
    again = GeartrainSubsystem()  # a process that never warms up gives the same responses
    for k, response in enumerate(responses[:6]):
        other = again.optimize(Targets(values={"gear_ratio_target": 6.0 + 0.9 * k}, options=options))
        assert other.design == response.design and other.outputs == response.outputs


def test_window_optima_hold_the_answer_of_every_window():
    options = GearTrainOptions.thesis()
    table, context = _table(options), durability_context(options)
    memo = FaceWidthMemo.empty(len(table))
    assert warm_windows(table, memo, context, 0.5)
    optima = set(window_optima(table, memo, 0.5).tolist())
    for target in np.random.default_rng(3).uniform(4.0, 21.0, 120):
        assert branch_and_bound(table, memo, table.window_rows(float(target), 0.5), context).row in optima, target
