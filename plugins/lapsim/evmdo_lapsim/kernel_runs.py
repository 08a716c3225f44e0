"""Compiled runs: the braking and driving passes of ``solver.py`` and the energy bookkeeping of ``energy.py``.

The passes are the reference loops on arrays; the bookkeeping is ``energy.segment_energy``
segment by segment (water-filling, the secant on the regeneration cap), so no [4, n]
temporaries are built.
"""

from __future__ import annotations

import math

import numpy as np

from .jit import njit
from .kernel_physics import MASS, electrical_power, lateral_utilisation, longitudinal_capacity, speed_state, torque_per_force, wheel_loads
from .kernel_tables import brake_deceleration, drive_acceleration

CHARGE_ITERATIONS = 6


@njit(inline=True)
def _lookup(table, inv_dv, inv_da, v, curvature):
    """Bilinear lookup of an acceleration table at (v, v^2 |kappa|) (clamped to the grid)."""
    imax, jmax = table.shape[0] - 2, table.shape[1] - 2
    x = v * inv_dv
    i = min(int(x), imax)
    fx = x - i
    if curvature == 0.0:  # straight: along the zero-lateral column
        return table[i, 0] + fx * (table[i + 1, 0] - table[i, 0])
    y = v * v * curvature * inv_da
    j = min(int(y), jmax)
    fy = min(y - j, 1.0)
    t00, t01, t10 = table[i, j], table[i, j + 1], table[i + 1, j]
    return t00 + fx * (t10 - t00) + fy * (t01 - t00 + fx * (table[i + 1, j + 1] - t10 - t01 + t00))


@njit(inline=True)
def _untabulated(table, inv_dv, inv_da, v, curvature):
    """Whether a cell ``_lookup`` reads at (v, v^2 |kappa|) is still NaN (a lazy table's untabulated node)."""
    imax, jmax = table.shape[0] - 2, table.shape[1] - 2
    i = min(int(v * inv_dv), imax)
    if curvature == 0.0:
        return not (table[i, 0] == table[i, 0] and table[i + 1, 0] == table[i + 1, 0])
    j = min(int(v * v * curvature * inv_da), jmax)
    return not (table[i, j] == table[i, j] and table[i, j + 1] == table[i, j + 1]
                and table[i + 1, j] == table[i + 1, j] and table[i + 1, j + 1] == table[i + 1, j + 1])


@njit
def tabulate_cells(table, axes, inv_dv, inv_da, v, curvature):
    """Fill the NaN cells ``_lookup`` reads at (v, v^2 |kappa|) as ``kernel_tables.acceleration_grids`` would.

    ``axes`` (p, speeds, lateral, power limit, braking) says what the table holds: the braking
    deceleration, or the driving acceleration at the power limit; a cell's value is the same
    function of its node whether it is computed here, on first use, or with the whole grid.
    """
    p, speeds, lateral, power_limit, braking = axes
    imax, jmax = table.shape[0] - 2, table.shape[1] - 2
    i = min(int(v * inv_dv), imax)
    j = 0 if curvature == 0.0 else min(int(v * v * curvature * inv_da), jmax)
    last = j if curvature == 0.0 else j + 1
    for row in range(i, i + 2):
        state_known = False
        for column in range(j, last + 1):
            if table[row, column] == table[row, column]:
                continue
            if not state_known:  # one speed state per grid speed, as the full grid computes it
                state, state_known = speed_state(p, speeds[row]), True
            if braking:
                table[row, column] = brake_deceleration(p, state, lateral[column])
            else:
                table[row, column] = drive_acceleration(p, state, speeds[row], lateral[column], power_limit)


@njit
def backward_sweep(table, inv_dv, inv_da, lengths, curvatures, caps, end_speed, out, wrap, lazy, axes):
    """Braking pass into ``out`` (eq. 3.16); with ``wrap`` it lowers an existing envelope and stops where it no longer does.

    ``lazy``: the table's untabulated (NaN) cells are tabulated on first use (``tabulate_cells`` with ``axes``).
    """
    count = lengths.size
    v = min(end_speed, caps[count])
    out[count] = v
    for s in range(count - 1, -1, -1):
        cap = caps[s]
        if cap <= v:
            v = cap
        else:
            if lazy and _untabulated(table, inv_dv, inv_da, v, curvatures[s]):
                tabulate_cells(table, axes, inv_dv, inv_da, v, curvatures[s])
            b = _lookup(table, inv_dv, inv_da, v, curvatures[s])
            v = min(math.sqrt(v * v + 2.0 * b * lengths[s]), cap)
        if wrap and v >= out[s]:
            break
        out[s] = v


@njit
def forward_sweep(table, inv_dv, inv_da, lengths, curvatures, envelope, start_speed, merge, use_merge, lazy, axes):
    """Full-throttle pass under the braking envelope (eq. 3.14); joins ``merge`` where it meets it (``lazy``: as ``backward_sweep``)."""
    count = lengths.size
    out = np.empty(count + 1)
    v = min(start_speed, envelope[0])
    out[0] = v
    for s in range(count):
        cap = envelope[s + 1]
        if cap <= v:
            v = cap
        else:
            if lazy and _untabulated(table, inv_dv, inv_da, v, curvatures[s]):
                tabulate_cells(table, axes, inv_dv, inv_da, v, curvatures[s])
            a = _lookup(table, inv_dv, inv_da, v, curvatures[s])
            v2 = v * v + 2.0 * a * lengths[s]
            v = min(math.sqrt(v2) if v2 > 0.0 else 0.0, cap)
        if use_merge and v <= merge[s + 1]:
            out[s + 1:] = merge[s + 1:]
            break
        out[s + 1] = v
    return out


