"""The certified solver: problem 4.6 over every one of the ~half-million designs at once.

The space is tabulated once (:mod:`.design_space`); the answer is the global optimum: the
feasible design of highest energy density (ties go to the first in variable order), or, when
no design is feasible, the design of least normalised violation (ties to the highest energy
density). :func:`solve_exhaustive` finds it through the target-free tables of
:mod:`.target_groups` (a call costs about one comparison per group of designs with the same
targeted outputs); :func:`solve_exhaustive_reference` compares every design, and is what it
is tested against, and what a call whose targets are priced by the augmented Lagrangian uses.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from evmdo.protocol import LocalProblem

from .design_space import DesignSpace
from .problem import AccumulatorOptions, constraint_scales
from .target_groups import SCREENED_OPTION_SETS, ScreenedSpace, TargetGroups, screened_space, target_groups

#: Relative width of a violation tie (the least violation and those within it are equally good).
TIE_TOLERANCE = 1e-12
#: Groups whose target constraints an infeasible call evaluates at a time (in order of target-free violation).
GROUP_CHUNK = 1024


@dataclass(frozen=True)
class SolverResult:
    """Index of the chosen design in the space, its local objective, and the cost."""

    index: int
    objective: float
    evaluations: int
    feasible_count: int | None = None
    failures: tuple[str, ...] = ()


def solve_exhaustive(space: DesignSpace, problem: LocalProblem[AccumulatorOptions]) -> SolverResult:
    """The global optimum of problem 4.6 for the problem's targets, certified by enumeration."""
    if problem.priced:  # the penalty makes the objective depend on the targets: compare every design
        return solve_exhaustive_reference(space, problem)
    groups, tables = _tables(space, problem)
    feasible = np.ones(len(tables.screened), dtype=bool)
    for values in problem.target_constraints(tables.screened_outputs).values():
        feasible &= values <= 0.0
    count = int(np.count_nonzero(feasible))
    if count:
        index = int(tables.screened[np.argmax(feasible)])
        return SolverResult(index, float(tables.objective[index]), space.size, count)
    scales = constraint_scales(problem.values, problem.options)
    least, parts = np.inf, []
    # groups in order of their least target-free violation: once that alone exceeds the tie threshold of
    # the least total violation found so far, no later group can reach or tie the least
    for start in range(0, groups.count, GROUP_CHUNK):
        if tables.least_violation[start] > least + TIE_TOLERANCE * max(least, 1.0):
            break
        g = problem.target_constraints({name: values[start:start + GROUP_CHUNK] for name, values in tables.ordered_outputs.items()})
        # the reference's sum, term by term: equal outputs give equal terms
        target_violation = sum(np.maximum(values, 0.0) / scales[name] for name, values in g.items()) if g \
            else np.zeros(len(tables.least_violation[start:start + GROUP_CHUNK]))
        total = tables.least_violation[start:start + GROUP_CHUNK] + target_violation
        least = min(least, total.min())  # = the least over the designs: rounding dv + t is monotone in dv
        parts.append((start, total, target_violation))
    threshold = least + TIE_TOLERANCE * max(least, 1.0)
    tied = []
    for start, total, target_violation in parts:
        for position in np.flatnonzero(total <= threshold).tolist():
            members = groups.group_members(int(tables.by_least_violation[start + position]))
            tied.append(members[tables.design_violation[members] + target_violation[position] <= threshold])
    candidates = np.sort(np.concatenate(tied))  # design order: the first of equal objectives wins, as argmin
    index = int(candidates[np.argmin(tables.objective[candidates])])
    return SolverResult(index, float(tables.objective[index]), space.size, 0)


def solve_exhaustive_reference(space: DesignSpace, problem: LocalProblem[AccumulatorOptions]) -> SolverResult:
    """The same optimum from every design's constraints and objective (the definition, vectorised)."""
    design_ok, design_violation = space.design_screen(problem.options)
    g = problem.target_constraints(space.outputs)
    feasible = design_ok.copy()
    for values in g.values():
        feasible &= values <= 0.0
    objective = problem.objective(space.outputs)
    count = int(np.count_nonzero(feasible))
    if count:
        index = int(np.argmin(np.where(feasible, objective, np.inf)))
        return SolverResult(index, float(objective[index]), space.size, count)
    scales = constraint_scales(problem.values, problem.options)
    violation = design_violation + sum(np.maximum(values, 0.0) / scales[name] for name, values in g.items())
    least = violation.min()
    tied = violation <= least + TIE_TOLERANCE * max(least, 1.0)
    index = int(np.argmin(np.where(tied, objective, np.inf)))
    return SolverResult(index, float(objective[index]), space.size, 0)


def _tables(space: DesignSpace, problem: LocalProblem[AccumulatorOptions]) -> tuple[TargetGroups, ScreenedSpace]:
    """The space's groups by the spec's targeted outputs and the options' screened tables, kept on the space."""
    names = tuple(sorted({t.output for t in problem.spec.targets if t.output is not None}))
    kept = space.exhaustive_tables
    if names not in kept:
        kept[names] = (target_groups(space.outputs, names), {})
    groups, screened = kept[names]
    key = (problem.options, type(problem.subsystem).objective)
    if key not in screened:
        if len(screened) >= SCREENED_OPTION_SETS:
            screened.clear()
        design_ok, design_violation = space.design_screen(problem.options)
        objective = np.asarray(problem.objective(space.outputs), dtype=float)  # unpriced: target-free
        screened[key] = screened_space(groups, objective, design_ok, design_violation)
    return groups, screened[key]
