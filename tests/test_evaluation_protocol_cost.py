"""Issue 13, round six: the protocol's and subsystems' share of a system evaluation does less work, the same answers.

A design is checked once by the core (``Subsystem.evaluate_checked``), the gear train's exact solver hands
its evaluation to the core, the window search reads the ratio order in place, a study's events are derived
once: every test here holds the new path equal to the one it replaced, bad input included.
"""

from __future__ import annotations

import dataclasses
import random
from pathlib import Path

import numpy as np
import pytest

from evmdo.contracts import Targets
from evmdo.errors import InputError
from evmdo.protocol import LocalProblem, run_protocol
from evmdo.subsystem import Subsystem

STUDIES = Path(__file__).resolve().parents[1] / "examples" / "studies"
THESIS_GEARS = {"overload_factor": 1, "reliability_factor": 1, "bending_safety_factor": 1, "contact_safety_factor": 1}


@pytest.fixture(scope="module")
def subsystems():
    from evmdo.plugins import get_plugin_manager

    return get_plugin_manager().subsystems()


def _without_time(response):
    return response.model_dump(exclude={"wall_time_s"})


def test_a_fixed_design_evaluated_once_checked_equals_the_plugins_own_evaluation(subsystems):
    aero, accumulator = subsystems["aero"], subsystems["accumulator"]
    rng = random.Random(5)
    for _ in range(12):
        design = {name: rng.uniform(-4.0, 4.0) for name in aero.spec.baseline_design}
        response = aero.optimize(Targets(fixed_design=design, seed=0))
        evaluation = aero.evaluate(design, options=aero.parse_options({}))
        assert response.design == evaluation.design and response.outputs == evaluation.outputs
        assert aero.evaluate_checked(aero.check_design(design), None, aero.parse_options({})) == evaluation
    pack = dict(accumulator.spec.baseline_design)
    options = accumulator.parse_options({"rules": "none"})
    assert accumulator.evaluate_checked(accumulator.check_design(pack), None, options) == accumulator.evaluate(pack, None, options)


@pytest.mark.parametrize("design, message", [
    ({"alpha_f3_deg": 9.0, "alpha_r2_deg": 0.0, "alpha_r3_deg": 0.0}, "alpha_f3_deg=9.0 is outside [-4.0, 4.0] deg"),
    ({"alpha_f3_deg": 0.0, "alpha_r2_deg": 0.0}, "aero: design lacks 'alpha_r3_deg'"),
    ({"alpha_f3_deg": "flat", "alpha_r2_deg": 0.0, "alpha_r3_deg": 0.0}, "alpha_f3_deg must be a number, got 'flat'"),
])
def test_a_bad_fixed_design_is_still_the_same_one_line_error(subsystems, design, message):
    aero = subsystems["aero"]
    with pytest.raises(InputError) as raised:
        aero.optimize(Targets(fixed_design=design, seed=1))
    with pytest.raises(InputError) as direct:
        aero.check_design(design)
    assert str(raised.value) == str(direct.value) and message in str(raised.value)
    with pytest.raises(InputError) as evaluated:  # a direct evaluate still checks
        aero.evaluate(design)
    assert str(evaluated.value) == str(direct.value)


class _EvaluateOnly(Subsystem):
    """A plugin that implements evaluate only: the core's evaluate_checked default goes through it."""

    def __init__(self, inner: Subsystem):
        self.inner, self.calls = inner, 0

    @property
    def spec(self):
        return self.inner.spec

    def evaluate(self, design, state=None, options=None):
        self.calls += 1
        return self.inner.evaluate(design, state, options)

    def objective(self, outputs, options=None):
        return self.inner.objective(outputs, options)


def test_a_plugin_without_evaluate_checked_is_evaluated_through_its_evaluate(subsystems):
    wrapped = _EvaluateOnly(subsystems["aero"])
    design = {"alpha_f3_deg": 1.0, "alpha_r2_deg": -2.0, "alpha_r3_deg": 0.5}
    response = run_protocol(wrapped, Targets(fixed_design=design, seed=0))
    assert wrapped.calls == 1 and response.outputs == subsystems["aero"].evaluate(design, options=subsystems["aero"].parse_options({})).outputs


def test_the_gear_solvers_evaluation_is_the_one_the_core_made(subsystems):
    gears = subsystems["geartrain"]
    rng = random.Random(11)
    for _ in range(20):
        targets = Targets(values={"gear_ratio_target": rng.uniform(5.0, 20.0)}, options=THESIS_GEARS, seed=0)
        problem = LocalProblem(gears, targets)
        solution = gears.solve(problem)
        assert solution.evaluation is not None
        assert solution.evaluation == problem.evaluate(gears.check_design(solution.design))
        assert solution.design == gears.check_design(solution.design)
        response = run_protocol(gears, targets)
        assert response.design == solution.design and response.outputs == solution.evaluation.outputs


