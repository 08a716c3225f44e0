"""The core's local-optimisation protocol on a small subsystem whose answers are known exactly.

The grid subsystem has one design variable x in [0, 10] on a 0.01 grid, outputs y = x and
z = 2 x, minimises x, and solves by scanning the whole grid at once, so it exercises the
vectorised target constraints and penalty as the accumulator and gear train use them.
"""

import numpy as np
import pytest
from pydantic import BaseModel, ConfigDict, Field

from evmdo.contracts import Evaluation, OutputSpec, RealVariable, SubsystemSpec, Targets, TargetSpec
from evmdo.errors import InputError
from evmdo.protocol import LocalProblem, Solution
from evmdo.subsystem import Subsystem
from evmdo.targets import relaxed_target_constraints

GRID = np.round(np.arange(0.0, 10.0 + 1e-9, 0.01), 2)


class GridOptions(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)
    y_slack: float = Field(0.5, ge=0.0)
    z_limit: float = Field(100.0)


class GridSubsystem(Subsystem):
    response_cache_size = 3

    def __init__(self):
        self.solves = 0

    @property
    def spec(self):
        return SubsystemSpec(
            name="grid", version="1", design_variables=[RealVariable(name="x", lower=0.0, upper=10.0)],
            targets=[TargetSpec(name="y_target", lower=0.0, upper=10.0, output="y", tolerance_option="y_slack"),
                     TargetSpec(name="z_min", lower=0.0, upper=20.0, output="z", sense="at_least"),
                     TargetSpec(name="z_max", lower=0.0, upper=20.0, output="z", sense="at_most", default=18.0,
                                relative_tolerance=0.1)],
            outputs=[OutputSpec(name="y"), OutputSpec(name="z")], baseline_design={"x": 1.0},
            example_targets={"y_target": 3.0}, impossible_targets={"y_target": 9.9, "z_max": 5.0},
            solvers=["scan", "other"], options_model=GridOptions)

    def evaluate(self, design, state=None, options=None):
        x = self.check_design(design)["x"]
        options = options or GridOptions()
        return Evaluation(design={"x": x}, outputs={"y": x, "z": 2 * x}, constraints={"z_limit": 2 * x - options.z_limit})

    def objective(self, outputs, options=None):
        return outputs["y"]

    def solve(self, problem: LocalProblem) -> Solution:
        self.solves += 1
        outputs = {"y": GRID, "z": 2 * GRID}
        g = problem.target_constraints(outputs)
        violation = sum(np.maximum(v, 0.0) for v in g.values()) if g else np.zeros_like(GRID)
        objective = problem.objective(outputs)
        best = int(np.lexsort((objective, violation))[0])
        return Solution(design={"x": float(GRID[best])}, evaluations=GRID.size)


@pytest.fixture
def grid():
    return GridSubsystem()


def test_relaxed_constraints_follow_sense_tolerance_and_default(grid):
    response = grid.optimize(Targets(values={"y_target": 3.0, "z_min": 5.0}))
    # y within 3 +- 0.5, z >= 5 (x >= 2.5), z <= 18 * 1.1 by default: the lightest x is 2.5
    assert response.design == {"x": 2.5} and response.feasible and response.status == "optimized"
    assert set(response.constraints) == {"z_limit", "y_target_above", "y_target_below", "z_min_below", "z_max_above"}
    assert response.constraints["y_target_below"] == 0.0  # on the window's edge, not 1e-16 outside
    assert response.constraints["z_max_above"] == pytest.approx(5.0 - 19.8)
    assert response.target_deviation == {"y_target": pytest.approx(-0.5), "z_min": 0.0}
    assert response.objective == 2.5 and response.penalty == 0.0 and response.solver == "scan"


def test_tolerance_comes_from_the_options_and_impossible_targets_are_infeasible(grid):
    tight = grid.optimize(Targets(values={"y_target": 3.0}, options={"y_slack": 0.1}))
    assert tight.design == {"x": 2.9}
    impossible = grid.optimize(Targets(values=grid.spec.impossible_targets))
    assert not impossible.feasible and impossible.violation > 0


def test_vectorised_constraints_equal_the_scalar_ones(grid):
    spec, values = grid.spec, {"y_target": 4.0, "z_min": 3.0, "z_max": 15.0}
    arrays = relaxed_target_constraints(spec.targets, values, {"y": GRID, "z": 2 * GRID}, GridOptions())
    for index in (0, 250, 399, 1000):
        scalars = relaxed_target_constraints(spec.targets, values, {"y": GRID[index], "z": 2 * GRID[index]}, GridOptions())
        assert {k: float(v[index]) for k, v in arrays.items()} == scalars


def test_priced_targets_leave_the_constraints_and_enter_the_objective(grid):
    targets = Targets(values={"y_target": 6.0, "z_min": 1.0}, multipliers={"y_target": 0.5}, weights={"y_target": 2.0})
    response = grid.optimize(targets)
    assert "y_target_above" not in response.constraints and "z_min_below" in response.constraints
    # minimise x + 0.5 (6 - x) + 4 (6 - x)^2 on the grid: x = 6 - 1 / 16 -> the grid point 5.94
    assert response.design == {"x": 5.94}
    c = 6.0 - 5.94
    assert response.penalty == pytest.approx(0.5 * c + (2.0 * c) ** 2)
    assert response.objective == pytest.approx(5.94 + response.penalty)


