"""The margins with the face-width terms built once equal the previous per-round computation, bit for bit."""

from __future__ import annotations

import numpy as np

from evmdo_geartrain.candidates import candidate_table
from evmdo_geartrain.durability import StageLoad, stage_loads, stages_damage
from evmdo_geartrain.margins import GRID_POINTS, GRID_ROUNDS, MARGINS, SCALE_BRACKET, design_margins
from evmdo_geartrain.model import DAMAGE_LIMIT_PCT, durability_context
from evmdo_geartrain.options import GearTrainOptions


def _repeat(load: StageLoad, times: int) -> StageLoad:
    return type(load)(*(np.concatenate([getattr(load, f)] * times) for f in load.__dataclass_fields__))


def reference_margins(design: dict, options: GearTrainOptions) -> dict:
    """The margins as computed before (loads repeated, full damage model every round), verbatim."""
    context = durability_context(options)
    loads = stage_loads(design, context.bins, context.steel, options.planets)
    size = np.atleast_1d(np.asarray(design["fw1_in"], dtype=float)).size

    def durable_at(copies: int):
        stages = (_repeat(loads[0], 3 * copies), _repeat(loads[1], 3 * copies))
        faces = tuple(np.tile(np.atleast_1d(np.asarray(design[k], dtype=float)), 3 * copies) for k in ("fw1_in", "fw2_in"))
        kind = np.tile(np.repeat(np.arange(3), size), copies)
        torque, bending_only = kind == 0, kind == 1

        def durable(log_factor: np.ndarray) -> np.ndarray:
            factor = np.exp(log_factor)
            bending_factor = np.where(torque, factor, context.design_bending * np.where(bending_only, factor, 1.0))
            contact_factor = np.where(torque, np.sqrt(factor), context.design_contact * np.where(kind == 2, factor, 1.0))
            bending, surface = stages_damage(stages, context.steel, faces, context.bins.flank_masks, bending_factor, contact_factor)
            bending, surface = bending.max(axis=1), surface.max(axis=1)
            worst = np.where(torque, np.maximum(bending, surface), np.where(bending_only, bending, surface))
            return worst <= DAMAGE_LIMIT_PCT
        return durable

    low, high = np.full(3 * size, np.log(SCALE_BRACKET[0])), np.full(3 * size, np.log(SCALE_BRACKET[1]))
    never_fails = durable_at(1)(high)
    durable = durable_at(GRID_POINTS)
    fractions = np.arange(1, GRID_POINTS + 1)[:, None] / (GRID_POINTS + 1)
    for _ in range(GRID_ROUNDS):
        points = low + fractions * (high - low)
        holds = durable(points.ravel()).reshape(points.shape)
        passed = holds.sum(axis=0)
        column = np.arange(points.shape[1])
        new_low = np.where(passed > 0, points[np.maximum(passed - 1, 0), column], low)
        high = np.where(passed < GRID_POINTS, points[np.minimum(passed, GRID_POINTS - 1), column], high)
        low = new_low
    factors = np.where(never_fails, SCALE_BRACKET[1], np.exp(low))
    return {name: factors[k * size:(k + 1) * size] for k, name in enumerate(MARGINS)}


def test_margins_equal_the_previous_computation_for_random_designs():
    rng = np.random.default_rng(5)
    for options in (GearTrainOptions.thesis(), GearTrainOptions()):
        table = candidate_table(options.planets, options.max_outer_diameter_in)
        rows = rng.choice(len(table), 60, replace=False)
        design = table.rows(rows)
        (fw1_low, fw1_high), (fw2_low, fw2_high) = table.face_width_bounds_in(rows)
        design["fw1_in"], design["fw2_in"] = rng.uniform(fw1_low, fw1_high), rng.uniform(fw2_low, fw2_high)
        expected = reference_margins(design, options)
        batched = design_margins(design, options)
        for name in MARGINS:
            assert np.array_equal(batched[name], expected[name]), name
        for k in range(0, 60, 6):  # one design at a time, as evaluate calls it
            single = {key: value[k:k + 1] for key, value in design.items()}
            alone, reference = design_margins(single, options), reference_margins(single, options)
            assert all(np.array_equal(alone[name], reference[name]) for name in MARGINS), k
