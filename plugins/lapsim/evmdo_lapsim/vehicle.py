"""The vehicle the simulator drives: masses, centre of gravity and drivetrain from an assembly."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from evmdo.contracts import ROLE_ACCUMULATOR, ROLE_AERO, ROLE_GEARTRAIN_FRONT, ROLE_GEARTRAIN_REAR, BatteryProperties, VehicleAssembly
from evmdo.errors import InputError

from .aero import AeroTable, constant_map, solve_aero_table
from .motor import RPM_PER_RADPS, MotorModel
from .motor_voltage import motor_at_voltage
from .parameters import ChassisParameters, chassis_parameters
from .sag import dc_link_voltage_V


@dataclass(frozen=True)
class MassBreakdown:
    """Total, sprung and unsprung masses, kg, and the total centre of gravity [x, y, z], m."""

    total_kg: float
    sprung_kg: float
    unsprung_kg: float
    cog_m: tuple[float, float, float]


def assemble_masses(assembly: VehicleAssembly, chassis: ChassisParameters, battery: BatteryProperties,
                    gear_mass_front_kg: float, gear_mass_rear_kg: float) -> MassBreakdown:
    """Sprung (chassis, driver, accumulator) plus unsprung (wheels, uprights, gear trains) plus extras.

    Driver and chassis sit at the sprung CoG, the accumulator at its own CoG when it gives one;
    the gear trains sit at their axle's wheel centres.
    """
    sprung_cog, unsprung_cog = chassis.sprung_cog_m, chassis.unsprung_cog_m
    front_axle = (0.0, unsprung_cog[1], unsprung_cog[2])
    rear_axle = (chassis.wheel_base_m, unsprung_cog[1], unsprung_cog[2])
    sprung = [(chassis.chassis_sprung_mass_kg, sprung_cog), (chassis.driver_mass_kg, sprung_cog),
              (battery.mass_kg, battery.cog_m or sprung_cog)]
    unsprung = [(chassis.unsprung_base_mass_kg, unsprung_cog), (gear_mass_front_kg, front_axle), (gear_mass_rear_kg, rear_axle)]
    for contribution in assembly.components.values():
        for item in contribution.masses:
            (sprung if item.sprung else unsprung).append((item.mass_kg, item.cog_m))
    parts = sprung + unsprung
    total = sum(mass for mass, _ in parts)
    x, y, z = (sum(mass * position[axis] for mass, position in parts) / total for axis in range(3))
    cog = (x, y, z)
    return MassBreakdown(total_kg=total, sprung_kg=sum(m for m, _ in sprung), unsprung_kg=sum(m for m, _ in unsprung), cog_m=cog)


@dataclass(frozen=True)
class VehicleModel:
    """Everything the solver needs about one fixed vehicle."""

    chassis: ChassisParameters
    motor: MotorModel
    battery: BatteryProperties
    masses: MassBreakdown
    gear_ratio: tuple[float, float]           # front, rear: motor speed over wheel speed
    gear_efficiency: tuple[float, float]
    aero: AeroTable
    auxiliary_power_W: float = 0.0            # pumps, fans: drawn from the accumulator all the time on track
    # The pack as the motors see it (voltage_dependent model): open-circuit voltage and resistance.
    # Zero resistance and no voltage model (fixed_600V, the thesis's reading) leave the tables as shipped.
    pack_open_circuit_V: float = 0.0
    pack_resistance_ohm: float = 0.0
    voltage_dependent: bool = False

    @property
    def mass_kg(self) -> float:
        return self.masses.total_kg

    @property
    def rpm_limited_speed_mps(self) -> float:
        """Speed at which the faster-spinning axle's motors reach their speed limit, m/s."""
        omega_wheel = self.motor.speed_limit_rpm / RPM_PER_RADPS / max(self.gear_ratio)
        return omega_wheel * self.chassis.wheel_loaded_radius_m

    def motor_speed_rpm(self, speed_mps, axle: int):
        """Motor speed of an axle (0 front, 1 rear) at vehicle speed ``speed_mps``, rpm."""
        return np.asarray(speed_mps) / self.chassis.wheel_loaded_radius_m * self.gear_ratio[axle] * RPM_PER_RADPS


