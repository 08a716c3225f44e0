"""One run in one compiled call: steady caps, both passes, energy bookkeeping, pack losses, totals and loads.

What ``events.solve_run`` does with ``solver.speed_profile``, ``energy.segment_energy``,
``sag.with_pack_losses`` and ``loads.run_loads`` (the reference, which stays the specification),
fused so that a run costs one call into the kernel instead of a dozen small numpy and kernel
calls: the Python around the kernel was as costly as the kernel itself.
"""

from __future__ import annotations

import math

import numpy as np

from .jit import njit
from .kernel_runs import backward_sweep, forward_sweep, segment_energy

# Columns of the per-segment array (``kernel_runs.segment_energy``'s nine, then the pack's I^2 R).
TIME, AX, AY, OUT_J, IN_J, DRAG_J, ROLLING_J, FRICTION_J, POWER_W, PACK_J = range(10)
SEGMENT_ROWS = 10
# Entries of the totals vector: the run's sums, then :class:`loads.RunLoads`'s fields.
(TOTAL_TIME, TOTAL_OUT_J, TOTAL_IN_J, TOTAL_DRAG_J, DURATION, DISTANCE, MOTOR_J, INVERTER_J, GEAR_J, FRICTION_TOTAL_J,
 REGENERATED_J, AUXILIARY_J, POWER_SQUARED_TIME, PEAK_POWER, PEAK_LOSSES, PACK_TOTAL_J) = range(16)
TOTALS = 16


@njit(inline=True)
def _interp_sorted(x, xp, fp):
    """np.interp(x, xp, fp) at one point for a non-decreasing xp (its binary search and formula)."""
    n = xp.size
    if x < xp[0]:
        return fp[0]
    if x >= xp[n - 1]:
        return fp[n - 1]
    low, high = 0, n - 1  # xp[low] <= x < xp[high]
    while high - low > 1:
        middle = (low + high) >> 1
        if xp[middle] <= x:
            low = middle
        else:
            high = middle
    if xp[low] == x:
        return fp[low]
    return (fp[low + 1] - fp[low]) / (xp[low + 1] - xp[low]) * (x - xp[low]) + fp[low]


@njit
def steady_caps(capability, inverse_square, top_speed, curvature):
    """``node_caps(SteadyStateLimits.max_speed(curvature))``: the speed cap at each of the n+1 nodes."""
    count = curvature.size
    segment = np.empty(count)
    for s in range(count):
        segment[s] = min(1.0 / math.sqrt(_interp_sorted(abs(curvature[s]), capability, inverse_square)), top_speed)
    caps = np.empty(count + 1)
    caps[0], caps[count] = segment[0], segment[count - 1]
    for s in range(1, count):
        caps[s] = min(segment[s - 1], segment[s])
    return caps


@njit
def braking_envelope(brake, inv_dv, inv_da, lengths, curvatures, caps, closed, lazy, axes):
    """``kernel.braking_envelope``: eq. 3.16, a closed lap's braking zone wrapped round its start (``lazy``: see ``solve``)."""
    rising = True
    for s in range(caps.size - 1):
        if not caps[s + 1] - caps[s] >= 0.0:  # as np.all(np.diff(caps) >= 0): a nan is no rise
            rising = False
            break
    if rising and not closed:
        return caps.copy()
    envelope = np.empty(caps.size)
    backward_sweep(brake, inv_dv, inv_da, lengths, curvatures, caps, caps[-1], envelope, False, lazy, axes)
    if closed:
        backward_sweep(brake, inv_dv, inv_da, lengths, curvatures, caps, min(envelope[0], caps[-1]), envelope, True, lazy, axes)
    return envelope


@njit
def solve(p, drive, brake, inv_dv, inv_da, capability, inverse_square, top_speed, lengths, curvature, start_speed,
          closed, charge_power, merge_speed, merge_steady, merge_braking, merge_wheels, merge_segments, merged, sag,
          drive_lazy, drive_axes, brake_lazy, brake_axes):
    """Speeds, caps, envelope [n+1], per-wheel [h, 3, 4] and per-segment [h, 10] arrays and totals of one run.

    h = n but for a merged run, whose segments from its join with the earlier run on (h of n)
    are the earlier run's ``merge_*`` and are not repeated here.

    ``inv_dv``, ``inv_da``: inverse grid steps of the (drive, brake) tables. ``merged``: a later
    run joining ``merge_*`` (the standing lap) where it meets it; its segments from there on are
    the earlier run's. ``sag``: (open-circuit V, resistance ohm,
    auxiliary W, inverter efficiency, on) of the pack (off: no pack losses, the thesis's reading).
    ``drive_lazy``/``brake_lazy``: that table's untabulated (NaN) cells are tabulated on first use
    from its ``*_axes`` (``kernel_runs.tabulate_cells``), so a run tabulates only the nodes it reads.
    """
    count = lengths.size
    magnitude = np.abs(curvature)
    if merged:
        steady, envelope = merge_steady, merge_braking
        speeds = forward_sweep(drive, inv_dv[0], inv_da[0], lengths, magnitude, envelope, start_speed, merge_speed, True,
                               drive_lazy, drive_axes)
        joined_at = 0
        for s in range(count, -1, -1):
            if speeds[s] != merge_speed[s]:
                joined_at = min(s + 1, count)
                break
    else:
        steady = steady_caps(capability, inverse_square, top_speed, curvature)
        envelope = braking_envelope(brake, inv_dv[1], inv_da[1], lengths, magnitude, steady, closed, brake_lazy, brake_axes)
        speeds = forward_sweep(drive, inv_dv[0], inv_da[0], lengths, magnitude, envelope, start_speed, envelope, False,
                               drive_lazy, drive_axes)
        joined_at = count
    # a merged run keeps only its head's segments: from the join on they are the earlier run's (not copied)
    wheels, segments = np.empty((joined_at, 3, 4)), np.empty((joined_at, SEGMENT_ROWS))
    segment_energy(p, speeds, lengths, curvature, charge_power, wheels, segments, joined_at)
    if sag[4] <= 0.0:  # no pack: no I^2 R (with it, _totals books every head segment's)
        segments[:, PACK_J] = 0.0
    tail_wheels, tail_segments = (merge_wheels, merge_segments) if merged else (wheels, segments)
    return speeds, steady, envelope, wheels, segments, _joined_totals(speeds, lengths, wheels, segments, sag, joined_at,
                                                                       tail_wheels, tail_segments)


