"""The compiled lap-simulation kernel: what ``envelope``, ``solver`` and ``energy`` call when it is on.

The kernel is on by default; ``EVMDO_LAPSIM_KERNEL=reference`` (or ``LapSim(kernel=False)``)
selects the vectorised numpy/Python reference, which stays the specification the kernel is
tested against (``plugins/lapsim/tests/test_lapsim_kernel.py``). Without numba the reference
runs, after one :class:`KernelUnavailableWarning`; ``NUMBA_DISABLE_JIT=1`` (debugging) runs
the kernel as plain Python: right, but slow.
"""

from __future__ import annotations

import os
import warnings

import numpy as np

from . import kernel_lap, kernel_physics as kp, kernel_runs, kernel_tables
from .energy import SegmentEnergy
from .jit import AVAILABLE
from .motor import MINIMUM_EFFICIENCY, RPM_PER_RADPS
from .vehicle import VehicleModel

__all__ = ["AVAILABLE", "KernelUnavailableWarning", "default_enabled", "enabled", "vehicle_parameters",
           "acceleration_grids", "acceleration_grids_pair", "steady_lateral", "steady_lateral_pair",
           "power_limited_top_speed", "braking_envelope", "forward_sweep",
           "segment_energy", "solve_run", "solve_totals"]


class KernelUnavailableWarning(RuntimeWarning):
    """The compiled kernel was asked for but numba is not importable: the numpy reference runs instead."""


_warned_unavailable = False


def default_enabled() -> bool:
    """The kernel unless ``EVMDO_LAPSIM_KERNEL`` says ``reference``."""
    return os.environ.get("EVMDO_LAPSIM_KERNEL", "compiled").strip().lower() != "reference"


def enabled(requested: bool | None = None) -> bool:
    """Whether the kernel runs: as ``requested`` (None: :func:`default_enabled`) and numba importable.

    Without numba the kernel would run as plain Python, about a hundred times slower than the
    numpy reference, so the reference runs instead, after one warning per process.
    """
    global _warned_unavailable
    wanted = default_enabled() if requested is None else bool(requested)
    if wanted and not AVAILABLE:
        if not _warned_unavailable:
            _warned_unavailable = True
            warnings.warn("numba is not importable: the lap simulation runs its numpy reference path (same results, "
                          "several times slower); install numba for the compiled kernel", KernelUnavailableWarning, stacklevel=3)
        return False
    return wanted


