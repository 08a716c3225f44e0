"""A process's one-off warm-up of the exact search for a ratio slack: every row a window can visit, analysed at once.

A window [t - s, t + s] visits (analyses) the rows whose mass bound does not exceed its optimum.
The warm-up bounds every window's optimum from above with the rows already analysed: the
windows centred in a piece [c, c + d] of the ratio axis (d = s / PIECES_PER_SLACK) all contain
the piece's core [c + d - s, c + s], so none has an optimum heavier than the lightest durable
row analysed in that core. A row is then needed only if its bound does not exceed the heaviest
such bound over the pieces its windows are centred in. Those rows are analysed, a few lightest
first per piece, in large batches, and the bounds tightened, until no row is pending: from then
on every window is a masked look-up (``exact.branch_and_bound`` analyses nothing more). Where a
core holds no durable row yet (the ends of the table), everything is pending; ``MAX_ROWS`` caps
the work, and the search stays exact past it because it analyses whatever it still lacks.
"""

from __future__ import annotations

import numpy as np

from .candidates import CandidateTable
from .exact import FaceWidthMemo, fill_face_widths
from .model import DurabilityContext

PIECES_PER_SLACK = 8
ROWS_PER_PIECE = 4  # analysed per piece and round, lightest bound first
MAX_ROWS = 12_000  # 1-2 s of analyses on this machine; the lazy search covers the rest
MAX_PIECES = 4096  # slacks under (ratio range) PIECES_PER_SLACK / MAX_PIECES are not warmed up (0.07 for the default table)
EDGE = 1e-9  # cores a hair narrower, windows' centres a hair wider: float rounding never loses a row


def _piece_limits(table: CandidateTable, memo: FaceWidthMemo, slack: float, corners: np.ndarray, delta: float) -> np.ndarray:
    """Per piece, the lightest durable mass analysed in its core (inf when none)."""
    mass = memo.mass_kg[table.ratio_order]
    known = np.where(np.isnan(mass), np.inf, mass)
    low = np.searchsorted(table.sorted_ratio, corners + delta - slack + EDGE, side="left")
    high = np.searchsorted(table.sorted_ratio, corners + slack - EDGE, side="right")
    return np.array([known[a:b].min() if b > a else np.inf for a, b in zip(low, high)])


def warm_windows(table: CandidateTable, memo: FaceWidthMemo, context: DurabilityContext, slack: float,
                 centres: tuple[float, float] | None = None) -> bool:
    """Analyse every row a window of half-width ``slack`` centred in ``centres`` (default: anywhere) can visit.

    Up to MAX_ROWS rows; False when not attempted (too small a slack for the range).
    """
    ratio, bound = table.sorted_ratio, table.lightest_mass_kg[table.ratio_order]
    delta = slack / PIECES_PER_SLACK
    low, high = centres or (ratio[0] - slack, ratio[-1] + slack)
    if (high - low) / delta > MAX_PIECES:
        return False
    start = low - delta
    corners = start + delta * np.arange(int(np.ceil((high - start) / delta)) + 2)
    # the pieces holding the centres of a row's windows: |g - t| <= slack
    first = np.floor((ratio - slack - EDGE - start) / delta).astype(np.int64)
    last = np.floor((ratio + slack + EDGE - start) / delta).astype(np.int64)
    outside = (last < 1) | (first > corners.size - 2)  # no window centred in the range holds the row
    first, last = np.clip(first, 0, corners.size - 1), np.clip(last, 0, corners.size - 1)
    span = int((last - first).max()) + 1
    own_piece = np.clip(np.floor((ratio - start) / delta).astype(np.int64), 0, corners.size - 1)
    analysed = 0
    while analysed < MAX_ROWS:
        limits = _piece_limits(table, memo, slack, corners, delta)
        heaviest = np.full(ratio.size, -np.inf)
        for shift in range(span):
            piece = np.minimum(first + shift, last)
            np.maximum(heaviest, limits[piece], out=heaviest)
        heaviest[outside] = -np.inf
        pending = np.flatnonzero(np.isnan(memo.mass_kg[table.ratio_order]) & (bound <= heaviest))
        if pending.size == 0:
            break
        by_piece = pending[np.lexsort((bound[pending], own_piece[pending]))]
        pieces = own_piece[by_piece]
        rank = np.arange(by_piece.size) - np.searchsorted(pieces, pieces, side="left")
        chosen = by_piece[rank < ROWS_PER_PIECE][:MAX_ROWS - analysed]
        fill_face_widths(table, memo, table.ratio_order[chosen], context)
        analysed += chosen.size
    return True


def _sparse_argmin(better, size: int) -> list[np.ndarray]:
    """Level k holds, for every start i, the best index of [i, i + 2^k) (a sparse table for range minima)."""
    levels = [np.arange(size)]
    while 2 ** len(levels) <= size:
        previous, step = levels[-1], 2 ** (len(levels) - 1)
        levels.append(better(previous[:-step], previous[step:]))
    return levels


def window_optima(table: CandidateTable, memo: FaceWidthMemo, slack: float) -> np.ndarray:
    """The rows that are the optimum of some window of half-width ``slack``, from the rows analysed so far.

    After ``warm_windows`` a window's optimum is its lightest analysed durable row (ties as
    ``exact.branch_and_bound`` breaks them). A window's rows change only where its centre crosses
    a row's ratio +- slack, so one centre at every crossing and one between each two cover every
    window; each one's optimum is a range minimum over the ratio-sorted durable rows. Used to
    evaluate those designs ahead (a row missed would only be evaluated when it is chosen).
    """
    mass = memo.mass_kg[table.ratio_order]
    durable = np.flatnonzero(np.isfinite(mass))
    if durable.size == 0:
        return np.empty(0, dtype=np.int64)
    ratio, mass = table.sorted_ratio[durable], mass[durable]
    row = table.ratio_order[durable]
    narrowest = table.lightest_mass_kg[row]

    def better(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        first = (mass[a] < mass[b]) | ((mass[a] == mass[b]) & ((narrowest[a] < narrowest[b])
                                                            | ((narrowest[a] == narrowest[b]) & (row[a] <= row[b]))))
        return np.where(first, a, b)

    crossings = np.unique(np.concatenate([ratio - slack, ratio + slack]))
    centres = np.concatenate([crossings, 0.5 * (crossings[:-1] + crossings[1:])])
    low = np.searchsorted(ratio, centres - slack, side="left")
    high = np.searchsorted(ratio, centres + slack, side="right")
    low, high = low[high > low], high[high > low]
    levels = _sparse_argmin(better, ratio.size)
    level = np.floor(np.log2(high - low)).astype(np.int64)
    best = np.empty(low.size, dtype=np.int64)
    for k in np.unique(level):
        at = level == k
        best[at] = better(levels[k][low[at]], levels[k][high[at] - 2 ** k])
    return np.unique(row[best])
