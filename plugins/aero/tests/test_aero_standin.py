"""The STAND-IN aero model: calibration to thesis table 5.8 and physical invariants."""

import json
from importlib import resources

import numpy as np
import pytest

from evmdo_aero import standin
from evmdo_aero.calibration import calibration_points, predicted_forces_N, relative_residuals
from evmdo_aero.standin import StandInModel


@pytest.fixture(scope="module")
def model():
    return StandInModel.load()


def at(model, f3=0.0, r2=0.0, r3=0.0, speed=30.514, front=None, rear=None):
    static_front, static_rear = model.static_ride_heights_mm
    return {k: float(v) for k, v in model.coefficients(f3, r2, r3, speed, static_front if front is None else front,
                                                        static_rear if rear is None else rear).items()}


def test_every_table_5_8_force_within_half_a_percent(model):
    downforce, drag = relative_residuals(model, calibration_points())
    assert len(downforce) == 7
    assert np.max(np.abs(downforce)) < 0.005
    assert np.max(np.abs(drag)) < 0.005


def test_baseline_forces_reproduce_the_table(model):
    points = calibration_points()
    downforce, drag = predicted_forces_N(model, points[:1])
    assert downforce[0] == pytest.approx(2383.87, rel=5e-3)
    assert drag[0] == pytest.approx(869.53, rel=5e-3)


def test_aoa_effects_keep_the_table_signs(model):
    base = at(model)
    low_drag = at(model, 4, -4, -4)
    high_downforce = at(model, -4, 4, -4)
    assert low_drag["downforce_area_m2"] < base["downforce_area_m2"] < high_downforce["downforce_area_m2"]
    assert low_drag["drag_area_m2"] < base["drag_area_m2"] < high_downforce["drag_area_m2"]


def test_persisted_residuals_match_the_model(model):
    document = json.loads(resources.files("evmdo_aero").joinpath("data", "standin_calibrated.json").read_text())
    downforce, _ = relative_residuals(model, calibration_points())
    assert [r["downforce_rel"] for r in document["residuals"]] == pytest.approx(list(downforce), abs=1e-12)


def test_low_reynolds_lift_loss_is_monotonic_and_finite_at_standstill(model):
    speeds = np.linspace(0.0, 40.0, 41)
    lift = model.coefficients(0, 0, 0, speeds, 35, 40)["downforce_area_m2"]
    assert np.all(np.isfinite(lift)) and np.all(np.diff(lift) > 0)
    assert at(model, speed=11.611)["downforce_area_m2"] == pytest.approx(3.872, rel=2e-3)


def test_element_lift_saturates_at_its_peak():
    angles = np.linspace(0.0, 30.0, 301)
    curve = standin.element_lift_curve(angles, 15.0)
    assert np.argmax(curve) == 150
    assert np.gradient(curve, angles)[0] == pytest.approx(1.0, rel=1e-3)
    assert np.all(np.diff(np.gradient(curve, angles)) < 0)


def test_ground_effect_peaks_then_loses_close_to_the_ground():
    heights = np.linspace(0.0, 80.0, 801)
    factor = standin.ground_effect_factor(heights, 37.5, 15.0, 0.55)
    peak = heights[np.argmax(factor)]
    assert 13.0 < peak < 17.0
    assert factor[0] < factor[np.argmax(factor)] and factor[-1] < factor[np.argmax(factor)]
    assert standin.ground_effect_factor(37.5, 37.5, 15.0, 0.55) == pytest.approx(1.0)


def test_lowering_the_car_adds_downforce_until_the_floor_chokes(model):
    static = at(model)["downforce_area_m2"]
    heights = np.linspace(0.0, 60.0, 121)
    lift = model.coefficients(0, 0, 0, 30.514, heights, heights + 5.0)["downforce_area_m2"]
    best = heights[np.argmax(lift)]
    assert 3.0 < best < 25.0, best
    assert lift.max() > static and lift[0] < lift.max() - 0.1 and lift[-1] < static


def test_nose_down_pitch_moves_the_balance_forward(model):
    static = at(model)["front_downforce_share"]
    assert at(model, front=25)["front_downforce_share"] > static > at(model, front=45)["front_downforce_share"]


def test_induced_drag_grows_with_the_square_of_lift():
    assert standin.induced_drag_area_m2(2.0, 1.1, 2.0) == pytest.approx(4 * standin.induced_drag_area_m2(1.0, 1.1, 2.0))


def test_front_share_is_the_moment_balance(model):
    assert standin.front_axle_share(0.0, 1.525) == 1.0 and standin.front_axle_share(1.525, 1.525) == 0.0
    assert 0.44 < at(model)["front_downforce_share"] < 0.50
