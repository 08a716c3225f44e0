"""The voltage-dependent motor and the sagging pack (issue 14 item 4), checked analytically.

At the reference voltage the model is the shipped tables; the base speed scales linearly with
the DC-link voltage; above it the torque falls under the 600 V curve; the pack's terminal
current solves P = V I with V = V_oc - I R; energy is conserved (cells = terminals + I^2 R);
the thesis's fixed_600V reading is bit-identical whatever the pack publishes.
"""

from __future__ import annotations

import numpy as np
import pytest

from evmdo.contracts import BatteryProperties
from evmdo_lapsim import events as ev, kernel, runs as lapsim_runs
from evmdo_lapsim.baseline import BASELINE_BATTERY, baseline_assembly
from evmdo_lapsim.energy import SegmentEnergy
from evmdo_lapsim.loads import chain_losses_W, run_loads
from evmdo_lapsim.motor import MotorModel
from evmdo_lapsim.motor_voltage import motor_at_voltage
from evmdo_lapsim.parameters import chassis_parameters
from evmdo_lapsim.sag import dc_link_voltage_V, pack_current_A, with_pack_losses
from evmdo_lapsim.simulator import LapSim, Prepared

FLAT_TORQUE_NM = 21.0  # motor_torque.csv: flat from 2 000 to 16 000 rpm at 600 V


@pytest.fixture(scope="module")
def motor() -> MotorModel:
    return MotorModel.from_parameters(chassis_parameters().motor)


def base_speed_rpm(model: MotorModel) -> float:
    """Highest speed at which the model still gives the flat (current-limited) torque."""
    speeds = np.linspace(2000.0, model.speed_limit_rpm, 18001)
    flat = np.isclose(model.peak_torque(speeds), FLAT_TORQUE_NM, rtol=0, atol=1e-9)
    return float(speeds[flat][-1])


def test_at_and_above_the_reference_voltage_the_model_is_the_shipped_motor(motor):
    for voltage in (600.0, 650.0):
        assert motor_at_voltage(motor, voltage) is motor
    nearly = motor_at_voltage(motor, 600.0 * (1 - 1e-12))  # the scaling path itself, at k -> 1
    speeds = np.linspace(0.0, motor.speed_limit_rpm, 2001)
    assert np.allclose(nearly.peak_torque(speeds), motor.peak_torque(speeds), rtol=1e-9, atol=1e-9)
    torques = np.linspace(0.0, 22.3, 50)[:, None]
    assert np.allclose(nearly.efficiency(torques, speeds[None, :]), motor.efficiency(torques, speeds[None, :]), atol=1e-9)


@pytest.mark.parametrize("voltage", [300.0, 450.0, 540.0])
def test_base_speed_scales_linearly_with_the_voltage(motor, voltage):
    moved = motor_at_voltage(motor, voltage)
    assert base_speed_rpm(moved) == pytest.approx(16000.0 * voltage / 600.0, abs=1.0)
    assert base_speed_rpm(motor) == pytest.approx(16000.0, abs=1.0)


def test_above_base_speed_a_lower_voltage_gives_less_torque_and_below_it_the_same(motor):
    moved = motor_at_voltage(motor, 450.0)  # base speed 12 000 rpm
    below, above = np.array([500.0, 1500.0, 6000.0, 11900.0]), np.array([12500.0, 14000.0, 16500.0, 18000.0, 19900.0])
    assert np.array_equal(moved.peak_torque(below), motor.peak_torque(below))
    assert np.all(moved.peak_torque(above) < motor.peak_torque(above) - 0.1)
    # the voltage-limited envelope is a function of n / V: 450 V at n is 600 V at 4n/3
    n = np.array([13000.0, 14000.0, 15000.0])
    assert np.allclose(moved.peak_torque(n), motor.peak_torque(n * 600.0 / 450.0), atol=1e-9)
    assert moved.peak_torque(np.array([20000.0 * 1.0001]))[0] == 0.0  # the mechanical limit stays


def test_the_efficiency_loses_only_the_field_weakening_term_above_the_new_base_speed(motor):
    moved = motor_at_voltage(motor, 450.0)
    torque = np.full(3, 10.0)
    low = np.array([3000.0, 8000.0, 11500.0])
    assert np.allclose(moved.efficiency(torque, low), motor.efficiency(torque, low), atol=1e-12)
    high = np.array([13000.0, 15000.0, 17000.0])
    assert np.all(moved.efficiency(torque, high) < motor.efficiency(torque, high) - 1e-3)
    # the added loss is c [(w - k w_b)^2 - (w - w_b)+^2]: check it at 15 000 rpm, 10 N m
    omega, omega_base = 15000.0 * np.pi / 30.0, 16000.0 * np.pi / 30.0
    shaft = 10.0 * omega
    reference_loss = shaft * (1.0 / motor.efficiency(np.array([10.0]), np.array([15000.0]))[0] - 1.0)
    expected = shaft / (shaft + reference_loss + 0.01026 * (omega - 0.75 * omega_base) ** 2)
    assert moved.efficiency(np.array([10.0]), np.array([15000.0]))[0] == pytest.approx(expected, rel=2e-3)


