"""What a speed profile costs: per-segment wheel torques, battery energy, regeneration and losses.

Given the solved speeds, each segment's tire force demand is m a_x + drag + rolling resistance.
Driving demand is shared between the four motors by water-filling (equal torques, bounded by
each wheel's tire and motor limits: the least copper loss); braking demand goes to regeneration
first, bounded by each wheel's tire and motor limits and by the accumulator's charge power, and
the friction brakes take the rest.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .forces import electrical_power_W, longitudinal_capacity, speed_state, torque_to_force, wheel_loads
from .vehicle import VehicleModel

JOULE_PER_WH = 3600.0
CHARGE_ITERATIONS = 3


def water_fill(demand_N: np.ndarray, limits_N: np.ndarray) -> np.ndarray:
    """Share ``demand`` [n] over four wheels as equally as their ``limits`` [4, n] allow.

    Demand above the total limit is shared in proportion to the limits (the profile is feasible
    up to interpolation error, so this only absorbs round-off).
    """
    order = np.sort(limits_N, axis=0)
    taken = np.zeros_like(demand_N)
    level = np.full(demand_N.shape, np.inf)
    for k in range(4):
        candidate = (demand_N - taken) / (4 - k)
        fits = (candidate <= order[k]) & np.isinf(level)
        level = np.where(fits, candidate, level)
        taken = taken + order[k]
    total = limits_N.sum(axis=0)
    with np.errstate(divide="ignore", invalid="ignore"):
        overflow = np.where(total > 0, demand_N / total, 0.0) * limits_N
    return np.where(np.isinf(level), overflow, np.minimum(limits_N, level))


@dataclass(frozen=True)
class SegmentEnergy:
    """Per-segment results of one run [n] (wheel arrays [4, n], front outer, front inner, rear outer, rear inner)."""

    time_s: np.ndarray
    ax_mps2: np.ndarray
    ay_mps2: np.ndarray
    wheel_force_N: np.ndarray         # tire force from the motors (negative regenerating)
    motor_torque_Nm: np.ndarray
    motor_speed_rpm: np.ndarray
    battery_out_J: np.ndarray         # drawn from the accumulator
    battery_in_J: np.ndarray          # regenerated into it
    drag_J: np.ndarray
    rolling_J: np.ndarray
    friction_brake_J: np.ndarray

    def total_Wh(self, name: str) -> float:
        return float(getattr(self, name).sum()) / JOULE_PER_WH


def segment_energy(vehicle: VehicleModel, speeds_mps: np.ndarray, lengths_m: np.ndarray, curvature_1pm: np.ndarray,
                   charge_power_W: float) -> SegmentEnergy:
    """Energy bookkeeping of a solved run (vectorised over its segments)."""
    start, end = speeds_mps[:-1], speeds_mps[1:]
    mean = 0.5 * (start + end)
    with np.errstate(divide="ignore"):
        time = np.where(mean > 0, lengths_m / mean, np.inf)
    ax = (end**2 - start**2) / (2.0 * lengths_m)
    ay = mean**2 * curvature_1pm
    state = speed_state(vehicle, mean)
    demand = vehicle.mass_kg * ax + state.resistance_N
    capacity = longitudinal_capacity(vehicle, wheel_loads(vehicle, state, ax, ay), ay)
    driving = water_fill(np.maximum(demand, 0.0), np.minimum(capacity, state.drive_limit_N))
    braking = np.maximum(-demand, 0.0)
    regen = water_fill(braking, np.minimum(capacity, state.regen_limit_N))
    regen = regen * np.minimum(braking / np.maximum(regen.sum(axis=0), 1e-12), 1.0)
    for _ in range(CHARGE_ITERATIONS):  # efficiency changes with torque: rescale until under the charge power
        recovered = -electrical_power_W(vehicle, state, -regen)
        with np.errstate(divide="ignore", invalid="ignore"):
            regen = regen * np.where(recovered > charge_power_W, charge_power_W / recovered * (1 - 1e-9), 1.0)
    forces = np.where(demand > 0, driving, -regen)
    power = electrical_power_W(vehicle, state, forces)
    speed_rpm = state.motor_speed_rpm[[0, 0, 1, 1]]
    torque = forces / np.where(forces < 0, torque_to_force(vehicle, True), torque_to_force(vehicle))
    return SegmentEnergy(time_s=time, ax_mps2=ax, ay_mps2=ay, wheel_force_N=forces, motor_torque_Nm=torque,
                         motor_speed_rpm=speed_rpm, battery_out_J=np.maximum(power, 0.0) * time,
                         battery_in_J=np.maximum(-power, 0.0) * time, drag_J=state.drag_N * lengths_m,
                         rolling_J=state.rolling_N * lengths_m, friction_brake_J=(braking - regen.sum(axis=0)) * lengths_m)