def test_a_row_design_is_the_tables_row(subsystems):
    from evmdo_geartrain.subsystem import GeartrainSubsystem, _table

    table = _table(subsystems["geartrain"].parse_options(THESIS_GEARS))
    for row in (0, 1, len(table) // 2 - 1, len(table) // 2, len(table) - 1, np.int64(12345)):
        columns = table.rows(int(row))
        expected = {k: int(columns[k]) for k in ("dp1", "dp2", "n1", "n2", "n3", "n4")}
        expected |= {"fw1_in": 0.5, "fw2_in": 0.75, "ring_output": bool(columns["ring_output"])}
        design = GeartrainSubsystem._row_design(table, row, 0.5, 0.75)
        assert design == expected and [type(v) for v in design.values()] == [type(v) for v in expected.values()]


def test_the_window_search_on_a_warmed_memo_equals_the_branch_and_bound_of_the_window_rows():
    from evmdo_geartrain.exact import FaceWidthMemo, branch_and_bound, window_search
    from evmdo_geartrain.model import durability_context
    from evmdo_geartrain.options import GearTrainOptions
    from evmdo_geartrain.subsystem import _table
    from evmdo_geartrain.warmup import warm_windows

    options = GearTrainOptions.thesis()
    table, context = _table(options), durability_context(options)
    warmed = FaceWidthMemo.for_table(table)
    assert warm_windows(table, warmed, context, 0.5)
    reference = FaceWidthMemo.empty(len(table))
    reference.fw1_in[:], reference.fw2_in[:], reference.mass_kg[:] = warmed.fw1_in, warmed.fw2_in, warmed.mass_kg
    targets = np.random.default_rng(13).uniform(1.0, 60.0, 400)
    for target in [*targets, float(table.sorted_ratio[0]), float(table.sorted_ratio[-1]), 0.2, 70.0]:
        expected = branch_and_bound(table, reference, table.window_rows(float(target), 0.5), context)
        assert dataclasses.asdict(window_search(table, warmed, float(target), 0.5, context)) == dataclasses.asdict(expected)
    assert np.array_equal(warmed.mass_kg, reference.mass_kg, equal_nan=True)


def test_the_window_bounds_are_the_window_spans(subsystems):
    from evmdo_geartrain.subsystem import _table

    table = _table(subsystems["geartrain"].parse_options(THESIS_GEARS))
    for target, slack in ((7.0, 0.3), (12.0, 1e-3), (30.0, 0.5), (0.5, 0.1), (99.0, 2.0)):
        widen = 1e-9 * (abs(target) + slack + 1.0)
        expected = np.searchsorted(table.sorted_ratio, [target - slack - widen, target + slack + widen])
        assert table.window_bounds(target, slack) == tuple(int(v) for v in expected)


def test_a_studys_events_are_derived_once_per_configuration():
    from evmdo.plugins import get_plugin_manager
    from evmdo.study.config import load_study
    from evmdo.study.problem import build_problem

    config, _ = load_study(STUDIES / "endurance_battery1.yaml")
    analysis = build_problem(config, get_plugin_manager()).analysis
    assert analysis.events == config.events and "endurance" in analysis.events and len(analysis.events) < 5
    other, _ = load_study(STUDIES / "all_events_battery2.yaml")
    analysis.config = other  # a new configuration object: its own events
    assert analysis.events == other.events and len(other.events) == 5


def test_contributions_are_kept_per_role_so_the_wings_churn_keeps_the_gear_trains():
    from evmdo.plugins import get_plugin_manager
    from evmdo.study.config import load_study
    from evmdo.study.problem import CONTRIBUTION_CACHE_SIZE, build_problem

    config, _ = load_study(STUDIES / "all_events_battery2.yaml")
    coordinator = build_problem(config, get_plugin_manager())
    evaluation = coordinator.evaluate(coordinator.decode(coordinator.encode({**config.fix, **{
        v.name: v.start for v in config.free_variables}})))
    analysis, gears = coordinator.analysis, evaluation.responses["geartrain_front"]
    kept = analysis.contribution("geartrain_front", gears)
    aero = analysis.links["aero"].subsystem
    rng = random.Random(17)
    for _ in range(CONTRIBUTION_CACHE_SIZE + 20):  # more wing designs than a role keeps
        design = {name: rng.uniform(-4.0, 4.0) for name in aero.spec.baseline_design}
        analysis.contribution("aero", aero.optimize(Targets(fixed_design=design, seed=0)))
    assert len(analysis._contributions["aero"]) == CONTRIBUTION_CACHE_SIZE
    assert analysis.contribution("geartrain_front", gears) is kept
