"""Pareto fronts: the non-dominated filter, the knee, DMulti-MADS on an analytic front, a toy study."""

import json
import math
import shutil
from pathlib import Path

import numpy as np
import pytest

from evmdo.optimize import nomad_minimize
from evmdo.optimize.pareto import distance_to_curve, knee_index, non_dominated
from evmdo.study.config import load_study
from evmdo.study.runner import run_study
from evmdo.testing import blocked_plugin_manager
from evmdo_test_support import toy_vehicle

TOY_PARETO = Path(__file__).parent / "data" / "toy_pareto.yaml"
#: The largest distance of a computed front point to the analytic front, in objective units
#: (both objectives span [0, 4]): 2.5 % of the range. DMulti-MADS reaches 0.056-0.061 in 300
#: evaluations over seeds 0-2 (0.07-0.84 in 150: its last points stay in the front's sparse ends).
FRONT_DISTANCE_BOUND = 0.1
#: Half the front points lie this close to it (0.0005-0.0012 measured).
FRONT_MEDIAN_BOUND = 0.005


def test_the_filter_keeps_exactly_the_non_dominated_points_once():
    points = np.array([[1, 5], [2, 3], [3, 3], [2, 3], [4, 1], [5, 0], [5, 5], [1.5, 4]], dtype=float)
    assert non_dominated(points).tolist() == [True, True, False, False, True, True, False, True]


def test_the_filter_agrees_with_a_brute_force_check_on_random_points():
    rng = np.random.default_rng(3)
    points = rng.integers(0, 6, size=(300, 3)).astype(float)  # many ties and duplicates
    keep = non_dominated(points)
    for i, p in enumerate(points):
        dominated = any(np.all(q <= p) and np.any(q < p) for q in points)
        duplicate = any(np.array_equal(points[j], p) for j in range(i))
        assert keep[i] == (not dominated and not duplicate)


def test_the_knee_is_the_point_farthest_from_the_line_between_the_extremes():
    # front of a quarter circle, shifted and scaled: the knee is the 45 degree point
    angles = np.linspace(0, np.pi / 2, 91)
    front = np.column_stack([10 + 3 * (1 - np.cos(angles)), 200 + 50 * (1 - np.sin(angles))])
    assert knee_index(front) == 45
    # the same definition written out: distance to the segment between the normalised extremes
    normal = (front - front.min(axis=0)) / np.ptp(front, axis=0)
    assert knee_index(front) == int(np.argmax((1 - normal.sum(axis=1)) / math.sqrt(2)))
    assert knee_index(front[:1]) == 0


def _analytic_front(samples: int = 2001) -> np.ndarray:
    f1 = np.linspace(0.0, 4.0, samples)
    return np.column_stack([f1, (np.sqrt(f1) - 2.0) ** 2])


def test_dmultimads_finds_the_analytic_front_of_two_paraboloids():
    # f1 = x^2 + y^2, f2 = (x-2)^2 + y^2: the front is y = 0, 0 <= x <= 2, i.e. f2 = (sqrt(f1) - 2)^2
    evaluated = []

    def blackbox(point):
        x, y = point
        values = [x * x + y * y, (x - 2) ** 2 + y * y]
        evaluated.append(values)
        return values, []

    result = nomad_minimize(blackbox, [0.5, 1.5], [-3.0, -3.0], [3.0, 3.0], n_objectives=2, budget=300, seed=0)
    computed = np.array(evaluated)[non_dominated(np.array(evaluated))]
    assert len(computed) >= 30
    distance = distance_to_curve(computed, _analytic_front())
    assert distance.max() < FRONT_DISTANCE_BOUND and np.median(distance) < FRONT_MEDIAN_BOUND
    assert computed[:, 0].min() < 0.2 and computed[:, 1].min() < 0.2  # it reaches both ends
    nomad_front = np.array([f for _, f in result.front])
    assert len(nomad_front) >= 10 and distance_to_curve(nomad_front, _analytic_front()).max() < FRONT_DISTANCE_BOUND


