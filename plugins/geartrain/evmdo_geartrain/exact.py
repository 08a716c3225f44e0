"""The exact local optimizer of problem 4.11: enumeration, monotone root-finds, branch and bound.

For a tooth set the mass is c1 FW1 + c2 FW2 and each stage's damage falls as its own face
width grows (1/F beats the slow growth of K_m and K_s), so the lightest durable design of a
tooth set takes, per stage, the larger of 8/DP and the face width where the stage's worst
damage reaches 100 % (a regula falsi in log F, kept on the durable side). Tooth sets are visited
in order of their mass at the narrowest face widths, a lower bound, and the search stops when
that bound cannot beat the best durable mass found: the result is the global optimum over the
discrete choices. Durable face widths are memoised per tooth set, so nearby targets reuse them.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .candidates import CandidateTable
from .durability import scaled_stresses, stage_loads, stage_worst_damage
from .model import DAMAGE_LIMIT_PCT, DurabilityContext

CHUNK = 48
ROOT_STEPS = 40
COMPACT_FRACTION = 0.9  # drop converged designs from the evaluations once they are a tenth of them
LOG_WIDTH_TOLERANCE = 1e-8  # bracket on log(face width)
LOG_DAMAGE_TOLERANCE = 1e-6  # stop when the durable end's damage is within 1e-6 (relative) of the limit
ROOT_LIMIT_PCT = DAMAGE_LIMIT_PCT * (1.0 - 1e-9)  # stay durable when the design is re-analysed alone


@dataclass
class FaceWidthMemo:
    """Lightest durable face widths per candidate row and the mass there (NaN: not yet computed, inf: none within bounds).

    A memo made :meth:`for_table` also keeps the masses in the table's ratio order
    (``sorted_mass_kg``, written with ``mass_kg``), so that a ratio window reads slices.
    """

    fw1_in: np.ndarray
    fw2_in: np.ndarray
    mass_kg: np.ndarray
    ratio_rank: np.ndarray | None = None
    sorted_mass_kg: np.ndarray | None = None

    @classmethod
    def empty(cls, size: int) -> FaceWidthMemo:
        return cls(np.full(size, np.nan), np.full(size, np.nan), np.full(size, np.nan))

    @classmethod
    def for_table(cls, table: CandidateTable) -> FaceWidthMemo:
        """An empty memo of ``table``'s rows that also keeps their masses in ratio order."""
        memo = cls.empty(len(table))
        memo.ratio_rank, memo.sorted_mass_kg = table.ratio_rank, np.full(len(table), np.nan)
        return memo

    def write(self, rows: np.ndarray, fw1_in: np.ndarray, fw2_in: np.ndarray, mass_kg: np.ndarray) -> None:
        """Record the lightest durable face widths of ``rows`` and their masses (the mass last: it marks a row known)."""
        self.fw1_in[rows], self.fw2_in[rows] = fw1_in, fw2_in
        self.mass_kg[rows] = mass_kg
        if self.sorted_mass_kg is not None and self.ratio_rank is not None:
            self.sorted_mass_kg[self.ratio_rank[rows]] = mass_kg


def _log_excess(load, context: DurabilityContext, log_face):
    """log(worst damage / limit), floored so that regula falsi stays finite on hugely durable faces."""
    worst = stage_worst_damage(load, context.steel, np.exp(log_face), context.bins.flank_masks)
    return np.log(np.maximum(worst, 1e-30) / ROOT_LIMIT_PCT)


def _take(load, index):
    """The loads of the designs at ``index``."""
    return type(load)(*(getattr(load, f)[index] for f in load.__dataclass_fields__))


