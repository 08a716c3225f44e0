"""The candidate table: every admissible tooth set in both output configurations, with its bounds.

The tooth sets themselves (``tooth_sets``) depend only on the planet count and the diameter
limit; they come from the shipped data file when it is current (``tooth_set_file``). Each set
appears twice, ring output first, then carrier output. The table is built once per setting
and reused for every target.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from .kinematics import stepped_ratio
from .mass import stage_mass_coefficients_kg_per_in
from .model import face_width_bounds_in
from .tooth_set_file import tooth_sets
from .tooth_sets import DIAMETRAL_PITCHES, TEETH_MAX, TEETH_MIN

__all__ = ["DIAMETRAL_PITCHES", "TEETH_MAX", "TEETH_MIN", "CandidateTable", "candidate_table", "table_from_tooth_sets"]


@dataclass(frozen=True)
class CandidateTable:
    """Admissible tooth sets, one row per set and output configuration.

    Rows 0..n-1 are the n tooth sets with ring output, rows n..2n-1 the same sets with carrier
    output. The gear ratio and the mass at the narrowest face widths (a lower bound on the
    durable mass) are stored per row, because every target scans them. Everything else is the
    same in both configurations and is derived only for the rows asked for: the branch and
    bound visits a few hundred, and a process's first call stays fast.
    """

    tooth_sets: np.ndarray  # (6, n): dp1, dp2, n1, n2, n3, n4, as stored (uint8 from the shipped file)
    planets: int
    gear_ratio: np.ndarray  # (2n,)
    lightest_mass_kg: np.ndarray  # (2n,)
    face_width_tolerance_in: float = 0.0  # allowance below FW >= 8/DP, part of the lower bounds
    ratio_order: np.ndarray = field(default_factory=lambda: np.empty(0, dtype=np.int64))  # rows by gear ratio
    sorted_ratio: np.ndarray = field(default_factory=lambda: np.empty(0))
    # in ratio order: each row's position, and the mass bounds (a window's are then a slice, not a gather)
    ratio_rank: np.ndarray = field(default_factory=lambda: np.empty(0, dtype=np.int64))
    sorted_lightest_mass_kg: np.ndarray = field(default_factory=lambda: np.empty(0))

    def __post_init__(self) -> None:
        if self.ratio_order.size != self.gear_ratio.size:
            order = np.argsort(self.gear_ratio, kind="stable")
            object.__setattr__(self, "ratio_order", order)
            object.__setattr__(self, "sorted_ratio", self.gear_ratio[order])
        if self.ratio_rank.size != self.gear_ratio.size:
            rank = np.empty_like(self.ratio_order)
            rank[self.ratio_order] = np.arange(self.ratio_order.size)
            object.__setattr__(self, "ratio_rank", rank)
            object.__setattr__(self, "sorted_lightest_mass_kg", self.lightest_mass_kg[self.ratio_order])

    def window_rows(self, target: float, slack: float) -> np.ndarray:
        """The rows with |GR - target| <= slack as the float arithmetic gives it, in ratio order (not row order).

        GR - target rounds monotonically in GR, so these rows are one run of the ratio-sorted
        table: a search a hair wider, then the exact test on that run only.
        """
        start, stop, inside = self.window_span(target, slack)
        return self.ratio_order[start:stop][inside]

    def window_span(self, target: float, slack: float) -> tuple[int, int, np.ndarray]:
        """The run [start, stop) of the ratio order that holds :meth:`window_rows`, and which of its rows they are."""
        start, stop = self.window_bounds(target, slack)
        return start, stop, np.abs(self.sorted_ratio[start:stop] - target) <= slack

    def window_bounds(self, target: float, slack: float) -> tuple[int, int]:
        """The run [start, stop) of :meth:`window_span`: a hair wider than the window, so that rounding loses no row."""
        widen = 1e-9 * (abs(target) + slack + 1.0)
        sorted_ratio = self.sorted_ratio
        return int(sorted_ratio.searchsorted(target - slack - widen)), int(sorted_ratio.searchsorted(target + slack + widen))

    def __len__(self) -> int:
        return self.gear_ratio.size

    def _sets(self, index) -> np.ndarray:
        return self.tooth_sets[:, np.asarray(index) % self.tooth_sets.shape[1]]

    def rows(self, index) -> dict[str, np.ndarray]:
        """The design columns of the selected rows (face widths not included)."""
        dp1, dp2, n1, n2, n3, n4 = self._sets(index)
        teeth = {k: v.astype(np.int64) for k, v in zip(("n1", "n2", "n3", "n4"), (n1, n2, n3, n4))}
        return {"dp1": dp1.astype(float), "dp2": dp2.astype(float), **teeth,
                "ring_output": np.asarray(index) < self.tooth_sets.shape[1]}

    def row_design(self, row: int) -> dict[str, int | bool]:
        """One row's design columns as Python values (:meth:`rows` of one row, without its arrays)."""
        row, sets = int(row), self.tooth_sets.shape[1]
        dp1, dp2, n1, n2, n3, n4 = (int(value) for value in self.tooth_sets[:, row % sets].tolist())
        return {"dp1": dp1, "dp2": dp2, "n1": n1, "n2": n2, "n3": n3, "n4": n4, "ring_output": row < sets}

    def face_width_bounds_in(self, index) -> tuple[tuple[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]]:
        """(lightest, widest) allowed FW1 and (lightest, widest) allowed FW2 of the selected rows."""
        dp1, dp2, n1, _, n3, _ = self._sets(index)
        tolerance = self.face_width_tolerance_in
        return (face_width_bounds_in(dp1.astype(float), n1, tolerance),
                face_width_bounds_in(dp2.astype(float), n3, tolerance))

    def mass_per_fw_kg_per_in(self, index) -> tuple[np.ndarray, np.ndarray]:
        """Mass per inch of FW1 and of FW2 of the selected rows, kg/in."""
        dp1, dp2, n1, n2, n3, n4 = self._sets(index)
        return stage_mass_coefficients_kg_per_in(n1, n2, n3, n4, dp1.astype(float), dp2.astype(float), self.planets)


