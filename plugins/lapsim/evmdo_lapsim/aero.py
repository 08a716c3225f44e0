"""Aerodynamic loads on a speed grid, with ride heights from the heave springs (Hooke's law).

The aero department's :class:`AeroMap` gives C_L*A, C_D*A and the front downforce share against
speed and front/rear ride heights. Ride heights fall as downforce compresses the heave springs,
which changes the coefficients: the fixed point is solved once per speed on a grid, vectorised,
and the simulator only interpolates the result (the map is never queried per track segment).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from evmdo.contracts import AeroIncrement, AeroMap

from .parameters import ChassisParameters

FIXED_POINT_ITERATIONS = 50
FIXED_POINT_TOLERANCE_MM = 1e-4


def _axis_weights(grid: np.ndarray, values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Lower index and fraction of ``values`` on ``grid`` (clamped; a length-1 axis gives index 0)."""
    if grid.size == 1:
        return np.zeros(values.shape, dtype=int), np.zeros(values.shape)
    clamped = np.clip(values, grid[0], grid[-1])
    index = np.clip(np.searchsorted(grid, clamped) - 1, 0, grid.size - 2)
    return index, (clamped - grid[index]) / (grid[index + 1] - grid[index])


def interpolate_map(grid: np.ndarray, axes: tuple[np.ndarray, np.ndarray, np.ndarray],
                    speed_mps: np.ndarray, front_mm: np.ndarray, rear_mm: np.ndarray) -> np.ndarray:
    """Trilinear interpolation of one coefficient grid [speed, front, rear]."""
    (i, fi), (j, fj), (k, fk) = (_axis_weights(axis, value) for axis, value in zip(axes, (speed_mps, front_mm, rear_mm)))
    i1 = np.minimum(i + 1, grid.shape[0] - 1)
    j1 = np.minimum(j + 1, grid.shape[1] - 1)
    k1 = np.minimum(k + 1, grid.shape[2] - 1)
    result = np.zeros(np.shape(speed_mps))
    for ii, wi in ((i, 1 - fi), (i1, fi)):
        for jj, wj in ((j, 1 - fj), (j1, fj)):
            for kk, wk in ((k, 1 - fk), (k1, fk)):
                result = result + wi * wj * wk * grid[ii, jj, kk]
    return result


def axle_heave_rate(spring_stiffness_Npm: float, motion_ratio: float) -> float:
    """Wheel-centre heave rate of one axle, N/m: k MR^2 with MR = spring travel per wheel travel."""
    return spring_stiffness_Npm * motion_ratio**2


@dataclass(frozen=True)
class AeroTable:
    """Converged aero coefficients on a speed grid; loads at any speed by interpolation."""

    speed_mps: np.ndarray
    downforce_area_m2: np.ndarray
    drag_area_m2: np.ndarray
    front_share: np.ndarray
    ride_height_front_mm: np.ndarray
    ride_height_rear_mm: np.ndarray
    air_density_kgpm3: float

    def dynamic_pressure_factor(self, speed_mps: np.ndarray) -> np.ndarray:
        return 0.5 * self.air_density_kgpm3 * np.asarray(speed_mps) ** 2

    def downforce_N(self, speed_mps):
        return self.dynamic_pressure_factor(speed_mps) * np.interp(speed_mps, self.speed_mps, self.downforce_area_m2)

    def drag_N(self, speed_mps):
        return self.dynamic_pressure_factor(speed_mps) * np.interp(speed_mps, self.speed_mps, self.drag_area_m2)

    def front_downforce_share(self, speed_mps):
        return np.interp(speed_mps, self.speed_mps, self.front_share)


def constant_map(chassis: ChassisParameters) -> AeroMap:
    """The aero used when the vehicle has no aero component (thesis baseline, neutral attitude)."""
    return AeroMap.constant(chassis.default_downforce_area_m2, chassis.default_drag_area_m2,
                            chassis.default_front_downforce_share, source="lapsim default (no aero component)")


def solve_aero_table(aero_map: AeroMap, chassis: ChassisParameters, speed_mps: np.ndarray,
                     increments: Sequence[AeroIncrement] = (), compiled: bool = False) -> AeroTable:
    """Solve ride height <-> downforce at every grid speed (damped fixed point, vectorised; compiled on request).

    ``increments`` (other departments' drag and downforce) add to the map everywhere; their
    downforce compresses the springs like the wings' does.
    """
    added_drag = sum(item.drag_area_m2 for item in increments)
    added_lift = sum(item.downforce_area_m2 for item in increments)
    added_front = sum(item.downforce_area_m2 * item.front_downforce_share for item in increments)
    rate_front = axle_heave_rate(chassis.heave_spring_stiffness_front_Npm, chassis.heave_motion_ratio_front)
    rate_rear = axle_heave_rate(chassis.heave_spring_stiffness_rear_Npm, chassis.heave_motion_ratio_rear)
    q = 0.5 * aero_map.air_density_kgpm3 * speed_mps**2
    if compiled and aero_map.is_lazy:  # only the nodes the fixed point reads are computed
        front, rear, map_lift, map_drag, front_share = _on_nodes(aero_map, np.ascontiguousarray(speed_mps, dtype=float), q,
                                                                 rate_front, rate_rear, float(added_front), float(added_lift))
        return _table(aero_map, speed_mps, front, rear, map_lift, map_drag, front_share, added_drag, added_lift, added_front)
    speed_axis, front_axis, rear_axis, lift, drag, share = aero_map.arrays()
    axes = (speed_axis, front_axis, rear_axis)
    iterations = 1 if lift.shape[1] == lift.shape[2] == share.shape[1] == share.shape[2] == 1 else FIXED_POINT_ITERATIONS
    if compiled and lift.shape == drag.shape == share.shape:
        from .kernel_aero import aero_table

        flat = np.concatenate([np.ravel(np.asarray(values, dtype=float)) for values in (*axes, lift, drag, share)])
        front, rear, map_lift, map_drag, front_share = aero_table(
            flat, lift.shape, np.ascontiguousarray(speed_mps, dtype=float), q, float(aero_map.static_ride_height_front_mm),
            float(aero_map.static_ride_height_rear_mm), rate_front, rate_rear, float(added_front), float(added_lift),
            iterations, FIXED_POINT_TOLERANCE_MM)
    else:
        front, rear = _ride_heights(aero_map, axes, lift, share, speed_mps, q, rate_front, rate_rear, added_front,
                                    added_lift, iterations)
        map_lift = interpolate_map(lift, axes, speed_mps, front, rear)
        front_share = interpolate_map(share, axes, speed_mps, front, rear)
        map_drag = interpolate_map(drag, axes, speed_mps, front, rear)
    return _table(aero_map, speed_mps, front, rear, map_lift, map_drag, front_share, added_drag, added_lift, added_front)


