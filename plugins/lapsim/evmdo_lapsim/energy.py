"""What a speed profile costs: per-segment wheel torques, battery energy, regeneration and losses.

Given the solved speeds, each segment's tire force demand is m a_x + drag + rolling resistance.
Driving demand is shared between the four motors by water-filling (equal torques, bounded by
each wheel's tire and motor limits: the least copper loss); braking demand goes to regeneration
first, bounded by each wheel's tire and motor limits and by the accumulator's charge power, and
the friction brakes take the rest.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .forces import electrical_power_W, longitudinal_capacity, speed_state, torque_to_force, wheel_loads
from .vehicle import VehicleModel

JOULE_PER_WH = 3600.0
CHARGE_ITERATIONS = 6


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


def _cap_regeneration(vehicle: VehicleModel, state, forces: np.ndarray, recovered: np.ndarray,
                      charge_power_W: float) -> tuple[np.ndarray, np.ndarray]:
    """Scale regenerating forces [4, m] so the recovered battery power [m] meets the cap (secant on the scale).

    Efficiency changes with torque, so the recovered power is not proportional to the scale;
    the secant iteration converges in a few steps where plain rescaling crawls.
    """
    target = charge_power_W * (1.0 - 1e-9)
    scale_old, recovered_old = np.ones(recovered.shape), recovered
    scale = target / recovered
    for _ in range(CHARGE_ITERATIONS):
        recovered = -electrical_power_W(vehicle, state, forces * scale)
        error = recovered - target
        if np.all(np.abs(error) <= 1e-7 * charge_power_W):
            break
        with np.errstate(divide="ignore", invalid="ignore"):
            slope = (recovered - recovered_old) / (scale - scale_old)
            step = np.where(slope > 0, error / slope, 0.0)
        scale_old, recovered_old = scale, recovered
        scale = np.clip(scale - step, 0.0, 1.0)
    else:  # not converged in the allowed steps: report the power of the forces returned
        recovered = -electrical_power_W(vehicle, state, forces * scale)
    return forces * scale, -recovered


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
    pack_loss_J: np.ndarray | None = None  # I^2 R inside the accumulator (None: no sag modelled), already in battery_out/in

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
    regen_limits = np.minimum(capacity, state.regen_limit_N)
    regen = water_fill(np.minimum(braking, regen_limits.sum(axis=0)), regen_limits)
    forces = np.where(demand > 0, driving, -regen)
    power = electrical_power_W(vehicle, state, forces)
    capped = np.nonzero(-power > charge_power_W)[0]
    if capped.size:
        forces[:, capped], power[capped] = _cap_regeneration(vehicle, state.subset(capped), forces[:, capped],
                                                             -power[capped], charge_power_W)
    regen = np.maximum(-forces, 0.0)
    speed_rpm = state.motor_speed_rpm[[0, 0, 1, 1]]
    torque = forces / np.where(forces < 0, torque_to_force(vehicle, True), torque_to_force(vehicle))
    return SegmentEnergy(time_s=time, ax_mps2=ax, ay_mps2=ay, wheel_force_N=forces, motor_torque_Nm=torque,
                         motor_speed_rpm=speed_rpm, battery_out_J=np.maximum(power, 0.0) * time,
                         battery_in_J=np.maximum(-power, 0.0) * time, drag_J=state.drag_N * lengths_m,
                         rolling_J=state.rolling_N * lengths_m, friction_brake_J=(braking - regen.sum(axis=0)) * lengths_m)


def joined(first: SegmentEnergy, second: SegmentEnergy) -> SegmentEnergy:
    """Segments of ``first`` followed by those of ``second`` (an optional field only when both carry it)."""
    pairs = {name: (getattr(first, name), getattr(second, name)) for name in SegmentEnergy.__dataclass_fields__}
    return SegmentEnergy(**{name: None if a is None or b is None else np.concatenate([a, b], axis=-1)  # type: ignore[arg-type]
                            for name, (a, b) in pairs.items()})


def tail(energy: SegmentEnergy, start: int) -> SegmentEnergy:
    """Segments from ``start`` on."""
    values = {name: getattr(energy, name) for name in SegmentEnergy.__dataclass_fields__}
    return SegmentEnergy(**{name: None if value is None else value[..., start:]  # type: ignore[arg-type]
                            for name, value in values.items()})


class LaterEnergy(SegmentEnergy):
    """A segment record computed when a field is first read (``build`` gives it, once).

    A study reads a run's totals only; its segments are for traces, plots and tests. The
    record's fields are ``build()``'s. ``dataclasses.replace`` and the like, which pass every
    field, get a plain segment record.
    """

    def __init__(self, build: Callable[[], SegmentEnergy] | None = None, **fields):
        if fields:  # every field given (dataclasses.replace, copies): an ordinary record
            super().__init__(**fields)
        else:
            object.__setattr__(self, "_build", build)

    def __getattr__(self, name: str):  # only for what the instance lacks: the fields, until built
        build = self.__dict__.get("_build")
        if build is None or name not in SegmentEnergy.__dataclass_fields__:
            raise AttributeError(name)
        whole = build()
        for field_name in SegmentEnergy.__dataclass_fields__:
            object.__setattr__(self, field_name, getattr(whole, field_name))
        del self.__dict__["_build"]
        return self.__dict__[name]


class JoinedEnergy(LaterEnergy):
    """``joined(head, tail(earlier, <head's segments>))``, put together when a field is first read.

    A later run whose segments from its join with an earlier run on are that run's (the
    endurance's running lap, joining the standing lap's profile) keeps its own head only:
    a study reads its totals, and only traces, plots and tests read its segments.
    """

    def __init__(self, head: SegmentEnergy | None = None, earlier: SegmentEnergy | None = None, **fields):
        if fields:
            super().__init__(**fields)
        else:
            assert head is not None and earlier is not None
            super().__init__(lambda: joined(head, tail(earlier, int(head.time_s.size))))
