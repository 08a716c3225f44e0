"""Aero evaluation at a state, the aero map for the lap simulator, and the local optimizer."""

import numpy as np
import pytest

from evmdo.contracts import AeroMap, Targets
from evmdo.errors import InputError
from evmdo_aero.aeromap import interpolate_map
from evmdo_aero.settings import load_settings
from evmdo_aero.subsystem import AeroSubsystem

BASELINE = {"alpha_f3_deg": 0.0, "alpha_r2_deg": 0.0, "alpha_r3_deg": 0.0}

# Heave springs and motion ratios of table 3.1: what the lap simulator lowers the car with.
SPRING_N_PER_M = {"front": 52538.0505, "rear": 61294.3923}
MOTION_RATIO = {"front": 1.25, "rear": 1.2823}


@pytest.fixture(scope="module")
def aero():
    return AeroSubsystem()


@pytest.fixture(scope="module")
def aero_map(aero):
    return aero.vehicle_contribution(aero.evaluate(BASELINE), "aero").aero_map


def test_default_state_is_the_calibration_point(aero):
    outputs = aero.evaluate(BASELINE).outputs
    assert outputs["downforce_N"] == pytest.approx(2383.87, rel=0.01)
    assert outputs["drag_N"] == pytest.approx(869.53, rel=0.01)
    assert outputs["downforce_area_m2"] == pytest.approx(4.18, rel=0.01)
    assert 0.44 < outputs["front_downforce_share"] < 0.50


def test_state_sets_speed_and_attitude(aero):
    slow = aero.evaluate(BASELINE, {"speed_mps": 41.80 / 3.6}).outputs
    assert slow["downforce_N"] == pytest.approx(319.72, rel=0.01)
    lowered = aero.evaluate(BASELINE, {"ride_height_front_mm": 20.0, "ride_height_rear_mm": 25.0}).outputs
    assert lowered["downforce_area_m2"] > aero.evaluate(BASELINE).outputs["downforce_area_m2"]


@pytest.mark.parametrize("state, key", [({"speed": 3.0}, "speed"), ({"speed_mps": 90.0}, "speed_mps"),
                                        ({"ride_height_front_mm": "low"}, "ride_height_front_mm")])
def test_bad_state_names_the_key(aero, state, key):
    with pytest.raises(InputError, match=key):
        aero.evaluate(BASELINE, state)


def test_map_is_a_core_contract_covering_the_lapsim_range(aero_map):
    assert isinstance(aero_map, AeroMap)
    AeroMap.model_validate(aero_map.model_dump())
    settings = load_settings()
    assert aero_map.speed_mps[0] == 0.0 and aero_map.speed_mps[-1] >= 40.0
    assert aero_map.static_ride_height_front_mm == settings.static_ride_height_front_mm
    # Hooke's law on the heave springs at 35 m/s, motion ratio applied either way round
    downforce = 0.5 * 1.225 * 35.0**2 * 4.6
    for axle, share in (("front", 0.5), ("rear", 0.5)):
        wheel_rates = (SPRING_N_PER_M[axle] * MOTION_RATIO[axle] ** 2, SPRING_N_PER_M[axle] / MOTION_RATIO[axle] ** 2)
        static = getattr(aero_map, f"static_ride_height_{axle}_mm")
        heights = getattr(aero_map, f"ride_height_{axle}_mm")
        deepest = static - 1000.0 * downforce * share / min(wheel_rates)
        assert heights[0] <= max(deepest, 0.0) and heights[-1] >= static


def test_map_interpolation_error_is_small(aero, aero_map):
    rng = np.random.default_rng(5)
    states = np.column_stack([rng.uniform(0, 40, 300), rng.uniform(0, 60, 300), rng.uniform(0, 60, 300)])
    direct = aero.surrogate.predict(np.column_stack([np.zeros((300, 3)), states]))
    for name in ("downforce_area_m2", "drag_area_m2", "front_downforce_share"):
        interpolated = interpolate_map(aero_map, name, *states.T)
        span = np.ptp(direct[name])
        assert np.max(np.abs(interpolated - direct[name])) < 0.01 * span, name


def test_map_at_grid_nodes_is_the_surrogate(aero, aero_map):
    i, j, k = 6, 7, 8
    state = {"speed_mps": aero_map.speed_mps[i], "ride_height_front_mm": aero_map.ride_height_front_mm[j],
             "ride_height_rear_mm": aero_map.ride_height_rear_mm[k]}
    outputs = aero.evaluate(BASELINE, state).outputs
    assert aero_map.downforce_area_m2[i][j][k] == pytest.approx(outputs["downforce_area_m2"], rel=1e-9)


def test_other_roles_get_nothing(aero):
    assert aero.vehicle_contribution(aero.evaluate(BASELINE), "accumulator") is None


def test_max_downforce_beats_the_baseline_within_the_drag_target(aero):
    response = aero.optimize(Targets(values={"drag_area_target_m2": 1.53}, budget=60))
    base = aero.evaluate(BASELINE).outputs
    assert response.feasible
    assert response.outputs["drag_area_m2"] <= 1.53 + 1e-9
    assert response.outputs["downforce_area_m2"] > base["downforce_area_m2"]


def test_max_lift_to_drag_objective_and_reference_state(aero):
    targets = Targets(options={"objective": "max_lift_to_drag", "speed_mps": 20.0}, budget=60)
    response = aero.optimize(targets)
    base = aero.evaluate(BASELINE, {"speed_mps": 20.0}).outputs
    assert response.objective == pytest.approx(-response.outputs["downforce_area_m2"] / response.outputs["drag_area_m2"])
    assert -response.objective > base["downforce_area_m2"] / base["drag_area_m2"]
    assert response.outputs == aero.evaluate(response.design, {"speed_mps": 20.0}).outputs


def test_augmented_lagrangian_targets_are_priced_not_constrained(aero):
    targets = Targets(values={"drag_area_target_m2": 1.2}, weights={"drag_area_target_m2": 1.0}, budget=30)
    response = aero.optimize(targets)
    assert response.feasible and "drag_area_target_m2" in response.target_deviation


def test_bad_options_and_solver_are_input_errors(aero):
    with pytest.raises(InputError, match="options.objective"):
        aero.optimize(Targets(options={"objective": "fastest"}))
    with pytest.raises(InputError, match="options.colour"):
        aero.optimize(Targets(options={"colour": 1}))
    with pytest.raises(InputError, match="solver"):
        aero.optimize(Targets(solver="simplex"))
