"""Every tooth-count set the target-independent rules of problem 4.11 allow.

For each pair of diametral pitches, the sun and stage-1 planet fix the centre distance, and
concentricity then fixes the ring (n4 = n3 + (n1 + n2) DP2/DP1, which must be a whole number).
What survives the ordering rules, the ring diameter limit, the assembly condition and the
planet clearance depends only on the planet count and the diameter limit. All 25 pitch pairs
are enumerated in one vectorised pass; ``tooth_set_file`` ships the result for the defaults.
"""

from __future__ import annotations

import numpy as np

from .data import packaged_json
from .kinematics import assembly_remainder, planet_clearance_in
from .mass import MASS_MODEL

DIAMETRAL_PITCHES = (18, 20, 24, 28, 32)
TEETH_MIN, TEETH_MAX = 18, 120


def rim_depth_modules() -> float:
    """Radial depth of the ring's rim over the module, q (the mass model's constant)."""
    return packaged_json(MASS_MODEL)["ring_rim_depth_over_module"]


def largest_ring_teeth(dp2: int, max_outer_diameter_in: float) -> int:
    """Largest ring the diameter limit allows: (n4 + 2 q) / DP2 <= d_o,max."""
    return min(TEETH_MAX, int(np.floor(max_outer_diameter_in * dp2 - 2.0 * rim_depth_modules() + 1e-9)))


def _stage1_pairs() -> tuple[np.ndarray, np.ndarray]:
    """Every (n1, n2) with n1 <= n2, n1-major: the order each pitch pair's rows are listed in."""
    teeth = np.arange(TEETH_MIN, TEETH_MAX + 1)
    n1, n2 = np.meshgrid(teeth, teeth, indexing="ij")
    keep = n1 <= n2
    return n1[keep], n2[keep]


def enumerate_tooth_sets(planets: int, max_outer_diameter_in: float) -> np.ndarray:
    """Rows (dp1, dp2, n1, n2, n3, n4), shape (6, sets), pitch pair by pitch pair (dp1 outer), then n1, n2, n3."""
    pair_n1, pair_n2 = _stage1_pairs()
    pitches = np.array(DIAMETRAL_PITCHES)
    dp1 = np.repeat(pitches, pitches.size * pair_n1.size)
    dp2 = np.tile(np.repeat(pitches, pair_n1.size), pitches.size)
    n1, n2 = np.tile(pair_n1, pitches.size**2), np.tile(pair_n2, pitches.size**2)
    ring_excess = (n1 + n2) * dp2
    largest_ring = np.array([largest_ring_teeth(p, max_outer_diameter_in) for p in DIAMETRAL_PITCHES])
    largest_ring = largest_ring[np.searchsorted(pitches, dp2)]
    # The clearance only falls as n3 grows, so a stage-1 pair whose smallest n3 already clashes
    # is dropped before its run of n3 is listed (every listed row is still tested below).
    keep = (ring_excess % dp1 == 0) & (planet_clearance_in(n1, n2, TEETH_MIN, dp1, dp2, planets) >= 0)
    dp1, dp2, n1, n2, ring_step = dp1[keep], dp2[keep], n1[keep], n2[keep], ring_excess[keep] // dp1[keep]
    # For each (n1, n2) the admissible n3 form one run 18..min(n2, largest ring - step).
    count = np.maximum(np.minimum(n2, largest_ring[keep] - ring_step) - TEETH_MIN + 1, 0)
    dp1, dp2, n1, n2, ring_step = (np.repeat(v, count) for v in (dp1, dp2, n1, n2, ring_step))
    n3 = TEETH_MIN + np.arange(count.sum()) - np.repeat(np.cumsum(count) - count, count)
    n4 = n3 + ring_step
    keep = (assembly_remainder(n1, n2, n3, n4, planets) == 0) & (planet_clearance_in(n1, n2, n3, dp1, dp2, planets) >= 0)
    return np.stack([dp1[keep], dp2[keep], n1[keep], n2[keep], n3[keep], n4[keep]])
