"""The local-optimisation protocol the core runs for every subsystem.

``Subsystem.optimize(targets)`` lands here. The core parses the options with the spec's
options model, validates the targets (known, finite, inside their declared range, defaults
filled in) and the solver, honours ``fixed_design``, and hands the plugin's solver a
:class:`LocalProblem`: the plugin's objective plus the augmented-Lagrangian penalty of the
priced targets, and the relaxed constraints of the others, built from each
:class:`~evmdo.contracts.TargetSpec`. It then answers with one :class:`Response`, timed, and
keeps it in the subsystem's bounded response cache, so that repeated targets cost a look-up.
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Generic, TypeVar, cast

from pydantic import BaseModel

from .cache import BoundedCache, typed_items_key
from .contracts import DesignValue, Evaluation, Response, Targets
from .errors import InputError
from .io import parse_model
from .targets import (
    augmented_lagrangian_penalty,
    check_penalty_targets,
    priced_targets,
    relaxed_target_constraints,
    target_inconsistency,
    target_tolerance,
    with_defaults,
)

if TYPE_CHECKING:
    from .subsystem import Subsystem

Options = TypeVar("Options")
"""The options model of a subsystem (its spec's ``options_model``), or None when it has none."""


@dataclass(frozen=True)
class Assessment:
    """One design as the local problem sees it: its evaluation, objective (penalty included) and constraints."""

    evaluation: Evaluation
    objective: float
    constraints: dict[str, float]

    @property
    def violation(self) -> float:
        return float(sum(max(0.0, g) for g in self.constraints.values()))


@dataclass
class Solution:
    """What a plugin's solver returns: the chosen design and the model evaluations it cost.

    ``evaluation`` may carry the chosen design's evaluation (with the problem's options) when
    the solver has it; otherwise the core evaluates the design once more.
    """

    design: Mapping[str, DesignValue]
    evaluations: int
    evaluation: Evaluation | None = None
    details: dict[str, Any] = field(default_factory=dict)


def parse_options(subsystem: Subsystem, raw: Mapping[str, Any] | BaseModel | None) -> Any:
    """``Targets.options`` validated by the spec's options model (its defaults for None).

    A frozen options model is parsed once per distinct options and subsystem (a bounded cache):
    a study sends the same options with every evaluation, and the model cannot be changed.
    """
    spec = subsystem.spec
    model = spec.options_model
    if isinstance(raw, BaseModel):
        return raw
    if raw is not None and not isinstance(raw, Mapping):
        raise InputError("options must be a mapping of option names to values", key="options", value=raw)
    if model is None:
        if raw:
            raise InputError(f"{spec.name} takes no options", key="options", value=dict(raw))
        return None
    options = dict(raw or {})
    if not model.model_config.get("frozen"):  # a mutable options model: every call gets its own
        return parse_model(model, options, spec.name, "options")
    key = (model, typed_items_key(options.items()))  # as given: a reordered mapping is a miss, not a wrong hit
    cache = subsystem.__dict__.get("_evmdo_options")
    if cache is None:
        cache = subsystem.__dict__["_evmdo_options"] = BoundedCache(OPTIONS_CACHE_SIZE)
    try:
        parsed = cache.get(key)
    except TypeError:  # a nested (unhashable) value: validated every call
        return parse_model(model, options, spec.name, "options")
    if parsed is None:
        parsed = parse_model(model, options, spec.name, "options")
        cache.put(key, parsed)
    return parsed


#: Parsed options kept per subsystem: a study sends the same few option sets with every evaluation.
OPTIONS_CACHE_SIZE = 64


class LocalProblem(Generic[Options]):
    """One call's local problem, as the core hands it to a plugin's solver.

    :ivar values: the validated target values, defaults included.
    :ivar priced: targets priced by the augmented Lagrangian (sent with a multiplier or weight).
    :ivar options: the parsed options model (None when the spec names none); a solver annotates
        ``problem: LocalProblem[MyOptions]``.
    """

    def __init__(self, subsystem: Subsystem, targets: Targets):
        self.subsystem, self.spec, self.targets = subsystem, subsystem.spec, targets
        self.options = cast(Options, parse_options(subsystem, targets.options))
        try:
            sent = self.spec.validate_targets(dict(targets.values))
        except ValueError as error:
            raise InputError(str(error), key="values") from None
        self.values = with_defaults(self.spec, sent)
        self.solver = targets.solver or self.spec.solvers[0]
        if self.solver not in self.spec.solvers:
            raise InputError(f"{self.spec.name}: unknown solver; choose one of {self.spec.solvers}", key="solver",
                             value=targets.solver)
        check_penalty_targets(self.spec, targets, sent)
        self.priced = priced_targets(targets)
        self.budget, self.seed = targets.budget, targets.seed

    @property
    def start_design(self) -> dict[str, DesignValue]:
        """The validated start design: ``Targets.start_design``, else the spec's baseline."""
        return self.subsystem.check_design(self.targets.start_design or self.spec.baseline_design)

    def window(self, name: str) -> tuple[float, float] | None:
        """(value, tolerance) of target ``name`` when it is a relaxed constraint in this call, else None."""
        if name not in self.values or name in self.priced:
            return None
        target = next(t for t in self.spec.targets if t.name == name)
        return self.values[name], target_tolerance(target, self.options, self.values[name])

    def target_constraints(self, outputs: Mapping[str, Any]) -> dict[str, Any]:
        """Relaxed constraints (g <= 0) of the targets not priced, for one design or arrays of designs."""
        return relaxed_target_constraints(self.spec.targets, self.values, outputs, self.options, skip=self.priced)

    def penalty(self, outputs: Mapping[str, Any]) -> Any:
        """The augmented-Lagrangian penalty of the priced targets (0 without multipliers and weights)."""
        if not self.priced:
            return 0.0
        return augmented_lagrangian_penalty(target_inconsistency(self.spec, self.targets, outputs, self.priced),
                                            self.targets)

    def objective(self, outputs: Mapping[str, Any]) -> Any:
        """The plugin's local objective plus the penalty: what the solver minimises."""
        return self.subsystem.objective(outputs, self.options) + self.penalty(outputs)

    def evaluate(self, design: Mapping[str, DesignValue], state: Mapping[str, float] | None = None) -> Evaluation:
        """The subsystem's evaluation of ``design`` with this call's options."""
        if self.options is None:
            return self.subsystem.evaluate(design, state)
        return self.subsystem.evaluate(design, state, options=self.options)

    def evaluate_checked(self, design: dict[str, DesignValue]) -> Evaluation:
        """:meth:`evaluate` of a design ``subsystem.check_design`` returned (not checked again)."""
        return self.subsystem.evaluate_checked(design, None, self.options)

    def assess(self, design: Mapping[str, DesignValue]) -> Assessment:
        """Evaluate ``design``: objective (penalty included) and every constraint, the design's then the targets'."""
        evaluation = self.evaluate(design)
        constraints = {**evaluation.constraints, **self.target_constraints(evaluation.outputs)}
        return Assessment(evaluation, float(self.objective(evaluation.outputs)),
                          {name: float(g) for name, g in constraints.items()})


def _cache(subsystem: Subsystem) -> BoundedCache[Response]:
    cache = subsystem.__dict__.get("_evmdo_responses")
    if cache is None:
        cache = subsystem.__dict__["_evmdo_responses"] = BoundedCache(subsystem.response_cache_size)
    return cache


def run_protocol(subsystem: Subsystem, targets: Targets) -> Response:
    """Answer ``targets`` with the plugin's solver (or evaluate ``targets.fixed_design``), cached."""
    started = time.perf_counter()
    key = targets.model_dump_json()
    cache = _cache(subsystem)
    cached = cache.get(key)
    if cached is not None:
        return cached.model_copy(update={"status": "cached", "wall_time_s": time.perf_counter() - started})
    problem: LocalProblem[Any] = LocalProblem(subsystem, targets)
    if targets.fixed_design is not None:  # checked here once: the evaluation does not check it again
        evaluation, evaluations, status = problem.evaluate_checked(subsystem.check_design(targets.fixed_design)), 1, "evaluated"
    else:
        solution = subsystem.solve(problem)
        evaluation = solution.evaluation or problem.evaluate_checked(subsystem.check_design(solution.design))
        evaluations, status = solution.evaluations, "optimized"
    penalty = float(problem.penalty(evaluation.outputs))
    response = subsystem.respond(
        evaluation, targets, target_constraints={k: float(g) for k, g in problem.target_constraints(evaluation.outputs).items()},
        objective=float(problem.objective(evaluation.outputs)), penalty=penalty, evaluations=evaluations,
        started=started, solver=problem.solver, status=status)
    cache.put(key, response)
    return response
