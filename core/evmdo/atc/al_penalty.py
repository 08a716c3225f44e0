"""The augmented-Lagrangian penalty a subsystem adds to its local objective.

A subsystem that receives :class:`~evmdo.contracts.Targets` with ``multipliers`` or
``weights`` minimises ``f_j(x) + phi(c)``, ``phi(c) = v'c + ||w o c||^2`` with
``c = target - output`` for every target it was sent (Tosserams et al. 2006, eq. 8).
These helpers keep that arithmetic identical in every plugin.
"""

from __future__ import annotations

from collections.abc import Mapping

from ..contracts import OutputValue, SubsystemSpec, Targets
from ..errors import InputError


def uses_augmented_lagrangian(targets: Targets) -> bool:
    """True when the targets carry multipliers or weights (augmented-Lagrangian ATC)."""
    return bool(targets.multipliers or targets.weights)


def check_penalty_targets(spec: SubsystemSpec, targets: Targets) -> None:
    """Raise :class:`InputError` for a multiplier or weight without a target, or a negative weight."""
    for group in ("multipliers", "weights"):
        unknown = set(getattr(targets, group)) - set(targets.values)
        if unknown:
            raise InputError(f"{spec.name}: {group} name targets that were not sent: {sorted(unknown)}",
                             key=group, value=sorted(unknown))
    for name, weight in targets.weights.items():
        if weight < 0.0:
            raise InputError(f"{spec.name}: penalty weight must be >= 0, got {weight}", key=f"weights.{name}", value=weight)
    outputs = {t.name: t.output for t in spec.targets}
    for name in targets.values:
        if outputs.get(name) is None:
            raise InputError(f"{spec.name}: target '{name}' names no output to compare with", key="values", value=name)


def target_inconsistency(spec: SubsystemSpec, targets: Targets, outputs: Mapping[str, OutputValue]) -> dict[str, float]:
    """``c = target - output`` for every target sent, in each target's unit."""
    output_of = {t.name: t.output for t in spec.targets}
    return {name: value - float(outputs[output_of[name]]) for name, value in targets.values.items()}


def augmented_lagrangian_penalty(inconsistency: Mapping[str, float], targets: Targets) -> float:
    """``phi(c) = sum_k v_k c_k + (w_k c_k)^2``; a missing multiplier is 0, a missing weight 0."""
    penalty = 0.0
    for name, c in inconsistency.items():
        weight = targets.weights.get(name, 0.0)
        penalty += targets.multipliers.get(name, 0.0) * c + (weight * c) ** 2
    return penalty