def vehicle_parameters(vehicle: VehicleModel) -> np.ndarray:
    """The vehicle as the kernel takes it, one float vector (see ``kernel_physics``), built once per vehicle and kept on it.

    The scalars are set in one assignment and the motor's tables (torque curve, uniform efficiency
    map, search hints: the bulk of the vector) come ready-made from the motor, which many vehicles
    share; only the aero tables are the vehicle's own.
    """
    cached = vehicle.__dict__.get("_kernel_parameters")
    if cached is not None:
        return cached
    c, tire, motor = vehicle.chassis, vehicle.chassis.tire, vehicle.motor
    motor_tables, (curve_count, grid_rows, grid_columns, torque_step, speed_step, buckets, span) = _motor_tables(motor)
    weight, a, wheel_base, radius = vehicle.mass_kg * c.gravity_mps2, vehicle.masses.cog_m[0], c.wheel_base_m, c.wheel_loaded_radius_m
    (ratio_f, ratio_r), (efficiency_f, efficiency_r) = vehicle.gear_ratio, vehicle.gear_efficiency
    mass, cog_z = vehicle.mass_kg, vehicle.masses.cog_m[2]
    aero = vehicle.aero
    aero_tables = [np.ravel(np.asarray(values, dtype=float)) for values in (
        aero.speed_mps, aero.downforce_area_m2, aero.drag_area_m2, aero.front_share)]
    aero_count = aero_tables[0].size
    drive_f, drive_r = ratio_f * efficiency_f / radius, ratio_r * efficiency_r / radius
    regen_f, regen_r = ratio_f * (1.0 / efficiency_f) / radius, ratio_r * (1.0 / efficiency_r) / radius
    curve_at = kp.PARAMETER_COUNT + 4 * aero_count
    grid_at = curve_at + 2 * curve_count
    values = {
        kp.MASS: vehicle.mass_kg, kp.GRAVITY: c.gravity_mps2, kp.WHEEL_BASE: c.wheel_base_m, kp.COG_X: a, kp.COG_Z: cog_z,
        kp.TRACK: c.track_m, kp.LLTD: c.lateral_load_transfer_front, kp.ROLLING: c.rolling_resistance_coefficient,
        kp.RADIUS: radius, kp.INVERTER: c.inverter_efficiency, kp.AIR_DENSITY: aero.air_density_kgpm3,
        kp.RATIO_F: ratio_f, kp.RATIO_R: ratio_r, kp.GEAR_EFF_F: efficiency_f, kp.GEAR_EFF_R: efficiency_r,
        kp.FZ_REF: tire.fz_reference_N, kp.MUX_REF: tire.mu_x_reference, kp.MUY_REF: tire.mu_y_reference,
        kp.MUX_SENS: tire.mu_x_load_sensitivity_1pN, kp.MUY_SENS: tire.mu_y_load_sensitivity_1pN,
        kp.SPEED_LIMIT_RPM: motor.speed_limit_rpm, kp.TORQUE_STEP: torque_step, kp.MAP_SPEED_STEP: speed_step,
        kp.MIN_EFFICIENCY: MINIMUM_EFFICIENCY, kp.RPM_PER_RADPS: RPM_PER_RADPS,
        kp.STATIC_F: weight * (wheel_base - a) / wheel_base, kp.STATIC_R: weight * a / wheel_base, kp.WEIGHT: weight,
        kp.RPM_PER_MPS_F: ratio_f / radius * RPM_PER_RADPS, kp.RPM_PER_MPS_R: ratio_r / radius * RPM_PER_RADPS,
        kp.DRIVE_FORCE_F: drive_f, kp.DRIVE_FORCE_R: drive_r, kp.REGEN_FORCE_F: regen_f, kp.REGEN_FORCE_R: regen_r,
        kp.TORQUE_DRIVE_F: 1.0 / drive_f, kp.TORQUE_DRIVE_R: 1.0 / drive_r,
        kp.TORQUE_REGEN_F: 1.0 / regen_f, kp.TORQUE_REGEN_R: 1.0 / regen_r,
        kp.INV_TORQUE_STEP: 1.0 / torque_step, kp.INV_MAP_SPEED_STEP: 1.0 / speed_step,
        kp.PITCH_PER_AX: mass * cog_z / wheel_base, kp.ROLL_PER_AY: mass * cog_z / c.track_m,
        kp.FRONT_LATERAL: (wheel_base - a) / wheel_base, kp.REAR_LATERAL: a / wheel_base,
        kp.CHAIN_F: c.inverter_efficiency * efficiency_f, kp.CHAIN_R: c.inverter_efficiency * efficiency_r,
        kp.AERO_AT: kp.PARAMETER_COUNT, kp.AERO_COUNT: aero_count, kp.CURVE_AT: curve_at, kp.CURVE_COUNT: curve_count,
        kp.GRID_AT: grid_at, kp.GRID_ROWS: grid_rows, kp.GRID_COLUMNS: grid_columns,
        kp.HINT_AT: grid_at + grid_rows * grid_columns, kp.HINT_COUNT: buckets, kp.HINT_PER_RPM: buckets / span,
    }
    p = np.empty(kp.PARAMETER_COUNT)
    p[list(values)] = list(values.values())
    flat = np.concatenate([p, *aero_tables, motor_tables])
    object.__setattr__(vehicle, "_kernel_parameters", flat)
    return flat