def test_fixed_design_is_evaluated_not_solved(grid):
    response = grid.optimize(Targets(values={"y_target": 3.0}, fixed_design={"x": 7.0}, options={"z_limit": 10.0}))
    assert response.status == "evaluated" and response.evaluations == 1 and grid.solves == 0
    assert response.constraint_violations == {"y_target_above": pytest.approx(3.5), "z_limit": pytest.approx(4.0)}


def test_responses_are_cached_with_a_bound(grid):
    first = grid.optimize(Targets(values={"y_target": 3.0}))
    again = grid.optimize(Targets(values={"y_target": 3.0}))
    assert again.status == "cached" and again.design == first.design and grid.solves == 1
    for value in (4.0, 5.0, 6.0):  # three more fill the cache of three: the first is forgotten
        grid.optimize(Targets(values={"y_target": value}))
    assert grid.optimize(Targets(values={"y_target": 3.0})).status == "optimized" and grid.solves == 5


@pytest.mark.parametrize("targets, match", [
    (Targets(values={"y_target": 11.0}), r"y_target=11.0 is outside \[0.0, 10.0\]"),
    (Targets(values={"y_target": float("inf")}), "y_target must be a finite number"),
    (Targets(values={"w": 1.0}), "unknown target"),
    (Targets(options={"y_slak": 1.0}), "options.y_slak"),
    (Targets(options={"y_slack": -1.0}), "options.y_slack"),
    (Targets(solver="simplex"), "solver"),
    (Targets(values={"y_target": 3.0}, weights={"z_min": 1.0}), "z_min"),
    (Targets(values={"y_target": 3.0}, weights={"y_target": -1.0}), "weights.y_target"),
])
def test_bad_targets_options_and_solvers_are_input_errors(grid, targets, match):
    with pytest.raises(InputError, match=match):
        grid.optimize(targets)


def test_a_subsystem_without_a_solver_says_what_to_implement():
    class NoSolver(GridSubsystem):
        solve = Subsystem.solve

    with pytest.raises(NotImplementedError, match="implement solve"):
        NoSolver().optimize(Targets(values={"y_target": 3.0}))


def test_a_tolerance_option_the_model_lacks_is_a_spec_error():
    with pytest.raises(ValueError, match="'y_slack', which the options model does not have"):
        SubsystemSpec(name="bad", version="1", design_variables=[RealVariable(name="x", lower=0, upper=1)],
                      targets=[TargetSpec(name="t", lower=0, upper=1, output="y", tolerance_option="y_slack")],
                      outputs=[OutputSpec(name="y")], baseline_design={"x": 0.5}, options_model=BaseModel)


def test_a_constructed_response_is_a_valid_one(grid):
    """respond() builds responses without validating them again; what it builds must validate."""
    from evmdo.contracts import Response

    for targets in (Targets(values={"y_target": 3.0}), Targets(values={"y_target": 9.9, "z_max": 5.0}),
                    Targets(values={"y_target": 3.0}, multipliers={"y_target": 0.5}, weights={"y_target": 2.0})):
        response = grid.optimize(targets)
        assert Response.model_validate(response.model_dump()) == response
        assert Response.model_validate_json(response.model_dump_json()) == response
    evaluation = grid.evaluate({"x": 1.0})
    with pytest.raises(ValueError, match="status"):
        grid.respond(evaluation, Targets(), evaluations=1, started=0.0, solver="scan", status="guessed")
    numpy_numbers = grid.respond(evaluation, Targets(), objective=np.float64(1.0), penalty=np.float64(0.0),
                                 evaluations=np.int64(3), started=0.0, solver="scan")
    assert type(numpy_numbers.evaluations) is int and type(numpy_numbers.objective) is float


def test_frozen_options_are_parsed_once_per_distinct_options(grid):
    first = grid.parse_options({"y_slack": 0.2})
    assert grid.parse_options({"y_slack": 0.2}) is first  # a study sends the same options every evaluation
    assert grid.parse_options({"y_slack": 0.3}) is not first and grid.parse_options({"y_slack": 0.3}).y_slack == 0.3
    assert grid.parse_options(None) == GridOptions()
    for _ in range(2):  # a bad value is an error every time, never a cached answer
        with pytest.raises(InputError, match="y_slack"):
            grid.parse_options({"y_slack": -1.0})


def test_mutable_options_models_are_parsed_every_call():
    class Mutable(BaseModel):
        model_config = ConfigDict(extra="forbid")
        y_slack: float = 0.5

    class MutableGrid(GridSubsystem):
        @property
        def spec(self):
            return super().spec.model_copy(update={"options_model": Mutable})

    subsystem = MutableGrid()
    assert subsystem.parse_options({"y_slack": 0.1}) is not subsystem.parse_options({"y_slack": 0.1})