def _lightest_durable(load, context: DurabilityContext, lower, upper) -> np.ndarray:
    """Per design, the narrowest face width in [lower, upper] whose worst damage is at most 100 % (inf if none).

    log(damage) is nearly linear in log(F) (damage ~ F^-1/b), so an Illinois regula falsi in
    log-log converges in a few steps; the durable end of the bracket is returned. Each design's
    iteration is its own, so converged designs are dropped from the damage evaluations.
    """
    f_low = _log_excess(load, context, np.log(lower))
    f_high = _log_excess(load, context, np.log(upper))
    result = np.where(f_low <= 0.0, lower, np.where(f_high <= 0.0, upper, np.inf))
    idx = np.flatnonzero((f_low > 0.0) & (f_high <= 0.0))
    if idx.size:
        sub = _take(load, idx)
        x_lo, x_hi, f_lo, f_hi = np.log(lower[idx]), np.log(upper[idx]), f_low[idx], f_high[idx]
        side = np.zeros(idx.size)
        active, active_load = np.arange(idx.size), sub  # always includes every open design
        for _ in range(ROOT_STEPS):
            open_ = (x_hi - x_lo > LOG_WIDTH_TOLERANCE) & (f_hi < -LOG_DAMAGE_TOLERANCE)
            if not np.any(open_):
                break
            x = (x_lo * f_hi - x_hi * f_lo) / (f_hi - f_lo)
            x = np.where(np.isfinite(x) & (x > x_lo) & (x < x_hi), x, 0.5 * (x_lo + x_hi))
            live = np.flatnonzero(open_)
            if live.size < COMPACT_FRACTION * active.size:
                active, active_load = live, _take(sub, live)
            f = np.full(idx.size, np.nan)  # closed designs are not updated below
            f[active] = _log_excess(active_load, context, x[active])
            durable = (f <= 0.0) & open_
            failed = (f > 0.0) & open_
            f_lo = np.where(durable & (side < 0), 0.5 * f_lo, f_lo)  # Illinois: halve the stale end
            f_hi = np.where(failed & (side > 0), 0.5 * f_hi, f_hi)
            x_hi, f_hi = np.where(durable, x, x_hi), np.where(durable, f, f_hi)
            x_lo, f_lo = np.where(failed, x, x_lo), np.where(failed, f, f_lo)
            side = np.where(durable, -1.0, np.where(failed, 1.0, side))
        result[idx] = np.clip(np.exp(x_hi), lower[idx], upper[idx])
    return result


def fill_face_widths(table: CandidateTable, memo: FaceWidthMemo, rows: np.ndarray, context: DurabilityContext) -> None:
    """Compute the lightest durable face widths of ``rows`` that the memo lacks.

    A row counts as known once its mass is written, last: a thread that finds a row's widths but
    not yet its mass computes it again (the same numbers) rather than waiting on the other.
    """
    todo = rows[np.isnan(memo.mass_kg[rows])]
    if todo.size == 0:
        return
    # at the design loading times the required safety factors: the damage constraints of model.analyse
    stage1, stage2 = (scaled_stresses(load, context.constraint_bending, context.constraint_contact)
                      for load in stage_loads(table.rows(todo), context.bins, context.steel, context.planets))
    # Both stages' roots in one batch: every row is solved on its own, so this only halves the calls.
    both = type(stage1)(*(np.concatenate([getattr(stage1, f), getattr(stage2, f)]) for f in stage1.__dataclass_fields__))
    fw1_bounds, fw2_bounds = table.face_width_bounds_in(todo)
    lower, upper = np.concatenate([fw1_bounds[0], fw2_bounds[0]]), np.concatenate([fw1_bounds[1], fw2_bounds[1]])
    widths = _lightest_durable(both, context, lower, upper)
    fw1_in, fw2_in = widths[:todo.size], widths[todo.size:]
    per_fw = table.mass_per_fw_kg_per_in(todo)
    memo.write(todo, fw1_in, fw2_in, per_fw[0] * fw1_in + per_fw[1] * fw2_in)


@dataclass
class ExactResult:
    """The chosen row, its face widths and how many tooth sets the search looked at."""

    row: int | None
    fw1_in: float = float("nan")
    fw2_in: float = float("nan")
    visited: int = 0
    objective: float = float("inf")


def branch_and_bound(table: CandidateTable, memo: FaceWidthMemo, rows: np.ndarray, context: DurabilityContext,
                     penalty: np.ndarray | None = None) -> ExactResult:
    """Lightest durable row among ``rows`` (in any order), plus an optional per-row penalty on the objective.

    The answer is the least objective, ties to the least lower bound, then to the first row:
    what visiting the rows (ascending) in order of their bound gives. Only rows whose bound does not exceed
    the best objective known can win or tie, so those the memo lacks are analysed, CHUNK at a
    time, lightest bound first, until none is left; every other row is a masked look-up.
    """
    bound = table.lightest_mass_kg[rows] if penalty is None else table.lightest_mass_kg[rows] + penalty
    return _search(table, memo, rows, bound, lambda: memo.mass_kg[rows], context, penalty)


