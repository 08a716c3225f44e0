"""A benchmark element: a :class:`Subsystem` whose local problem SciPy's SLSQP solves.

Two ways to answer :class:`Targets`, as the Targets contract describes:

* with ``multipliers``/``weights`` (augmented-Lagrangian ATC): minimise
  ``f_j(x) + phi(target - output)`` subject to the element's own constraints;
* without them (nested ATC, and the contract kit): targets are relaxed equality
  constraints ``|output - target| <= target_tolerance``; first the least-deviation design
  is found, then, where the element has an objective, ``f_j`` is minimised within the tolerance.

SLSQP is deterministic, so ``Targets.seed`` cannot change the answer.
"""

from __future__ import annotations

import time
from abc import abstractmethod
from collections.abc import Callable, Mapping

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError
from scipy.optimize import minimize

from evmdo.atc.al_penalty import (augmented_lagrangian_penalty, check_penalty_targets, target_inconsistency,
                                  uses_augmented_lagrangian)
from evmdo.contracts import Evaluation, Response, SubsystemSpec, Targets
from evmdo.errors import InputError
from evmdo.subsystem import Subsystem

from .spec import element_spec

Point = dict[str, float]


class ElementOptions(BaseModel):
    """``Targets.options`` understood by the benchmark elements."""

    model_config = ConfigDict(extra="forbid")
    target_tolerance: float = Field(1e-6, gt=0.0, description="Allowed |output - target| in relaxed-target mode.")
    constraint_margin: float = Field(1e-9, ge=0.0, description="SLSQP solves g <= -margin so reported g <= 0 holds.")
    ftol: float = Field(1e-12, gt=0.0, description="SLSQP's objective tolerance.")