def at_power_limit(vehicle: VehicleModel, traction_power_W: float, compiled: bool = False) -> VehicleModel:
    """The vehicle with its motor tables at the DC-link voltage of full-throttle ``traction_power_W``.

    The tables are built once per power limit (the forward and backward passes read them), so the
    voltage is the one under the largest load the run allows: exact where the power limit binds,
    which above base speed (the only region where the voltage changes the motor) it does at full
    throttle. The per-segment current and its I^2 R loss are booked in ``sag.with_pack_losses``.
    ``compiled`` moves the efficiency map with the kernel (the same values).
    """
    if not vehicle.voltage_dependent:
        return vehicle
    terminal_W = traction_power_W + vehicle.auxiliary_power_W
    voltage = float(dc_link_voltage_V(terminal_W, vehicle.pack_open_circuit_V, vehicle.pack_resistance_ohm))
    return replace(vehicle, motor=motor_at_voltage(vehicle.motor, voltage, compiled))


def _required(assembly: VehicleAssembly, role: str, attribute: str):
    value = getattr(assembly.components.get(role), attribute, None) if role in assembly.components else None
    if value is None:
        raise InputError(f"the vehicle needs a '{role}' component with {attribute}; it has {sorted(assembly.components)}",
                         source="vehicle", key=f"components.{role}")
    return value


def build_vehicle(assembly: VehicleAssembly, aero_speed_step_mps: float = 1.0, compiled: bool = False) -> VehicleModel:
    """Resolve an assembly into a :class:`VehicleModel` (aero solved on a speed grid, by the kernel if ``compiled``)."""
    chassis = chassis_parameters(assembly.chassis)
    battery = _required(assembly, ROLE_ACCUMULATOR, "battery")
    front = _required(assembly, ROLE_GEARTRAIN_FRONT, "gear_train")
    rear = _required(assembly, ROLE_GEARTRAIN_REAR, "gear_train")
    aero_component = assembly.components.get(ROLE_AERO)
    aero_map = aero_component.aero_map if aero_component and aero_component.aero_map else constant_map(chassis)
    site_density = assembly.competition.air_density_kgpm3
    if site_density is not None:  # the coefficients are the map's; the air is the competition site's
        aero_map = aero_map.model_copy(update={"air_density_kgpm3": site_density})
    motor = MotorModel.from_parameters(chassis.motor)
    masses = assemble_masses(assembly, chassis, battery, front.mass_kg, rear.mass_kg)
    top = motor.speed_limit_rpm / RPM_PER_RADPS / max(front.gear_ratio, rear.gear_ratio) * chassis.wheel_loaded_radius_m
    count = max(2, math.ceil(1.05 * top / aero_speed_step_mps) + 1)
    aero = solve_aero_table(aero_map, chassis, np.linspace(0.0, 1.05 * top, count), assembly.aero_increments(), compiled)
    return VehicleModel(chassis=chassis, motor=motor, battery=battery, masses=masses,
                        gear_ratio=(front.gear_ratio, rear.gear_ratio),
                        gear_efficiency=(front.efficiency, rear.efficiency), aero=aero,
                        auxiliary_power_W=assembly.auxiliary_power_W(), **_pack(assembly, battery))


def _pack(assembly: VehicleAssembly, battery: BatteryProperties) -> dict[str, Any]:
    """Voltage-model fields of :class:`VehicleModel`: none in the thesis's fixed-600 V reading."""
    if assembly.powertrain.motor_voltage_model == "fixed_600V":
        return {}
    return {"voltage_dependent": True, "pack_resistance_ohm": battery.internal_resistance_ohm,
            "pack_open_circuit_V": battery.open_circuit_voltage_V or battery.voltage_V}
