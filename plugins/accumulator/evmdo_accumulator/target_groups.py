"""What the exhaustive solver needs of the space that the targets do not change, built once.

Every target is matched against one output (voltage, energy, charge power), and those outputs
depend on the cell and the cell counts in series and in parallel only: the 518 400 designs share
about 29 000 distinct triples. Grouped by them (:class:`TargetGroups`, once per space), a call
evaluates its target constraints once per group instead of once per design. Per options
(:class:`ScreenedSpace`) the designs that pass the target-free screen are kept in objective
order with their targeted outputs, and the groups in order of their least target-free
violation: the feasible optimum is then the first screened design that meets the targets, and
the least violation of an infeasible call is looked for only in the groups whose target-free
violation alone does not already exceed it.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

#: Option sets whose screened tables a space keeps (parameter studies pass many; keep memory bounded).
SCREENED_OPTION_SETS = 16


@dataclass(frozen=True)
class TargetGroups:
    """Designs grouped by the values of the targeted outputs (equal within a group, bit for bit).

    :ivar group_of: the group of every design.
    :ivar members: every design, grouped (in design order within a group); group ``k`` is
        ``members[start[k]:start[k + 1]]``.
    :ivar outputs: the targeted outputs' values, one per group.
    """

    group_of: np.ndarray
    members: np.ndarray
    start: np.ndarray
    outputs: dict[str, np.ndarray]

    @property
    def count(self) -> int:
        return len(self.start) - 1

    def group_members(self, group: int) -> np.ndarray:
        return self.members[self.start[group]:self.start[group + 1]]


def target_groups(outputs: dict[str, np.ndarray], names: Sequence[str]) -> TargetGroups:
    """Group the designs of ``outputs`` by the values of the outputs ``names``."""
    columns = [outputs[name] for name in names]
    size = len(next(iter(outputs.values())))
    members = np.lexsort(columns[::-1]) if columns else np.arange(size)  # stable: design order within a group
    changed = np.zeros(size, dtype=bool)
    changed[0] = True
    for column in columns:
        ordered = column[members]
        changed[1:] |= ordered[1:] != ordered[:-1]
    starts = np.flatnonzero(changed)
    group_of = np.empty(size, dtype=np.intp)
    group_of[members] = np.cumsum(changed) - 1
    first = members[starts]
    return TargetGroups(group_of, members, np.append(starts, size), {name: outputs[name][first] for name in names})


@dataclass(frozen=True)
class ScreenedSpace:
    """One option set's target-free view of the space.

    :ivar objective: the local objective of every design (no penalty: nothing is priced).
    :ivar screened: the designs meeting every target-free constraint, by (objective, index).
    :ivar screened_outputs: their targeted outputs.
    :ivar design_violation: every design's normalised target-free violation.
    :ivar by_least_violation: the groups by their least target-free violation (ascending).
    :ivar least_violation: that least violation, in that order.
    :ivar ordered_outputs: the groups' targeted outputs, in that order.
    """

    objective: np.ndarray
    screened: np.ndarray
    screened_outputs: dict[str, np.ndarray]
    design_violation: np.ndarray
    by_least_violation: np.ndarray
    least_violation: np.ndarray
    ordered_outputs: dict[str, np.ndarray]


def screened_space(groups: TargetGroups, objective: np.ndarray, design_ok: np.ndarray,
                   design_violation: np.ndarray) -> ScreenedSpace:
    """The tables of one option set (its screen and objective over the space)."""
    passing = np.flatnonzero(design_ok)
    screened = passing[np.argsort(objective[passing], kind="stable")]  # ties stay in design order
    least = np.minimum.reduceat(design_violation[groups.members], groups.start[:-1])
    order = np.argsort(least, kind="stable")
    return ScreenedSpace(objective, screened, {name: values[groups.group_of[screened]] for name, values in groups.outputs.items()},
                         design_violation, order, least[order], {name: values[order] for name, values in groups.outputs.items()})