class SlsqpElement(Subsystem):
    """Base of the three elements: subclasses give the analysis, constraints and local objective."""

    name: str
    default_iterations = 200

    def __init__(self) -> None:
        self._spec = element_spec(self.name)
        self._names = [v.name for v in self._spec.design_variables]
        self._bounds = [(v.lower, v.upper) for v in self._spec.design_variables]

    @property
    def spec(self) -> SubsystemSpec:
        return self._spec

    @abstractmethod
    def analyse(self, z: Point) -> Point:
        """The element's outputs (its responses and its copies of linked variables)."""

    @abstractmethod
    def constraint_values(self, z: Point) -> Point:
        """The element's inequality constraints, g <= 0."""

    def local_objective(self, z: Point) -> float | None:
        """The element's own objective f_j; None for an element that has none."""
        return None

    def evaluate(self, design: Mapping, state: Mapping[str, float] | None = None) -> Evaluation:
        z = self.check_design(design)
        outputs = {name: float(value) for name, value in self.analyse(z).items()}
        return Evaluation(design=z, outputs=outputs, constraints={k: float(g) for k, g in self.constraint_values(z).items()})

    def optimize(self, targets: Targets) -> Response:
        started = time.perf_counter()
        options = self._options(targets)
        try:
            self.spec.validate_targets(targets.values)
        except ValueError as error:
            raise InputError(str(error), key="values") from None
        penalised = uses_augmented_lagrangian(targets)
        if penalised:
            check_penalty_targets(self.spec, targets)
        if targets.fixed_design is not None:
            evaluation = self.evaluate(targets.fixed_design)
            return self._respond(evaluation, targets, options, penalised, 1, started, "evaluated")
        start = self.check_design(targets.start_design or self.spec.baseline_design)
        x0 = np.array([start[name] for name in self._names])
        maxiter = targets.budget or self.default_iterations
        if penalised:
            x, evaluations = self._solve(self._penalised_objective(targets), x0, options, maxiter)
        else:
            x, evaluations = self._solve_relaxed(targets, x0, options, maxiter)
        evaluation = self.evaluate(self._point(x))
        return self._respond(evaluation, targets, options, penalised, evaluations, started, "optimized")

    def _options(self, targets: Targets) -> ElementOptions:
        if targets.solver not in (None, "slsqp"):
            raise InputError(f"{self.name}: unknown solver '{targets.solver}' (offered: slsqp)", key="solver",
                             value=targets.solver)
        try:
            return ElementOptions.model_validate(targets.options)
        except ValidationError as error:
            first = error.errors()[0]
            key = ".".join(str(part) for part in first["loc"])
            raise InputError(f"{self.name}: {first['msg']}", key=f"options.{key}", value=first.get("input")) from None

    def _point(self, x: np.ndarray) -> Point:
        clipped = np.clip(x, [b[0] for b in self._bounds], [b[1] for b in self._bounds])
        return dict(zip(self._names, clipped.tolist()))

    def _penalised_objective(self, targets: Targets) -> Callable[[Point], float]:
        def penalised(z: Point) -> float:
            c = target_inconsistency(self.spec, targets, self.analyse(z))
            return (self.local_objective(z) or 0.0) + augmented_lagrangian_penalty(c, targets)
        return penalised

    def _deviation(self, targets: Targets, z: Point) -> np.ndarray:
        return np.array(list(target_inconsistency(self.spec, targets, self.analyse(z)).values()))

    def _solve(self, objective: Callable[[Point], float], x0: np.ndarray, options: ElementOptions, maxiter: int,
               extra: Callable[[Point], np.ndarray] | None = None) -> tuple[np.ndarray, int]:
        """SLSQP on ``objective`` subject to g <= -margin (and ``extra(z) >= 0``) within the bounds."""
        margin = options.constraint_margin
        constraints = [{"type": "ineq",
                        "fun": lambda x: -np.array(list(self.constraint_values(self._point(x)).values())) - margin}]
        if extra is not None:
            constraints.append({"type": "ineq", "fun": lambda x: extra(self._point(x))})
        result = minimize(lambda x: objective(self._point(x)), x0, method="SLSQP", bounds=self._bounds,
                          constraints=constraints, options={"ftol": options.ftol, "maxiter": maxiter})
        return result.x, int(result.nfev)

    def _solve_relaxed(self, targets: Targets, x0: np.ndarray, options: ElementOptions, maxiter: int):
        """Least-deviation design, then the local objective within the target tolerance."""
        if not targets.values:
            x, evaluations = x0, 0
        else:
            x, evaluations = self._solve(lambda z: float(np.sum(self._deviation(targets, z) ** 2)), x0, options, maxiter)
        if self.local_objective(self._point(x)) is None:
            return x, evaluations
        # solve within half the tolerance so the reported deviation is inside it
        inner = 0.5 * options.target_tolerance
        within = (lambda z: inner**2 - self._deviation(targets, z) ** 2) if targets.values else None
        if targets.values and np.max(np.abs(self._deviation(targets, self._point(x)))) > inner:
            return x, evaluations
        refined, more = self._solve(lambda z: self.local_objective(z), x, options, maxiter, extra=within)
        if not self._meets(targets, refined, options):  # SLSQP may stop outside; keep the least-deviation design
            return x, evaluations + more
        return refined, evaluations + more

    def _meets(self, targets: Targets, x: np.ndarray, options: ElementOptions) -> bool:
        z = self._point(x)
        deviation = self._deviation(targets, z) if targets.values else np.zeros(1)
        feasible = all(g <= 0.0 for g in self.constraint_values(z).values())
        return feasible and float(np.max(np.abs(deviation))) <= options.target_tolerance

    def _respond(self, evaluation: Evaluation, targets: Targets, options: ElementOptions, penalised: bool,
                 evaluations: int, started: float, status: str) -> Response:
        target_constraints = None
        if not penalised:
            c = target_inconsistency(self.spec, targets, evaluation.outputs)
            target_constraints = {f"target_{name}": abs(value) - options.target_tolerance for name, value in c.items()}
        return self.respond(evaluation, targets, target_constraints=target_constraints,
                            objective=self.local_objective(evaluation.design), evaluations=evaluations,
                            started=started, solver="slsqp", status=status)
