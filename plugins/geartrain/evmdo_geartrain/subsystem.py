"""The gear-train Subsystem: evaluation, and the exact and NOMAD local solvers of problem 4.11."""

from __future__ import annotations

from collections.abc import Mapping
from functools import lru_cache
from typing import Any

import numpy as np

from evmdo.cache import BoundedCache
from evmdo.contracts import Evaluation, GearTrainProperties, SubsystemSpec, VehicleContribution
from evmdo.protocol import LocalProblem, Solution
from evmdo.subsystem import Subsystem

from . import warm_cache
from .candidates import CandidateTable, candidate_table
from .durability import stage_loads
from .exact import ExactResult, FaceWidthMemo, branch_and_bound, window_search
from .margins import design_margins
from .model import DurabilityContext, analyse, design_arrays, durability_context
from .nomad_solver import nomad_optimize
from .options import GearTrainOptions
from .spec import RATIO_TARGET, geartrain_spec
from .warmup import warm_windows, window_optima

DEFAULT_NOMAD_BUDGET = 1000
#: Analysed designs kept per process: a study's tooth sets repeat (about 20 distinct chosen designs in 1 500
#: all-events evaluations), and their durability margins cost a root-find per stage and load.
EVALUATION_CACHE_SIZE = 1024
WARM_AFTER_CALLS = 8  # windows with the same options and slack before the process warms up for them
SEARCH_CONTEXTS = 16  # options objects whose table, memo and durability context are kept at hand


@lru_cache(maxsize=8)
def _memo(options: GearTrainOptions) -> FaceWidthMemo:
    """Lightest durable face widths under ``options`` (every option but the ratio slack shapes them)."""
    return FaceWidthMemo.for_table(_table(options))


def _table(options: GearTrainOptions) -> CandidateTable:
    return candidate_table(options.planets, options.max_outer_diameter_in, options.face_width_rule_tolerance_in)


def _analysed(arrays: dict[str, np.ndarray], options: GearTrainOptions) -> tuple[dict[str, np.ndarray], dict[str, np.ndarray]]:
    """The outputs (margins included) and constraints of designs given as arrays, one entry per design."""
    context = durability_context(options)
    loads = stage_loads(arrays, context.bins, context.steel, options.planets)  # shared by both analyses
    outputs, constraints = analyse(arrays, options, loads)
    outputs.update(design_margins(arrays, options, loads))
    return outputs, {k: np.asarray(v, dtype=float) for k, v in constraints.items()}


def _evaluations(arrays: dict[str, np.ndarray], options: GearTrainOptions, designs: list[dict]) -> list[Evaluation]:
    """The evaluations (margins included) of designs given as arrays, one per entry of ``designs``."""
    return _evaluations_of(*_analysed(arrays, options), designs)


def _evaluations_of(outputs: dict[str, np.ndarray], constraints: dict[str, np.ndarray], designs: list[dict]) -> list[Evaluation]:
    """One evaluation per entry of ``designs`` from its outputs' and constraints' arrays."""
    outputs_lists = {k: v.tolist() for k, v in outputs.items()}
    constraint_lists = {k: v.tolist() for k, v in constraints.items()}
    return [Evaluation(design=checked, outputs={k: v[i] for k, v in outputs_lists.items()},
                       constraints={k: v[i] for k, v in constraint_lists.items()}) for i, checked in enumerate(designs)]


def owned_copy(evaluation: Evaluation) -> Evaluation:
    """A copy of a cached evaluation that its caller may change: equal to ``model_copy(deep=True)``'s
    (its dicts and vector outputs rebuilt; the leaves are immutable numbers, booleans and strings) without
    ``copy.deepcopy``'s per-leaf machinery (about ninety calls per evaluation) or a second validation."""
    return Evaluation.model_construct(
        _fields_set=set(evaluation.model_fields_set), design=dict(evaluation.design),
        outputs={name: list(value) if isinstance(value, list) else value for name, value in evaluation.outputs.items()},
        constraints=dict(evaluation.constraints))


