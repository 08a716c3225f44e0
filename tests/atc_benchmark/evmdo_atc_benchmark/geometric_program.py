"""The Kim (2001) geometric program: one function per equation, and its all-in-one solve.

minimise ``f = z1^2 + z2^2`` over ``z1..z14 > 0`` subject to ``g1..g6 <= 0`` and
``h1..h4 = 0``. The equalities define the responses ``z1, z2, z3, z6`` as analyses, which is
how the ATC elements use them. Every function accepts floats or numpy arrays.
"""

from __future__ import annotations

from functools import lru_cache
from importlib import resources

import numpy as np
import yaml


@lru_cache(maxsize=1)
def problem_data() -> dict:
    """The benchmark's data file: bounds, start, known optimum, elements and link map."""
    text = resources.files("evmdo_atc_benchmark").joinpath("data/geometric_program.yaml").read_text()
    return yaml.safe_load(text)


def response_z1(z3, z4, z5):
    """h1: ``z1^2 = z3^2 + z4^-2 + z5^2``."""
    return np.sqrt(z3**2 + z4**-2 + z5**2)


def response_z2(z5, z6, z7):
    """h2: ``z2^2 = z5^2 + z6^2 + z7^2``."""
    return np.sqrt(z5**2 + z6**2 + z7**2)


def response_z3(z8, z9, z10, z11):
    """h3: ``z3^2 = z8^2 + z9^-2 + z10^-2 + z11^2``."""
    return np.sqrt(z8**2 + z9**-2 + z10**-2 + z11**2)


def response_z6(z11, z12, z13, z14):
    """h4: ``z6^2 = z11^2 + z12^2 + z13^2 + z14^2``."""
    return np.sqrt(z11**2 + z12**2 + z13**2 + z14**2)


def objective(z1, z2):
    """f = z1^2 + z2^2."""
    return z1**2 + z2**2


def g1(z3, z4, z5):
    return (z3**-2 + z4**2) * z5**-2 - 1.0


def g2(z5, z6, z7):
    return (z5**2 + z6**-2) * z7**-2 - 1.0


def g3(z8, z9, z11):
    return (z8**2 + z9**2) * z11**-2 - 1.0


def g4(z8, z10, z11):
    return (z8**-2 + z10**2) * z11**-2 - 1.0


def g5(z11, z12, z13):
    return (z11**2 + z12**-2) * z13**-2 - 1.0


def g6(z11, z12, z14):
    return (z11**2 + z12**2) * z14**-2 - 1.0


def inequalities(z: np.ndarray) -> np.ndarray:
    """g1..g6 for the full vector ``z = (z1..z14)``."""
    z1, z2, z3, z4, z5, z6, z7, z8, z9, z10, z11, z12, z13, z14 = z
    return np.array([g1(z3, z4, z5), g2(z5, z6, z7), g3(z8, z9, z11), g4(z8, z10, z11),
                     g5(z11, z12, z13), g6(z11, z12, z14)])


def equalities(z: np.ndarray) -> np.ndarray:
    """h1..h4 for the full vector, written as ``z_i^2 - (sum of squares)``."""
    z1, z2, z3, z4, z5, z6, z7, z8, z9, z10, z11, z12, z13, z14 = z
    return np.array([z1**2 - response_z1(z3, z4, z5) ** 2, z2**2 - response_z2(z5, z6, z7) ** 2,
                     z3**2 - response_z3(z8, z9, z10, z11) ** 2, z6**2 - response_z6(z11, z12, z13, z14) ** 2])


def solve_all_in_one(start: np.ndarray | None = None) -> tuple[np.ndarray, float]:
    """Solve the undecomposed problem with SLSQP; return ``(z, f)``. The reference for ATC."""
    from scipy.optimize import minimize  # here, not at import: plugin discovery in every CLI process loads this module

    data = problem_data()
    bounds = data["variable_bounds"]
    z0 = np.full(14, data["start_value"]) if start is None else np.asarray(start, dtype=float)
    result = minimize(lambda z: objective(z[0], z[1]), z0, method="SLSQP",
                      bounds=[(bounds["lower"], bounds["upper"])] * 14,
                      constraints=[{"type": "ineq", "fun": lambda z: -inequalities(z)},
                                   {"type": "eq", "fun": equalities}],
                      options={"ftol": 1e-12, "maxiter": 500})
    if not result.success:
        raise RuntimeError(f"all-in-one SLSQP failed: {result.message}")
    return result.x, float(result.fun)