@njit(inline=True)
def water_fill(demand, limits):
    """Share ``demand`` over four wheels as equally as their ``limits`` (a 4-tuple) allow."""
    a, b, c, d = limits[0], limits[1], limits[2], limits[3]
    level = demand / 4
    if level <= min(min(a, b), min(c, d)):  # the common case, no wheel at its limit: the sort's first step
        return level, level, level, level
    if a > b:  # a five-comparison sorting network: no allocation per segment
        a, b = b, a
    if c > d:
        c, d = d, c
    if a > c:
        a, c = c, a
    if b > d:
        b, d = d, b
    if b > c:
        b, c = c, b
    taken, level = 0.0, math.inf
    for k, limit in enumerate((a, b, c, d)):
        candidate = (demand - taken) / (4 - k)
        if candidate <= limit and level == math.inf:
            level = candidate
        taken += limit
    if level == math.inf:
        total = limits[0] + limits[1] + limits[2] + limits[3]
        share = demand / total if total > 0 else 0.0
        return share * limits[0], share * limits[1], share * limits[2], share * limits[3]
    return min(limits[0], level), min(limits[1], level), min(limits[2], level), min(limits[3], level)


@njit(inline=True)
def _capped_regeneration(p, state, v, forces, recovered, charge_power):
    """Scale on the regenerating forces so the recovered power meets the cap (secant); (scale, recovered)."""
    target = charge_power * (1.0 - 1e-9)
    scale_old, recovered_old = 1.0, recovered
    scale = target / recovered
    for iteration in range(CHARGE_ITERATIONS + 1):  # the last pass only reports the power of the scale reached
        recovered = -electrical_power(p, state, v, forces, scale)
        error = recovered - target
        if iteration == CHARGE_ITERATIONS or abs(error) <= 1e-7 * charge_power:
            break
        step = 0.0
        if scale != scale_old:
            slope = (recovered - recovered_old) / (scale - scale_old)
            if slope > 0:
                step = error / slope
        scale_old, recovered_old = scale, recovered
        scale = min(max(scale - step, 0.0), 1.0)
    return scale, recovered


@njit(inline=True)
def segment_forces(p, state, mean, ax, ay, charge_power):
    """Wheel forces (a 4-tuple, negative regenerating), battery power and braking demand of one segment."""
    demand = p[MASS] * ax + state[2]
    loads = wheel_loads(p, state, ax, ay)
    front_use, rear_use = lateral_utilisation(p, loads, ay)
    capacity = longitudinal_capacity(p, loads, front_use, rear_use)
    braking = max(-demand, 0.0)
    if demand > 0:
        forces = water_fill(demand, (min(capacity[0], state[7]), min(capacity[1], state[7]), min(capacity[2], state[8]),
                                     min(capacity[3], state[8])))
    else:
        limits = (min(capacity[0], state[9]), min(capacity[1], state[9]), min(capacity[2], state[10]),
                  min(capacity[3], state[10]))
        regen = water_fill(min(braking, limits[0] + limits[1] + limits[2] + limits[3]), limits)
        forces = (-regen[0], -regen[1], -regen[2], -regen[3])
    power = electrical_power(p, state, mean, forces, 1.0)
    if -power > charge_power:
        scale, recovered = _capped_regeneration(p, state, mean, forces, -power, charge_power)
        forces = (forces[0] * scale, forces[1] * scale, forces[2] * scale, forces[3] * scale)
        power = -recovered
    return forces, power, braking


@njit
def segment_energy(p, speeds, lengths, curvature, charge_power, wheels, rows, stop):
    """Bookkeeping of segments [0, stop) into ``wheels`` [n, 3, 4] (force, torque, rpm per wheel) and ``rows`` [n, 9+].

    Segment-major, so that each segment's results are stored side by side. ``rows`` columns:
    time, a_x, a_y, battery out J, battery in J, drag J, rolling J, friction brake J, power W.
    The loop body is written out here: an inlined helper taking the arrays would pay reference
    counting on each of them per segment.
    """
    for s in range(stop):
        start, end = speeds[s], speeds[s + 1]
        mean = 0.5 * (start + end)
        time = lengths[s] / mean if mean > 0 else math.inf
        ax = (end * end - start * start) / (2.0 * lengths[s])
        ay = mean * mean * curvature[s]
        state = speed_state(p, mean)
        forces, power, braking = segment_forces(p, state, mean, ax, ay, charge_power)
        regenerated = 0.0
        for w in range(4):
            axle = 0 if w < 2 else 1
            wheels[s, 0, w] = forces[w]
            wheels[s, 1, w] = forces[w] * torque_per_force(p, axle, forces[w] < 0)
            wheels[s, 2, w] = state[5 + axle]
            regenerated += max(-forces[w], 0.0)
        rows[s, 0], rows[s, 1], rows[s, 2] = time, ax, ay
        rows[s, 3], rows[s, 4] = max(power, 0.0) * time, max(-power, 0.0) * time
        rows[s, 5], rows[s, 6] = state[3] * lengths[s], state[4] * lengths[s]
        rows[s, 7], rows[s, 8] = (braking - regenerated) * lengths[s], power
