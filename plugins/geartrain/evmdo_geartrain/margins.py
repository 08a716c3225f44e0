"""How far a gear train is from failing: the margins every evaluation reports.

* ``torque_scale_at_failure``: the factor on every nominal spectrum torque (K_o = K_R = 1, no
  safety factor) at which the worst Miner damage reaches 100 %;
* ``bending_safety_factor`` / ``contact_safety_factor``: AGMA's S_F and S_H achieved over the
  spectrum, i.e. the factor on every bending (contact) stress of the design loading (K_o, K_R
  applied) at which the worst bending (pitting) damage reaches 100 %.

Damage grows monotonically with each factor, so each is bracketed on its logarithm by a few
rounds of a grid search: every round evaluates ``GRID_POINTS`` factors of every search in one
batch and keeps the sub-interval where damage crosses 100 %. Eight batched damage evaluations
replace forty bisection steps, each a Python round trip (the margins were most of a study
evaluation's time).
"""

from __future__ import annotations

import numpy as np

from . import agma
from .durability import StageLoad, stage_loads
from .fatigue import GearSteel, miner_damage_pct
from .model import DAMAGE_LIMIT_PCT, durability_context
from .options import GearTrainOptions

GRID_POINTS = 7  # interior points per round: each round narrows the bracket 8-fold
GRID_ROUNDS = 7  # brackets log(factor) to 13.8 / 8^7 = 6.6e-6: a relative error below any printed digit
SCALE_BRACKET = (1e-3, 1e3)  # a factor is reported at the bracket's end when damage never crosses 100 % inside it
MARGINS = ("torque_scale_at_failure", "bending_safety_factor", "contact_safety_factor")


def _width_terms(load: StageLoad, face_width_in) -> np.ndarray:
    """log(K_m K_s / F) per design and gear (m, 2): what the face width adds to each log stress ratio.

    The same operations as :func:`durability.stage_damage`, done once per design instead of
    once per grid round: the face widths do not change while a margin is searched.
    """
    face = np.maximum(np.broadcast_to(np.asarray(face_width_in, dtype=float), load.diametral_pitch.shape), 1e-9)
    load_distribution = agma.load_distribution_factor(face, load.pinion_diameter_in)
    size = agma.size_factor(face[:, None], load.lewis_y, load.diametral_pitch[:, None])
    return np.log(load_distribution[:, None] * size / face[:, None])


def _worst_damages(stages, widths, steel: GearSteel, flank_masks, log_bending, log_contact, copies: int):
    """Worst bending and worst pitting damage of every row (copy, design), percent.

    ``log_bending``/``log_contact`` are the logs of the stress factors, one per row; the designs'
    loads are broadcast over the copies, so the arrays (and their sums) are those of the loads
    repeated ``copies`` times.
    """
    bending, surface = [], []
    for load, width in zip(stages, widths):
        size = load.cycles.shape[0]
        shape = (copies * size,) + load.cycles.shape[1:]
        cycles = np.broadcast_to(load.cycles[None], (copies,) + load.cycles.shape).reshape(shape)
        ratio = (load.log_bending_ratio[None] + log_bending.reshape(copies, size, 1, 1)).reshape(shape)
        life = steel.bending_life.inverse_cycles_from_log_ratio(ratio + np.tile(width, (copies, 1))[:, :, None])
        bending.append(miner_damage_pct(cycles, life, flank_masks).max(axis=1))
        ratio = (load.log_surface_ratio[None] + log_contact.reshape(copies, size, 1)).reshape(shape[:1] + shape[2:])
        life = steel.surface_life.inverse_cycles_from_log_ratio(ratio + 0.5 * np.tile(width[:, :1], (copies, 1)))
        surface.append(miner_damage_pct(cycles, life[:, None, :], flank_masks).max(axis=1))
    return np.maximum(*bending), np.maximum(*surface)


def design_margins(design: dict[str, np.ndarray], options: GearTrainOptions,
                   loads: tuple[StageLoad, StageLoad] | None = None) -> dict[str, np.ndarray]:
    """The three margins of designs given as arrays (one entry per design); ``loads`` when already built."""
    context = durability_context(options)
    loads = loads or stage_loads(design, context.bins, context.steel, options.planets)
    widths = [_width_terms(load, design[k]) for load, k in zip(loads, ("fw1_in", "fw2_in"))]
    size = np.atleast_1d(np.asarray(design["fw1_in"], dtype=float)).size

    def durable_at(copies: int):
        """The durability test of ``copies`` x 3 x size rows: (grid point, search kind, design)."""
        kind = np.tile(np.repeat(np.arange(3), size), copies)  # torque scale, then S_F, then S_H searches
        torque, bending_only = kind == 0, kind == 1

        def durable(log_factor: np.ndarray) -> np.ndarray:
            factor = np.exp(log_factor)
            bending_factor = np.where(torque, factor, context.design_bending * np.where(bending_only, factor, 1.0))
            contact_factor = np.where(torque, np.sqrt(factor), context.design_contact * np.where(kind == 2, factor, 1.0))
            bending, surface = _worst_damages(loads, widths, context.steel, context.bins.flank_masks,
                                              np.log(bending_factor), np.log(contact_factor), 3 * copies)
            worst = np.where(torque, np.maximum(bending, surface), np.where(bending_only, bending, surface))
            return worst <= DAMAGE_LIMIT_PCT
        return durable

    low, high = np.full(3 * size, np.log(SCALE_BRACKET[0])), np.full(3 * size, np.log(SCALE_BRACKET[1]))
    never_fails = durable_at(1)(high)
    durable = durable_at(GRID_POINTS)
    fractions = np.arange(1, GRID_POINTS + 1)[:, None] / (GRID_POINTS + 1)
    for _ in range(GRID_ROUNDS):
        points = low + fractions * (high - low)  # [GRID_POINTS, 3 size]
        holds = durable(points.ravel()).reshape(points.shape)
        passed = holds.sum(axis=0)  # damage is monotone in the factor: the first `passed` points hold
        column = np.arange(points.shape[1])
        new_low = np.where(passed > 0, points[np.maximum(passed - 1, 0), column], low)
        high = np.where(passed < GRID_POINTS, points[np.minimum(passed, GRID_POINTS - 1), column], high)
        low = new_low
    factors = np.where(never_fails, SCALE_BRACKET[1], np.exp(low))  # the durable end of each bracket
    return {name: factors[k * size:(k + 1) * size] for k, name in enumerate(MARGINS)}
