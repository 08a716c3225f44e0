"""One run in one compiled call: steady caps, both passes, energy bookkeeping, pack losses, totals and loads.

What ``runs.solve_run`` does with ``solver.speed_profile``, ``energy.segment_energy``,
``sag.with_pack_losses`` and ``loads.run_loads`` (the reference, which stays the specification),
fused so that a run costs one call into the kernel instead of a dozen small numpy and kernel
calls: the Python around the kernel was as costly as the kernel itself.
"""

from __future__ import annotations

import math

import numpy as np

from .jit import njit
from .kernel_book import (  # noqa: F401 - the columns and totals entries are kernel_lap's public names
    AUXILIARY_J,
    AX,
    AY,
    BOOK_COLUMNS,
    DISTANCE,
    DRAG_J,
    DURATION,
    FRICTION_J,
    FRICTION_TOTAL_J,
    GEAR_J,
    IN_J,
    INVERTER_J,
    MOTOR_J,
    OUT_J,
    PACK_J,
    PACK_TOTAL_J,
    PEAK_LOSSES,
    PEAK_POWER,
    POWER_SQUARED_TIME,
    POWER_W,
    REGENERATED_J,
    ROLLING_J,
    SEGMENT_ROWS,
    TIME,
    TOTAL_DRAG_J,
    TOTAL_IN_J,
    TOTAL_OUT_J,
    TOTAL_TIME,
    TOTALS,
    add_segment,
    book_head,
    book_tail,
    pack_loss,
)
from .kernel_runs import backward_sweep, forward_sweep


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
    magnitude, cap = math.nan, 0.0
    for s in range(count):
        if abs(curvature[s]) != magnitude:  # an arc's segments share their curvature: its cap computed once
            magnitude = abs(curvature[s])
            cap = min(1.0 / math.sqrt(_interp_sorted(magnitude, capability, inverse_square)), top_speed)
        segment[s] = cap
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
          drive_lazy, drive_axes, brake_lazy, brake_axes, record, keep_book, merge_book):
    """Speeds, caps, envelope [n+1], per-wheel [h, 3, 4] and per-segment [h, 10] arrays, totals and book [h, 8] of one run.

    h = n but for a merged run, whose segments from its join with the earlier run on (h of n)
    are the earlier run's ``merge_*`` and are not repeated here.

    ``inv_dv``, ``inv_da``: inverse grid steps of the (drive, brake) tables. ``merged``: a later
    run joining ``merge_*`` (the standing lap) where it meets it; its segments from there on are
    the earlier run's. ``sag``: (open-circuit V, resistance ohm,
    auxiliary W, inverter efficiency, on) of the pack (off: no pack losses, the thesis's reading).
    ``drive_lazy``/``brake_lazy``: that table's untabulated (NaN) cells are tabulated on first use
    from its ``*_axes`` (``kernel_runs.tabulate_cells``), so a run tabulates only the nodes it reads.
    ``record``: the per-wheel and per-segment arrays are written (else they have no rows), and a
    merged run's tail is summed from the earlier run's ``merge_wheels``/``merge_segments``; without
    it, from the earlier run's compact ``merge_book`` (``kernel_book``). ``keep_book``: this run's
    book is kept (else it has no rows), for a later run to merge into.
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
    rows = joined_at if record else 0
    wheels, segments = np.empty((rows, 3, 4)), np.empty((rows, SEGMENT_ROWS))
    book = np.empty((joined_at if keep_book else 0, BOOK_COLUMNS))
    totals = np.zeros(TOTALS)
    peak_power, peak_losses = book_head(p, speeds, lengths, curvature, charge_power, sag, joined_at, totals, record, wheels,
                                        segments, keep_book, book)
    if record:
        for s in range(joined_at, count):
            peak_power, peak_losses = _book_segment(totals, speeds, lengths, merge_wheels, merge_segments, s, sag[2], sag[3],
                                                    peak_power, peak_losses)
    else:
        peak_power, peak_losses = book_tail(lengths, merge_book, joined_at, sag, totals, peak_power, peak_losses)
    totals[AUXILIARY_J] = sag[2] * totals[DURATION]
    totals[PEAK_POWER], totals[PEAK_LOSSES] = peak_power, peak_losses
    return speeds, steady, envelope, wheels, segments, totals, book


@njit(inline=True)
def _pack_loss(segments, s, open_circuit, resistance, auxiliary):
    """``sag.with_pack_losses`` on segment s of ``segments`` (``kernel_book.pack_loss``), in place."""
    segments[s, OUT_J], segments[s, IN_J], segments[s, PACK_J] = pack_loss(segments[s, TIME], segments[s, OUT_J],
                                                                           segments[s, IN_J], open_circuit, resistance,
                                                                           auxiliary)


@njit(inline=True)
def _book_segment(totals, speeds, lengths, wheels, segments, s, auxiliary, inverter_efficiency, peak_power, peak_losses):
    """Segment s (of ``wheels``, ``segments``) added to the run's sums (``kernel_book.add_segment``); the new peaks."""
    shaft, force = 0.0, 0.0
    for w in range(4):
        shaft += wheels[s, 1, w] * wheels[s, 2, w]
        force += wheels[s, 0, w]
    shaft /= 60.0 / (2.0 * math.pi)
    wheel = force * (0.5 * (speeds[s] + speeds[s + 1]))
    return add_segment(totals, segments[s, TIME], segments[s, OUT_J], segments[s, IN_J], segments[s, DRAG_J], lengths[s],
                       segments[s, FRICTION_J], segments[s, PACK_J], shaft, wheel, auxiliary, inverter_efficiency, peak_power,
                       peak_losses)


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
