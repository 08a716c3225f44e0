"""Per-evaluation savings of the lap simulator hold the model: the same numbers, bit for bit.

Two power limits on one vehicle (the fixed-600 V motor) are tabulated in one kernel pass
(``envelope.performance_pair``), or lazily, each node when a run first reads it (what
``LapSim.simulate`` does); the kernel's parameter vector takes the motor's tables
ready-made; chassis parameters are parsed once per process. Each is held here to the code it
replaced, exactly, on the baseline and on 20 random designs.
"""

from __future__ import annotations

import dataclasses
import importlib.util
from pathlib import Path

import numpy as np
import pytest
from pydantic import ValidationError

from evmdo_lapsim import events as ev, kernel, kernel_physics as kp
from evmdo_lapsim.baseline import baseline_assembly
from evmdo_lapsim.motor import MINIMUM_EFFICIENCY, RPM_PER_RADPS
from evmdo_lapsim.parameters import chassis_parameters
from evmdo_lapsim.simulator import LapSim, Prepared


def _kernel_tests():
    """``test_lapsim_kernel`` (its 20 random designs), loaded by path: the suite imports tests as files."""
    path = Path(__file__).with_name("test_lapsim_kernel.py")
    spec = importlib.util.spec_from_file_location("_lapsim_kernel_designs", path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


_KERNEL_TESTS = _kernel_tests()
DESIGNS, random_design = _KERNEL_TESTS.DESIGNS, _KERNEL_TESTS.random_design

pytestmark = pytest.mark.skipif(not kernel.AVAILABLE, reason="numba is not importable")


def _assembly(seed: int | None, voltage_model: str):
    assembly = baseline_assembly() if seed is None else random_design(seed)
    powertrain = assembly.powertrain.model_copy(update={"motor_voltage_model": voltage_model})
    if seed is None:  # the baseline runs the endurance at its events' limit: give it its own
        powertrain = powertrain.model_copy(update={"endurance_power_limit_W": 0.55 * powertrain.power_limit_W})
    return assembly.model_copy(update={"powertrain": powertrain})


def _tables(performance) -> list[np.ndarray]:
    return [performance.drive.table, performance.brake.table, performance.steady.lateral_capability_mps2,
            np.array([performance.steady.top_speed_mps, performance.power_limit_W])]


@pytest.fixture(scope="module")
def simulator():
    return LapSim(kernel=True)


@pytest.mark.parametrize("seed", [None, *range(DESIGNS)])
def test_shared_pass_gives_the_tables_of_two(simulator, seed):
    assembly = _assembly(seed, "fixed_600V")
    shared, separate = Prepared(assembly, simulator.settings, True), Prepared(assembly, simulator.settings, True, shared=False)
    assert shared.endurance.vehicle is shared.events.vehicle and shared.endurance.brake is shared.events.brake
    for ours, theirs in ((shared.events, separate.events), (shared.endurance, separate.endurance)):
        for mine, reference in zip(_tables(ours), _tables(theirs)):
            np.testing.assert_array_equal(mine, reference)


@pytest.mark.parametrize("voltage_model", ["fixed_600V", "voltage_dependent"])
@pytest.mark.parametrize("seed", [None, *range(DESIGNS)])
def test_simulation_is_unchanged_bit_for_bit(simulator, seed, voltage_model, monkeypatch):
    assembly = _assembly(seed, voltage_model)
    ours = simulator.simulate(assembly)
    original = Prepared.__init__
    monkeypatch.setattr(Prepared, "__init__", lambda self, *args, **kwargs: original(self, *args, **{**kwargs, "shared": False,
                                                                                                     "lazy": False}))
    theirs = simulator.simulate(assembly)
    assert ours.model_dump() == theirs.model_dump()


@pytest.mark.parametrize("seed", [None, *range(0, DESIGNS, 2)])
def test_lazy_tables_hold_the_full_tables_values(simulator, seed):
    assembly = _assembly(seed, "fixed_600V")
    lazy, full = Prepared(assembly, simulator.settings, True, lazy=True), Prepared(assembly, simulator.settings, True, lazy=False)
    tables = {id(t): t for p in (lazy.events, lazy.endurance) for t in (p.drive, p.brake)}
    assert all(np.isnan(table.table).all() for table in tables.values())  # nothing tabulated before a run reads it
    simulator.simulate(assembly)  # warm
    for name, performance in (("acceleration", lazy.events), ("autocross", lazy.events), ("endurance", lazy.endurance)):
        ev.solve_run(performance, simulator.track(name, assembly.competition), 0.0, name == "endurance")
    read = [np.isfinite(table.table).mean() for table in tables.values()]
    assert all(0.0 < share < 1.0 for share in read), read  # the runs read some nodes, not all
    for mine, reference in ((lazy.events, full.events), (lazy.endurance, full.endurance)):
        tabulated = np.isfinite(mine.drive.table)
        np.testing.assert_array_equal(mine.drive.table[tabulated], reference.drive.table[tabulated])
        np.testing.assert_array_equal(mine.drive.grid(), reference.drive.table)  # the rest on demand
        np.testing.assert_array_equal(mine.brake.grid(), reference.brake.table)
        assert mine.drive.values == reference.drive.values


def test_two_vehicles_get_lazy_tables_of_their_own(simulator):
    """Under the voltage-dependent motor each power limit has its own vehicle: each lazy table tabulates
    from its own (the shared brake table from the events' vehicle), as the full tables are built."""
    assembly = _assembly(1, "voltage_dependent")
    lazy, full = Prepared(assembly, simulator.settings, True, lazy=True), Prepared(assembly, simulator.settings, True)
    assert lazy.endurance.vehicle is not lazy.events.vehicle and lazy.endurance.brake is lazy.events.brake
    assert lazy.endurance.drive.lazy[0] is lazy.endurance.vehicle and lazy.endurance.brake.lazy[0] is lazy.events.vehicle
    for name, performance in (("autocross", lazy.events), ("endurance", lazy.endurance)):
        ev.solve_run(performance, simulator.track(name, assembly.competition), 0.0, name == "endurance")
    for mine, reference in ((lazy.events, full.events), (lazy.endurance, full.endurance)):
        tabulated = np.isfinite(mine.drive.table)
        assert 0 < tabulated.sum() < tabulated.size
        np.testing.assert_array_equal(mine.drive.table[tabulated], reference.drive.table[tabulated])
        np.testing.assert_array_equal(mine.drive.grid(), reference.drive.table)
        np.testing.assert_array_equal(mine.brake.grid(), reference.brake.table)


def _reference_parameters(vehicle) -> np.ndarray:
    """The parameter vector as ``kernel.vehicle_parameters`` built it before the motor's tables were kept (v0.1 + kernel)."""
    c, tire, motor = vehicle.chassis, vehicle.chassis.tire, vehicle.motor
    grid, (torque_step, speed_step) = motor._uniform_map()
    p = np.empty(kp.PARAMETER_COUNT)
    p[[kp.MASS, kp.GRAVITY, kp.WHEEL_BASE, kp.COG_X, kp.COG_Z, kp.TRACK, kp.LLTD, kp.ROLLING, kp.RADIUS,
       kp.INVERTER, kp.AIR_DENSITY]] = (vehicle.mass_kg, c.gravity_mps2, c.wheel_base_m, vehicle.masses.cog_m[0],
                                        vehicle.masses.cog_m[2], c.track_m, c.lateral_load_transfer_front,
                                        c.rolling_resistance_coefficient, c.wheel_loaded_radius_m,
                                        c.inverter_efficiency, vehicle.aero.air_density_kgpm3)
    p[[kp.RATIO_F, kp.RATIO_R, kp.GEAR_EFF_F, kp.GEAR_EFF_R]] = (*vehicle.gear_ratio, *vehicle.gear_efficiency)
    p[[kp.FZ_REF, kp.MUX_REF, kp.MUY_REF, kp.MUX_SENS, kp.MUY_SENS]] = (
        tire.fz_reference_N, tire.mu_x_reference, tire.mu_y_reference, tire.mu_x_load_sensitivity_1pN,
        tire.mu_y_load_sensitivity_1pN)
    p[[kp.SPEED_LIMIT_RPM, kp.TORQUE_STEP, kp.MAP_SPEED_STEP, kp.MIN_EFFICIENCY, kp.RPM_PER_RADPS]] = (
        motor.speed_limit_rpm, torque_step, speed_step, MINIMUM_EFFICIENCY, RPM_PER_RADPS)
    weight, a, wheel_base, radius = vehicle.mass_kg * c.gravity_mps2, vehicle.masses.cog_m[0], c.wheel_base_m, c.wheel_loaded_radius_m
    (ratio_f, ratio_r), (efficiency_f, efficiency_r) = vehicle.gear_ratio, vehicle.gear_efficiency
    p[[kp.STATIC_F, kp.STATIC_R, kp.WEIGHT, kp.RPM_PER_MPS_F, kp.RPM_PER_MPS_R]] = (
        weight * (wheel_base - a) / wheel_base, weight * a / wheel_base, weight,
        ratio_f / radius * RPM_PER_RADPS, ratio_r / radius * RPM_PER_RADPS)
    p[[kp.DRIVE_FORCE_F, kp.DRIVE_FORCE_R, kp.REGEN_FORCE_F, kp.REGEN_FORCE_R]] = (
        ratio_f * efficiency_f / radius, ratio_r * efficiency_r / radius,
        ratio_f * (1.0 / efficiency_f) / radius, ratio_r * (1.0 / efficiency_r) / radius)
    p[[kp.TORQUE_DRIVE_F, kp.TORQUE_DRIVE_R, kp.TORQUE_REGEN_F, kp.TORQUE_REGEN_R]] = (
        1.0 / p[[kp.DRIVE_FORCE_F, kp.DRIVE_FORCE_R, kp.REGEN_FORCE_F, kp.REGEN_FORCE_R]])
    mass, cog_z = vehicle.mass_kg, vehicle.masses.cog_m[2]
    p[[kp.INV_TORQUE_STEP, kp.INV_MAP_SPEED_STEP, kp.PITCH_PER_AX, kp.ROLL_PER_AY, kp.FRONT_LATERAL, kp.REAR_LATERAL]] = (
        1.0 / torque_step, 1.0 / speed_step, mass * cog_z / wheel_base, mass * cog_z / c.track_m,
        (wheel_base - a) / wheel_base, a / wheel_base)
    p[[kp.CHAIN_F, kp.CHAIN_R]] = (c.inverter_efficiency * efficiency_f, c.inverter_efficiency * efficiency_r)
    aero = vehicle.aero
    tables = [np.ravel(np.asarray(values, dtype=float)) for values in (
        aero.speed_mps, aero.downforce_area_m2, aero.drag_area_m2, aero.front_share,
        motor.curve_speed_rpm, motor.curve_torque_Nm, grid)]
    p[kp.AERO_AT], p[kp.AERO_COUNT] = kp.PARAMETER_COUNT, tables[0].size
    p[kp.CURVE_AT], p[kp.CURVE_COUNT] = p[kp.AERO_AT] + 4 * tables[0].size, tables[4].size
    p[kp.GRID_AT], (p[kp.GRID_ROWS], p[kp.GRID_COLUMNS]) = p[kp.CURVE_AT] + 2 * tables[4].size, np.shape(grid)
    knots = tables[4]
    buckets = kp.HINT_BUCKETS_PER_KNOT * knots.size
    span = float(knots[-1] - knots[0]) if knots.size > 1 else 1.0
    starts = knots[0] + np.arange(buckets) * (span / buckets)
    hints = np.clip(np.searchsorted(knots, starts, side="right") - 1, 0, max(knots.size - 2, 0)).astype(float)
    p[kp.HINT_AT], p[kp.HINT_COUNT], p[kp.HINT_PER_RPM] = p[kp.GRID_AT] + grid.size, buckets, buckets / span
    return np.concatenate([p, *tables, hints])


@pytest.mark.parametrize("voltage_model", ["fixed_600V", "voltage_dependent"])
@pytest.mark.parametrize("seed", [None, *range(0, DESIGNS, 4)])
def test_parameter_vector_is_the_one_built_in_full(simulator, seed, voltage_model):
    prepared = Prepared(_assembly(seed, voltage_model), simulator.settings, True)
    for vehicle in {id(p.vehicle): p.vehicle for p in (prepared.events, prepared.endurance)}.values():
        fresh = dataclasses.replace(vehicle)  # no vector kept on it yet
        np.testing.assert_array_equal(kernel.vehicle_parameters(fresh), _reference_parameters(fresh))


def test_chassis_parameters_are_parsed_once_and_stay_frozen():
    overrides = {"regeneration_limit": "power_limit", "tire": {"mu_x_reference": 1.4}}
    first = chassis_parameters(overrides)
    assert chassis_parameters(dict(overrides)) is first
    assert chassis_parameters({"regeneration_limit": "charge_power"}) is not first
    assert first.tire.mu_x_reference == 1.4
    with pytest.raises(ValidationError):
        first.tire.mu_x_reference = 2.0  # frozen: sharing one parse between evaluations is safe