def window_search(table: CandidateTable, memo: FaceWidthMemo, target: float, slack: float,
                  context: DurabilityContext) -> ExactResult:
    """:func:`branch_and_bound` over ``table.window_rows(target, slack)``, the same result.

    With a memo made :meth:`FaceWidthMemo.for_table`, the window's bounds and masses are slices of
    the ratio order (the rows are one run of it), not gathers from rows spread over the table,
    and the search reads them in place (:func:`_slice_search`).
    """
    start, stop = table.window_bounds(target, slack)
    sorted_ratio = table.sorted_ratio
    # the rows inside the window are one run of the ratio order: all of [start, stop) when both ends are
    ends_inside = stop == start or (abs(sorted_ratio[start] - target) <= slack and abs(sorted_ratio[stop - 1] - target) <= slack)
    if memo.sorted_mass_kg is None or not ends_inside:  # the run's ends outside the window: rare
        start, stop, inside = table.window_span(target, slack)
        return branch_and_bound(table, memo, table.ratio_order[start:stop][inside], context)
    return _slice_search(table, memo, start, stop, context)


def _slice_search(table: CandidateTable, memo: FaceWidthMemo, start: int, stop: int, context: DurabilityContext) -> ExactResult:
    """:func:`_search` over the ratio order's run [start, stop), without a penalty, on views of the sorted arrays.

    The same steps and answer in fewer passes over the window (a few thousand rows): the best
    known mass, then the rows whose bound does not exceed it (the visited rows, found once); the
    pending rows and the ties are among those (a durable mass is never below its row's bound).
    """
    assert memo.sorted_mass_kg is not None
    rows, bound = table.ratio_order[start:stop], table.sorted_lightest_mass_kg[start:stop]
    mass = memo.sorted_mass_kg[start:stop]  # a view: the fills below write through it
    while True:
        best = float(np.fmin.reduce(mass, initial=np.inf))  # fmin skips the NaN (not analysed yet)
        within = np.flatnonzero(bound <= best)
        pending = within[np.isnan(mass[within])]
        if pending.size == 0:
            break
        if pending.size > CHUNK:
            pending = pending[np.argpartition(bound[pending], CHUNK)[:CHUNK]]
        fill_face_widths(table, memo, rows[pending], context)
    if not np.isfinite(best):
        return ExactResult(row=None, visited=int(within.size))
    ties = within[mass[within] == best]
    k = int(ties[np.lexsort((rows[ties], bound[ties]))[0]]) if ties.size > 1 else int(ties[0])
    row = int(rows[k])
    return ExactResult(row=row, fw1_in=float(memo.fw1_in[row]), fw2_in=float(memo.fw2_in[row]), visited=int(within.size),
                       objective=float(mass[k]))


def _search(table: CandidateTable, memo: FaceWidthMemo, rows: np.ndarray, bound: np.ndarray,
            masses: Callable[[], np.ndarray], context: DurabilityContext, penalty: np.ndarray | None) -> ExactResult:
    """The search of :func:`branch_and_bound`; ``masses()`` reads the memo's masses of ``rows``."""
    while True:
        mass = masses()  # NaN: not analysed yet, inf: not durable
        objective = mass if penalty is None else mass + penalty
        best = float(np.fmin.reduce(objective, initial=np.inf))  # fmin skips the NaN
        pending = np.flatnonzero(np.isnan(objective) & (bound <= best))
        if pending.size == 0:
            break
        if pending.size > CHUNK:
            pending = pending[np.argpartition(bound[pending], CHUNK)[:CHUNK]]
        fill_face_widths(table, memo, rows[pending], context)
    visited = int(np.count_nonzero(bound <= best))
    if not np.isfinite(best):
        return ExactResult(row=None, visited=visited)
    ties = np.flatnonzero(objective == best)
    k = int(ties[np.lexsort((rows[ties], bound[ties]))[0]]) if ties.size > 1 else int(ties[0])
    row = int(rows[k])
    return ExactResult(row=row, fw1_in=float(memo.fw1_in[row]), fw2_in=float(memo.fw2_in[row]), visited=visited,
                       objective=float(objective[k]))
