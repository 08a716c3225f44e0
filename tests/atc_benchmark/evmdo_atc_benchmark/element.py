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

from abc import abstractmethod
from collections.abc import Callable, Mapping
from typing import Any, ClassVar

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from evmdo.contracts import Evaluation, SubsystemSpec
from evmdo.protocol import LocalProblem, Solution
from evmdo.subsystem import Subsystem
from evmdo.targets import target_inconsistency

from .spec import element_spec

Point = dict[str, float]


class ElementOptions(BaseModel):
    """``Targets.options`` understood by the benchmark elements."""

    model_config = ConfigDict(extra="forbid", frozen=True)
    target_tolerance: float = Field(1e-6, gt=0.0, description="Allowed |output - target| in relaxed-target mode.")
    constraint_margin: float = Field(1e-9, ge=0.0, description="SLSQP solves g <= -margin so reported g <= 0 holds.")
    ftol: float = Field(1e-12, gt=0.0, description="SLSQP's objective tolerance.")


class SlsqpElement(Subsystem):
    """Base of the three elements: subclasses give the analysis, constraints and local objective."""

    name: str
    default_iterations = 200
    #: False for an element with no objective of its own (it only matches its targets).
    has_objective: ClassVar[bool] = False

    def __init__(self) -> None:
        self._spec = element_spec(self.name, ElementOptions)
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

    def objective(self, outputs: Mapping[str, Any], options: Any = None) -> float:
        """The element's own objective f_j, from its outputs; 0 for an element that has none."""
        return 0.0

    def evaluate(self, design: Mapping, state: Mapping[str, float] | None = None, options: Any = None) -> Evaluation:
        z = self.check_design(design)
        outputs = {name: float(value) for name, value in self.analyse(z).items()}
        return Evaluation(design=z, outputs=outputs, constraints={k: float(g) for k, g in self.constraint_values(z).items()})

    def solve(self, problem: LocalProblem) -> Solution:
        """SLSQP on f_j + phi (priced targets), or least deviation then f_j within the tolerance."""
        start = problem.start_design
        x0 = np.array([start[name] for name in self._names])
        maxiter = problem.budget or self.default_iterations
        if problem.priced:
            x, evaluations = self._solve(lambda z: float(problem.objective(self.analyse(z))), x0, problem.options, maxiter)
        else:
            x, evaluations = self._solve_relaxed(problem, x0, maxiter)
        return Solution(design=self._point(x), evaluations=evaluations)

    def _point(self, x: np.ndarray) -> Point:
        clipped = np.clip(x, [b[0] for b in self._bounds], [b[1] for b in self._bounds])
        return dict(zip(self._names, clipped.tolist()))

    def _deviation(self, problem: LocalProblem, z: Point) -> np.ndarray:
        return np.array(list(target_inconsistency(self.spec, problem.targets, self.analyse(z)).values()))

    def _own_objective(self, z: Point) -> float:
        return self.objective(self.analyse(z))

    def _solve(self, objective: Callable[[Point], float], x0: np.ndarray, options: ElementOptions, maxiter: int,
               extra: Callable[[Point], np.ndarray] | None = None) -> tuple[np.ndarray, int]:
        """SLSQP on ``objective`` subject to g <= -margin (and ``extra(z) >= 0``) within the bounds."""
        from scipy.optimize import minimize  # on first solve: plugin discovery (every CLI process) stays light

        margin = options.constraint_margin
        constraints = [{"type": "ineq",
                        "fun": lambda x: -np.array(list(self.constraint_values(self._point(x)).values())) - margin}]
        if extra is not None:
            constraints.append({"type": "ineq", "fun": lambda x: extra(self._point(x))})
        result = minimize(lambda x: objective(self._point(x)), x0, method="SLSQP", bounds=self._bounds,
                          constraints=constraints, options={"ftol": options.ftol, "maxiter": maxiter})
        return result.x, int(result.nfev)

    def _solve_relaxed(self, problem: LocalProblem, x0: np.ndarray, maxiter: int):
        """Least-deviation design, then the local objective within the target tolerance."""
        options, sent = problem.options, bool(problem.targets.values)
        if not sent:
            x, evaluations = x0, 0
        else:
            x, evaluations = self._solve(lambda z: float(np.sum(self._deviation(problem, z) ** 2)), x0, options, maxiter)
        if not self.has_objective:
            return x, evaluations
        # solve within half the tolerance so the reported deviation is inside it
        inner = 0.5 * options.target_tolerance
        within = (lambda z: inner**2 - self._deviation(problem, z) ** 2) if sent else None
        if sent and np.max(np.abs(self._deviation(problem, self._point(x)))) > inner:
            return x, evaluations
        refined, more = self._solve(self._own_objective, x, options, maxiter, extra=within)
        if not self._meets(problem, refined):  # SLSQP may stop outside; keep the least-deviation design
            return x, evaluations + more
        return refined, evaluations + more

    def _meets(self, problem: LocalProblem, x: np.ndarray) -> bool:
        z = self._point(x)
        deviation = self._deviation(problem, z) if problem.targets.values else np.zeros(1)
        feasible = all(g <= 0.0 for g in self.constraint_values(z).values())
        return feasible and float(np.max(np.abs(deviation))) <= problem.options.target_tolerance