def _motor_tables(motor) -> tuple[np.ndarray, tuple]:
    """The motor's part of the parameter vector (torque curve, uniform map, curve search hints) and its sizes, kept on the motor."""
    cached = motor.__dict__.get("_kernel_tables")
    if cached is not None:
        return cached
    grid, (torque_step, speed_step) = motor._uniform_map()
    knots = np.ravel(np.asarray(motor.curve_speed_rpm, dtype=float))
    torques = np.ravel(np.asarray(motor.curve_torque_Nm, dtype=float))
    buckets = kp.HINT_BUCKETS_PER_KNOT * knots.size
    span = float(knots[-1] - knots[0]) if knots.size > 1 else 1.0
    starts = knots[0] + np.arange(buckets) * (span / buckets)
    hints = np.clip(np.searchsorted(knots, starts, side="right") - 1, 0, max(knots.size - 2, 0)).astype(float)
    rows, columns = np.shape(grid)
    tables = np.concatenate([knots, torques, np.ravel(np.asarray(grid, dtype=float)), hints])
    cached = (tables, (knots.size, rows, columns, torque_step, speed_step, buckets, span))
    object.__setattr__(motor, "_kernel_tables", cached)
    return cached


def acceleration_grids(vehicle: VehicleModel, speeds: np.ndarray, lateral: np.ndarray, power_limit_W: float,
                       with_brake: bool) -> tuple[np.ndarray, np.ndarray | None]:
    """Driving and (optionally) braking acceleration on the grid, each [speeds, lateral]."""
    drive, brake = kernel_tables.acceleration_grids(vehicle_parameters(vehicle), np.asarray(speeds, dtype=float),
                                                    np.asarray(lateral, dtype=float), float(power_limit_W), with_brake)
    return drive, (brake if with_brake else None)


