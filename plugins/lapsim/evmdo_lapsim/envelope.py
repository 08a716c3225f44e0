"""Precomputed performance of one vehicle: acceleration tables and steady-state speeds.

Rather than solving eq. 3.13 and 3.14 per segment, the simulator tabulates, vectorised over a
speed x lateral-acceleration grid, the maximum driving acceleration (tires, motor torque at
speed, rpm, power and battery limits) and the maximum braking deceleration (brakes saturate the
tires). Any segment's limits are then a bilinear lookup at (v, v^2 |kappa|). The steady-state
cornering capability a_y,max(v) inverts to the maximum speed for any curvature.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import kernel
from .forces import brake_capability, drive_capability, speed_state, steady_lateral_capability
from .vehicle import VehicleModel


@dataclass(frozen=True)
class AccelerationTable:
    """Acceleration on a regular (speed, lateral acceleration) grid [speed, lateral].

    A lazy table (``lazy``: vehicle, speed grid, lateral grid, power limit, braking) starts as NaN
    and the compiled kernel tabulates a node when a run first reads it (a run reads about half
    of them); :meth:`grid`, :attr:`values` and :meth:`lookup` tabulate the rest first.
    """

    speed_step_mps: float
    lateral_step_mps2: float
    speed_count: int
    lateral_count: int
    table: np.ndarray
    lazy: tuple | None = None

    @classmethod
    def tabulate(cls, speed_grid: np.ndarray, lateral_grid: np.ndarray, grid: np.ndarray, lazy: tuple | None = None) -> AccelerationTable:
        return cls(speed_step_mps=float(speed_grid[1] - speed_grid[0]), lateral_step_mps2=float(lateral_grid[1] - lateral_grid[0]),
                   speed_count=speed_grid.size, lateral_count=lateral_grid.size,
                   table=np.ascontiguousarray(grid.reshape(speed_grid.size, lateral_grid.size), dtype=float), lazy=lazy)

    def grid(self) -> np.ndarray:
        """The whole table (a lazy one tabulated in full first)."""
        if self.lazy is not None and not self.__dict__.get("_complete"):
            kernel.complete_table(self)
            object.__setattr__(self, "_complete", True)
        return self.table

    @property
    def values(self) -> list[float]:
        """The table flattened row-major as Python floats (the reference solver's loops index it)."""
        cached = self.__dict__.get("_values")
        if cached is None:
            cached = self.grid().ravel().tolist()
            object.__setattr__(self, "_values", cached)
        return cached

    def lookup(self, speed_mps: np.ndarray, lateral_mps2: np.ndarray) -> np.ndarray:
        """Vectorised bilinear lookup (the solver inlines the same arithmetic on floats)."""
        grid = self.grid()
        x = np.clip(np.asarray(speed_mps) / self.speed_step_mps, 0, self.speed_count - 1 - 1e-9)
        y = np.clip(np.asarray(lateral_mps2) / self.lateral_step_mps2, 0, self.lateral_count - 1 - 1e-9)
        i, j = x.astype(int), y.astype(int)
        fx, fy = x - i, y - j
        return ((1 - fx) * (1 - fy) * grid[i, j] + fx * (1 - fy) * grid[i + 1, j]
                + (1 - fx) * fy * grid[i, j + 1] + fx * fy * grid[i + 1, j + 1])


@dataclass(frozen=True)
class SteadyStateLimits:
    """Steady-state cornering capability against speed and the vehicle's top speed."""

    speed_mps: np.ndarray
    lateral_capability_mps2: np.ndarray
    top_speed_mps: float

    def max_speed(self, curvature_1pm: np.ndarray) -> np.ndarray:
        """Largest steady speed on each curvature (eq. 3.13), m/s.

        kappa_max(v) = a_y,max(v) / v^2 falls with speed; its running minimum is inverted in
        x = 1/v^2, where a constant-friction car is exactly linear.
        """
        speed = self.speed_mps[1:]
        curvature_capability = np.minimum.accumulate(self.lateral_capability_mps2[1:] / speed**2)
        inverse_square = 1.0 / speed**2
        x = np.interp(np.abs(curvature_1pm), curvature_capability[::-1], inverse_square[::-1])
        return np.minimum(1.0 / np.sqrt(x), self.top_speed_mps)


@dataclass(frozen=True)
class Performance:
    """One vehicle at one power limit: what the solver needs."""

    vehicle: VehicleModel
    power_limit_W: float
    drive: AccelerationTable
    brake: AccelerationTable
    steady: SteadyStateLimits
    compiled: bool = False           # solved by the compiled kernel (else the numpy reference)


def speed_grid(vehicle: VehicleModel, step_mps: float) -> np.ndarray:
    count = math.ceil(vehicle.rpm_limited_speed_mps / step_mps) + 2
    return np.arange(count) * step_mps


TOP_SPEED_BISECTIONS = 30


def _steady_lateral(vehicle: VehicleModel, speeds: np.ndarray, power_limit_W: float, compiled: bool,
                    iterations: int = 22) -> np.ndarray:
    if compiled:
        return kernel.steady_lateral(vehicle, speeds, power_limit_W, iterations)
    return steady_lateral_capability(vehicle, speed_state(vehicle, speeds), power_limit_W, iterations=iterations)


def steady_state_limits(vehicle: VehicleModel, speeds: np.ndarray, power_limit_W: float,
                        compiled: bool = False, lateral: np.ndarray | None = None) -> SteadyStateLimits:
    """The steady cornering capability at ``speeds`` and the top speed; ``lateral``: the capability, computed already."""
    if lateral is None:
        lateral = _steady_lateral(vehicle, speeds, power_limit_W, compiled)
    top = vehicle.rpm_limited_speed_mps
    unpowered = np.nonzero((lateral < 0) & (speeds > 0) & (speeds < top))[0]
    if unpowered.size:  # drag or power caps the top speed below the rpm limit: find it between grid nodes
        first = unpowered[0]
        top = float(speeds[max(first - 1, 0)]) if first <= 1 else _power_limited_top_speed(
            vehicle, float(speeds[first - 1]), float(speeds[first]), power_limit_W, compiled)
    return SteadyStateLimits(speed_mps=speeds, lateral_capability_mps2=lateral, top_speed_mps=top)


def _power_limited_top_speed(vehicle: VehicleModel, low: float, high: float, power_limit_W: float,
                             compiled: bool = False) -> float:
    """Highest speed in [low, high] the car can hold on a straight (bisection; ``low`` holds, ``high`` does not).

    Without it a power-limited car (a low endurance power limit) would be capped at the grid
    speed below its real top speed, up to one speed step slow on every straight.
    """
    if compiled:
        return kernel.power_limited_top_speed(vehicle, low, high, power_limit_W, TOP_SPEED_BISECTIONS)
    for _ in range(TOP_SPEED_BISECTIONS):
        middle = 0.5 * (low + high)
        holds = _steady_lateral(vehicle, np.array([middle]), power_limit_W, compiled, iterations=1)
        low, high = (middle, high) if holds[0] >= 0 else (low, middle)
    return low


def lateral_grid(lateral_max_mps2: float, step_mps2: float) -> np.ndarray:
    return np.arange(math.ceil(lateral_max_mps2 / step_mps2) + 2) * step_mps2


def _grid_state(vehicle: VehicleModel, speeds: np.ndarray, lateral: np.ndarray):
    """The speed state and lateral accelerations of every (speed, lateral) grid node, flattened."""
    every_speed = np.repeat(speeds, lateral.size)
    return speed_state(vehicle, every_speed), np.tile(lateral, speeds.size)


def brake_table(vehicle: VehicleModel, speeds: np.ndarray, lateral: np.ndarray) -> AccelerationTable:
    state, ay = _grid_state(vehicle, speeds, lateral)
    return AccelerationTable.tabulate(speeds, lateral, brake_capability(vehicle, state, ay).reshape(speeds.size, lateral.size))


def performance(vehicle: VehicleModel, power_limit_W: float, speed_step_mps: float, lateral_step_mps2: float,
                brake: AccelerationTable | None = None, compiled: bool = False, lazy: bool = False) -> Performance:
    """Tabulate a vehicle at a power limit (the brake table does not depend on it and can be shared).

    ``compiled`` builds the same tables with the compiled kernel (see ``kernel.py``); ``lazy`` (with
    ``compiled``) leaves each node to the kernel's first read of it (see :class:`AccelerationTable`).
    """
    power = min(power_limit_W, vehicle.battery.discharge_power_W)
    speeds = speed_grid(vehicle, speed_step_mps)
    steady = steady_state_limits(vehicle, speeds, power, compiled)
    lateral = lateral_grid(float(steady.lateral_capability_mps2.max()) * 1.02, lateral_step_mps2)
    if compiled and lazy:
        untabulated = np.full((speeds.size, lateral.size), np.nan)
        if brake is None:
            brake = AccelerationTable.tabulate(speeds, lateral, untabulated.copy(), (vehicle, speeds, lateral, 0.0, True))
        return Performance(vehicle=vehicle, power_limit_W=power, brake=brake, steady=steady, compiled=True,
                           drive=AccelerationTable.tabulate(speeds, lateral, untabulated, (vehicle, speeds, lateral, power, False)))
    if compiled:
        drive_grid, brake_grid = kernel.acceleration_grids(vehicle, speeds, lateral, power, with_brake=brake is None)
        if brake is None:
            assert brake_grid is not None  # asked for with_brake
            brake = AccelerationTable.tabulate(speeds, lateral, brake_grid)
        return Performance(vehicle=vehicle, power_limit_W=power, drive=AccelerationTable.tabulate(speeds, lateral, drive_grid),
                           brake=brake, steady=steady, compiled=True)
    state, ay = _grid_state(vehicle, speeds, lateral)
    drive_grid, _ = drive_capability(vehicle, state, ay, power)
    if brake is None:
        brake = brake_table(vehicle, speeds, lateral)
    return Performance(vehicle=vehicle, power_limit_W=power,
                       drive=AccelerationTable.tabulate(speeds, lateral, drive_grid.reshape(speeds.size, lateral.size)),
                       brake=brake, steady=steady)


def performance_pair(vehicle: VehicleModel, power_limit_W: float, other_power_limit_W: float, speed_step_mps: float,
                     lateral_step_mps2: float, lazy: bool = False) -> tuple[Performance, Performance]:
    """``performance`` at two power limits of one vehicle, compiled, the brake table shared, the grids in one kernel pass.

    The same tables as ``performance(vehicle, power_limit_W)`` and ``performance(vehicle,
    other_power_limit_W, brake=<the first's brake>)``: a lateral grid is ``k * step`` for k up to
    a count set by the steady capability, so both are tabulated on the longer grid and each
    keeps its own columns (a node's value does not depend on the grid around it). ``lazy``: lazy
    tables (see :class:`AccelerationTable`), each node tabulated when a run first reads it.
    """
    powers = [min(limit, vehicle.battery.discharge_power_W) for limit in (power_limit_W, other_power_limit_W)]
    speeds = speed_grid(vehicle, speed_step_mps)
    capabilities = kernel.steady_lateral_pair(vehicle, speeds, powers[0], powers[1])  # one bisection per speed for both limits
    steadies = [steady_state_limits(vehicle, speeds, power, True, lateral) for power, lateral in zip(powers, capabilities)]
    laterals = [lateral_grid(float(steady.lateral_capability_mps2.max()) * 1.02, lateral_step_mps2) for steady in steadies]
    if lazy:
        untabulated = lambda lateral: np.full((speeds.size, lateral.size), np.nan)  # noqa: E731
        brake = AccelerationTable.tabulate(speeds, laterals[0], untabulated(laterals[0]), (vehicle, speeds, laterals[0], 0.0, True))
        return tuple(Performance(vehicle=vehicle, power_limit_W=power, brake=brake, steady=steady, compiled=True,
                                 drive=AccelerationTable.tabulate(speeds, lateral, untabulated(lateral), (vehicle, speeds, lateral, power, False)))
                     for power, steady, lateral in zip(powers, steadies, laterals))  # type: ignore[return-value]
    widest = max(laterals, key=lambda grid: grid.size)
    drive, other_drive, brake_grid = kernel.acceleration_grids_pair(vehicle, speeds, widest, *powers)
    brake = AccelerationTable.tabulate(speeds, laterals[0], brake_grid[:, :laterals[0].size])
    return tuple(Performance(vehicle=vehicle, power_limit_W=power, brake=brake, steady=steady, compiled=True,
                             drive=AccelerationTable.tabulate(speeds, lateral, grid[:, :lateral.size]))
                 for power, steady, lateral, grid in zip(powers, steadies, laterals, (drive, other_drive)))  # type: ignore[return-value]
