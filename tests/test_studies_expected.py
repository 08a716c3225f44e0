"""The chapter-5 studies with the real plugins, at small budgets: the qualitative outcomes of the thesis.

Budgets here are small for CI; the full studies live in examples/studies/ (see RESULTS.md). The
studies evaluate in this process (``in_process``, as a sweep's member does): the outcomes are the
model's, the same records either way (tests/test_sweep_inline.py); real worker processes are the
claim of tests/test_study_runner.py and tests/reliability/.
"""

from pathlib import Path

import pytest

from evmdo.plugins import EvmdoPluginManager
from evmdo.study.config import load_study
from evmdo.study.runner import run_single

STUDIES = Path(__file__).resolve().parents[1] / "examples" / "studies"
VEHICLE_PLUGINS = ["aero", "accumulator", "geartrain", "lapsim"]


@pytest.fixture(scope="module")
def manager():
    return EvmdoPluginManager(selected=VEHICLE_PLUGINS)


@pytest.fixture(scope="module")
def outcomes(manager, tmp_path_factory):
    cache = {}

    def run(name: str, budget: int):
        if name not in cache:
            config, baseline = load_study(STUDIES / f"{name}.yaml", [f"budget={budget}", "workers=1"])
            cache[name] = run_single(config, baseline, manager, tmp_path_factory.mktemp(name), progress=False, in_process=True)
        return cache[name]
    return run


def drag_area(outcome) -> float:
    return outcome.best["subsystems"]["aero"]["outputs"]["drag_area_m2"]


def downforce_area(outcome) -> float:
    return outcome.best["subsystems"]["aero"]["outputs"]["downforce_area_m2"]


def baseline_aero(manager):
    return manager.subsystem("aero").evaluate({"alpha_f3_deg": 0.0, "alpha_r2_deg": 0.0, "alpha_r3_deg": 0.0}).outputs


def test_acceleration_picks_low_drag_angles_and_beats_the_baseline(outcomes, manager):
    outcome = outcomes("acceleration_battery1", 120)
    assert outcome.best["events"]["acceleration"]["score"] > outcome.baseline["events"]["acceleration"]["score"]
    assert drag_area(outcome) < baseline_aero(manager)["drag_area_m2"]


def test_skidpad_picks_low_ratios_and_downforce_angles(outcomes, manager):
    outcome = outcomes("skidpad_battery1", 120)
    variables = outcome.best["variables"]
    assert variables["gear_ratio_front_target"] < 10 and variables["gear_ratio_rear_target"] < 10
    assert downforce_area(outcome) > baseline_aero(manager)["downforce_area_m2"]
    assert outcome.best["events"]["skidpad"]["score"] > outcome.baseline["events"]["skidpad"]["score"]


@pytest.mark.xfail(strict=True, reason="at budget 120 the study stops at a local optimum (80 kW, front ratio at "
                   "its 20 bound, efficiency 89.9) on the stand-in lap and on the real 2016 Lincoln lap alike; the "
                   "10 kW region scores 95.8 (95.2 on the real lap) when the study holds P_limit there")
def test_efficiency_drives_the_power_limit_down(outcomes):
    outcome = outcomes("efficiency_battery2", 120)
    assert outcome.best["variables"]["endurance_power_limit_W"] < 20_000  # lower bound 10 kW


def test_efficiency_cuts_drag_and_the_energy_per_lap(outcomes, manager):
    outcome = outcomes("efficiency_battery2", 120)
    assert drag_area(outcome) < baseline_aero(manager)["drag_area_m2"]
    best, base = outcome.best["events"]["endurance"], outcome.baseline["events"]["endurance"]
    assert (best["energy_used_Wh"] - best["energy_regenerated_Wh"]) / best["laps_completed"] < \
        (base["energy_used_Wh"] - base["energy_regenerated_Wh"]) / base["laps_completed"]
    assert outcome.best["events"]["efficiency"]["score"] > outcome.baseline["events"]["efficiency"]["score"]


def test_all_events_beats_the_baseline_and_resembles_the_endurance_optimum(outcomes):
    everything = outcomes("all_events_battery2", 200)
    endurance = outcomes("endurance_battery2", 200)
    assert everything.best["total_score"] > everything.baseline["total_score"]
    # endurance carries 275 of the 675 points: its optimum is nearly the all-events optimum
    assert everything.best["events"]["endurance"]["score"] == pytest.approx(
        endurance.best["events"]["endurance"]["score"], rel=0.02)
