"""Kinematics of the two-stage stepped planetary (thesis section 3.3.3, eq. 4.15).

Sun 1 meshes planet 2; planet 3, on the same shaft as 2, meshes ring 4. The sun is the input.
With ring output the carrier is held; with carrier output the ring is held. Every function
takes numpy arrays (or scalars) of tooth counts and diametral pitches, so candidate designs
are treated in bulk.
"""

from __future__ import annotations

import numpy as np


def pitch_diameter_in(teeth, diametral_pitch_per_in):
    """d = n / DP, inches."""
    return np.asarray(teeth, dtype=float) / np.asarray(diametral_pitch_per_in, dtype=float)


def stepped_ratio(n1, n2, n3, n4):
    """Ratio of the held-carrier train, n2 n4 / (n1 n3): sun speed over ring speed."""
    return (np.asarray(n2, dtype=float) * n4) / (np.asarray(n1, dtype=float) * n3)


def gear_ratio(n1, n2, n3, n4, ring_output):
    """Motor over wheel speed: n2 n4/(n1 n3) with ring output, 1 + n2 n4/(n1 n3) with carrier output."""
    return stepped_ratio(n1, n2, n3, n4) + np.where(ring_output, 0.0, 1.0)


def concentric_ring_teeth(n1, n2, n3, dp1, dp2):
    """Ring tooth count that makes the two stages concentric (eq. 4.15): n4 = n3 + (n1 + n2) DP2/DP1."""
    return np.asarray(n3, dtype=float) + (np.asarray(n1, dtype=float) + n2) * np.asarray(dp2, dtype=float) / dp1


def concentricity_error_teeth(n1, n2, n3, n4, dp1, dp2):
    """n4 minus its concentric value, in ring teeth (0 when the stages share one axis)."""
    return np.asarray(n4, dtype=float) - concentric_ring_teeth(n1, n2, n3, dp1, dp2)


def assembly_remainder(n1, n2, n3, n4, planets):
    """Equal-spacing assembly condition for identical stepped planets.

    Planets equally spaced at 2 pi / N can all be inserted when
    (n1 n3 + n4 n2) / (N gcd(n2, n3)) is an integer: rotating a planet by a multiple of
    2 pi / gcd(n2, n3) maps both of its gears onto themselves, which is the freedom left to
    phase it against the sun and the ring. Returns the distance (in units of that quotient)
    to the nearest integer, 0 when the planets assemble.
    """
    n1, n2, n3, n4 = (np.asarray(v, dtype=np.int64) for v in (n1, n2, n3, n4))
    divisor = planets * np.gcd(n2, n3)
    remainder = (n1 * n3 + n4 * n2) % divisor
    return np.minimum(remainder, divisor - remainder) / divisor


def planet_clearance_in(n1, n2, n3, dp1, dp2, planets):
    """Gap between the tip circles of adjacent planets, inches, for the tighter of the two stages.

    Adjacent planet centres are 2 a sin(pi/N) apart, a = (n1 + n2)/(2 DP1); each planet gear's
    tip diameter is (n + 2)/DP. Negative means neighbouring planets clash.
    """
    centre_distance_in = (np.asarray(n1, dtype=float) + n2) / (2.0 * np.asarray(dp1, dtype=float))
    spacing_in = 2.0 * centre_distance_in * np.sin(np.pi / planets)
    tip_stage1_in = (np.asarray(n2, dtype=float) + 2.0) / dp1
    tip_stage2_in = (np.asarray(n3, dtype=float) + 2.0) / dp2
    return spacing_in - np.maximum(tip_stage1_in, tip_stage2_in)


def sun_speed_over_carrier(gear_ratio_value, ring_output):
    """Sun speed relative to the carrier per unit motor speed: 1 (carrier held) or 1 - 1/GR (ring held)."""
    return np.where(ring_output, 1.0, 1.0 - 1.0 / np.asarray(gear_ratio_value, dtype=float))


def cycles_per_motor_rev(n1, n2, n3, n4, ring_output, planets):
    """Tooth engagements of each gear per motor revolution, shape (..., 4) for gears 1-4.

    Relative to the carrier the sun turns (1 or 1 - 1/GR) per motor revolution and meets N
    planets each turn; each planet turns n1/n2 times as fast and engages once per turn on each
    of its gears; the ring turns 1/GR relative to the carrier in both configurations (it is the
    output with the carrier held, and held while the carrier is the output) and meets N planets.
    """
    ratio = gear_ratio(n1, n2, n3, n4, ring_output)
    sun_relative = sun_speed_over_carrier(ratio, ring_output)
    planet_relative = sun_relative * np.asarray(n1, dtype=float) / n2
    ring_relative = 1.0 / ratio
    return np.stack([planets * sun_relative, planet_relative, planet_relative, planets * ring_relative], axis=-1)
