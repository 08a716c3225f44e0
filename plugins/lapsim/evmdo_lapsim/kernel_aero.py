"""Compiled ride-height <-> downforce fixed point of ``aero.solve_aero_table``, and the converged coefficients.

The same damped iteration over every grid speed at once, with the same stopping rule (the
largest ride-height change of any speed under the tolerance), on scalars: the vectorised
reference spends ~40 small numpy calls per iteration on a few dozen speeds. The map travels as
one flat vector (three axes, then the lift, drag and share grids [speed, front, rear]) so the
inlined helpers take a single array: helpers taking several arrays pay reference counting on
each at every call.
"""

from __future__ import annotations

import numpy as np

from .jit import njit


@njit(inline=True)
def _weights(flat, at, n, value):
    """Lower index, upper index and fraction of ``value`` on the axis flat[at:at + n] (``aero._axis_weights``)."""
    if n == 1:
        return 0, 0, 0.0
    value = min(max(value, flat[at]), flat[at + n - 1])
    # searchsorted(axis, value, "left") - 1, clipped to [0, n - 2]: the count of knots below value (at most
    # n - 1: the clamp), by bisection (a walk from the first knot: the same count)
    low, high = 0, n - 1  # the count is in [low, high]
    while low < high:
        middle = (low + high) >> 1
        if flat[at + middle] < value:
            low = middle + 1
        else:
            high = middle
    i = min(max(low - 1, 0), n - 2)
    return i, i + 1, (value - flat[at + i]) / (flat[at + i + 1] - flat[at + i])


@njit(inline=True)
def _trilinear(flat, grid_at, shape, speed_weights, front_weights, rear_weights):
    """One coefficient grid [speed, front, rear] at the given axis weights (corners summed as the reference)."""
    si, si1, sf = speed_weights
    fi, fi1, ff = front_weights
    ri, ri1, rf = rear_weights
    front_count, rear_count = shape[1], shape[2]
    total = 0.0
    for ii, wi in ((si, 1.0 - sf), (si1, sf)):
        for jj, wj in ((fi, 1.0 - ff), (fi1, ff)):
            for kk, wk in ((ri, 1.0 - rf), (ri1, rf)):
                total += wi * wj * wk * flat[grid_at + (ii * front_count + jj) * rear_count + kk]
    return total


@njit(inline=True)
def _sprung_ride_heights(q, lift, front_share, static_front, static_rear, rate_front, rate_rear, added_front, added_lift):
    """Front and rear ride heights (mm) where the springs carry the map's and the increments' downforce at ``q``."""
    downforce = q * lift
    front = static_front - 1000.0 * downforce * front_share / rate_front - 1000.0 * q * added_front / rate_front
    rear = static_rear - 1000.0 * downforce * (1 - front_share) / rate_rear - 1000.0 * q * (added_lift - added_front) / rate_rear
    return front, rear


@njit(inline=True)
def _damped_iteration(axes, grid, lift_at, share_at, shape, speeds, q, front, rear, target_front, target_rear, damping,
                      static_front, static_rear, rate_front, rate_rear, added_front, added_lift):
    """One damped step of every speed's ride heights towards the springs' (``target_*``, undamped): the largest change.

    ``axes`` holds the three axes flat, ``grid`` the lift and share grids at ``lift_at`` and
    ``share_at`` (the same array as ``axes`` for a full map's flat vector).
    """
    speed_count, front_count, rear_count = shape
    front_at, rear_at = speed_count, speed_count + front_count
    change = 0.0
    for s in range(speeds.size):
        at_speed = _weights(axes, 0, speed_count, speeds[s])
        at_front, at_rear = _weights(axes, front_at, front_count, front[s]), _weights(axes, rear_at, rear_count, rear[s])
        target_front[s], target_rear[s] = _sprung_ride_heights(
            q[s], _trilinear(grid, lift_at, shape, at_speed, at_front, at_rear),
            _trilinear(grid, share_at, shape, at_speed, at_front, at_rear),
            static_front, static_rear, rate_front, rate_rear, added_front, added_lift)
        change = max(change, abs(target_front[s] - front[s]), abs(target_rear[s] - rear[s]))
    for s in range(speeds.size):
        front[s] += damping * (target_front[s] - front[s])
        rear[s] += damping * (target_rear[s] - rear[s])
    return change


@njit
def aero_table(flat, shape, speeds, q, static_front, static_rear, rate_front, rate_rear, added_front, added_lift,
               iterations, tolerance):
    """Ride heights (mm) and the map's lift, drag and front share at them, at each of ``speeds``.

    ``flat``: speed, front and rear axes then the lift, drag and share grids, ``shape`` their
    (speed, front, rear) sizes. Damped fixed point as the reference.
    """
    speed_count, front_count, rear_count = shape
    front_at, rear_at = speed_count, speed_count + front_count
    size = speed_count * front_count * rear_count
    lift_at = rear_at + rear_count
    drag_at, share_at = lift_at + size, lift_at + 2 * size
    count = speeds.size
    front, rear = np.full(count, static_front), np.full(count, static_rear)
    new_front, new_rear = np.empty(count), np.empty(count)
    damping = 1.0 if iterations == 1 else 0.5
    for _ in range(iterations):
        change = _damped_iteration(flat, flat, lift_at, share_at, shape, speeds, q, front, rear, new_front, new_rear, damping,
                                   static_front, static_rear, rate_front, rate_rear, added_front, added_lift)
        if change < tolerance:
            break
    lift, drag, share = np.empty(count), np.empty(count), np.empty(count)
    for s in range(count):
        at_speed = _weights(flat, 0, speed_count, speeds[s])
        at_front, at_rear = _weights(flat, front_at, front_count, front[s]), _weights(flat, rear_at, rear_count, rear[s])
        lift[s] = _trilinear(flat, lift_at, shape, at_speed, at_front, at_rear)
        drag[s] = _trilinear(flat, drag_at, shape, at_speed, at_front, at_rear)
        share[s] = _trilinear(flat, share_at, shape, at_speed, at_front, at_rear)
    return front, rear, lift, drag, share


