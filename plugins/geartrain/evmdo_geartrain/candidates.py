"""The candidate table: every admissible tooth set in both output configurations, with its bounds.

The tooth sets themselves (``tooth_sets``) depend only on the planet count and the diameter
limit; they come from the shipped data file when it is current (``tooth_set_file``). Each set
appears twice, ring output first, then carrier output. Everything but the gear ratio is the
same for both, so it is computed once per set. The table is built once per setting and reused
for every target.
"""

from __future__ import annotations

from dataclasses import dataclass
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
    """Columns of admissible tooth sets, one row per set and output configuration."""

    dp1: np.ndarray
    dp2: np.ndarray
    n1: np.ndarray
    n2: np.ndarray
    n3: np.ndarray
    n4: np.ndarray
    ring_output: np.ndarray
    gear_ratio: np.ndarray
    fw1_bounds_in: tuple[np.ndarray, np.ndarray]
    fw2_bounds_in: tuple[np.ndarray, np.ndarray]
    mass_per_fw_kg_per_in: tuple[np.ndarray, np.ndarray]

    def __len__(self) -> int:
        return self.n1.size

    lightest_mass_kg: np.ndarray  # mass at the narrowest allowed face widths: a lower bound on the durable mass

    def rows(self, index) -> dict[str, np.ndarray]:
        """The design columns of the selected rows (face widths not included)."""
        return {k: getattr(self, k)[index] for k in ("dp1", "dp2", "n1", "n2", "n3", "n4", "ring_output")}


def table_from_tooth_sets(sets: np.ndarray, planets: int) -> CandidateTable:
    """The candidate table of tooth sets given as rows (dp1, dp2, n1, n2, n3, n4), shape (6, sets)."""
    dp1, dp2, n1, n2, n3, n4 = sets
    dp1, dp2 = dp1.astype(float), dp2.astype(float)
    stepped = stepped_ratio(n1, n2, n3, n4)
    fw1_bounds, fw2_bounds = face_width_bounds_in(dp1, n1), face_width_bounds_in(dp2, n3)
    per_fw = stage_mass_coefficients_kg_per_in(n1, n2, n3, n4, dp1, dp2, planets)
    lightest = per_fw[0] * fw1_bounds[0] + per_fw[1] * fw2_bounds[0]

    def both(column: np.ndarray) -> np.ndarray:
        return np.concatenate([column, column])

    return CandidateTable(
        dp1=both(dp1), dp2=both(dp2), n1=both(n1), n2=both(n2), n3=both(n3), n4=both(n4),
        ring_output=np.repeat([True, False], n1.size), gear_ratio=np.concatenate([stepped + 0.0, stepped + 1.0]),
        fw1_bounds_in=(both(fw1_bounds[0]), both(fw1_bounds[1])), fw2_bounds_in=(both(fw2_bounds[0]), both(fw2_bounds[1])),
        mass_per_fw_kg_per_in=(both(per_fw[0]), both(per_fw[1])), lightest_mass_kg=both(lightest),
    )


@lru_cache(maxsize=8)
def candidate_table(planets: int, max_outer_diameter_in: float) -> CandidateTable:
    """All admissible tooth sets in both output configurations (built once per setting)."""
    return table_from_tooth_sets(tooth_sets(planets, max_outer_diameter_in), planets)