@njit(inline=True)
def _pack_loss(segments, s, open_circuit, resistance, auxiliary):
    """``sag.with_pack_losses`` on segment s: I^2 R added to what is drawn, withheld from what is regenerated."""
    time = segments[s, TIME]
    traction = (segments[s, OUT_J] - segments[s, IN_J]) / time if time > 0 else 0.0
    terminal = traction + auxiliary
    root = math.sqrt(max(open_circuit * open_circuit - 4.0 * resistance * terminal, 0.0))
    current = 2.0 * terminal / (open_circuit + root)
    loss = current * current * resistance * time if math.isfinite(time) else 0.0
    if terminal >= 0.0:
        segments[s, OUT_J] += loss
    else:
        segments[s, IN_J] -= loss
    segments[s, PACK_J] = loss


@njit(inline=True)
def _book_segment(totals, speeds, lengths, wheels, segments, s, auxiliary, inverter_efficiency, peak_power, peak_losses):
    """Segment s (of ``wheels``, ``segments``) added to the run's sums; the peaks of power and losses with it."""
    time = segments[s, TIME]
    totals[TOTAL_TIME] += time
    totals[TOTAL_OUT_J] += segments[s, OUT_J]
    totals[TOTAL_IN_J] += segments[s, IN_J]
    totals[TOTAL_DRAG_J] += segments[s, DRAG_J]
    totals[DISTANCE] += lengths[s]
    totals[FRICTION_TOTAL_J] += segments[s, FRICTION_J]
    totals[REGENERATED_J] += segments[s, IN_J]
    if not (math.isfinite(time) and time > 0):
        return peak_power, peak_losses
    battery = (segments[s, OUT_J] - segments[s, IN_J] - segments[s, PACK_J]) / time
    shaft, force = 0.0, 0.0
    for w in range(4):
        shaft += wheels[s, 1, w] * wheels[s, 2, w]
        force += wheels[s, 0, w]
    shaft /= 60.0 / (2.0 * math.pi)
    wheel = force * (0.5 * (speeds[s] + speeds[s + 1]))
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
    totals[PACK_TOTAL_J] += segments[s, PACK_J]
    return max(peak_power, power), max(peak_losses, motor + inverter)


@njit
def _totals(speeds, lengths, wheels, segments, sag, losses_until):
    """:func:`_joined_totals` of one run's own arrays: pack losses on segments [0, losses_until), every segment summed."""
    return _joined_totals(speeds, lengths, wheels, segments, sag, losses_until, wheels, segments)


@njit
def _joined_totals(speeds, lengths, head_wheels, head_segments, sag, head, tail_wheels, tail_segments):
    """The run's sums and ``loads.run_loads`` (chain losses per finite segment) in one pass.

    Segments [0, head) are ``head_*``'s (with the pack on, ``sag[4]``, they get their I^2 R first,
    in the same pass); those from ``head`` on, a merged run's tail, are the earlier run's
    ``tail_*`` (losses included), read in place. Summed in segment order either way.
    """
    open_circuit, resistance, auxiliary, inverter_efficiency = sag[0], sag[1], sag[2], sag[3]
    pack_on = sag[4] > 0.0
    totals = np.zeros(TOTALS)
    peak_power, peak_losses = auxiliary, 0.0
    for s in range(head):
        if pack_on:
            _pack_loss(head_segments, s, open_circuit, resistance, auxiliary)
        peak_power, peak_losses = _book_segment(totals, speeds, lengths, head_wheels, head_segments, s, auxiliary,
                                                inverter_efficiency, peak_power, peak_losses)
    for s in range(head, lengths.size):
        peak_power, peak_losses = _book_segment(totals, speeds, lengths, tail_wheels, tail_segments, s, auxiliary,
                                                inverter_efficiency, peak_power, peak_losses)
    totals[AUXILIARY_J] = auxiliary * totals[DURATION]
    totals[PEAK_POWER], totals[PEAK_LOSSES] = peak_power, peak_losses
    return totals