@njit(inline=True)
def _missing_corners(values_known, listed, shape, speed_weights, front_weights, rear_weights, missing, count):
    """Append the flat indices of the cell's corners not yet known nor ``listed`` to ``missing`` (from ``count``),
    marking them listed; the new count."""
    front_count, rear_count = shape[1], shape[2]
    for ii in (speed_weights[0], speed_weights[1]):
        for jj in (front_weights[0], front_weights[1]):
            for kk in (rear_weights[0], rear_weights[1]):
                node = (ii * front_count + jj) * rear_count + kk
                if not values_known[node] and not listed[node]:
                    listed[node] = True
                    missing[count] = node
                    count += 1
    return count


@njit(inline=True)
def _missing_at(axes, shape, known, listed, speed, front, rear, missing, count):
    """:func:`_missing_corners` of the cell at (speed, front, rear)."""
    speed_count, front_count, rear_count = shape
    return _missing_corners(known, listed, shape, _weights(axes, 0, speed_count, speed),
                            _weights(axes, speed_count, front_count, front),
                            _weights(axes, speed_count + front_count, rear_count, rear), missing, count)


@njit(inline=True)
def _sorted_unlisted(missing, listed, count):
    """Sort ``missing[:count]`` in place (insertion: the list comes nearly sorted, speed by speed) and clear their marks."""
    for k in range(1, count):
        node, at = missing[k], k
        while at > 0 and missing[at - 1] > node:
            missing[at] = missing[at - 1]
            at -= 1
        missing[at] = node
    for k in range(count):
        listed[missing[k]] = False
    return count


#: Where the damped iteration heads from ride heights x towards their last target T: x + (T - x) times these.
PREFETCH_FRACTIONS = (0.5, 0.75, 0.875, 1.0)


@njit
def aero_table_on_nodes(axes, shape, values, known, constants, state, progress, missing, listed):
    """:func:`aero_table` on a map known only at some nodes: stops when it needs others, resumes where it stopped.

    ``axes``: the three axes, flat; ``values``: lift, drag and share at every node, flat (grid after
    grid), read only where ``known``; ``constants``: static front and rear ride heights, heave
    rates front and rear, the increments' front and total downforce areas, the tolerance, the
    iteration limit. ``state`` rows (one column per speed; few arguments: each costs at every
    call): the speeds, their dynamic pressures, the ride heights front and rear (start static),
    the last undamped targets front and rear (NaN before the first iteration), then the results
    lift, drag and share; ``progress``: [iterations done, 1 once converged]. Before each iteration (all its interpolation cells are fixed by the ride
    heights it starts from) and before the final coefficients, the cells' unknown corners go to
    ``missing`` and their count is returned: the caller fills them and calls again (with them, the
    corners of the cells the iteration heads for, to save calls: whether known or not changes no
    value). They are listed once each and sorted, as ``np.unique`` would give them (``listed``:
    a scratch mask over the nodes, all False between calls). 0 means done: ``lift``, ``drag``, ``share`` hold the result. The arithmetic is
    :func:`aero_table`'s, value for value.
    """
    static_front, static_rear, rate_front, rate_rear = constants[0], constants[1], constants[2], constants[3]
    added_front, added_lift, tolerance, iterations = constants[4], constants[5], constants[6], int(constants[7])
    speeds, q, front, rear, target_front, target_rear = state[0], state[1], state[2], state[3], state[4], state[5]
    lift, drag, share = state[6], state[7], state[8]
    speed_count, front_count, rear_count = shape
    front_at, rear_at = speed_count, speed_count + front_count
    size = speed_count * front_count * rear_count
    drag_at, share_at = size, 2 * size
    count = state.shape[1]
    damping = 1.0 if iterations == 1 else 0.5
    while True:
        needed = 0
        for s in range(count):
            needed = _missing_at(axes, shape, known, listed, speeds[s], front[s], rear[s], missing, needed)
        if needed:
            for s in range(count):
                if not np.isnan(target_front[s]):
                    for fraction in PREFETCH_FRACTIONS:
                        needed = _missing_at(axes, shape, known, listed, speeds[s],
                                             front[s] + fraction * (target_front[s] - front[s]),
                                             rear[s] + fraction * (target_rear[s] - rear[s]), missing, needed)
            return _sorted_unlisted(missing, listed, needed)
        if progress[1] == 1 or progress[0] >= iterations:
            break
        change = _damped_iteration(axes, values, 0, share_at, shape, speeds, q, front, rear, target_front, target_rear,
                                   damping, static_front, static_rear, rate_front, rate_rear, added_front, added_lift)
        progress[0] += 1
        if change < tolerance:
            progress[1] = 1
    for s in range(count):
        at_speed = _weights(axes, 0, speed_count, speeds[s])
        at_front, at_rear = _weights(axes, front_at, front_count, front[s]), _weights(axes, rear_at, rear_count, rear[s])
        lift[s] = _trilinear(values, 0, shape, at_speed, at_front, at_rear)
        drag[s] = _trilinear(values, drag_at, shape, at_speed, at_front, at_rear)
        share[s] = _trilinear(values, share_at, shape, at_speed, at_front, at_rear)
    return 0
