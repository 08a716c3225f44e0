"""Mass and outer diameter of an axle's pair of gear trains (calibrated model, see mass_model.json).

m = rho' pi/4 [d1^2 FW1 + N (d2^2 FW1 + d3^2 FW2) + ((d4 + 2 q/DP2)^2 - d4^2) FW2]

in inches and kg: solid discs for the sun and planets, an annulus for the ring. The thesis's
team model is not public; this form with two fitted constants reproduces every printed mass.
"""

from __future__ import annotations

import numpy as np

from .data import packaged_json
from .kinematics import pitch_diameter_in

MASS_MODEL = "mass_model.json"


def ring_outer_diameter_in(n4, dp2):
    """Outer diameter of the ring's rim, d4 + 2 q / DP2: the gear train's outer diameter d_o."""
    rim_depth_modules = packaged_json(MASS_MODEL)["ring_rim_depth_over_module"]
    return pitch_diameter_in(n4, dp2) + 2.0 * rim_depth_modules / np.asarray(dp2, dtype=float)


def ring_rim_thickness_in(dp2, dedendum_modules: float):
    """Rim thickness of the ring below its tooth roots, (q - dedendum)/DP2, inches (for K_B)."""
    rim_depth_modules = packaged_json(MASS_MODEL)["ring_rim_depth_over_module"]
    return (rim_depth_modules - dedendum_modules) / np.asarray(dp2, dtype=float)


def stage_mass_coefficients_kg_per_in(n1, n2, n3, n4, dp1, dp2, planets):
    """Mass per inch of face width of stage 1 and stage 2, kg/in: mass = c1 FW1 + c2 FW2."""
    density = packaged_json(MASS_MODEL)["effective_density_kg_per_in3"]
    d1, d2 = pitch_diameter_in(n1, dp1), pitch_diameter_in(n2, dp1)
    d3, d4 = pitch_diameter_in(n3, dp2), pitch_diameter_in(n4, dp2)
    ring_annulus_in2 = ring_outer_diameter_in(n4, dp2) ** 2 - d4**2
    stage1 = density * np.pi / 4.0 * (d1**2 + planets * d2**2)
    stage2 = density * np.pi / 4.0 * (planets * d3**2 + ring_annulus_in2)
    return stage1, stage2


def axle_mass_kg(n1, n2, n3, n4, dp1, dp2, fw1_in, fw2_in, planets):
    """Mass of the axle's two gear trains, kg (the thesis's m_gear)."""
    stage1, stage2 = stage_mass_coefficients_kg_per_in(n1, n2, n3, n4, dp1, dp2, planets)
    return stage1 * np.asarray(fw1_in, dtype=float) + stage2 * np.asarray(fw2_in, dtype=float)