class GeartrainSubsystem(Subsystem):
    """One wheel's stepped planetary, designed per axle pair (roles geartrain_front / geartrain_rear)."""

    @property
    def spec(self) -> SubsystemSpec:
        return geartrain_spec()

    def evaluate(self, design: Mapping, state: Mapping[str, float] | None = None,
                 options: GearTrainOptions | None = None) -> Evaluation:
        """Analyse one design with the given options (the defaults when None), margins included.

        The state is unused (a gear train has none); repeated designs come from a bounded cache.
        """
        return self.evaluate_checked(self.check_design(design), state, options)

    def evaluate_checked(self, design: dict, state: Mapping[str, float] | None = None,
                         options: GearTrainOptions | None = None) -> Evaluation:
        """:meth:`evaluate` of a design ``check_design`` returned (the core's protocol or the exact solver checked it)."""
        checked, options = design, options or GearTrainOptions()
        key = (tuple(sorted(checked.items())), options)
        cache = self._evaluation_cache()
        cached = cache.get(key)
        if cached is None:
            cached = _evaluations(design_arrays(checked), options, [checked])[0]
            cache.put(key, cached)
        return owned_copy(cached)  # callers own their copy

    def _evaluation_cache(self) -> BoundedCache:
        """This instance's analysed designs, by design and options (filled by ``evaluate`` and the warm-up)."""
        cache = self.__dict__.get("_evaluations")
        if cache is None:  # not setdefault: that would build a cache on every call
            cache = self.__dict__["_evaluations"] = BoundedCache(EVALUATION_CACHE_SIZE)
        return cache

    def _warm(self, problem: LocalProblem[GearTrainOptions], table: CandidateTable, memo: FaceWidthMemo,
              context: DurabilityContext, slack: float) -> None:
        """Once per process, options and slack: analyse every row a window can visit, and evaluate the windows' optima.

        Done at the WARM_AFTER_CALLS-th window with them (a study, not a test's few calls). About
        a second, after which a window is a masked look-up and its optimum's evaluation a cache
        hit (``warmup``); the evaluations are those one design at a time gives. The numbers are
        kept on disk (``warm_cache``): a later process with the same options, slack and model
        reads them instead.
        """
        options, seen = problem.options, self.__dict__.setdefault("_windows_seen", {})
        seen[options, slack] = calls = seen.get((options, slack), 0) + 1
        if calls != WARM_AFTER_CALLS:
            return
        key = warm_cache.warm_key(table, context, options, slack)
        record = warm_cache.load(key, len(table))
        if record is not None:
            record.fill(memo)
        else:
            if not warm_windows(table, memo, context, slack):
                return
            optima = window_optima(table, memo, slack)
            outputs, constraints = _analysed(self._optima_arrays(table, memo, optima), options) if optima.size else ({}, {})
            record = warm_cache.WarmRecord.of(memo, optima, outputs, constraints)
            warm_cache.store(key, record)
        rows = record.optima
        if rows.size == 0:
            return
        designs = [self.check_design(self._row_design(table, int(row), memo.fw1_in[row], memo.fw2_in[row])) for row in rows]
        cache = self._evaluation_cache()
        for checked, evaluation in zip(designs, _evaluations_of(record.outputs, record.constraints, designs)):
            cache.put((tuple(sorted(checked.items())), options), evaluation)

    @staticmethod
    def _optima_arrays(table: CandidateTable, memo: FaceWidthMemo, rows: np.ndarray) -> dict[str, np.ndarray]:
        return table.rows(rows) | {"fw1_in": memo.fw1_in[rows], "fw2_in": memo.fw2_in[rows]}

    def objective(self, outputs: Mapping[str, Any], options: GearTrainOptions | None = None) -> Any:
        """Problem 4.11 minimises the axle pair's gear-train mass."""
        return outputs["mass_kg"]

    def vehicle_contribution(self, evaluation: Evaluation, role: str) -> VehicleContribution:
        return VehicleContribution(role=role, gear_train=GearTrainProperties(
            gear_ratio=evaluation.scalar("gear_ratio"), mass_kg=evaluation.scalar("mass_kg")))

    def solve(self, problem: LocalProblem[GearTrainOptions]) -> Solution:
        """The certified exact optimizer (default), or NOMAD over all nine variables."""
        if problem.solver == "nomad":
            def target_terms(ratio: float) -> tuple[float, dict[str, float]]:
                outputs = {"gear_ratio": ratio}
                return float(problem.penalty(outputs)), {k: float(g) for k, g in problem.target_constraints(outputs).items()}

            design, evaluations, _ = nomad_optimize(problem.start_design, problem.options,
                                                    problem.budget or DEFAULT_NOMAD_BUDGET, problem.seed, target_terms)
            return Solution(design=design, evaluations=evaluations)
        options = problem.options
        table, memo, context = self._search_context(options)
        window = problem.window(RATIO_TARGET)
        if window is not None:
            self._warm(problem, table, memo, context, window[1])
            result = self._nested_exact(table, memo, context, *window)
        elif RATIO_TARGET in problem.priced:
            result = branch_and_bound(table, memo, table.ratio_order, context, problem.penalty({"gear_ratio": table.sorted_ratio}))
        else:
            result = branch_and_bound(table, memo, table.ratio_order, context)
        assert result.row is not None, "the exact search always ends on a row (the closest ratio at worst)"
        # checked here, once: the core takes the solution's evaluation instead of checking and evaluating again
        design = self.check_design(self._row_design(table, result.row, result.fw1_in, result.fw2_in))
        return Solution(design=design, evaluations=result.visited, evaluation=self.evaluate_checked(design, None, options))

    def _search_context(self, options: GearTrainOptions) -> tuple[CandidateTable, FaceWidthMemo, DurabilityContext]:
        """The candidate table, face-width memo and durability context of ``options``: what every call with
        them reads. Kept per options object (the core parses a study's options once), held with it so that
        its id stays its own."""
        contexts = self.__dict__.get("_search_contexts")
        if contexts is None:
            contexts = self.__dict__["_search_contexts"] = BoundedCache(SEARCH_CONTEXTS)
        kept = contexts.get(id(options))
        if kept is None or kept[0] is not options:
            found = _table(options), _memo(options.model_copy(update={"ratio_slack": 1.0})), durability_context(options)
            kept = (options, found)
            contexts.put(id(options), kept)
        return kept[1]

    @staticmethod
    def _nested_exact(table: CandidateTable, memo: FaceWidthMemo, context: DurabilityContext, target: float,
                      slack: float) -> ExactResult:
        """Lightest durable design in the ratio window; else the least ratio violation that is durable."""
        result = window_search(table, memo, target, slack, context)
        visited = result.visited
        if result.row is None:  # the whole table's violations, once: rare, and far from the window
            excess = np.maximum(np.abs(table.gear_ratio - target) - slack, 0.0)
            for level in np.unique(excess[excess > 0.0])[:64]:
                result = branch_and_bound(table, memo, np.flatnonzero(excess == level), context)
                visited += result.visited
                if result.row is not None:
                    break
        if result.row is None:  # nothing durable anywhere near: closest ratio at its widest faces
            row = int(np.argmin(np.maximum(np.abs(table.gear_ratio - target) - slack, 0.0)))
            fw1_bounds, fw2_bounds = table.face_width_bounds_in(row)
            result.row, result.fw1_in, result.fw2_in = row, float(fw1_bounds[1]), float(fw2_bounds[1])
        result.visited = visited
        return result

    @staticmethod
    def _row_design(table: CandidateTable, row: int, fw1_in: float, fw2_in: float) -> dict:
        """The design of candidate ``row`` at the given face widths."""
        columns = table.row_design(row)
        return {**{k: columns[k] for k in ("dp1", "dp2", "n1", "n2", "n3", "n4")},
                "fw1_in": float(fw1_in), "fw2_in": float(fw2_in), "ring_output": columns["ring_output"]}
