"""The compiled kernel against the numpy reference: every event time and energy within 0.1 %.

On the thesis baseline and on 20 random designs (battery, gear trains, ride-height-dependent
aero, power limits, regeneration mode, added masses, drag increments, auxiliary loads), on the
shipped courses at the shipped 0.5 m resolution. The kernel also runs with the JIT disabled.
"""

from __future__ import annotations

import contextlib
import io
import json
import os
import subprocess
import sys

import numpy as np
import pytest

from evmdo.contracts import (
    AeroIncrement,
    AeroMap,
    AuxiliaryLoad,
    BatteryProperties,
    GearTrainProperties,
    MassItem,
    PowertrainSettings,
    VehicleAssembly,
    VehicleContribution,
)
from evmdo_lapsim.baseline import baseline_assembly
from evmdo_lapsim.simulator import LapSim

RELATIVE = 1e-3
DESIGNS = 20


def random_aero_map(rng: np.random.Generator) -> AeroMap:
    """A map that varies with speed and both ride heights (so the ride-height fixed point matters)."""
    speeds, front, rear = [0.0, 15.0, 40.0], [20.0, 30.0, 40.0], [25.0, 35.0, 45.0]
    base_lift, base_drag = rng.uniform(2.0, 5.0), rng.uniform(1.0, 1.8)
    shape = (len(speeds), len(front), len(rear))
    lift = base_lift * (1.0 + 0.15 * rng.uniform(-1, 1, shape))
    drag = base_drag * (1.0 + 0.10 * rng.uniform(-1, 1, shape))
    share = np.clip(0.5 + 0.08 * rng.uniform(-1, 1, shape), 0.3, 0.7)
    return AeroMap(speed_mps=speeds, ride_height_front_mm=front, ride_height_rear_mm=rear,
                   downforce_area_m2=lift.tolist(), drag_area_m2=drag.tolist(), front_downforce_share=share.tolist(),
                   static_ride_height_front_mm=35.0, static_ride_height_rear_mm=40.0, source="random test map")


def random_design(seed: int) -> VehicleAssembly:
    rng = np.random.default_rng(seed)
    battery = BatteryProperties(voltage_V=rng.uniform(350, 600), energy_Wh=rng.uniform(4000, 9000),
                                discharge_power_W=rng.uniform(60e3, 200e3), charge_power_W=rng.uniform(15e3, 60e3),
                                mass_kg=rng.uniform(30, 70), cog_m=(rng.uniform(0.6, 1.2), 0.0, rng.uniform(0.15, 0.3)))
    gears = [GearTrainProperties(gear_ratio=rng.uniform(8, 18), mass_kg=rng.uniform(3, 7), efficiency=rng.uniform(0.93, 0.99))
             for _ in range(2)]
    extras = VehicleContribution(role="cooling", contributor="test",
                                 masses=[MassItem(name="radiator", mass_kg=rng.uniform(0, 8), cog_m=(1.0, 0.0, 0.3))],
                                 aero_increments=[AeroIncrement(name="radiator", drag_area_m2=rng.uniform(0, 0.1),
                                                                downforce_area_m2=rng.uniform(-0.1, 0.2),
                                                                front_downforce_share=rng.uniform(0.3, 0.7))],
                                 auxiliary_loads=[AuxiliaryLoad(name="pumps", power_W=rng.uniform(0, 800))])
    components = {"accumulator": VehicleContribution(role="accumulator", battery=battery),
                  "geartrain_front": VehicleContribution(role="geartrain_front", gear_train=gears[0]),
                  "geartrain_rear": VehicleContribution(role="geartrain_rear", gear_train=gears[1]),
                  "aero": VehicleContribution(role="aero", aero_map=random_aero_map(rng)), "cooling": extras}
    power = rng.uniform(50e3, 80e3)
    return VehicleAssembly(components=components,
                           powertrain=PowertrainSettings(power_limit_W=power, endurance_power_limit_W=power * rng.uniform(0.6, 1.0)),
                           chassis={"regeneration_limit": "power_limit" if seed % 2 else "charge_power"})


