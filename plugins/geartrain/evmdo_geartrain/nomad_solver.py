"""The NOMAD local optimizer of problem 4.11, for parity with the thesis (MADS over all nine variables).

Categorical variables are integer-encoded (pitch index, output flag); every design and target
constraint goes to NOMAD as a progressive-barrier constraint, concentricity included, as in the
thesis, where a design whose gears do not mesh is simply infeasible.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping

import numpy as np

from evmdo.optimize import nomad_minimize

from .candidates import DIAMETRAL_PITCHES, TEETH_MAX, TEETH_MIN
from .model import analyse, design_arrays
from .options import GearTrainOptions

VARIABLES = ("dp1", "dp2", "n1", "n2", "n3", "n4", "fw1_in", "fw2_in", "ring_output")
LOWER = [0, 0, TEETH_MIN, TEETH_MIN, TEETH_MIN, TEETH_MIN, 0.0, 0.0, 0]
UPPER = [len(DIAMETRAL_PITCHES) - 1] * 2 + [TEETH_MAX] * 4 + [1.5, 1.5, 1]
INPUT_TYPES = ["I"] * 6 + ["R", "R", "I"]


def encode(design: Mapping) -> list[float]:
    """A design as NOMAD's point: pitch indices, tooth counts, face widths, output flag."""
    return [DIAMETRAL_PITCHES.index(int(design["dp1"])), DIAMETRAL_PITCHES.index(int(design["dp2"])),
            *(int(design[k]) for k in ("n1", "n2", "n3", "n4")), float(design["fw1_in"]), float(design["fw2_in"]),
            int(bool(design["ring_output"]))]


def decode(x: list[float]) -> dict:
    """NOMAD's point back to a design."""
    return {"dp1": DIAMETRAL_PITCHES[int(round(x[0]))], "dp2": DIAMETRAL_PITCHES[int(round(x[1]))],
            **{k: int(round(v)) for k, v in zip(("n1", "n2", "n3", "n4"), x[2:6])},
            "fw1_in": float(x[6]), "fw2_in": float(x[7]), "ring_output": bool(round(x[8]))}


def nomad_optimize(start: Mapping, options: GearTrainOptions, budget: int, seed: int,
                   target_terms: Callable[[float], tuple[float, dict[str, float]]]):
    """Run MADS from ``start``; ``target_terms(GR)`` gives the objective penalty and target constraints.

    Returns (design, evaluations, failures).
    """
    def blackbox(x: list[float]):
        design = decode(x)
        outputs, constraints = analyse(design_arrays(design), options)
        penalty, window = target_terms(float(outputs["gear_ratio"][0]))
        values = [float(np.asarray(v)[0]) for v in constraints.values()] + list(window.values())
        return float(outputs["mass_kg"][0]) + penalty, values

    _, probe = blackbox(encode(start))
    result = nomad_minimize(blackbox, encode(start), LOWER, UPPER, input_types=INPUT_TYPES,
                            n_constraints=len(probe), budget=budget, seed=seed)
    point = result.x_best or result.x_least_infeasible or encode(start)
    return decode(point), result.evaluations, result.failures