def _table(aero_map, speed_mps, front, rear, map_lift, map_drag, front_share, added_drag, added_lift, added_front) -> AeroTable:
    """The table of the map's coefficients at the converged ride heights plus the increments."""
    total_lift = map_lift + added_lift
    if added_lift != 0.0 or added_front != 0.0:
        with np.errstate(divide="ignore", invalid="ignore"):  # no downforce at all: the share is immaterial
            front_share = np.where(total_lift != 0.0, (map_lift * front_share + added_front) / total_lift, front_share)
    return AeroTable(speed_mps=speed_mps, downforce_area_m2=total_lift,
                     drag_area_m2=map_drag + added_drag,
                     front_share=front_share,
                     ride_height_front_mm=front, ride_height_rear_mm=rear, air_density_kgpm3=aero_map.air_density_kgpm3)


def _on_nodes(aero_map: AeroMap, speed_mps, q, rate_front, rate_rear, added_front, added_lift):
    """The compiled fixed point on a lazy map: the kernel stops for the cell corners it lacks, the map computes them."""
    from .kernel_aero import PREFETCH_FRACTIONS, aero_table_on_nodes

    shape = aero_map.grid_shape
    axes = np.concatenate([aero_map.speed_mps, aero_map.ride_height_front_mm, aero_map.ride_height_rear_mm])
    iterations = 1 if shape[1] == shape[2] == 1 else FIXED_POINT_ITERATIONS
    values, known = aero_map.node_buffers()
    count = speed_mps.size
    state = np.empty((9, count))  # speeds, q, ride heights, their targets, then lift, drag, share
    state[0], state[1] = speed_mps, q
    state[2], state[3] = aero_map.static_ride_height_front_mm, aero_map.static_ride_height_rear_mm
    state[4:6] = np.nan
    constants = np.array([aero_map.static_ride_height_front_mm, aero_map.static_ride_height_rear_mm, rate_front, rate_rear,
                          added_front, added_lift, FIXED_POINT_TOLERANCE_MM, iterations], dtype=float)
    progress = np.zeros(2, dtype=np.int64)
    missing = np.empty(8 * (1 + len(PREFETCH_FRACTIONS)) * count, dtype=np.int64)  # corners per speed
    flat_values = values.reshape(-1)
    listed = np.zeros(known.size, dtype=bool)  # the kernel's scratch: which nodes it has listed in ``missing``
    while needed := aero_table_on_nodes(axes, shape, flat_values, known, constants, state, progress, missing, listed):
        aero_map.fill_nodes(missing[:needed], distinct=True)  # listed once each and sorted by the kernel
    return state[2], state[3], state[6], state[7], state[8]


def _ride_heights(aero_map: AeroMap, axes, lift, share, speed_mps, q, rate_front, rate_rear, added_front, added_lift,
                  iterations):
    """The reference fixed point, vectorised over the speeds."""
    front = np.full(speed_mps.shape, aero_map.static_ride_height_front_mm)
    rear = np.full(speed_mps.shape, aero_map.static_ride_height_rear_mm)
    for _ in range(iterations):
        downforce = q * interpolate_map(lift, axes, speed_mps, front, rear)
        front_share = interpolate_map(share, axes, speed_mps, front, rear)
        new_front = (aero_map.static_ride_height_front_mm - 1000.0 * downforce * front_share / rate_front
                     - 1000.0 * q * added_front / rate_front)
        new_rear = (aero_map.static_ride_height_rear_mm - 1000.0 * downforce * (1 - front_share) / rate_rear
                    - 1000.0 * q * (added_lift - added_front) / rate_rear)
        change = max(np.max(np.abs(new_front - front)), np.max(np.abs(new_rear - rear)))
        damping = 1.0 if iterations == 1 else 0.5  # damped: the ride height <-> downforce loop can overshoot
        front, rear = front + damping * (new_front - front), rear + damping * (new_rear - rear)
        if change < FIXED_POINT_TOLERANCE_MM:
            break
    return front, rear