def table_from_tooth_sets(sets: np.ndarray, planets: int, face_width_tolerance_in: float = 0.0) -> CandidateTable:
    """The candidate table of tooth sets given as integer rows (dp1, dp2, n1, n2, n3, n4), shape (6, sets).

    Every formula below converts to float first, so the storage's integer type does not matter.
    The mass bound uses the same lower face widths as the rules, tolerance included, so it stays
    a lower bound of every durable design of the row.
    """
    dp1, dp2, n1, n2, n3, n4 = sets
    dp1, dp2 = dp1.astype(float), dp2.astype(float)
    stepped = stepped_ratio(n1, n2, n3, n4)
    fw1_min = face_width_bounds_in(dp1, n1, face_width_tolerance_in)[0]
    fw2_min = face_width_bounds_in(dp2, n3, face_width_tolerance_in)[0]
    per_fw = stage_mass_coefficients_kg_per_in(n1, n2, n3, n4, dp1, dp2, planets)
    lightest = per_fw[0] * fw1_min + per_fw[1] * fw2_min
    return CandidateTable(tooth_sets=sets, planets=planets, gear_ratio=np.concatenate([stepped + 0.0, stepped + 1.0]),
                          lightest_mass_kg=np.concatenate([lightest, lightest]),
                          face_width_tolerance_in=face_width_tolerance_in)


@lru_cache(maxsize=8)
def candidate_table(planets: int, max_outer_diameter_in: float, face_width_tolerance_in: float = 0.0) -> CandidateTable:
    """All admissible tooth sets in both output configurations (built once per setting)."""
    return table_from_tooth_sets(tooth_sets(planets, max_outer_diameter_in), planets, face_width_tolerance_in)
