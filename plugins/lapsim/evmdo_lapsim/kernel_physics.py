"""The wheel-force model of ``forces.py`` and ``motor.py`` at one operating point, for the compiled kernel.

Same equations, same iteration counts and same interpolation as the vectorised reference (which
stays the specification: ``tests/test_lapsim_kernel.py`` holds the two to 0.1 %), written on
scalars so numba compiles them into tight loops. A vehicle travels as ONE float vector ``p``:
the parameters at the indices below, then its tables (aero coefficients on their speed grid,
the peak-torque curve, the uniform efficiency map) at offsets stored in ``p`` itself. Helpers
take ``p`` and scalars and return tuples (wheel loads, capacities, forces as 4-tuples): an
inlined helper that receives several arrays costs reference-count traffic on each of them at
every call, which was four fifths of a segment's cost. Wheels are front outer, front inner,
rear outer, rear inner as in the reference.
"""

from __future__ import annotations

import math

from .jit import njit

# Indices into the parameter vector p (see kernel.vehicle_parameters).
MASS, GRAVITY, WHEEL_BASE, COG_X, COG_Z, TRACK, LLTD, ROLLING, RADIUS, INVERTER, AIR_DENSITY = range(11)
RATIO_F, RATIO_R, GEAR_EFF_F, GEAR_EFF_R = range(11, 15)
FZ_REF, MUX_REF, MUY_REF, MUX_SENS, MUY_SENS = range(15, 20)
SPEED_LIMIT_RPM, TORQUE_STEP, MAP_SPEED_STEP, MIN_EFFICIENCY, RPM_PER_RADPS = range(20, 25)
# Derived once per vehicle (fewer divisions per segment): static axle loads, rpm per m/s,
# tire force per N m of motor torque driving and regenerating, per axle.
STATIC_F, STATIC_R, WEIGHT, RPM_PER_MPS_F, RPM_PER_MPS_R = range(25, 30)
DRIVE_FORCE_F, DRIVE_FORCE_R, REGEN_FORCE_F, REGEN_FORCE_R = range(30, 34)
# Reciprocals and products of the above, so that the per-node and per-segment arithmetic
# multiplies instead of dividing (the results move by rounding only): motor torque per tire
# force, map steps, pitch and roll transfer per unit acceleration, each axle's share of a
# lateral force, inverter x gear efficiency per axle.
TORQUE_DRIVE_F, TORQUE_DRIVE_R, TORQUE_REGEN_F, TORQUE_REGEN_R = range(34, 38)
INV_TORQUE_STEP, INV_MAP_SPEED_STEP, PITCH_PER_AX, ROLL_PER_AY, FRONT_LATERAL, REAR_LATERAL = range(38, 44)
CHAIN_F, CHAIN_R = range(44, 46)
# Where the tables sit in p: aero [speed, lift, drag, share] x count, curve [rpm, torque] x count,
# efficiency grid rows x columns (row-major, by torque then speed).
AERO_AT, AERO_COUNT, CURVE_AT, CURVE_COUNT, GRID_AT, GRID_ROWS, GRID_COLUMNS = range(46, 53)
# The torque curve's knots are not evenly spaced: a table of buckets of equal rpm width gives the
# interval to start from (the largest knot index at or below the bucket's start), so a lookup
# walks one step at most instead of searching.
HINT_AT, HINT_COUNT, HINT_PER_RPM = range(53, 56)
PARAMETER_COUNT = 56
HINT_BUCKETS_PER_KNOT = 4
LOAD_TRANSFER_ITERATIONS = 4
POWER_ITERATIONS = 2
STEADY_ITERATIONS = 22


@njit(inline=True)
def interp_weights(x, xp):
    """Lower index and fraction of x on the ascending grid xp, clamped at its ends (as np.interp).

    The first guess assumes equal steps (the aero grid is a linspace), then walks to the right
    interval, so any ascending grid is still read right.
    """
    n = xp.size
    if x <= xp[0]:
        return 0, 0.0
    if x >= xp[n - 1]:
        return n - 2, 1.0
    i = min(max(int((x - xp[0]) / (xp[1] - xp[0])), 0), n - 2)
    while i > 0 and xp[i] > x:
        i -= 1
    while i < n - 2 and xp[i + 1] < x:
        i += 1
    return i, (x - xp[i]) / (xp[i + 1] - xp[i])


