"""Compiled per-vehicle tables: driving and braking acceleration on the (v, a_y) grid, steady cornering.

Scalar twins of ``forces.drive_capability``, ``forces.brake_capability`` and
``forces.steady_lateral_capability`` (same fixed-point and bisection counts), looped over the
grid of ``envelope.performance``. The speed state is computed once per grid speed.
"""

from __future__ import annotations

import numpy as np

from .jit import njit
from .kernel_physics import (
    FZ_REF,
    LOAD_TRANSFER_ITERATIONS,
    MASS,
    MUX_REF,
    MUY_REF,
    MUY_SENS,
    POWER_ITERATIONS,
    electrical_power,
    lateral_utilisation,
    longitudinal_capacity,
    speed_state,
    wheel_loads,
)


@njit(inline=True)
def power_scale(p, state, v, forces, power_limit, scale, iterations):
    """Common factor (<= 1) on the driving forces holding battery power at ``power_limit``."""
    for _ in range(iterations):
        power = electrical_power(p, state, v, forces, scale)
        if power <= power_limit * (1 + 1e-9):  # within the limit: another pass would compute the same power
            break
        scale = scale * power_limit / power
    return scale


@njit(inline=True)
def _drive_forces(p, state, ax, ay):
    """The tire- and motor-limited driving forces (a 4-tuple) at (a_x, a_y): one load-transfer pass."""
    front_limit, rear_limit = state[7], state[8]
    loads = wheel_loads(p, state, ax, ay)
    front_use, rear_use = lateral_utilisation(p, loads, ay)
    capacity = longitudinal_capacity(p, loads, front_use, rear_use)
    return (min(capacity[0], front_limit), min(capacity[1], front_limit), min(capacity[2], rear_limit),
            min(capacity[3], rear_limit))


@njit(inline=True)
def drive_unpowered(p, state, ay):
    """The load-transfer passes before the power limit enters: a_x after them (the same at every power limit)."""
    ax, scale = 0.0, 1.0
    for _ in range(LOAD_TRANSFER_ITERATIONS - 2):
        forces = _drive_forces(p, state, ax, ay)
        ax = ((forces[0] * scale + forces[1] * scale + forces[2] * scale + forces[3] * scale) - state[2]) / p[MASS]
    return ax


@njit(inline=True)
def drive_powered(p, state, v, ay, ax, power_limit):
    """The last two load-transfer passes from :func:`drive_unpowered`'s a_x, the battery power held at ``power_limit``."""
    scale = 1.0
    for iteration in range(LOAD_TRANSFER_ITERATIONS - 2, LOAD_TRANSFER_ITERATIONS):
        forces = _drive_forces(p, state, ax, ay)
        first = iteration == LOAD_TRANSFER_ITERATIONS - 2  # then once more: loads moved with the scaled acceleration
        scale = power_scale(p, state, v, forces, power_limit, 1.0 if first else scale, POWER_ITERATIONS if first else 1)
        ax = ((forces[0] * scale + forces[1] * scale + forces[2] * scale + forces[3] * scale) - state[2]) / p[MASS]
    return ax


@njit(inline=True)
def drive_acceleration(p, state, v, ay, power_limit):
    """Maximum driving acceleration at (v, a_y): tires, motor torque, battery power; load transfer iterated."""
    return drive_powered(p, state, v, ay, drive_unpowered(p, state, ay), power_limit)


@njit(inline=True)
def brake_deceleration(p, state, ay):
    """Maximum deceleration (positive) at (v, a_y): the brakes saturate every tire."""
    decel = 0.0
    for _ in range(LOAD_TRANSFER_ITERATIONS):
        loads = wheel_loads(p, state, -decel, ay)
        front_use, rear_use = lateral_utilisation(p, loads, ay)
        capacity = longitudinal_capacity(p, loads, front_use, rear_use)
        decel = (capacity[0] + capacity[1] + capacity[2] + capacity[3] + state[2]) / p[MASS]
    return decel


@njit
def steady_lateral(p, v, power_limit, iterations):
    """Largest steady lateral acceleration at speed v; -1 where even a straight fails (bisection)."""
    lateral, straight_power, motors_hold = steady_lateral_parts(p, v, iterations)
    return lateral if straight_power <= power_limit and motors_hold else -1.0


