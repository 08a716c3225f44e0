"""A system evaluation as its run's row, encoded where it was evaluated (issue 13, the study loop's cost).

A worker process used to send each :class:`~evmdo.atc.SystemEvaluation` back whole: its pydantic
targets, responses and competition result, pickled in the worker, unpickled in the main process
(about 0.10 ms) and then dumped to the row's JSON columns there (about 0.08 ms). On two cores the
main process shares them with the workers, so that was time taken from the evaluations. A worker
now evaluates through :class:`EncodingEvaluator`, which answers with an :class:`EncodedEvaluation`:
the row's columns as JSON text, which pickle as plain strings, and the numbers the search and the
journal read. The evaluation itself travels along only when it may be the run's best (the worker's
best so far): the study's final best is that evaluation, not the point evaluated once more.

The run's best (feasible, least objective, the earliest of equals) is always one of them: its
worker's earlier evaluations reached the main process before it and were all worse.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from typing import Any

from pydantic_core import to_json

from ..atc import SystemEvaluation


def row_json(value: Any) -> str:
    """``value`` (dicts, lists, numbers, strings: a model's ``model_dump``) as the JSON text of a row's column.

    pydantic-core's encoder, not ``json.dumps``: the same value read back (``json.loads``),
    infinities and NaN included, at a sixth to an eighth of the encoding cost (0.012 against
    0.072 ms for a study's responses); the text is compact and not ASCII-escaped.
    """
    return to_json(value, inf_nan_mode="constants").decode()


@dataclass(frozen=True, slots=True)
class EncodedEvaluation:
    """One evaluation as its row's columns, with the attributes of a :class:`SystemEvaluation` the loop reads."""

    x: dict[str, Any]
    x_json: str
    targets_json: str
    responses_json: str
    events_json: str | None
    objective: float
    constraints: dict[str, float]
    wall_time_s: float
    error: str | None
    input_error: bool
    objectives: list[float] | None
    evaluation: SystemEvaluation | None = None
    """The evaluation itself, when it may be the run's best (or it was made in this process)."""

    @property
    def feasible(self) -> bool:
        return self.error is None and all(c <= 0.0 for c in self.constraints.values())


def encode(evaluation: SystemEvaluation | EncodedEvaluation, keep: bool = True) -> EncodedEvaluation:
    """``evaluation``'s row columns (an encoded one as it is); ``keep`` carries the evaluation itself along."""
    if isinstance(evaluation, EncodedEvaluation):
        return evaluation
    details = evaluation.details
    return EncodedEvaluation(
        x=evaluation.x, x_json=json.dumps(evaluation.x, default=str),
        targets_json=row_json({k: t.model_dump(mode="json") for k, t in evaluation.targets.items()}),
        responses_json=row_json({k: r.model_dump(mode="json") for k, r in evaluation.responses.items()}),
        events_json=row_json(details.model_dump(exclude={"traces", "energy_per_lap_Wh"})) if details is not None else None,
        objective=evaluation.objective, constraints=evaluation.constraints, wall_time_s=evaluation.wall_time_s,
        error=evaluation.error, input_error=evaluation.input_error, objectives=evaluation.objectives,
        evaluation=evaluation if keep else None)


class EncodingEvaluator:
    """``function`` (a coordinator's ``evaluate``) answering :class:`EncodedEvaluation`, for a worker process.

    It carries the evaluation itself along when it is feasible and no worse than every feasible one
    this process answered before (see the module); its state is the worker's own (a forked copy)."""

    def __init__(self, function):
        self.function = function
        self.best = math.inf

    def __call__(self, x) -> EncodedEvaluation:
        evaluation = self.function(x)
        keep = evaluation.feasible and evaluation.objective <= self.best
        if keep:
            self.best = evaluation.objective
        return encode(evaluation, keep)