@njit(inline=True)
def table_weights(p, at, n, x):
    """:func:`interp_weights` on the grid p[at:at + n] (n >= 2)."""
    if x <= p[at]:
        return 0, 0.0
    if x >= p[at + n - 1]:
        return n - 2, 1.0
    i = min(max(int((x - p[at]) / (p[at + 1] - p[at])), 0), n - 2)
    while i > 0 and p[at + i] > x:
        i -= 1
    while i < n - 2 and p[at + i + 1] < x:
        i += 1
    return i, (x - p[at + i]) / (p[at + i + 1] - p[at + i])


@njit(inline=True)
def peak_torque(p, rpm):
    """np.interp of the torque curve at rpm (the interval found from the bucket hints)."""
    at, n = int(p[CURVE_AT]), int(p[CURVE_COUNT])
    if n == 1:
        return p[at + 1]
    if rpm <= p[at]:
        return p[at + n]
    if rpm >= p[at + n - 1]:
        return p[at + 2 * n - 1]
    i = int(p[int(p[HINT_AT]) + min(int((rpm - p[at]) * p[HINT_PER_RPM]), int(p[HINT_COUNT]) - 1)])
    while i > 0 and p[at + i] > rpm:
        i -= 1
    while i < n - 2 and p[at + i + 1] < rpm:
        i += 1
    k = at + n + i
    return p[k] + (p[k + 1] - p[k]) * ((rpm - p[at + i]) / (p[at + i + 1] - p[at + i]))


@njit(inline=True)
def speed_state(p, v):
    """(axle_f, axle_r, resistance, drag, rolling, rpm_f, rpm_r, drive_f, drive_r, regen_f, regen_r) at speed v."""
    q = 0.5 * p[AIR_DENSITY] * v * v
    at, n = int(p[AERO_AT]), int(p[AERO_COUNT])
    if n == 1:
        lift, drag_area, share = p[at + 1], p[at + 2], p[at + 3]
    else:  # one search for the three coefficients on the same grid
        i, fraction = table_weights(p, at, n, v)
        k = at + n + i
        lift = p[k] + (p[k + 1] - p[k]) * fraction
        k += n
        drag_area = p[k] + (p[k + 1] - p[k]) * fraction
        k += n
        share = p[k] + (p[k + 1] - p[k]) * fraction
    downforce = q * lift
    axle_f = p[STATIC_F] + downforce * share
    axle_r = p[STATIC_R] + downforce * (1.0 - share)
    drag = q * drag_area
    rolling = p[ROLLING] * (p[WEIGHT] + downforce)
    rpm_f = v * p[RPM_PER_MPS_F]
    rpm_r = v * p[RPM_PER_MPS_R]
    limit = p[SPEED_LIMIT_RPM] * (1.0 + 1e-9)
    peak_f = peak_torque(p, rpm_f) if rpm_f <= limit else 0.0
    peak_r = peak_torque(p, rpm_r) if rpm_r <= limit else 0.0
    drive_f, drive_r = peak_f * p[DRIVE_FORCE_F], peak_r * p[DRIVE_FORCE_R]
    regen_f, regen_r = peak_f * p[REGEN_FORCE_F], peak_r * p[REGEN_FORCE_R]
    return axle_f, axle_r, drag + rolling, drag, rolling, rpm_f, rpm_r, drive_f, drive_r, regen_f, regen_r


@njit(inline=True)
def wheel_loads(p, state, ax, ay):
    """Vertical loads of the four wheels (static, aero, pitch and roll transfer)."""
    pitch = ax * p[PITCH_PER_AX]
    roll = abs(ay) * p[ROLL_PER_AY]
    lltd = p[LLTD]
    return (0.5 * state[0] - 0.5 * pitch + lltd * roll, 0.5 * state[0] - 0.5 * pitch - lltd * roll,
            0.5 * state[1] + 0.5 * pitch + (1.0 - lltd) * roll, 0.5 * state[1] + 0.5 * pitch + (lltd - 1.0) * roll)


@njit(inline=True)
def _peak_force(load, mu_reference, sensitivity, fz_reference):
    load = max(load, 0.0)
    return max(mu_reference + sensitivity * (load - fz_reference), 0.0) * load


