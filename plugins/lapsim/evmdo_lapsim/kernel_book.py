"""A run's energy bookkeeping, pack losses and sums in one pass over its segments, with or without its record.

``kernel_runs.segment_energy`` writes every segment's wheel forces, torques and speeds and its
energy columns; ``kernel_lap._joined_totals`` then read them back to add the pack's I^2 R and
sum the run. A study reads only the sums, so :func:`book_head` does all three per segment and
writes the record only when asked (``record``: a trace, a plot, a test reads it). A lap that a
later one merges into (the endurance's standing lap) keeps a compact book of what its sums add
per segment (:data:`BOOK_COLUMNS`), so the later lap sums its tail from it in place.

The arithmetic is that of the two passes, value for value and in the same order (the record,
the totals and the book are bit for bit what they gave: ``tests/test_lapsim_kernel_book.py``).
"""

from __future__ import annotations

import math

from .jit import njit
from .kernel_physics import speed_state, torque_per_force
from .kernel_runs import segment_forces

# Totals vector and per-segment record columns (``kernel_lap`` re-exports them).
TIME, AX, AY, OUT_J, IN_J, DRAG_J, ROLLING_J, FRICTION_J, POWER_W, PACK_J = range(10)
SEGMENT_ROWS = 10
(TOTAL_TIME, TOTAL_OUT_J, TOTAL_IN_J, TOTAL_DRAG_J, DURATION, DISTANCE, MOTOR_J, INVERTER_J, GEAR_J, FRICTION_TOTAL_J,
 REGENERATED_J, AUXILIARY_J, POWER_SQUARED_TIME, PEAK_POWER, PEAK_LOSSES, PACK_TOTAL_J) = range(16)
TOTALS = 16
# The compact book of a segment: time, battery out and in (pack losses included), drag, friction
# brake, pack loss (J), the motors' shaft power and the wheels' power (W).
BOOK_TIME, BOOK_OUT_J, BOOK_IN_J, BOOK_DRAG_J, BOOK_FRICTION_J, BOOK_PACK_J, BOOK_SHAFT_W, BOOK_WHEEL_W = range(8)
BOOK_COLUMNS = 8
RPM_PER_RADPS = 60.0 / (2.0 * math.pi)


@njit(inline=True)
def pack_loss(time, out_J, in_J, open_circuit, resistance, auxiliary):
    """``sag.with_pack_losses`` on one segment: (out, in, loss), I^2 R added to what is drawn, withheld from what is regenerated."""
    traction = (out_J - in_J) / time if time > 0 else 0.0
    terminal = traction + auxiliary
    root = math.sqrt(max(open_circuit * open_circuit - 4.0 * resistance * terminal, 0.0))
    current = 2.0 * terminal / (open_circuit + root)
    loss = current * current * resistance * time if math.isfinite(time) else 0.0
    if terminal >= 0.0:
        return out_J + loss, in_J, loss
    return out_J, in_J - loss, loss


@njit(inline=True)
def add_segment(totals, time, out_J, in_J, drag_J, length, friction_J, pack_J, shaft, wheel, auxiliary, inverter_efficiency,
                peak_power, peak_losses):
    """One segment added to the run's sums (``loads.run_loads``: chain losses on finite segments); the new peaks."""
    totals[TOTAL_TIME] += time
    totals[TOTAL_OUT_J] += out_J
    totals[TOTAL_IN_J] += in_J
    totals[TOTAL_DRAG_J] += drag_J
    totals[DISTANCE] += length
    totals[FRICTION_TOTAL_J] += friction_J
    totals[REGENERATED_J] += in_J
    if not (math.isfinite(time) and time > 0):
        return peak_power, peak_losses
    battery = (out_J - in_J - pack_J) / time
    if battery > 0:
        inverter = battery * (1.0 - inverter_efficiency)
    else:
        inverter = -battery * (1.0 / inverter_efficiency - 1.0)
    motor = max(battery - shaft - inverter, 0.0)
    power = battery + auxiliary
    totals[DURATION] += time
    totals[MOTOR_J] += motor * time
    totals[INVERTER_J] += inverter * time
    totals[GEAR_J] += abs(shaft - wheel) * time
    totals[POWER_SQUARED_TIME] += power * power * time
    totals[PACK_TOTAL_J] += pack_J
    return max(peak_power, power), max(peak_losses, motor + inverter)


