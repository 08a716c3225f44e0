"""Every tooth-count set the target-independent rules of problem 4.11 allow.

For each pair of diametral pitches, the sun and stage-1 planet fix the centre distance, and
concentricity then fixes the ring (n4 = n3 + (n1 + n2) DP2/DP1, which must be a whole number).
What survives the ordering rules, the ring diameter limit, the assembly condition and the
planet clearance is listed once per (planet count, diameter limit) and reused for every target,
in both output configurations (ring and carrier).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from .kinematics import assembly_remainder, planet_clearance_in, stepped_ratio
from .data import packaged_json
from .mass import MASS_MODEL, stage_mass_coefficients_kg_per_in
from .model import face_width_bounds_in

DIAMETRAL_PITCHES = (18, 20, 24, 28, 32)
TEETH_MIN, TEETH_MAX = 18, 120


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


def _tooth_sets(dp1: int, dp2: int, planets: int, max_outer_diameter_in: float) -> np.ndarray:
    """(n1, n2, n3, n4) rows for one pitch pair."""
    teeth = np.arange(TEETH_MIN, TEETH_MAX + 1)
    n1, n2 = np.meshgrid(teeth, teeth, indexing="ij")
    n1, n2 = n1.ravel(), n2.ravel()
    ring_excess = (n1 + n2) * dp2
    keep = (n1 <= n2) & (ring_excess % dp1 == 0)
    n1, n2, ring_step = n1[keep], n2[keep], ring_excess[keep] // dp1
    # Largest ring the diameter limit allows: (n4 + 2 q) / DP2 <= d_o,max.
    largest_ring = min(TEETH_MAX, int(np.floor(max_outer_diameter_in * dp2 - 2.0 * _rim_depth_modules() + 1e-9)))
    # For each (n1, n2) the admissible n3 form one run 18..min(n2, largest ring - step).
    n3_max = np.minimum(n2, largest_ring - ring_step)
    count = np.maximum(n3_max - TEETH_MIN + 1, 0)
    n1, n2, ring_step = (np.repeat(v, count) for v in (n1, n2, ring_step))
    offsets = np.arange(count.sum()) - np.repeat(np.cumsum(count) - count, count)
    n3 = TEETH_MIN + offsets
    n4 = n3 + ring_step
    keep = (assembly_remainder(n1, n2, n3, n4, planets) == 0) & (planet_clearance_in(n1, n2, n3, dp1, dp2, planets) >= 0)
    return np.stack([n1[keep], n2[keep], n3[keep], n4[keep]], axis=1)


def _rim_depth_modules() -> float:
    return packaged_json(MASS_MODEL)["ring_rim_depth_over_module"]


@lru_cache(maxsize=8)
def candidate_table(planets: int, max_outer_diameter_in: float) -> CandidateTable:
    """All admissible tooth sets in both output configurations (built once per setting)."""
    blocks = []
    for dp1 in DIAMETRAL_PITCHES:
        for dp2 in DIAMETRAL_PITCHES:
            sets = _tooth_sets(dp1, dp2, planets, max_outer_diameter_in)
            blocks.append(np.column_stack([np.full(len(sets), dp1), np.full(len(sets), dp2), sets]))
    rows = np.concatenate(blocks)
    rows = np.concatenate([rows, rows])
    ring_output = np.repeat([True, False], len(rows) // 2)
    dp1, dp2, n1, n2, n3, n4 = (rows[:, k] for k in range(6))
    ratio = stepped_ratio(n1, n2, n3, n4) + np.where(ring_output, 0.0, 1.0)
    fw1_bounds, fw2_bounds = face_width_bounds_in(dp1, n1), face_width_bounds_in(dp2, n3)
    per_fw = stage_mass_coefficients_kg_per_in(n1, n2, n3, n4, dp1.astype(float), dp2.astype(float), planets)
    return CandidateTable(
        dp1=dp1.astype(float), dp2=dp2.astype(float), n1=n1, n2=n2, n3=n3, n4=n4, ring_output=ring_output,
        gear_ratio=ratio, fw1_bounds_in=fw1_bounds, fw2_bounds_in=fw2_bounds, mass_per_fw_kg_per_in=per_fw,
        lightest_mass_kg=per_fw[0] * fw1_bounds[0] + per_fw[1] * fw2_bounds[0],
    )