@pytest.mark.parametrize("power", [-40000.0, 0.0, 1000.0, 80000.0, 150000.0])
def test_sag_solves_the_quadratic_on_its_high_voltage_branch(power):
    v_oc, resistance = 532.8, 0.18
    current = pack_current_A(power, v_oc, resistance)
    voltage = dc_link_voltage_V(power, v_oc, resistance)
    assert voltage == pytest.approx(v_oc - current * resistance, rel=1e-12)
    assert voltage * current == pytest.approx(power, rel=1e-9, abs=1e-6)
    assert voltage > v_oc / 2.0
    assert (voltage < v_oc) == (power > 0) and (voltage > v_oc) == (power < 0)
    assert pack_current_A(power, v_oc, 0.0) == pytest.approx(power / v_oc)


def test_energy_is_conserved_cells_equal_terminals_plus_i2r():
    count = 5
    time = np.array([1.0, 0.5, 2.0, 0.25, 1.5])
    out_J = np.array([60000.0, 40000.0, 0.0, 0.0, 1000.0]) * time
    in_J = np.array([0.0, 0.0, 30000.0, 500.0, 0.0]) * time
    zeros = np.zeros(count)
    energy = SegmentEnergy(time_s=time, ax_mps2=zeros, ay_mps2=zeros, wheel_force_N=np.zeros((4, count)),
                           motor_torque_Nm=np.zeros((4, count)), motor_speed_rpm=np.zeros((4, count)),
                           battery_out_J=out_J, battery_in_J=in_J, drag_J=zeros, rolling_J=zeros, friction_brake_J=zeros)
    auxiliary, v_oc, resistance = 800.0, 532.8, 0.18
    sagged = with_pack_losses(energy, auxiliary, v_oc, resistance)
    terminal_J = out_J - in_J + auxiliary * time
    cells_J = sagged.battery_out_J - sagged.battery_in_J + auxiliary * time
    assert np.allclose(cells_J, terminal_J + sagged.pack_loss_J, rtol=1e-12)
    current = pack_current_A(terminal_J / time, v_oc, resistance)
    assert np.allclose(sagged.pack_loss_J, current**2 * resistance * time)
    assert np.allclose(cells_J, v_oc * current * time)  # what the cells give (or take) is V_oc I t
    assert np.all(sagged.pack_loss_J > 0)


def _with_battery(assembly, mode: str, **battery):
    components = dict(assembly.components)
    pack = BatteryProperties(**{**BASELINE_BATTERY, **battery})
    components["accumulator"] = components["accumulator"].model_copy(update={"battery": pack})
    powertrain = assembly.powertrain.model_copy(update={"motor_voltage_model": mode})
    return assembly.model_copy(update={"components": components, "powertrain": powertrain})


def test_fixed_600V_is_bit_identical_whatever_the_pack_publishes():
    simulator = LapSim()
    plain = _with_battery(baseline_assembly(), "fixed_600V", open_circuit_voltage_V=None, internal_resistance_ohm=0.0)
    sagging = _with_battery(baseline_assembly(), "fixed_600V", open_circuit_voltage_V=300.0, internal_resistance_ohm=0.5)
    assert simulator.simulate(plain).model_dump() == simulator.simulate(sagging).model_dump()
    prepared = Prepared(sagging, simulator.settings)
    assert prepared.vehicle.motor is MotorModel.from_parameters(prepared.vehicle.chassis.motor)


def test_a_run_books_the_pack_loss_on_top_of_the_terminal_energy():
    simulator = LapSim()
    assembly = _with_battery(baseline_assembly(), "voltage_dependent")
    prepared = Prepared(assembly, simulator.settings)
    assert prepared.vehicle.motor.dc_voltage_V == pytest.approx(float(dc_link_voltage_V(80000.0, 532.8, 0.18)))
    assert prepared.endurance.vehicle.motor.dc_voltage_V > prepared.vehicle.motor.dc_voltage_V  # 74 kW sags less
    run = ev.solve_run(prepared.events, simulator.track("autocross"), 0.0, closed=False)
    lossless = kernel.segment_energy(prepared.vehicle, run.profile.speed_mps, run.lengths_m, run.curvature_1pm,
                                        lapsim_runs.regeneration_cap_W(prepared.events))
    net = lambda e: float(np.sum(e.battery_out_J - e.battery_in_J))  # noqa: E731
    assert net(run.energy) == pytest.approx(net(lossless) + float(np.sum(run.energy.pack_loss_J)), rel=1e-12)
    assert 0.005 < float(np.sum(run.energy.pack_loss_J)) / float(np.sum(lossless.battery_out_J)) < 0.08
    # the drivetrain's losses see the terminals, not the cells: I^2 R is the accumulator's own heat
    terminal_W = chain_losses_W(prepared.vehicle, run)[3]
    finite = np.isfinite(run.energy.time_s)
    assert np.allclose(terminal_W[finite], ((lossless.battery_out_J - lossless.battery_in_J) / lossless.time_s)[finite])
    assert run_loads(prepared.vehicle, run).pack_J == pytest.approx(float(np.sum(run.energy.pack_loss_J[finite])))


def test_a_lower_voltage_pack_is_slower_in_acceleration():
    simulator = LapSim()
    times = [simulator.simulate(_with_battery(baseline_assembly(), "voltage_dependent", open_circuit_voltage_V=v,
                                              internal_resistance_ohm=0.0), events=["acceleration"]).events.acceleration.time_s
             for v in (600.0, 500.0, 400.0)]
    assert times[0] < times[1] < times[2]
