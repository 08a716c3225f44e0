"""The memo-aware exact search gives the v0.2 branch and bound's designs, field for field.

The reference below is the branch and bound as it was before the masked look-ups (chunked
visits in order of the mass bound, strict improvement, the same face-width root-finder), kept
verbatim so that any change of answer, tie-breaking included, fails here.
"""

from __future__ import annotations

import numpy as np
import pytest

from evmdo.contracts import Targets
from evmdo.protocol import LocalProblem
from evmdo_geartrain.candidates import CandidateTable
from evmdo_geartrain.exact import CHUNK, FaceWidthMemo, fill_face_widths
from evmdo_geartrain.model import DurabilityContext, durability_context
from evmdo_geartrain.options import GearTrainOptions
from evmdo_geartrain.subsystem import GeartrainSubsystem, _table


def reference_branch_and_bound(table: CandidateTable, memo: FaceWidthMemo, rows, context: DurabilityContext, penalty=None):
    """(row, fw1, fw2) of the old chunked branch and bound (None when nothing is durable)."""
    extra = np.zeros(rows.size) if penalty is None else penalty
    bound = table.lightest_mass_kg[rows] + extra
    order = np.argsort(bound, kind="stable")
    best_row, best_objective, widths = None, float("inf"), (float("nan"), float("nan"))
    for start in range(0, rows.size, CHUNK):
        chunk = order[start:start + CHUNK]
        if bound[chunk[0]] >= best_objective:
            break
        fill_face_widths(table, memo, rows[chunk], context)
        selected = rows[chunk]
        per_fw = table.mass_per_fw_kg_per_in(selected)
        mass = per_fw[0] * memo.fw1_in[selected] + per_fw[1] * memo.fw2_in[selected]
        objective = np.where(np.isfinite(mass), mass + extra[chunk], np.inf)
        k = int(np.argmin(objective))
        if objective[k] < best_objective:
            best_row, best_objective = int(selected[k]), float(objective[k])
            widths = (float(memo.fw1_in[selected[k]]), float(memo.fw2_in[selected[k]]))
    return best_row, *widths


def reference_window(table: CandidateTable, memo: FaceWidthMemo, context: DurabilityContext, target: float, slack: float):
    """The old nested search: the ratio window, then the least violation that is durable, then the closest ratio."""
    excess = np.maximum(np.abs(table.gear_ratio - target) - slack, 0.0)
    result = reference_branch_and_bound(table, memo, np.flatnonzero(excess == 0.0), context)
    if result[0] is None:
        for level in np.unique(excess[excess > 0.0])[:64]:
            result = reference_branch_and_bound(table, memo, np.flatnonzero(excess == level), context)
            if result[0] is not None:
                break
    if result[0] is None:
        row = int(np.argmin(excess))
        fw1_bounds, fw2_bounds = table.face_width_bounds_in(row)
        result = (row, float(fw1_bounds[1]), float(fw2_bounds[1]))
    return result


def reference_design(table: CandidateTable, result) -> dict:
    row, fw1, fw2 = result
    return GeartrainSubsystem._row_design(table, row, fw1, fw2)


@pytest.fixture(scope="module")
def setting():
    options = GearTrainOptions.thesis()
    table, context = _table(options), durability_context(options)
    return options, table, context, FaceWidthMemo.empty(len(table))  # the reference's own memo


def test_window_designs_equal_the_old_branch_and_bound(setting):
    options, table, context, memo = setting
    subsystem, rng = GeartrainSubsystem(), np.random.default_rng(13)
    # 200 windows over the system's range, slacks from a hair to wide; plus the impossible ends
    cases = [(float(t), float(s)) for t, s in zip(rng.uniform(4.0, 21.0, 200), np.exp(rng.uniform(np.log(0.002), np.log(1.0), 200)))]
    cases += [(1.5, 0.05), (50.0, 0.5), (39.0, 0.2)]
    for target, slack in cases:
        response = subsystem.optimize(Targets(values={"gear_ratio_target": target},
                                              options=options.model_copy(update={"ratio_slack": slack}).model_dump()))
        assert response.design == reference_design(table, reference_window(table, memo, context, target, slack)), (target, slack)


def test_priced_designs_equal_the_old_branch_and_bound(setting):
    options, table, context, memo = setting
    subsystem, rng = GeartrainSubsystem(), np.random.default_rng(7)
    for target, weight, multiplier in zip(rng.uniform(5.0, 20.0, 24), np.exp(rng.uniform(np.log(0.01), np.log(30.0), 24)),
                                          rng.uniform(-2.0, 2.0, 24)):
        targets = Targets(values={"gear_ratio_target": float(target)}, weights={"gear_ratio_target": float(weight)},
                          multipliers={"gear_ratio_target": float(multiplier)}, options=options.model_dump())
        penalty = LocalProblem(subsystem, targets).penalty({"gear_ratio": table.gear_ratio})
        expected = reference_branch_and_bound(table, memo, np.arange(len(table)), context, penalty)
        assert subsystem.optimize(targets).design == reference_design(table, expected), (target, weight, multiplier)
