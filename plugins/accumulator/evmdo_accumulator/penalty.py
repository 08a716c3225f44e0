"""The augmented-Lagrangian target penalty, vectorised over designs.

With ``Targets.multipliers`` or ``Targets.weights`` (augmented-Lagrangian ATC), the targets to
be matched (``voltage_target_V``, ``energy_target_Wh``) leave the constraints and enter the
objective as ``phi = sum v c + (w c)^2``, ``c = target - output`` (Tosserams et al. 2006), the
core's convention. ``min_charge_power_W`` is a minimum, not a value to match: it stays a
constraint.
"""

from __future__ import annotations

import numpy as np
from evmdo.contracts import Targets

MATCHED_OUTPUT = {"voltage_target_V": "voltage_V", "energy_target_Wh": "energy_Wh"}


def uses_penalty(targets: Targets) -> bool:
    return bool(targets.multipliers or targets.weights)


def penalised_targets(targets: Targets) -> frozenset[str]:
    """The targets moved from the constraints into the penalty."""
    if not uses_penalty(targets):
        return frozenset()
    return frozenset(name for name in targets.values if name in MATCHED_OUTPUT)


def target_penalty(outputs: dict[str, np.ndarray], targets: Targets) -> np.ndarray | float:
    """phi(c) for every design in ``outputs``; 0 without multipliers and weights."""
    phi: np.ndarray | float = 0.0
    for name in penalised_targets(targets):
        c = targets.values[name] - outputs[MATCHED_OUTPUT[name]]
        phi = phi + targets.multipliers.get(name, 0.0) * c + (targets.weights.get(name, 0.0) * c) ** 2
    return phi
