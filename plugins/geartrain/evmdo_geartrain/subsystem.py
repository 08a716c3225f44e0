"""The gear-train Subsystem: evaluation, the exact and NOMAD local optimizers, and a response cache."""

from __future__ import annotations

import time
from collections import OrderedDict
from collections.abc import Mapping
from functools import lru_cache

import numpy as np

from evmdo.atc.al_penalty import augmented_lagrangian_penalty, check_penalty_targets, uses_augmented_lagrangian
from evmdo.contracts import Evaluation, GearTrainProperties, Response, SubsystemSpec, Targets, VehicleContribution
from evmdo.errors import InputError
from evmdo.subsystem import Subsystem

from .candidates import CandidateTable, candidate_table
from .exact import FaceWidthMemo, branch_and_bound
from .model import analyse, design_arrays, durability_context, ratio_window_constraints
from .nomad_solver import nomad_optimize
from .options import GearTrainOptions, parse_options
from .spec import geartrain_spec

TARGET = "gear_ratio_target"
RESPONSE_CACHE_SIZE = 4096
DEFAULT_NOMAD_BUDGET = 1000


@lru_cache(maxsize=8)
def _memo(planets: int, max_outer_diameter_in: float, material: str, spectrum_path: str | None) -> FaceWidthMemo:
    return FaceWidthMemo.empty(len(candidate_table(planets, max_outer_diameter_in)))


class GeartrainSubsystem(Subsystem):
    """One wheel's stepped planetary, designed per axle pair (roles geartrain_front / geartrain_rear)."""

    def __init__(self) -> None:
        self._responses: OrderedDict[str, Response] = OrderedDict()

    @property
    def spec(self) -> SubsystemSpec:
        return geartrain_spec()

    def evaluate(self, design: Mapping, state: Mapping[str, float] | None = None,
                 options: GearTrainOptions | None = None) -> Evaluation:
        """Analyse one design with the given options (the defaults when None)."""
        checked = self.check_design(design)
        outputs, constraints = analyse(design_arrays(checked), options or GearTrainOptions())
        return Evaluation(
            design=checked,
            outputs={k: (v[0].tolist() if np.ndim(v) == 2 else float(v[0])) for k, v in outputs.items()},
            constraints={k: float(v[0]) for k, v in constraints.items()})

    def vehicle_contribution(self, evaluation: Evaluation, role: str) -> VehicleContribution:
        return VehicleContribution(role=role, gear_train=GearTrainProperties(
            gear_ratio=float(evaluation.outputs["gear_ratio"]), mass_kg=float(evaluation.outputs["mass_kg"])))

    def optimize(self, targets: Targets) -> Response:
        started = time.perf_counter()
        key = targets.model_dump_json()
        cached = self._responses.get(key)
        if cached is not None:
            self._responses.move_to_end(key)
            return cached.model_copy(update={"status": "cached", "wall_time_s": time.perf_counter() - started})
        response = self._solve(targets, started)
        self._responses[key] = response
        if len(self._responses) > RESPONSE_CACHE_SIZE:
            self._responses.popitem(last=False)
        return response

    def _solve(self, targets: Targets, started: float) -> Response:
        options = parse_options(targets.options)
        try:
            values = self.spec.validate_targets(targets.values)
        except ValueError as error:
            raise InputError(str(error), key="values") from None
        solver = targets.solver or self.spec.solvers[0]
        if solver not in self.spec.solvers:
            raise InputError(f"unknown solver {solver!r}; geartrain offers {self.spec.solvers}", key="solver", value=solver)
        augmented = uses_augmented_lagrangian(targets)
        if augmented:
            check_penalty_targets(self.spec, targets)
        target = values.get(TARGET)

        def target_terms(ratio: float) -> tuple[float, dict[str, float]]:
            if target is None:
                return 0.0, {}
            if augmented:
                return augmented_lagrangian_penalty({TARGET: target - ratio}, targets), {}
            window = ratio_window_constraints(ratio, target, options.ratio_slack)
            return 0.0, {k: float(v) for k, v in window.items()}

        if targets.fixed_design is not None:
            evaluation, evaluations, status = self.evaluate(targets.fixed_design, options=options), 1, "evaluated"
        elif solver == "nomad":
            start = self.check_design(targets.start_design or self.spec.baseline_design)
            design, evaluations, _ = nomad_optimize(start, options, targets.budget or DEFAULT_NOMAD_BUDGET,
                                                    targets.seed, target_terms)
            evaluation, status = self.evaluate(design, options=options), "optimized"
        else:
            evaluation, evaluations = self._exact(options, target, augmented, targets)
            status = "optimized"
        penalty, window = target_terms(float(evaluation.outputs["gear_ratio"]))
        return self.respond(evaluation, targets, target_constraints=window,
                            objective=float(evaluation.outputs["mass_kg"]) + penalty, evaluations=evaluations,
                            started=started, solver=solver, status=status)

    def _exact(self, options: GearTrainOptions, target: float | None, augmented: bool, targets: Targets):
        table = candidate_table(options.planets, options.max_outer_diameter_in)
        memo = _memo(options.planets, options.max_outer_diameter_in, options.material, options.spectrum_path)
        context = durability_context(options)
        everything = np.arange(len(table))
        if target is None:
            result = branch_and_bound(table, memo, everything, context)
        elif augmented:
            c = target - table.gear_ratio
            penalty = targets.multipliers.get(TARGET, 0.0) * c + (targets.weights.get(TARGET, 0.0) * c) ** 2
            result = branch_and_bound(table, memo, everything, context, penalty)
        else:
            result = self._nested_exact(table, memo, context, target, options.ratio_slack)
        return self.evaluate(self._row_design(table, result.row, result.fw1_in, result.fw2_in), options=options), result.visited

    @staticmethod
    def _nested_exact(table: CandidateTable, memo: FaceWidthMemo, context, target: float, slack: float):
        """Lightest durable design in the ratio window; else the least ratio violation that is durable."""
        excess = table.gear_ratio - target  # in place from here: one temporary over the whole table
        np.abs(excess, out=excess)
        excess -= slack
        np.maximum(excess, 0.0, out=excess)
        result = branch_and_bound(table, memo, np.flatnonzero(excess == 0.0), context)
        visited = result.visited
        if result.row is None:
            for level in np.unique(excess[excess > 0.0])[:64]:
                result = branch_and_bound(table, memo, np.flatnonzero(excess == level), context)
                visited += result.visited
                if result.row is not None:
                    break
        if result.row is None:  # nothing durable anywhere near: closest ratio at its widest faces
            row = int(np.argmin(excess))
            fw1_bounds, fw2_bounds = table.face_width_bounds_in(row)
            result.row, result.fw1_in, result.fw2_in = row, float(fw1_bounds[1]), float(fw2_bounds[1])
        result.visited = visited
        return result

    @staticmethod
    def _row_design(table: CandidateTable, row: int, fw1_in: float, fw2_in: float) -> dict:
        columns = table.rows(row)
        design = {k: int(columns[k]) for k in ("dp1", "dp2", "n1", "n2", "n3", "n4")}
        return design | {"fw1_in": float(fw1_in), "fw2_in": float(fw2_in), "ring_output": bool(columns["ring_output"])}
