"""A run's journal for the system search: replay what is recorded, record each evaluation as it finishes.

The coordinator's search (:func:`evmdo.atc.system_search.search`) asks the journal about every
point of a block before it evaluates the new ones. The journal answers recorded points from
the run, the probed start point from memory, and a point that was in flight when two runs
died as failed; it marks the others in flight (the block in one write) and evaluates them through the executor,
recording each as soon as it finishes, so a kill or Ctrl-C in the middle of a block loses
only what was still running. With worker processes the mark is written just after the block is
sent to them, while they start evaluating, not before: a model that crashes costs its worker, not
this process, and no result is recorded before the mark.

With worker processes, a block's evaluations are written once the block is answered, while
NOMAD searches for the next one (:func:`evmdo.optimize.nomad.while_nomad_searches`,
:meth:`RunJournal.flush`): on two cores the main process's 0.3-0.5 ms per row then takes no core
from the workers, and the block's last row no longer delays NOMAD. Each row is still written,
and durable, before the next block is evaluated, and whatever stops the run (Ctrl-C, an error,
a lost cluster) writes what finished first; only a kill -9 of the main process within those few
milliseconds loses finished evaluations, which stay in flight and are evaluated again on
resume. Evaluations in the main process (``write_at_once``, a sweep's member, where a crashing
model ends the process) are written before the next evaluation starts, so a crash loses none that
finished: within a block as each finishes, and the block's last one together with the next block's
in-flight mark, in one transaction (a member's blocks are single points: one commit per evaluation,
not two).

It keeps the best feasible evaluation of this session in memory (:meth:`RunJournal.evaluation`),
so the study's final best is the recorded evaluation itself, not the point evaluated once more;
and it keeps the main process's growing heap out of full garbage collections while the run
lasts (:class:`evmdo.lifeline.FreezeSchedule`, undone by :meth:`RunJournal.close`).
"""

from __future__ import annotations

import gc
import math
from collections.abc import Sequence

from .. import timeline
from ..atc import SystemEvaluation
from ..lifeline import FreezeSchedule
from .encoded import EncodedEvaluation, encode
from .parallel import Failure, IsolatedPool
from .recorder import POISON_RUNS, Recorder, point_key


def failed_evaluation(coordinator, point: Sequence[float], reason: str) -> SystemEvaluation:
    return SystemEvaluation.failed({**coordinator.constants, **coordinator.decode(list(point))}, reason)