@njit(inline=True)
def lateral_utilisation(p, loads, ay):
    """Front and rear lateral utilisation (yaw-moment balance over each axle's two tires)."""
    demand = p[MASS] * abs(ay)
    if demand <= 0.0:
        return 0.0, 0.0
    mu, sensitivity, reference = p[MUY_REF], p[MUY_SENS], p[FZ_REF]
    front_capacity = _peak_force(loads[0], mu, sensitivity, reference) + _peak_force(loads[1], mu, sensitivity, reference)
    rear_capacity = _peak_force(loads[2], mu, sensitivity, reference) + _peak_force(loads[3], mu, sensitivity, reference)
    front_demand = demand * p[FRONT_LATERAL]
    rear_demand = demand * p[REAR_LATERAL]
    front = front_demand / front_capacity if front_capacity > 0.0 else math.inf
    rear = rear_demand / rear_capacity if rear_capacity > 0.0 else math.inf
    return front, rear


@njit(inline=True)
def _remaining(p, load, use):
    use = min(use, 1.0)
    return _peak_force(load, p[MUX_REF], p[MUX_SENS], p[FZ_REF]) * math.sqrt(1.0 - use * use)


@njit(inline=True)
def longitudinal_capacity(p, loads, front_use, rear_use):
    """Remaining longitudinal force of each wheel (friction ellipse)."""
    return (_remaining(p, loads[0], front_use), _remaining(p, loads[1], front_use),
            _remaining(p, loads[2], rear_use), _remaining(p, loads[3], rear_use))


@njit(inline=True)
def motor_efficiency(p, torque, rpm):
    """Bilinear lookup of the uniform efficiency map at |torque|, rpm (clamped), floored."""
    at, rows, columns = int(p[GRID_AT]), int(p[GRID_ROWS]), int(p[GRID_COLUMNS])
    x = min(max(abs(torque) * p[INV_TORQUE_STEP], 0.0), rows - 1.000001)
    y = min(max(rpm * p[INV_MAP_SPEED_STEP], 0.0), columns - 1.000001)
    i, j = int(x), int(y)
    fx, fy = x - i, y - j
    k = at + i * columns + j
    low = p[k] * (1 - fy) + p[k + 1] * fy
    high = p[k + columns] * (1 - fy) + p[k + columns + 1] * fy
    return max(low + fx * (high - low), p[MIN_EFFICIENCY])


@njit(inline=True)
def torque_per_force(p, axle, regenerating):
    """Motor torque per newton of tire force (gear losses oppose the power flow)."""
    if regenerating:
        return p[TORQUE_REGEN_F] if axle == 0 else p[TORQUE_REGEN_R]
    return p[TORQUE_DRIVE_F] if axle == 0 else p[TORQUE_DRIVE_R]


@njit(inline=True)
def motor_power(p, force, rpm, v, axle):
    """Battery power of one motor giving tire force ``force`` at speed v (negative regenerating), W."""
    if force == 0.0:  # no torque, no power (the chain efficiency is at least the map's floor)
        return 0.0
    regenerating = force < 0.0
    eta = motor_efficiency(p, force * torque_per_force(p, axle, regenerating), rpm)
    chain = p[CHAIN_F] if axle == 0 else p[CHAIN_R]
    mechanical = force * v
    if regenerating:
        return mechanical * (max(2.0 - 1.0 / eta, 0.0) * chain)
    return mechanical / (eta * chain)


@njit(inline=True)
def electrical_power(p, state, v, forces, scale):
    """Battery power of wheel forces ``forces * scale`` at speed v (negative regenerating), W.

    The two motors of an axle turn at the same speed, so equal forces (the common case: water-
    filled or motor-limited) draw the same power: it is computed once. One call site of
    :func:`motor_power` (a loop), so numba inlines its body once: compile time grows with the
    number of inlined copies.
    """
    total, previous_force, previous_power = 0.0, math.nan, 0.0
    for wheel in range(4):
        axle = wheel >> 1
        force = forces[wheel] * scale
        if wheel & 1 and force == previous_force:  # the inner motor of the axle, as loaded as the outer one
            power = previous_power
        else:
            power = motor_power(p, force, state[5 + axle], v, axle)
        previous_force, previous_power = force, power
        total += power
    return total
