"""Declarative targets: tolerances, relaxed target constraints and the augmented-Lagrangian penalty.

A :class:`~evmdo.contracts.TargetSpec` states the output a target is matched against, its
sense and its tolerance; these functions turn that into numbers. Every one works on scalar
outputs (one design) and on numpy arrays of outputs (a vectorised solver's many designs), so
a plugin's solver and the core's response use the same arithmetic.

With multipliers ``v`` or weights ``w`` (augmented-Lagrangian ATC, Tosserams et al. 2006,
eq. 8) a target leaves the constraints and enters the objective as
``phi(c) = v'c + ||w o c||^2``, ``c = target - output``.
"""

from __future__ import annotations

from collections.abc import Collection, Mapping, Sequence
from typing import Any

import numpy as np

from .contracts import SubsystemSpec, Targets, TargetSpec
from .errors import InputError

#: Outputs computed from data given to finite precision land within this of a limit they meet
#: exactly (e.g. a pack energy that equals the target plus its slack); such a constraint is 0.
ROUNDING_TOLERANCE = 1e-9


def _number(value: Any) -> Any:
    """A float for a scalar, a float array for a vector of designs."""
    if isinstance(value, float) or np.ndim(value) == 0:  # a float first: one design's output, without numpy's look
        return float(value)
    return np.asarray(value, dtype=float)


def _snap(g: Any) -> Any:
    if isinstance(g, float) or np.ndim(g) == 0:
        return 0.0 if abs(g) < ROUNDING_TOLERANCE else float(g)
    return np.where(np.abs(g) < ROUNDING_TOLERANCE, 0.0, g)


def target_tolerance(target: TargetSpec, options: Any, value: float = 0.0) -> float:
    """The target's tolerance at ``value``: its options field (or fixed tolerance) plus the relative part."""
    if target.tolerance_option is not None and options is None:
        raise InputError(f"target '{target.name}' takes its tolerance from option '{target.tolerance_option}', "
                         "but the subsystem's spec names no options model")
    absolute = target.tolerance if target.tolerance_option is None else float(getattr(options, target.tolerance_option))
    return absolute + target.relative_tolerance * abs(value) if target.relative_tolerance else absolute


def with_defaults(spec: SubsystemSpec, values: Mapping[str, float]) -> dict[str, float]:
    """The sent targets plus every target that has a default and was not sent."""
    completed = {t.name: t.default for t in spec.targets if t.default is not None and t.name not in values}
    return {**dict(values), **completed}


def relaxed_target_constraints(targets: Sequence[TargetSpec], values: Mapping[str, float], outputs: Mapping[str, Any],
                               options: Any = None, skip: Collection[str] = ()) -> dict[str, Any]:
    """The relaxed target constraints (g <= 0 met) of the targets in ``values``, in each target's unit.

    Targets in ``skip`` (those priced by the augmented Lagrangian) impose none.
    """
    g: dict[str, Any] = {}
    for target in targets:
        if target.name not in values or target.name in skip:
            continue
        if target.output is None:
            raise InputError(f"target '{target.name}' names no output to compare with", key="values", value=target.name)
        value, output = values[target.name], outputs[target.output]
        tolerance = target_tolerance(target, options, value)
        if target.sense in ("equal", "at_most"):
            g[target.constraint_name("above")] = _snap(output - (value + tolerance))
        if target.sense in ("equal", "at_least"):
            g[target.constraint_name("below")] = _snap((value - tolerance) - output)
    return g


def uses_augmented_lagrangian(targets: Targets) -> bool:
    """True when the targets carry multipliers or weights (augmented-Lagrangian ATC)."""
    return bool(targets.multipliers or targets.weights)


def priced_targets(targets: Targets) -> frozenset[str]:
    """The targets the augmented Lagrangian prices: those sent with a multiplier or a weight."""
    if not targets.multipliers and not targets.weights:  # the nested formulation: nothing priced
        return frozenset()
    return frozenset(set(targets.multipliers) | set(targets.weights))


def check_penalty_targets(spec: SubsystemSpec, targets: Targets, values: Mapping[str, float] | None = None) -> None:
    """Raise :class:`InputError` for a multiplier or weight without a target, or a negative weight.

    ``values`` are the target values to check against (``targets.values`` when None).
    """
    values = targets.values if values is None else values
    for group in ("multipliers", "weights"):
        sent = getattr(targets, group)
        unknown = set(sent) - set(values) if sent else ()
        if unknown:
            raise InputError(f"{spec.name}: {group} name targets that were not sent: {sorted(unknown)}",
                             key=group, value=sorted(unknown))
    for name, weight in targets.weights.items():
        if weight < 0.0:
            raise InputError(f"{spec.name}: penalty weight must be >= 0, got {weight}", key=f"weights.{name}", value=weight)
    outputs = {t.name: t.output for t in spec.targets}
    for name in values:
        if outputs.get(name) is None:
            raise InputError(f"{spec.name}: target '{name}' names no output to compare with", key="values", value=name)


def target_inconsistency(spec: SubsystemSpec, targets: Targets, outputs: Mapping[str, Any],
                         names: Collection[str] | None = None) -> dict[str, Any]:
    """``c = target - output`` for every target sent (or only ``names``), in each target's unit."""
    output_of = {t.name: t.output for t in spec.targets if t.output is not None}
    return {name: value - _number(outputs[output_of[name]]) for name, value in targets.values.items()
            if names is None or name in names}


def augmented_lagrangian_penalty(inconsistency: Mapping[str, Any], targets: Targets) -> Any:
    """``phi(c) = sum_k v_k c_k + (w_k c_k)^2``; a missing multiplier is 0, a missing weight 0."""
    penalty: Any = 0.0
    for name, c in inconsistency.items():
        weight = targets.weights.get(name, 0.0)
        penalty = penalty + targets.multipliers.get(name, 0.0) * c + (weight * c) ** 2
    return penalty