class RunJournal:
    """Replays, probes, in-flight marks and immediate recording for one run."""

    def __init__(self, coordinator, executor, recorder: Recorder, probes: dict[str, SystemEvaluation], progress,
                 write_at_once: bool = False):
        self.coordinator, self.executor, self.recorder = coordinator, executor, recorder
        self.probes = probes
        self.bar, self.task = progress
        self.replayed = 0
        self.best_score = -math.inf
        self._recorded = recorder.recorded()
        self._inflight = recorder.inflight()  # what earlier runs had in flight; this run marks a block at once
        self._pending: list[list[float]] = []  # the block's new points, in the order the search will evaluate them
        self._best: tuple[str, EncodedEvaluation] | None = None  # point key and evaluation of the best feasible one
        self._heap = FreezeSchedule()
        self._frozen_before = gc.get_freeze_count() > 0  # a heap frozen by someone else stays frozen (see close)
        self._unwritten: list[tuple[str, list[float], EncodedEvaluation]] = []  # finished, not yet written (see flush)
        self._pending_keys: list[str] = []  # the pending points' keys, computed once
        self.write_at_once = write_at_once  # evaluations in this process (a sweep's member): see the module

    def _finish(self, point: Sequence[float], evaluation: SystemEvaluation | EncodedEvaluation,
                key: str | None = None) -> None:
        """What the search learns now; the row is written by :meth:`flush`."""
        key = key or point_key(list(point))
        evaluation = encode(evaluation)  # one from a worker is already; one made here keeps itself along
        self._unwritten.append((key, list(point), evaluation))
        result = self.coordinator.blackbox_result(evaluation)
        self._recorded[key] = (None, [], "") if result is None else (result[0], result[1], None)
        if result is not None and all(c <= 0 for c in result[1]) and isinstance(result[0], float):
            self.best_score = max(self.best_score, -result[0])
        # the recorder's best (feasible, no error, least objective, the earliest of equals), kept in memory
        if evaluation.feasible and (self._best is None or evaluation.objective < self._best[1].objective):
            self._best = key, evaluation

    def flush(self, start: Sequence[list[float]] = ()) -> None:
        """Write the evaluations that finished since the last flush, in the order they finished, in one transaction,
        with ``start`` (the next block's points) marked in flight in it."""
        if not self._unwritten and not start:
            return
        unwritten = self._unwritten
        # only once written are they taken off: a failed write stops the run with them still pending
        self.recorder.record_many([(point, evaluation) for _, point, evaluation in unwritten],
                                  self.coordinator.constraint_names, keys=[key for key, _, _ in unwritten], start=start)
        self._unwritten = []
        best = f"{self.best_score:.2f}" if self.best_score > -math.inf else "-"
        self.bar.update(self.task, advance=len(unwritten), best=best)
        for _ in unwritten:
            self._heap.item_done()

    def evaluation(self, point: str) -> SystemEvaluation | None:
        """This session's evaluation of the recorded point ``point`` (a row's ``point``), if it is the best one kept."""
        return self._best[1].evaluation if self._best is not None and self._best[0] == point else None

    def close(self) -> None:
        """The run is over: the heap this journal froze goes back to the collector (this process may go on, e.g. a
        test's). A heap already frozen when the run began (a caller's :func:`evmdo.lifeline.frozen_heap`) stays
        frozen, as that function does: ``gc.unfreeze`` gives back every frozen object, not only the journal's."""
        if self._heap.freezes and not self._frozen_before:
            gc.unfreeze()

    def while_searching(self) -> None:
        """What the main process does while NOMAD searches for the next block (:func:`while_nomad_searches`): write
        the block's rows, off the workers' path; a run evaluating here writes them with the next block's mark."""
        if not self.write_at_once:
            self.flush()

    def lookup(self, point: Sequence[float]):
        if not self.write_at_once:  # a search run without while_nomad_searches (nothing is unwritten otherwise)
            self.flush()
        key = point_key(list(point))
        if key in self._recorded:
            self.replayed += 1
            self.bar.update(self.task, advance=1)
            objective, constraints, error = self._recorded[key]
            return True, (None if error is not None else (objective, constraints))
        if key in self.probes:  # the start point, evaluated before the run existed
            evaluation = self.probes.pop(key)
            self._finish(point, evaluation, key)
            return True, self.coordinator.blackbox_result(evaluation)
        runs = self._inflight.get(key, 0)
        if runs >= POISON_RUNS:  # it was being evaluated each time a run died: never again
            self._finish(point, failed_evaluation(self.coordinator, point, f"in flight when {runs} runs died; not retried"),
                         key)
            return True, None
        self._pending.append(list(point))
        self._pending_keys.append(key)
        return False, None

    def evaluate(self, xs: list[dict]) -> list[SystemEvaluation]:
        """The search's ``evaluate_batch``: the pending points, isolated, each recorded as it finishes."""
        points, self._pending = self._pending[:len(xs)], self._pending[len(xs):]
        keys, self._pending_keys = self._pending_keys[:len(xs)], self._pending_keys[len(xs):]
        if len(points) != len(xs):
            raise RuntimeError(f"the search evaluates {len(xs)} points but asked about {len(points)} new ones")
        results: list = [None] * len(xs)

        def on_done(index: int, outcome) -> None:
            if isinstance(outcome, Failure):
                outcome = failed_evaluation(self.coordinator, points[index], outcome.reason)
            self._finish(points[index], outcome, keys[index])
            results[index] = outcome
            if self.write_at_once and index < len(xs) - 1:  # the next evaluation here starts once this one is durable
                self.flush()

        def mark() -> None:  # in flight, in one write, before any result is recorded
            self.recorder.start(points)
            timeline.stamp("main.marked", len(xs))
        if isinstance(self.executor, IsolatedPool):  # the workers start first; nothing is recorded until the mark is written
            self.executor.map(xs, on_done, on_dispatched=mark)
        elif self.write_at_once:  # evaluated here: the rows finished so far and the mark, durable before it begins
            self.flush(start=points)
            self.executor.map(xs, on_done)
        else:  # on a cluster
            mark()
            self.executor.map(xs, on_done)
        return results

    def record(self, point: Sequence[float], evaluation: SystemEvaluation) -> None:
        """Already recorded by :meth:`evaluate` as it finished."""