@njit
def steady_lateral_parts(p, v, iterations):
    """:func:`steady_lateral`'s bisected lateral acceleration, the battery power of the straight at v, and whether
    the motors overcome the resistance there: the bisection does not depend on the power limit.

    Not inlined: called once per grid speed, and compiled once for all of its callers.
    """
    state = speed_state(p, v)
    front_motor, rear_motor = state[7], state[8]
    resistance = state[2]
    motor_total = front_motor + front_motor + rear_motor + rear_motor
    front_share = front_motor / max(motor_total, 1e-9) * resistance
    rear_share = rear_motor / max(motor_total, 1e-9) * resistance
    shared = (front_share, front_share, rear_share, rear_share)
    straight_power = electrical_power(p, state, v, shared, 1.0)
    mu_top = max(p[MUY_REF], p[MUX_REF]) - min(p[MUY_SENS], 0.0) * p[FZ_REF]
    low, high = 0.0, 1.5 * mu_top * (state[0] + state[1]) / p[MASS]
    for _ in range(iterations):
        middle = 0.5 * (low + high)
        loads = wheel_loads(p, state, 0.0, middle)
        front_use, rear_use = lateral_utilisation(p, loads, middle)
        capacity = longitudinal_capacity(p, loads, front_use, rear_use)
        supplied = (min(capacity[0], front_motor) + min(capacity[1], front_motor) + min(capacity[2], rear_motor)
                    + min(capacity[3], rear_motor))
        feasible = (supplied >= resistance and max(front_use, rear_use) <= 1.0
                    and min(min(loads[0], loads[1]), min(loads[2], loads[3])) >= 0.0)
        if feasible:
            low = middle
        else:
            high = middle
    return low, straight_power, motor_total >= resistance


@njit
def steady_lateral_grid(p, speeds, power_limit, iterations):
    """``steady_lateral`` at every speed of ``speeds``."""
    out = np.empty(speeds.size)
    for i in range(speeds.size):
        out[i] = steady_lateral(p, speeds[i], power_limit, iterations)
    return out


@njit
def steady_lateral_grid_pair(p, speeds, power_limit, other_power_limit, iterations):
    """``steady_lateral_grid`` at two power limits, each speed's bisection run once for both (the same values)."""
    out, other = np.empty(speeds.size), np.empty(speeds.size)
    for i in range(speeds.size):
        lateral, straight_power, motors_hold = steady_lateral_parts(p, speeds[i], iterations)
        out[i] = lateral if straight_power <= power_limit and motors_hold else -1.0
        other[i] = lateral if straight_power <= other_power_limit and motors_hold else -1.0
    return out, other


@njit
def power_limited_top_speed(p, low, high, power_limit, bisections):
    """Highest speed in [low, high] the car holds on a straight (``low`` holds, ``high`` does not)."""
    for _ in range(bisections):
        middle = 0.5 * (low + high)
        if steady_lateral(p, middle, power_limit, 1) >= 0:
            low = middle
        else:
            high = middle
    return low


@njit
def acceleration_grids(p, speeds, lateral, power_limit, with_brake):
    """Driving (and, with ``with_brake``, braking) acceleration on the speed x lateral grid."""
    drive = np.empty((speeds.size, lateral.size))
    brake = np.empty((speeds.size, lateral.size) if with_brake else (0, 0))
    for i in range(speeds.size):
        state = speed_state(p, speeds[i])
        for j in range(lateral.size):
            drive[i, j] = drive_acceleration(p, state, speeds[i], lateral[j], power_limit)
            if with_brake:
                brake[i, j] = brake_deceleration(p, state, lateral[j])
    return drive, brake


@njit
def acceleration_grids_pair(p, speeds, lateral, power_limit, other_power_limit):
    """``acceleration_grids`` (with the brake) and the driving grid at a second power limit, in one pass.

    The speed state and the load-transfer passes before the power limit enters are computed once
    per grid node for both limits (the same operations in the same order: the same values).
    """
    drive = np.empty((speeds.size, lateral.size))
    other = np.empty((speeds.size, lateral.size))
    brake = np.empty((speeds.size, lateral.size))
    for i in range(speeds.size):
        state = speed_state(p, speeds[i])
        for j in range(lateral.size):
            ax = drive_unpowered(p, state, lateral[j])
            drive[i, j] = drive_powered(p, state, speeds[i], lateral[j], ax, power_limit)
            other[i, j] = drive_powered(p, state, speeds[i], lateral[j], ax, other_power_limit)
            brake[i, j] = brake_deceleration(p, state, lateral[j])
    return drive, other, brake
