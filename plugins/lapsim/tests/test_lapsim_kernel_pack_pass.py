"""The kernel's fused pass against the two passes it replaced, bit for bit.

``kernel_lap._totals`` books each segment's pack I^2 R in the pass that sums the run (it was a
pass of its own before). The replaced code is kept here, transcribed as plain Python on floats
(the same IEEE operations in the same order), and the kernel must give exactly its numbers, on
a solved endurance run with the pack on, over the whole lap and over a merged run's head.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from evmdo_lapsim import events as ev, kernel, kernel_lap as kl, runs as lapsim_runs
from evmdo_lapsim.baseline import baseline_assembly
from evmdo_lapsim.simulator import LapSim, Prepared

pytestmark = pytest.mark.skipif(not kernel.AVAILABLE, reason="numba is not importable")


def two_pass_totals(speeds, lengths, wheels, segments, sag, stop):
    """The pack losses on segments [0, stop) in a pass of their own, then the sums (the replaced code)."""
    open_circuit, resistance, auxiliary, inverter_efficiency = (float(value) for value in sag[:4])
    segments = segments.copy()
    if sag[4] > 0.0:
        for s in range(stop):
            time = segments[s, kl.TIME]
            traction = (segments[s, kl.OUT_J] - segments[s, kl.IN_J]) / time if time > 0 else 0.0
            terminal = traction + auxiliary
            root = math.sqrt(max(open_circuit * open_circuit - 4.0 * resistance * terminal, 0.0))
            current = 2.0 * terminal / (open_circuit + root)
            loss = current * current * resistance * time if math.isfinite(time) else 0.0
            if terminal >= 0.0:
                segments[s, kl.OUT_J] += loss
            else:
                segments[s, kl.IN_J] -= loss
            segments[s, kl.PACK_J] = loss
    totals = [0.0] * kl.TOTALS
    peak_power, peak_losses = auxiliary, 0.0
    for s in range(lengths.size):
        row = [float(value) for value in segments[s]]
        time = row[kl.TIME]
        totals[kl.TOTAL_TIME] += time
        totals[kl.TOTAL_OUT_J] += row[kl.OUT_J]
        totals[kl.TOTAL_IN_J] += row[kl.IN_J]
        totals[kl.TOTAL_DRAG_J] += row[kl.DRAG_J]
        totals[kl.DISTANCE] += float(lengths[s])
        totals[kl.FRICTION_TOTAL_J] += row[kl.FRICTION_J]
        totals[kl.REGENERATED_J] += row[kl.IN_J]
        if not (math.isfinite(time) and time > 0):
            continue
        battery = (row[kl.OUT_J] - row[kl.IN_J] - row[kl.PACK_J]) / time
        shaft, force = 0.0, 0.0
        for w in range(4):
            shaft += float(wheels[s, 1, w]) * float(wheels[s, 2, w])
            force += float(wheels[s, 0, w])
        shaft /= 60.0 / (2.0 * math.pi)
        wheel = force * (0.5 * (float(speeds[s]) + float(speeds[s + 1])))
        inverter = battery * (1.0 - inverter_efficiency) if battery > 0 else -battery * (1.0 / inverter_efficiency - 1.0)
        motor = max(battery - shaft - inverter, 0.0)
        power = battery + auxiliary
        totals[kl.DURATION] += time
        totals[kl.MOTOR_J] += motor * time
        totals[kl.INVERTER_J] += inverter * time
        totals[kl.GEAR_J] += abs(shaft - wheel) * time
        totals[kl.POWER_SQUARED_TIME] += power * power * time
        totals[kl.PACK_TOTAL_J] += row[kl.PACK_J]
        peak_power, peak_losses = max(peak_power, power), max(peak_losses, motor + inverter)
    totals[kl.AUXILIARY_J] = auxiliary * totals[kl.DURATION]
    totals[kl.PEAK_POWER], totals[kl.PEAK_LOSSES] = peak_power, peak_losses
    return segments, np.array(totals)


@pytest.mark.parametrize("stop_fraction", [1.0, 0.4])
def test_pack_losses_in_the_summing_pass_equal_their_own_pass(stop_fraction):
    simulator = LapSim(kernel=True)
    prepared = Prepared(baseline_assembly(motor_voltage_model="voltage_dependent"), simulator.settings, True)
    run = ev.solve_run(prepared.endurance, simulator.track("endurance"), 0.0, True)
    speeds, _, _, wheels, solved_segments, _ = run.kernel_arrays
    sag = kernel._run_arguments(prepared.endurance)[8]
    assert sag[4] > 0.0  # the voltage-dependent model books pack losses
    stop = int(stop_fraction * run.lengths_m.size)
    raw = np.zeros_like(solved_segments)  # the segments before their pack losses: what segment_energy writes
    kernel.kernel_runs.segment_energy(kernel.vehicle_parameters(prepared.endurance.vehicle), speeds, run.lengths_m,
                                      run.curvature_1pm, lapsim_runs.regeneration_cap_W(prepared.endurance), np.empty_like(wheels), raw,
                                      run.lengths_m.size)
    expected_segments, expected_totals = two_pass_totals(speeds, run.lengths_m, wheels, raw, sag, stop)
    fused = raw.copy()
    totals = kl._totals(speeds, run.lengths_m, wheels, fused, sag, stop)
    assert np.array_equal(fused, expected_segments)
    assert np.array_equal(totals, expected_totals)
    if stop_fraction == 1.0:  # and what the run itself booked
        assert np.array_equal(solved_segments, expected_segments)
        assert np.array_equal(run.kernel_arrays[5], expected_totals)
