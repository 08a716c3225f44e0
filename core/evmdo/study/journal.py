"""A run's journal for the system search: replay what is recorded, record each evaluation as it finishes.

The coordinator's search (:func:`evmdo.atc.system_search.search`) asks the journal about every
point of a block before it evaluates the new ones. The journal answers recorded points from
the run, the probed start point from memory, and a point that was in flight when two runs
died as failed; it marks the others in flight (the block in one write) and evaluates them through the executor,
recording each as soon as it finishes, so a kill or Ctrl-C in the middle of a block loses
only what was still running.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from ..atc import SystemEvaluation
from .parallel import Failure
from .recorder import POISON_RUNS, Recorder, point_key


def failed_evaluation(coordinator, point: Sequence[float], reason: str) -> SystemEvaluation:
    return SystemEvaluation.failed({**coordinator.constants, **coordinator.decode(list(point))}, reason)


class RunJournal:
    """Replays, probes, in-flight marks and immediate recording for one run."""

    def __init__(self, coordinator, executor, recorder: Recorder, probes: dict[str, SystemEvaluation], progress):
        self.coordinator, self.executor, self.recorder = coordinator, executor, recorder
        self.probes = probes
        self.bar, self.task = progress
        self.replayed = 0
        self.best_score = -math.inf
        self._recorded = recorder.recorded()
        self._inflight = recorder.inflight()  # what earlier runs had in flight; this run marks a block at once
        self._pending: list[list[float]] = []  # the block's new points, in the order the search will evaluate them

    def _finish(self, point: Sequence[float], evaluation: SystemEvaluation) -> None:
        key = point_key(list(point))
        self.recorder.record(list(point), evaluation, self.coordinator.constraint_names)
        result = self.coordinator.blackbox_result(evaluation)
        self._recorded[key] = (None, [], "") if result is None else (result[0], result[1], None)
        if result is not None and all(c <= 0 for c in result[1]) and isinstance(result[0], float):
            self.best_score = max(self.best_score, -result[0])
        self.bar.update(self.task, advance=1, best=f"{self.best_score:.2f}" if self.best_score > -math.inf else "-")

    def lookup(self, point: Sequence[float]):
        key = point_key(list(point))
        if key in self._recorded:
            self.replayed += 1
            self.bar.update(self.task, advance=1)
            objective, constraints, error = self._recorded[key]
            return True, (None if error is not None else (objective, constraints))
        if key in self.probes:  # the start point, evaluated before the run existed
            evaluation = self.probes.pop(key)
            self._finish(point, evaluation)
            return True, self.coordinator.blackbox_result(evaluation)
        runs = self._inflight.get(key, 0)
        if runs >= POISON_RUNS:  # it was being evaluated each time a run died: never again
            self._finish(point, failed_evaluation(self.coordinator, point, f"in flight when {runs} runs died; not retried"))
            return True, None
        self._pending.append(list(point))
        return False, None

    def evaluate(self, xs: list[dict]) -> list[SystemEvaluation]:
        """The search's ``evaluate_batch``: the pending points, isolated, each recorded as it finishes."""
        points, self._pending = self._pending[:len(xs)], self._pending[len(xs):]
        if len(points) != len(xs):
            raise RuntimeError(f"the search evaluates {len(xs)} points but asked about {len(points)} new ones")
        self.recorder.start(points)  # in flight, in one write, before any of them runs
        results: list = [None] * len(xs)

        def on_done(index: int, outcome) -> None:
            if isinstance(outcome, Failure):
                outcome = failed_evaluation(self.coordinator, points[index], outcome.reason)
            self._finish(points[index], outcome)
            results[index] = outcome
        self.executor.map(xs, on_done)
        return results

    def record(self, point: Sequence[float], evaluation: SystemEvaluation) -> None:
        """Already recorded by :meth:`evaluate` as it finished."""