def figures(result) -> dict[str, float]:
    """Every event time, speed, energy and score, and the endurance loads, flattened."""
    out = {}
    for event in ("acceleration", "skidpad", "autocross", "endurance", "efficiency"):
        for key, value in getattr(result.events, event).model_dump().items():
            out[f"{event}.{key}"] = float(value)
    for event, loads in result.loads.items():
        for key, value in loads.model_dump().items():
            out[f"loads.{event}.{key}"] = float(value)
    return out


def assert_equivalent(compiled: dict[str, float], reference: dict[str, float]) -> None:
    assert compiled.keys() == reference.keys()
    off = {key: (compiled[key], reference[key]) for key in reference
           if compiled[key] != pytest.approx(reference[key], rel=RELATIVE, abs=1e-9)}
    assert not off, off


@pytest.fixture(scope="module")
def simulators():
    return LapSim(kernel=True), LapSim(kernel=False)


@pytest.mark.parametrize("seed", [None, *range(DESIGNS)])
def test_kernel_matches_reference(simulators, seed):
    compiled, reference = simulators
    assembly = baseline_assembly() if seed is None else random_design(seed)
    assert_equivalent(figures(compiled.simulate(assembly)), figures(reference.simulate(assembly)))


def test_kernel_speed_traces_match_reference(simulators):
    compiled, reference = simulators
    assembly = random_design(3)
    fast, slow = (simulator.simulate(assembly, ["autocross"], traces=True).traces["autocross"] for simulator in simulators)
    np.testing.assert_allclose(fast.speed_mps, slow.speed_mps, rtol=1e-6)
    np.testing.assert_allclose(fast.braking_speed_mps, slow.braking_speed_mps, rtol=1e-6)


SHORT_RUN = """
import json
from evmdo_lapsim.baseline import baseline_assembly
from evmdo_lapsim.simulator import LapSim
from evmdo_lapsim.synthetic import arcs
lap = arcs([(60, 0), (28.6, 9.1), (40, 0), (47.1, 15), (30, 0)], step_m=1.0, closed=True, name="short lap")
result = LapSim(track_loader=lambda name, resolution_m=None: lap, kernel={kernel}).simulate(baseline_assembly(),
                                                                                          ["autocross", "endurance"])
print(json.dumps([result.events.autocross.time_s, result.events.endurance.energy_used_Wh]))
"""


def test_kernel_runs_with_the_jit_disabled():
    """NUMBA_DISABLE_JIT=1 (debugging) runs the same kernel code as Python, with the same results.

    Only the interpreted kernel needs a process of its own (numba reads the variable at import); the
    numpy reference it is compared with runs the same script here, where numba plays no part."""
    env = {**os.environ, "NUMBA_DISABLE_JIT": "1"}
    done = subprocess.run([sys.executable, "-c", SHORT_RUN.format(kernel=True)], env=env, capture_output=True,
                          text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    interpreted = json.loads(done.stdout.strip().splitlines()[-1])
    printed = io.StringIO()
    with contextlib.redirect_stdout(printed):
        exec(SHORT_RUN.format(kernel=False), {})
    reference = json.loads(printed.getvalue().strip().splitlines()[-1])
    assert interpreted == pytest.approx(reference, rel=RELATIVE)


@pytest.mark.parametrize("seed", range(5))
def test_compiled_ride_heights_match_reference(seed):
    """The aero fixed point (ride heights against downforce) solved by the kernel and by numpy."""
    from evmdo_lapsim.vehicle import build_vehicle

    assembly = random_design(seed)
    fast, slow = (build_vehicle(assembly, 1.0, compiled=flag).aero for flag in (True, False))
    for name in ("ride_height_front_mm", "ride_height_rear_mm", "downforce_area_m2", "drag_area_m2", "front_share"):
        np.testing.assert_allclose(getattr(fast, name), getattr(slow, name), rtol=1e-6, atol=1e-6, err_msg=name)
