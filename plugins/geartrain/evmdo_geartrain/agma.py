"""AGMA spur-gear stress factors and stresses (Norton, Machine Design, 5th ed., chapter 12).

Bending:  sigma_b = W_t P_d / (F J) * K_a K_m / K_v * K_s K_B K_I
Pitting:  sigma_c = C_p sqrt(W_t / (F I d) * C_a C_m / C_v * C_s C_f)

US customary units throughout this module (lbf, in, psi, ft/min) because AGMA tabulates its
constants in them. Functions broadcast over numpy arrays.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from .data import packaged_csv, packaged_json

FACTORS = "agma_factors.json"
J_TABLE = "geometry_factor_j_20deg_hpstc.csv"
LARGEST_TABULATED_TEETH = 135


def factors() -> dict:
    """The AGMA factor settings of agma_factors.json."""
    return packaged_json(FACTORS)


@lru_cache(maxsize=1)
def _bending_geometry_lookup() -> np.ndarray:
    """J[own teeth, mating teeth] for integer counts up to LARGEST_TABULATED_TEETH.

    The AGMA chart is interpolated bilinearly in 1/N (J is close to linear in it) and
    extrapolated the same way below 21 teeth; counts above 135 are clamped to 135 (on lookup,
    so the grid stops there).
    """
    from scipy.interpolate import RegularGridInterpolator  # here: 0.3-0.5 s that listing or parsing plugins does not need

    table = packaged_csv(J_TABLE)
    counts = np.unique(table["pinion_teeth"])
    grid = np.empty((counts.size, counts.size))
    for p, g, jp, jg in zip(table["pinion_teeth"], table["gear_teeth"], table["J_pinion"], table["J_gear"]):
        i, k = np.searchsorted(counts, p), np.searchsorted(counts, g)
        grid[i, k], grid[k, i] = jp, jg  # grid[own, mate]
    inverse = 1.0 / counts[::-1]
    interpolate = RegularGridInterpolator((inverse, inverse), grid[::-1, ::-1], bounds_error=False, fill_value=None)
    teeth = np.arange(LARGEST_TABULATED_TEETH + 1, dtype=float)
    teeth[:2] = 2.0  # rows 0 and 1 are never looked up; keep them finite
    own, mate = np.meshgrid(1.0 / teeth, 1.0 / teeth, indexing="ij")
    return interpolate(np.stack([own, mate], axis=-1))


def bending_geometry_factor(own_teeth, mating_teeth):
    """AGMA J of a 20 deg full-depth tooth loaded at the highest point of single-tooth contact."""
    lookup = _bending_geometry_lookup()
    own = np.minimum(np.asarray(own_teeth, dtype=np.int64), LARGEST_TABULATED_TEETH)
    mate = np.minimum(np.asarray(mating_teeth, dtype=np.int64), LARGEST_TABULATED_TEETH)
    return lookup[own, mate]


def pitting_geometry_factor(pinion_teeth, gear_teeth, diametral_pitch_per_in, internal: bool):
    """AGMA I = cos(phi) / ((1/rho_p +- 1/rho_g) d_p), Norton eq. 12.22 (upper sign external).

    rho_p = sqrt((r_p + a)^2 - (r_p cos phi)^2) - (pi/P) cos phi, rho_g = C sin phi -+ rho_p,
    with a the addendum and C the centre distance (r_g - r_p for an internal mesh).
    """
    settings = factors()
    phi = np.radians(settings["pressure_angle_deg"])
    pitch = np.asarray(diametral_pitch_per_in, dtype=float)
    pinion_radius_in = np.asarray(pinion_teeth, dtype=float) / (2.0 * pitch)
    gear_radius_in = np.asarray(gear_teeth, dtype=float) / (2.0 * pitch)
    addendum_in = settings["addendum_modules"] / pitch
    rho_pinion = np.sqrt((pinion_radius_in + addendum_in) ** 2 - (pinion_radius_in * np.cos(phi)) ** 2) \
        - np.pi / pitch * np.cos(phi)
    if internal:
        rho_gear = (gear_radius_in - pinion_radius_in) * np.sin(phi) + rho_pinion
        curvature = 1.0 / rho_pinion - 1.0 / rho_gear
    else:
        rho_gear = (gear_radius_in + pinion_radius_in) * np.sin(phi) - rho_pinion
        curvature = 1.0 / rho_pinion + 1.0 / rho_gear
    return np.cos(phi) / (curvature * 2.0 * pinion_radius_in)


def pitch_line_velocity_fpm(pitch_diameter_in, speed_rpm):
    """V_t = pi d n / 12, ft/min."""
    return np.pi * np.asarray(pitch_diameter_in, dtype=float) * np.abs(speed_rpm) / 12.0


def dynamic_factor(pitch_line_velocity_fpm_value, quality_index: float | None = None):
    """K_v = (A / (A + sqrt(V_t)))^B, B = (12 - Q_v)^(2/3)/4, A = 50 + 56 (1 - B) (Norton eq. 12.16-12.18)."""
    quality = factors()["quality_index"] if quality_index is None else quality_index
    exponent_b = (12.0 - quality) ** (2.0 / 3.0) / 4.0
    constant_a = 50.0 + 56.0 * (1.0 - exponent_b)
    return (constant_a / (constant_a + np.sqrt(pitch_line_velocity_fpm_value))) ** exponent_b


def load_distribution_factor(face_width_in, pinion_pitch_diameter_in):
    """K_m: AGMA 2001's empirical K_m = 1 + C_mc (C_pf C_pm + C_ma C_e), or a constant (see the data file).

    C_pf = F/(10 d) - 0.025 for F <= 1 in, F/(10 d) - 0.0375 + 0.0125 F above, with
    F/(10 d) not taken below 0.05; C_ma = A + B F + C F^2.
    """
    settings = factors()["load_distribution"]
    face = np.asarray(face_width_in, dtype=float)
    if settings["method"] == "constant":
        return np.full_like(face, settings["constant"])
    ratio = np.maximum(face / (10.0 * np.asarray(pinion_pitch_diameter_in, dtype=float)), 0.05)
    pinion_proportion = np.where(face <= 1.0, ratio - 0.025, ratio - 0.0375 + 0.0125 * face)
    a, b, c = settings["mesh_alignment_ABC"]
    mesh_alignment = a + b * face + c * face**2
    return 1.0 + settings["lead_correction_C_mc"] * (
        pinion_proportion * settings["pinion_proportion_modifier_C_pm"]
        + mesh_alignment * settings["mesh_alignment_correction_C_e"])


def lewis_form_factor(teeth):
    """Lewis Y for 20 deg full-depth teeth, interpolated in the tabulated counts."""
    table = factors()["lewis_form_factor_20deg"]
    return np.interp(np.asarray(teeth, dtype=float), table["teeth"], table["Y"])


def size_factor(face_width_in, lewis_y, diametral_pitch_per_in):
    """K_s = max(1, 1.192 (F sqrt(Y) / P)^0.0535) (AGMA via Shigley eq. (a), sec. 14-10)."""
    face = np.maximum(np.asarray(face_width_in, dtype=float), 1e-12)
    return np.maximum(1.0, 1.192 * (face * np.sqrt(lewis_y) / diametral_pitch_per_in) ** 0.0535)


def rim_thickness_factor(backup_ratio):
    """K_B = 1.6 ln(2.242 / m_B) for m_B < 1.2, else 1 (Norton eq. 12.19)."""
    ratio = np.asarray(backup_ratio, dtype=float)
    return np.where(ratio < 1.2, 1.6 * np.log(2.242 / np.minimum(ratio, 1.2)), 1.0)


def bending_stress_psi(tangential_load_lbf, diametral_pitch_per_in, face_width_in, geometry_j,
                       application, load_distribution, dynamic, size, rim, idler):
    """sigma_b = W_t P_d / (F J) * K_a K_m / K_v * K_s K_B K_I, psi."""
    return (tangential_load_lbf * diametral_pitch_per_in / (face_width_in * geometry_j)
            * application * load_distribution / dynamic * size * rim * idler)


def surface_stress_psi(tangential_load_lbf, face_width_in, geometry_i, pinion_pitch_diameter_in,
                       application, load_distribution, dynamic, size, finish):
    """sigma_c = C_p sqrt(W_t / (F I d) * C_a C_m / C_v * C_s C_f), psi."""
    elastic = factors()["elastic_coefficient_sqrt_psi"]
    return elastic * np.sqrt(tangential_load_lbf / (face_width_in * geometry_i * pinion_pitch_diameter_in)
                             * application * load_distribution / dynamic * size * finish)
