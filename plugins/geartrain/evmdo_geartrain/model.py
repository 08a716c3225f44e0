"""The gear-train analysis: a design's outputs and the design constraints of problem 4.11.

Designs are handled as numpy arrays so that one call analyses one design (``evaluate``) or
thousands (the exact optimizer). Constraints are in g <= 0 form, each in its own unit: damage
in percent, tooth counts in teeth, lengths in inches.

Two loadings: the *design loading* multiplies every spectrum torque by the overload factor K_o
and divides the strengths by the reliability factor K_R (AGMA); its damage is what the
``*_damage_pct`` outputs report. The damage constraints are taken at the design loading with
the stresses raised further by the required safety factors S_F (bending) and S_H (contact),
which is AGMA's "achieved S_F >= required S_F" over a whole spectrum.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from .durability import StageLoad, stage_loads, stages_damage
from .fatigue import GearSteel, load_material
from .kinematics import assembly_remainder, concentricity_error_teeth, gear_ratio, pitch_diameter_in, planet_clearance_in
from .mass import axle_mass_kg, ring_outer_diameter_in
from .options import GearTrainOptions
from .spectrum import SpectrumBins, cached_bins

DAMAGE_LIMIT_PCT = 100.0
DAMAGE_REPORT_CAP_PCT = 1e12  # keeps hopeless designs finite for optimizers and JSON
MIN_FACE_WIDTH_MODULES = 8.0  # FW >= 8/DP (Norton: 8/P_d < F < 16/P_d)
MAX_FACE_WIDTH_PINION_DIAMETERS = 2.0  # FW1 <= 2 n1/DP1, FW2 <= 2 n3/DP2 (problem 4.11)


@dataclass(frozen=True)
class DurabilityContext:
    """What the damage model needs besides the design: steel, load spectrum, planet count, factors.

    ``design_bending``/``design_contact`` scale the nominal stresses to the design loading
    (K_o K_R and sqrt(K_o) K_R); ``required_bending``/``required_contact`` are S_F and S_H.
    """

    steel: GearSteel
    bins: SpectrumBins
    planets: int
    design_bending: float = 1.0
    design_contact: float = 1.0
    required_bending: float = 1.0
    required_contact: float = 1.0

    @property
    def constraint_bending(self) -> float:
        return self.design_bending * self.required_bending

    @property
    def constraint_contact(self) -> float:
        return self.design_contact * self.required_contact


@lru_cache(maxsize=16)
def _context(material: str, spectrum_path: str | None, planets: int, overload: float, reliability: float,
             bending_safety: float, contact_safety: float) -> DurabilityContext:
    return DurabilityContext(load_material(material), cached_bins(spectrum_path), planets,
                             design_bending=overload * reliability, design_contact=np.sqrt(overload) * reliability,
                             required_bending=bending_safety, required_contact=contact_safety)


def durability_context(options: GearTrainOptions) -> DurabilityContext:
    """The (cached) durability context of a set of options."""
    return _context(options.material, options.spectrum_path, options.planets, options.overload_factor,
                    options.reliability_factor, options.bending_safety_factor, options.contact_safety_factor)


def face_width_bounds_in(dp, pinion_teeth, tolerance_in: float = 0.0):
    """Lightest and widest face width the design rules allow: 8/DP (less a tolerance) and min(1.5, 2 d_pinion)."""
    dp = np.asarray(dp, dtype=float)
    upper = np.minimum(1.5, MAX_FACE_WIDTH_PINION_DIAMETERS * pitch_diameter_in(pinion_teeth, dp))
    return MIN_FACE_WIDTH_MODULES / dp - tolerance_in, upper


def geometry_constraints(d: dict, options: GearTrainOptions) -> dict[str, np.ndarray]:
    """Tooth-count ordering, concentricity, assembly, clearance, diameter and face-width rules."""
    n1, n2, n3, n4, dp1, dp2 = (d[k] for k in ("n1", "n2", "n3", "n4", "dp1", "dp2"))
    fw1_min, fw1_max = face_width_bounds_in(dp1, n1, options.face_width_rule_tolerance_in)
    fw2_min, fw2_max = face_width_bounds_in(dp2, n3, options.face_width_rule_tolerance_in)
    return {
        "sun_not_larger_than_planet2_teeth": np.asarray(n1 - n2, dtype=float),
        "planet3_not_larger_than_planet2_teeth": np.asarray(n3 - n2, dtype=float),
        "planet3_smaller_than_ring_teeth": np.asarray(n3 - n4, dtype=float),
        "sun_smaller_than_ring_teeth": np.asarray(n1 - n4, dtype=float),
        "concentricity_teeth": np.abs(concentricity_error_teeth(n1, n2, n3, n4, dp1, dp2)),
        "planet_assembly": assembly_remainder(n1, n2, n3, n4, options.planets),
        "planet_clearance_in": -planet_clearance_in(n1, n2, n3, dp1, dp2, options.planets),
        "outer_diameter_in": ring_outer_diameter_in(n4, dp2) - options.max_outer_diameter_in,
        "fw1_min_in": fw1_min - d["fw1_in"],
        "fw2_min_in": fw2_min - d["fw2_in"],
        "fw1_max_in": d["fw1_in"] - fw1_max,
        "fw2_max_in": d["fw2_in"] - fw2_max,
    }


def analyse(d: dict, options: GearTrainOptions,
            stages: tuple[StageLoad, StageLoad] | None = None) -> tuple[dict[str, np.ndarray], dict[str, np.ndarray]]:
    """Outputs and design constraints for designs given as arrays (one entry per design); ``stages`` when already built."""
    context = durability_context(options)
    stages = stages or stage_loads(d, context.bins, context.steel, options.planets)
    faces, masks = (d["fw1_in"], d["fw2_in"]), context.bins.flank_masks
    bending, surface = (np.minimum(damage, DAMAGE_REPORT_CAP_PCT) for damage in stages_damage(
        stages, context.steel, faces, masks, context.design_bending, context.design_contact))
    required_bending, required_surface = (np.minimum(damage, DAMAGE_REPORT_CAP_PCT) for damage in stages_damage(
        stages, context.steel, faces, masks, context.constraint_bending, context.constraint_contact))
    outputs = {
        "gear_ratio": gear_ratio(d["n1"], d["n2"], d["n3"], d["n4"], d["ring_output"]),
        "mass_kg": axle_mass_kg(d["n1"], d["n2"], d["n3"], d["n4"], d["dp1"], d["dp2"], d["fw1_in"], d["fw2_in"],
                                options.planets),
        "outer_diameter_in": ring_outer_diameter_in(d["n4"], d["dp2"]),
        "bending_damage_pct": bending,
        "surface_damage_pct": surface,
        "worst_damage_pct": np.maximum(bending.max(axis=1), surface.max(axis=1)),
    }
    # at the required safety factors: equal to the outputs' damage when S_F = S_H = 1
    constraints = {f"bending_damage_gear{i + 1}_pct": required_bending[:, i] - DAMAGE_LIMIT_PCT for i in range(4)}
    constraints.update({f"surface_damage_stage{i + 1}_pct": required_surface[:, i] - DAMAGE_LIMIT_PCT for i in range(2)})
    constraints.update(geometry_constraints(d, options))
    return outputs, constraints


def design_arrays(design: dict) -> dict[str, np.ndarray]:
    """One validated design as length-1 arrays."""
    arrays = {k: np.array([design[k]], dtype=float) for k in ("dp1", "dp2", "fw1_in", "fw2_in")}
    arrays.update({k: np.array([design[k]], dtype=np.int64) for k in ("n1", "n2", "n3", "n4")})
    arrays["ring_output"] = np.array([bool(design["ring_output"])])
    return arrays
