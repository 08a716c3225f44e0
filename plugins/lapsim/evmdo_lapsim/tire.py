"""Simplified load-sensitive tire (thesis figure 3.7) and its friction ellipse."""

from __future__ import annotations

import numpy as np

from .parameters import TireParameters


def friction_coefficient(load_N: np.ndarray, mu_reference: float, sensitivity_1pN: float,
                         fz_reference_N: float) -> np.ndarray:
    """Peak friction at vertical load ``load_N``: linear load sensitivity about the reference load."""
    return mu_reference + sensitivity_1pN * (load_N - fz_reference_N)


def peak_longitudinal_force(tire: TireParameters, load_N: np.ndarray) -> np.ndarray:
    """Fx_max(Fz), N; zero for a wheel off the ground."""
    load_N = np.maximum(load_N, 0.0)
    mu = friction_coefficient(load_N, tire.mu_x_reference, tire.mu_x_load_sensitivity_1pN, tire.fz_reference_N)
    return np.maximum(mu, 0.0) * load_N


def peak_lateral_force(tire: TireParameters, load_N: np.ndarray) -> np.ndarray:
    """Fy_max(Fz), N; zero for a wheel off the ground."""
    load_N = np.maximum(load_N, 0.0)
    mu = friction_coefficient(load_N, tire.mu_y_reference, tire.mu_y_load_sensitivity_1pN, tire.fz_reference_N)
    return np.maximum(mu, 0.0) * load_N


def remaining_longitudinal_force(peak_longitudinal_N: np.ndarray, lateral_utilisation: np.ndarray) -> np.ndarray:
    """Longitudinal force left by the friction ellipse (Fx/Fx_max)^2 + (Fy/Fy_max)^2 <= 1."""
    spare = 1.0 - np.minimum(lateral_utilisation, 1.0) ** 2
    return peak_longitudinal_N * np.sqrt(spare)
