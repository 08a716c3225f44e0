"""Where a run's energy went: motor, inverter and gear losses, friction braking, battery power.

What a cooling, brakes or electrical department sizes to, published per event as
:class:`evmdo.contracts.EventLoads`. The losses come from the run's own energy balance, so they
close it exactly: per segment the battery power less the motors' shaft power is the
inverter-plus-motor loss (all four wheels drive, or all regenerate, on one segment); the
inverter's share follows from its efficiency, and the gear trains lose the difference between
shaft and wheel power.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from evmdo.contracts import EventLoads

from . import kernel_lap as kl
from .energy import JOULE_PER_WH
from .motor import RPM_PER_RADPS
from .vehicle import VehicleModel


@dataclass(frozen=True)
class RunLoads:
    """Totals of one run (J, s, m) from which event figures are summed and averaged."""

    duration_s: float
    distance_m: float
    motor_J: float
    inverter_J: float
    gear_J: float
    friction_brake_J: float
    regenerated_J: float
    auxiliary_J: float
    power_squared_time: float      # sum of P^2 dt, W^2 s
    peak_power_W: float
    peak_losses_W: float
    pack_J: float = 0.0            # I^2 R inside the accumulator


def chain_losses_W(vehicle: VehicleModel, run) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Motor, inverter and gear loss powers and battery traction power (at the terminals) per segment [n], W."""
    energy = run.energy
    pack_loss_J = 0.0 if energy.pack_loss_J is None else energy.pack_loss_J  # at the cells: the inverters see the terminals
    with np.errstate(invalid="ignore", divide="ignore"):
        battery = (energy.battery_out_J - energy.battery_in_J - pack_loss_J) / energy.time_s
    shaft = (energy.motor_torque_Nm * energy.motor_speed_rpm).sum(axis=0) / RPM_PER_RADPS
    speeds = run.profile.speed_mps
    wheel = energy.wheel_force_N.sum(axis=0) * 0.5 * (speeds[:-1] + speeds[1:])
    inverter_eff = vehicle.chassis.inverter_efficiency
    inverter = np.where(battery > 0, battery * (1.0 - inverter_eff), -battery * (1.0 / inverter_eff - 1.0))
    motor = np.maximum(battery - shaft - inverter, 0.0)   # clipped: round-off on coasting segments
    return motor, inverter, np.abs(shaft - wheel), battery


def run_loads(vehicle: VehicleModel, run) -> RunLoads:
    """The loads of one solved :class:`runs.Run` (summed by the kernel when it solved the run)."""
    if getattr(run, "kernel_arrays", None) is not None:
        return _kernel_loads(run.kernel_arrays[5])
    energy, time = run.energy, run.energy.time_s
    finite = np.isfinite(time) & (time > 0)
    motor, inverter, gear, battery = (values[finite] for values in chain_losses_W(vehicle, run))
    time = time[finite]
    power = battery + run.auxiliary_power_W
    heat = motor + inverter
    return RunLoads(
        duration_s=float(time.sum()), distance_m=float(run.lengths_m.sum()),
        motor_J=float(motor @ time), inverter_J=float(inverter @ time),
        gear_J=float(gear @ time), friction_brake_J=float(energy.friction_brake_J.sum()),
        regenerated_J=float(energy.battery_in_J.sum()), auxiliary_J=run.auxiliary_power_W * float(time.sum()),
        power_squared_time=float(power**2 @ time), peak_power_W=float(power.max(initial=run.auxiliary_power_W)),
        peak_losses_W=float(heat.max(initial=0.0)),
        pack_J=0.0 if energy.pack_loss_J is None else float(energy.pack_loss_J[finite].sum()))


def _kernel_loads(totals: np.ndarray) -> RunLoads:
    """:class:`RunLoads` from ``kernel_lap._totals`` (the same sums, in one compiled pass)."""
    values = totals.tolist()
    return RunLoads(duration_s=values[kl.DURATION], distance_m=values[kl.DISTANCE], motor_J=values[kl.MOTOR_J],
                    inverter_J=values[kl.INVERTER_J], gear_J=values[kl.GEAR_J], friction_brake_J=values[kl.FRICTION_TOTAL_J],
                    regenerated_J=values[kl.REGENERATED_J], auxiliary_J=values[kl.AUXILIARY_J],
                    power_squared_time=values[kl.POWER_SQUARED_TIME], peak_power_W=values[kl.PEAK_POWER],
                    peak_losses_W=values[kl.PEAK_LOSSES], pack_J=values[kl.PACK_TOTAL_J])


_SUMMED = ("duration_s", "distance_m", "motor_J", "inverter_J", "gear_J", "friction_brake_J", "regenerated_J", "auxiliary_J",
           "power_squared_time", "pack_J")


def event_loads(parts: Sequence[tuple[RunLoads, int]]) -> EventLoads:
    """Sum runs (each counted ``count`` times, e.g. standing and running endurance laps) into event figures."""
    sums = dict.fromkeys(_SUMMED, 0)
    for run, count in parts:  # per figure, the runs added in order (as a sum() over them)
        for name in _SUMMED:
            sums[name] = sums[name] + getattr(run, name) * count

    def total(name: str) -> float:
        return float(sums[name])

    used = [(run, count) for run, count in parts if count > 0]
    duration, distance = total("duration_s"), total("distance_m")
    per_second = 1.0 / duration if duration > 0 else 0.0
    return EventLoads(
        duration_s=duration, distance_m=distance, mean_speed_mps=distance * per_second,
        motor_losses_Wh=total("motor_J") / JOULE_PER_WH, inverter_losses_Wh=total("inverter_J") / JOULE_PER_WH,
        gear_losses_Wh=total("gear_J") / JOULE_PER_WH, friction_brake_Wh=total("friction_brake_J") / JOULE_PER_WH,
        regenerated_Wh=total("regenerated_J") / JOULE_PER_WH, auxiliary_Wh=total("auxiliary_J") / JOULE_PER_WH,
        motor_losses_W=total("motor_J") * per_second, inverter_losses_W=total("inverter_J") * per_second,
        losses_W=(total("motor_J") + total("inverter_J")) * per_second,
        peak_losses_W=max((run.peak_losses_W for run, _ in used), default=0.0),
        friction_brake_W=total("friction_brake_J") * per_second,
        peak_power_W=max((run.peak_power_W for run, _ in used), default=0.0),
        rms_power_W=math.sqrt(total("power_squared_time") * per_second), pack_losses_Wh=total("pack_J") / JOULE_PER_WH)