@njit
def book_head(p, speeds, lengths, curvature, charge_power, sag, stop, totals, record, wheels, segments, keep_book, book):
    """Segments [0, stop): bookkeeping (``segment_energy``), pack losses (sag[4] on) and sums into ``totals``; the peaks.

    ``record``: each segment's wheel forces, torques and speeds into ``wheels`` [stop, 3, 4] and
    its columns into ``segments`` [stop, 10]; ``keep_book``: its compact book into ``book``
    [stop, 8]. Either may be skipped (their arrays then need no rows).
    """
    open_circuit, resistance, auxiliary, inverter_efficiency = sag[0], sag[1], sag[2], sag[3]
    pack_on = sag[4] > 0.0
    peak_power, peak_losses = auxiliary, 0.0
    # a segment driven as the one before it (a top-speed straight, an arc at its steady cap: the same mean
    # speed, a_x and a_y) has its forces and battery power: they are functions of those three alone
    # (placeholders, set at the first segment: a second call of an inlined helper would compile its body twice)
    state, state_speed = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0), math.nan
    forces, power, braking = (0.0, 0.0, 0.0, 0.0), 0.0, 0.0
    last_mean, last_ax, last_ay = math.nan, math.nan, math.nan
    for s in range(stop):
        start, end = speeds[s], speeds[s + 1]
        mean = 0.5 * (start + end)
        time = lengths[s] / mean if mean > 0 else math.inf
        ax = (end * end - start * start) / (2.0 * lengths[s])
        ay = mean * mean * curvature[s]
        if not (mean == last_mean and ax == last_ax and ay == last_ay):
            if mean != state_speed:
                state, state_speed = speed_state(p, mean), mean
            forces, power, braking = segment_forces(p, state, mean, ax, ay, charge_power)
            last_mean, last_ax, last_ay = mean, ax, ay
        regenerated, shaft, force = 0.0, 0.0, 0.0
        for w in range(4):
            axle = 0 if w < 2 else 1
            torque = forces[w] * torque_per_force(p, axle, forces[w] < 0)
            rpm = state[5 + axle]
            if record:
                wheels[s, 0, w], wheels[s, 1, w], wheels[s, 2, w] = forces[w], torque, rpm
            regenerated += max(-forces[w], 0.0)
            shaft += torque * rpm
            force += forces[w]
        shaft /= RPM_PER_RADPS
        wheel = force * mean
        out_J, in_J = max(power, 0.0) * time, max(-power, 0.0) * time
        drag_J, friction_J = state[3] * lengths[s], (braking - regenerated) * lengths[s]
        pack_J = 0.0
        if pack_on:
            out_J, in_J, pack_J = pack_loss(time, out_J, in_J, open_circuit, resistance, auxiliary)
        if record:
            segments[s, TIME], segments[s, AX], segments[s, AY] = time, ax, ay
            segments[s, OUT_J], segments[s, IN_J], segments[s, DRAG_J] = out_J, in_J, drag_J
            segments[s, ROLLING_J], segments[s, FRICTION_J] = state[4] * lengths[s], friction_J
            segments[s, POWER_W], segments[s, PACK_J] = power, pack_J
        if keep_book:
            book[s, BOOK_TIME], book[s, BOOK_OUT_J], book[s, BOOK_IN_J], book[s, BOOK_DRAG_J] = time, out_J, in_J, drag_J
            book[s, BOOK_FRICTION_J], book[s, BOOK_PACK_J], book[s, BOOK_SHAFT_W], book[s, BOOK_WHEEL_W] = (
                friction_J, pack_J, shaft, wheel)
        peak_power, peak_losses = add_segment(totals, time, out_J, in_J, drag_J, lengths[s], friction_J, pack_J, shaft, wheel,
                                              auxiliary, inverter_efficiency, peak_power, peak_losses)
    return peak_power, peak_losses


@njit
def book_tail(lengths, book, start, sag, totals, peak_power, peak_losses):
    """Segments [start, n) summed from an earlier run's compact ``book`` (a merged run's tail, read in place); the peaks."""
    auxiliary, inverter_efficiency = sag[2], sag[3]
    for s in range(start, lengths.size):
        peak_power, peak_losses = add_segment(totals, book[s, BOOK_TIME], book[s, BOOK_OUT_J], book[s, BOOK_IN_J],
                                              book[s, BOOK_DRAG_J], lengths[s], book[s, BOOK_FRICTION_J], book[s, BOOK_PACK_J],
                                              book[s, BOOK_SHAFT_W], book[s, BOOK_WHEEL_W], auxiliary, inverter_efficiency,
                                              peak_power, peak_losses)
    return peak_power, peak_losses
