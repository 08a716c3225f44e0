"""Analytic cases and invariants of the lap simulator (synthetic tracks, no shipped-track dependence)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from evmdo.contracts import AeroMap, MassItem, VehicleContribution
from evmdo_lapsim.baseline import baseline_assembly
from evmdo_lapsim.simulator import LapSim
from evmdo_lapsim.synthetic import SyntheticTrack, arcs

G = 9.81
THESIS_ACCELERATION_SEGMENTS = np.concatenate([np.full(200, 0.005), np.full(500, 0.01), np.full(690, 0.1)])
# A closed stand-in lap: straights, hairpins, a slalom and a sweeper (lengths m, radii m).
TEST_LAP = arcs([(60, 0), (28.6, 9.1), (40, 0), (20, 15), (20, -15), (20, 15), (50, 0), (47.1, 15), (30, 0),
                 (70.7, 22.5), (45, 0), (28.6, -9.1), (25, 0), (62.8, 20)], step_m=0.5, closed=True, name="test lap")


def synthetic_loader(name: str, resolution_m=None):
    if name == "acceleration":
        return SyntheticTrack(THESIS_ACCELERATION_SEGMENTS, np.zeros(THESIS_ACCELERATION_SEGMENTS.size), name=name)
    if name == "autocross":
        return SyntheticTrack(TEST_LAP.segment_length_m, TEST_LAP.curvature_1pm, name=name, closed=False)
    return TEST_LAP


@pytest.fixture(scope="module")
def simulator() -> LapSim:
    return LapSim(track_loader=synthetic_loader)


def idealised(mu: float, **chassis):
    """Constant friction, no aero, no load sensitivity, no rolling resistance, ample power and torque."""
    assembly = baseline_assembly(power_limit_W=1e9, endurance_power_limit_W=1e9)
    assembly.components["aero"] = VehicleContribution(role="aero", aero_map=AeroMap.constant(0.0, 0.0))
    battery = assembly.components["accumulator"].battery.model_copy(update={"discharge_power_W": 1e10})
    assembly.components["accumulator"] = VehicleContribution(role="accumulator", battery=battery)
    assembly.chassis = {"rolling_resistance_coefficient": 0.0,
                        "tire": {"mu_x_reference": mu, "mu_y_reference": mu, "mu_x_load_sensitivity_1pN": 0.0,
                                 "mu_y_load_sensitivity_1pN": 0.0},
                        "motor": {"torque_scale": 10.0, "speed_limit_rpm": 40000.0}, "gravity_mps2": G, **chassis}
    return assembly


@pytest.mark.parametrize("mu", [1.0, 1.6])
def test_skidpad_speed_is_sqrt_mu_g_r(simulator, mu):
    speed = simulator.simulate(idealised(mu), ["skidpad"]).events.skidpad.speed_kmh / 3.6
    assert speed == pytest.approx(math.sqrt(mu * G * 9.125), rel=1e-3)


@pytest.mark.parametrize("mu", [1.0, 1.5])
def test_traction_limited_awd_straight(simulator, mu):
    result = simulator.simulate(idealised(mu), ["acceleration"]).events.acceleration
    assert result.time_s == pytest.approx(math.sqrt(2 * 75.0 / (mu * G)), rel=1e-3)
    assert result.top_speed_kmh / 3.6 == pytest.approx(math.sqrt(2 * mu * G * 75.0), rel=1e-3)


def test_more_downforce_at_equal_drag_never_slows_the_skidpad(simulator):
    speeds = []
    for downforce in (0.0, 2.0, 4.18, 6.0):
        assembly = baseline_assembly()
        assembly.components["aero"] = VehicleContribution(role="aero", aero_map=AeroMap.constant(downforce, 1.52, 0.5))
        speeds.append(simulator.simulate(assembly, ["skidpad"]).events.skidpad.speed_kmh)
    assert all(b >= a for a, b in zip(speeds, speeds[1:])) and speeds[-1] > speeds[0]


def test_a_higher_power_limit_never_slows_acceleration(simulator):
    times = [simulator.simulate(baseline_assembly(power_limit_W=p), ["acceleration"]).events.acceleration.time_s
             for p in (30e3, 50e3, 80e3, 120e3)]
    assert all(b <= a for a, b in zip(times, times[1:])) and times[-1] < times[0]


def test_a_heavier_car_is_never_faster(simulator):
    events = ["acceleration", "skidpad", "autocross", "endurance"]
    light = simulator.simulate(baseline_assembly(), events).events
    heavy_assembly = baseline_assembly()
    heavy_assembly.components["ballast"] = VehicleContribution(
        role="ballast", masses=[MassItem(name="ballast", mass_kg=25.0, cog_m=(0.7015, 0.5588, 0.30))])
    heavy = simulator.simulate(heavy_assembly, events).events
    assert heavy.acceleration.time_s > light.acceleration.time_s
    assert heavy.skidpad.time_s > light.skidpad.time_s
    assert heavy.autocross.time_s > light.autocross.time_s
    assert heavy.endurance.average_lap_s > light.endurance.average_lap_s


def test_rpm_limit_sets_the_top_speed(simulator):
    result = simulator.simulate(baseline_assembly(), ["acceleration"]).events.acceleration
    rpm_limited = 20000 / 13.947 * 2 * math.pi / 60 * 0.2032 * 3.6
    assert result.top_speed_kmh == pytest.approx(rpm_limited, rel=1e-6)
    assert rpm_limited == pytest.approx(109.85, abs=0.01)
