"""The nested coordinator: targets down, responses up, infeasibility reaches NOMAD."""

import math

import pytest

from evmdo.atc import NestedATC, SubsystemLink
from evmdo.contracts import RealVariable
from evmdo_test_support.toy_plugin import Cylinder

# Cost of a tank system: a bigger volume earns revenue, the tank's area costs material.
PRICE_PER_M3, COST_PER_M2 = 10.0, 3.0


def analysis(x, responses):
    tank = responses["tank"]
    return -(PRICE_PER_M3 * tank.outputs["volume_m3"] - COST_PER_M2 * tank.outputs["area_m2"]), {}, None


def make_coordinator(upper=6.0, budget=None):
    link = SubsystemLink(role="tank", subsystem=Cylinder(), targets={"volume_target_m3": "volume"}, budget=budget)
    return NestedATC([RealVariable(name="volume", lower=0.05, upper=upper, unit="m^3")], [link], analysis)


def test_targets_go_down_and_deviations_come_up():
    coordinator = make_coordinator(budget=500)
    evaluation = coordinator.evaluate({"volume": 1.0})
    response = evaluation.responses["tank"]
    assert evaluation.targets["tank"].values == {"volume_target_m3": 1.0}
    assert response.feasible and abs(response.target_deviation["volume_target_m3"]) <= 0.01 + 1e-9
    radius, height = response.design["radius_m"], response.design["height_m"]
    assert math.isclose(height, 2 * radius, rel_tol=0.05)  # min-area cylinder: h = 2 r


def test_unmeetable_targets_become_constraints():
    coordinator = make_coordinator(upper=9.0)
    evaluation = coordinator.evaluate({"volume": 8.0})  # the largest cylinder holds 2 pi = 6.28 m^3
    assert not evaluation.feasible
    assert evaluation.constraints["tank_violation"] > 0


def test_system_optimum_matches_the_analytic_one():
    # With the min-area cylinder, profit(V) = 10 V - 3 k V^(2/3), k = 3 (2 pi)^(1/3), is convex in
    # V^(1/3): its stationary point is a minimum, so the optimum is the largest allowed volume.
    coordinator = make_coordinator(upper=6.0)
    result = coordinator.optimize({"volume": 1.0}, budget=15, seed=0)
    assert result.feasible and not result.failures
    assert coordinator.decode(result.x_best)["volume"] == 6.0
    k = 3 * (2 * math.pi) ** (1 / 3)
    assert result.f_best == pytest.approx(-(PRICE_PER_M3 * 6.0 - COST_PER_M2 * k * 6.0 ** (2 / 3)), rel=0.06)  # inner NOMAD budget 150