def acceleration_grids_pair(vehicle: VehicleModel, speeds: np.ndarray, lateral: np.ndarray, power_limit_W: float,
                            other_power_limit_W: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Driving acceleration at two power limits and braking on one grid, in one compiled pass (each [speeds, lateral])."""
    return kernel_tables.acceleration_grids_pair(vehicle_parameters(vehicle), np.asarray(speeds, dtype=float),
                                                 np.asarray(lateral, dtype=float), float(power_limit_W), float(other_power_limit_W))


def steady_lateral(vehicle: VehicleModel, speeds: np.ndarray, power_limit_W: float, iterations: int = kp.STEADY_ITERATIONS):
    """Steady lateral capability at each speed, m/s^2 (-1 where a straight fails)."""
    return kernel_tables.steady_lateral_grid(vehicle_parameters(vehicle), np.asarray(speeds, dtype=float), float(power_limit_W), iterations)


def steady_lateral_pair(vehicle: VehicleModel, speeds: np.ndarray, power_limit_W: float, other_power_limit_W: float,
                        iterations: int = kp.STEADY_ITERATIONS) -> tuple[np.ndarray, np.ndarray]:
    """:func:`steady_lateral` at two power limits in one compiled pass (each speed's bisection once)."""
    return kernel_tables.steady_lateral_grid_pair(vehicle_parameters(vehicle), np.asarray(speeds, dtype=float), float(power_limit_W),
                                                  float(other_power_limit_W), iterations)


def power_limited_top_speed(vehicle: VehicleModel, low: float, high: float, power_limit_W: float, bisections: int) -> float:
    """``envelope._power_limited_top_speed`` in one compiled call."""
    return float(kernel_tables.power_limited_top_speed(vehicle_parameters(vehicle), float(low), float(high),
                                                       float(power_limit_W), bisections))


#: What a sweep takes for a table tabulated in full (``kernel_runs.tabulate_cells``'s axes, unused).
NO_AXES = (np.zeros(1), np.zeros(1), np.zeros(1), 0.0, False)


def table_axes(table) -> tuple:
    """``kernel_runs.tabulate_cells``'s axes of a lazy :class:`envelope.AccelerationTable` (else :data:`NO_AXES`)."""
    lazy = table.lazy
    if lazy is None:
        return NO_AXES
    vehicle, speeds, lateral, power_limit_W, braking = lazy
    return (vehicle_parameters(vehicle), speeds, lateral, float(power_limit_W), bool(braking))


def complete_table(table) -> None:
    """Tabulate every cell of a lazy table still NaN (the values the whole grid gives)."""
    vehicle, speeds, lateral, power_limit_W, braking = table.lazy
    drive, brake = acceleration_grids(vehicle, speeds, lateral, 0.0 if braking else power_limit_W, with_brake=braking)
    full = drive if brake is None else brake
    missing = np.isnan(table.table)
    table.table[missing] = full[missing]


def _inverse_steps(table):
    return table.grid(), 1.0 / table.speed_step_mps, 1.0 / table.lateral_step_mps2


def braking_envelope(brake, lengths: np.ndarray, curvatures: np.ndarray, caps: np.ndarray, closed: bool) -> np.ndarray:
    """The braking envelope (eq. 3.16); a closed lap's braking zone wrapped round its start."""
    if not closed and bool(np.all(np.diff(caps) >= 0.0)):
        return caps.copy()
    grid, inv_dv, inv_da = _inverse_steps(brake)
    envelope = np.empty(caps.size)
    kernel_runs.backward_sweep(grid, inv_dv, inv_da, lengths, curvatures, caps, caps[-1], envelope, False, False, NO_AXES)
    if closed:
        kernel_runs.backward_sweep(grid, inv_dv, inv_da, lengths, curvatures, caps, min(envelope[0], caps[-1]), envelope, True,
                                   False, NO_AXES)
    return envelope


def forward_sweep(drive, lengths: np.ndarray, curvatures: np.ndarray, envelope: np.ndarray, start_speed_mps: float,
                  merge: np.ndarray | None = None) -> np.ndarray:
    """Full-throttle pass under ``envelope``, joining ``merge`` where it meets it."""
    grid, inv_dv, inv_da = _inverse_steps(drive)
    return kernel_runs.forward_sweep(grid, inv_dv, inv_da, lengths, curvatures, envelope, float(start_speed_mps),
                                     envelope if merge is None else merge, merge is not None, False, NO_AXES)


def segment_energy(vehicle: VehicleModel, speeds_mps: np.ndarray, lengths_m: np.ndarray, curvature_1pm: np.ndarray,
                   charge_power_W: float) -> SegmentEnergy:
    """The kernel's :func:`energy.segment_energy`."""
    p = vehicle_parameters(vehicle)
    count = lengths_m.size
    wheels, rows = np.empty((count, 3, 4)), np.empty((count, 9))
    kernel_runs.segment_energy(p, np.ascontiguousarray(speeds_mps, dtype=float), np.ascontiguousarray(lengths_m, dtype=float),
                               np.ascontiguousarray(curvature_1pm, dtype=float), float(charge_power_W), wheels, rows, count)
    per_wheel, (time, ax, ay, out_J, in_J, drag_J, rolling_J, friction_J, _) = wheels.transpose(1, 2, 0), rows.T
    return SegmentEnergy(time_s=time, ax_mps2=ax, ay_mps2=ay, wheel_force_N=per_wheel[0], motor_torque_Nm=per_wheel[1],
                         motor_speed_rpm=per_wheel[2], battery_out_J=out_J, battery_in_J=in_J, drag_J=drag_J,
                         rolling_J=rolling_J, friction_brake_J=friction_J)

_NO_MERGE = (np.zeros(1), np.zeros(1), np.zeros(1), np.zeros((0, 3, 4)), np.zeros((0, kernel_lap.SEGMENT_ROWS)))
_NO_BOOK = np.zeros((0, kernel_lap.BOOK_COLUMNS))


def _steady_arrays(steady) -> tuple[np.ndarray, np.ndarray]:
    """``SteadyStateLimits.max_speed``'s interpolation table (curvature capability, 1/v^2), kept on it."""
    cached = steady.__dict__.get("_kernel_arrays")
    if cached is None:
        speed = steady.speed_mps[1:]
        capability = np.minimum.accumulate(steady.lateral_capability_mps2[1:] / speed**2)
        cached = (np.ascontiguousarray(capability[::-1]), np.ascontiguousarray((1.0 / speed**2)[::-1]))
        object.__setattr__(steady, "_kernel_arrays", cached)
    return cached


def _run_arguments(performance) -> tuple:
    """What every run of ``performance`` passes ``kernel_lap.solve`` (vehicle, tables, steps, pack), built once and kept on it."""
    cached = performance.__dict__.get("_kernel_run_arguments")
    if cached is None:
        vehicle, drive, brake = performance.vehicle, performance.drive, performance.brake
        capability, inverse_square = _steady_arrays(performance.steady)
        sag = np.array([vehicle.pack_open_circuit_V, vehicle.pack_resistance_ohm, vehicle.auxiliary_power_W,
                        vehicle.chassis.inverter_efficiency, 1.0 if vehicle.voltage_dependent else 0.0])
        cached = (vehicle_parameters(vehicle), drive.table, brake.table, (1.0 / drive.speed_step_mps, 1.0 / brake.speed_step_mps),
                  (1.0 / drive.lateral_step_mps2, 1.0 / brake.lateral_step_mps2), capability, inverse_square,
                  float(performance.steady.top_speed_mps), sag,
                  (drive.lazy is not None, table_axes(drive), brake.lazy is not None, table_axes(brake)))
        object.__setattr__(performance, "_kernel_run_arguments", cached)
    return cached


def solve_run(performance, lengths: np.ndarray, curvature: np.ndarray, start_speed_mps: float, closed: bool,
              charge_power_W: float, merge=None):
    """``kernel_lap.solve`` on a performance: (speeds, caps, envelope, per-wheel, per-segment, totals).

    ``merge``: the earlier run's speeds, caps, envelope and its per-wheel and per-segment arrays in
    full (``Run.kernel_arrays``, a merged run's completed by ``runs._segment_arrays``); a merged
    run's own per-wheel and per-segment arrays are its head's, up to where it joins the earlier run.
    """
    merge_speed, merge_steady, merge_braking, merge_wheels, merge_segments = (
        _NO_MERGE if merge is None else (merge[0], merge[1], merge[2], merge[3], merge[4]))
    return _solve(performance, lengths, curvature, start_speed_mps, closed, charge_power_W, merge_speed, merge_steady,
                  merge_braking, merge_wheels, merge_segments, merge is not None, True, False, _NO_BOOK)[:6]


def solve_totals(performance, lengths: np.ndarray, curvature: np.ndarray, start_speed_mps: float, closed: bool,
                 charge_power_W: float, merge=None, keep_book: bool = False):
    """:func:`solve_run` without the per-wheel and per-segment record: (speeds, caps, envelope, totals, book).

    The same speeds and totals, bit for bit (``kernel_book``). ``merge``: the earlier run's speeds,
    caps, envelope and its compact book in full; ``keep_book``: this run's book is returned (else
    it has no rows), for a later run to merge into.
    """
    merge_speed, merge_steady, merge_braking, merge_book = (
        (_NO_MERGE[0], _NO_MERGE[1], _NO_MERGE[2], _NO_BOOK) if merge is None else merge)
    speeds, steady, envelope, _, _, totals, book = _solve(
        performance, lengths, curvature, start_speed_mps, closed, charge_power_W, merge_speed, merge_steady, merge_braking,
        _NO_MERGE[3], _NO_MERGE[4], merge is not None, False, bool(keep_book), merge_book)
    return speeds, steady, envelope, totals, book


def _solve(performance, lengths, curvature, start_speed_mps, closed, charge_power_W, merge_speed, merge_steady, merge_braking,
           merge_wheels, merge_segments, merged, record, keep_book, merge_book):
    p, drive, brake, steps, lateral_steps, capability, inverse_square, top_speed, sag, lazy = _run_arguments(performance)
    return kernel_lap.solve(p, drive, brake, steps, lateral_steps, capability, inverse_square, top_speed, lengths,
                            curvature, float(start_speed_mps), bool(closed), float(charge_power_W), merge_speed,
                            merge_steady, merge_braking, merge_wheels, merge_segments, merged, sag, *lazy, record, keep_book,
                            merge_book)