@pytest.fixture
def manager():
    return blocked_plugin_manager(toy_vehicle)


def test_a_toy_pareto_study_finds_its_analytic_front_and_reports_the_knee(manager, tmp_path):
    config, baseline = load_study(TOY_PARETO)
    outcome = run_study(config, baseline, manager, tmp_path / "run", progress=False)
    data = outcome.as_json()
    front = np.array([[p["objectives"]["accel_endurance"], p["objectives"]["efficiency_points"]] for p in data["pareto"]])
    assert len(front) >= 10
    # accel_endurance = 297.61 + (100 - efficiency) / 2 on the front (ratio 11.9, any power limit);
    # in 300 evaluations (20 of them a Latin-hypercube sample) a few points keep a ratio 0.9 off
    # (0.81 points below, 0.3 % of the scale); the median point is 0.05 points below
    below = (297.61 + (100 - front[:, 1]) / 2) - front[:, 0]
    assert below.max() < 1.0 and np.median(below) < 0.1
    assert front[:, 1].max() > 85 and front[:, 1].min() < 30  # spans most of the power range
    assert set(data["pareto"][0]) == {"variables", "objectives"} and set(data["pareto"][0]["variables"]) == {"ratio_target",
                                                                                                                 "power_W"}
    knee = data["pareto"][data["pareto_knee"]]
    assert data["best"]["variables"]["power_W"] == pytest.approx(knee["variables"]["power_W"])
    assert (tmp_path / "run" / "pareto.csv").is_file() and (tmp_path / "run" / "pareto.png").is_file()
    json.dumps(data)


@pytest.fixture(scope="module")
def recorded_40(tmp_path_factory) -> Path:
    """The toy Pareto study recorded at budget 40, for the tests that read it (a test that resumes it
    resumes a copy)."""
    run = tmp_path_factory.mktemp("pareto") / "run"
    config, baseline = load_study(TOY_PARETO, ["budget=40"])
    run_study(config, baseline, blocked_plugin_manager(toy_vehicle), run, progress=False)
    return run


def test_the_report_of_a_pareto_study_has_its_front(manager, recorded_40, tmp_path):
    from evmdo.study.report import write_report
    text = write_report(recorded_40, manager, tmp_path / "report").read_text()
    assert "## Pareto front" in text and "knee #" in text and (tmp_path / "report" / "pareto.png").is_file()


@pytest.mark.parametrize("override, message", [
    ("objectives.1.quantity=gear.no_such_output", "gear.no_such_output"),
    ("objectives.1.quantity=simulation.endurance.no_such_quantity", "simulation.endurance.no_such_quantity"),
])
def test_an_objective_nobody_provides_is_one_line_naming_file_key_and_value(manager, tmp_path, override, message):
    from evmdo.errors import InputError
    config, baseline = load_study(TOY_PARETO, [])
    data = config.model_dump()
    index, _, value = override.partition("=")
    data["objectives"][1] = {**data["objectives"][1], "quantity": value, "points": None}
    config = type(config).model_validate(data)
    with pytest.raises(InputError) as error:
        run_study(config, baseline, manager, tmp_path / "run", progress=False, source=str(TOY_PARETO))
    text = str(error.value)
    assert str(TOY_PARETO) in text and "objectives.1.quantity" in text and message in text and "\n" not in text
    assert not (tmp_path / "run").exists()


def test_a_resumed_pareto_study_replays_its_records_and_goes_on(manager, recorded_40, tmp_path):
    shutil.copytree(recorded_40, tmp_path / "run")
    longer, baseline = load_study(TOY_PARETO, ["budget=80"])
    resumed = run_study(longer, baseline, manager, tmp_path / "run", progress=False, resume=True)
    fresh = run_study(longer, baseline, manager, tmp_path / "fresh", progress=False)
    assert resumed.replayed == 40 and resumed.evaluations == 80
    assert resumed.as_json()["pareto"] == fresh.as_json()["pareto"]
