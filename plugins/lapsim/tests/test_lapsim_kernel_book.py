"""Round six's bookkeeping in one pass (``kernel_book``): the same record and sums as the two passes, and runs
solved for their totals only give the same numbers as recorded runs, bit for bit.

The study path (``LapSim.simulate`` without traces) no longer writes each segment's wheel forces,
torques and speeds and energy columns: it books, adds the pack's losses and sums them in one
pass and builds the record only when something reads it. The old passes stay here as the
reference: ``kernel_runs.segment_energy`` then ``kernel_lap._totals``.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pytest

from evmdo_lapsim import events as ev, kernel, kernel_lap as kl, runs as lapsim_runs
from evmdo_lapsim.baseline import baseline_assembly
from evmdo_lapsim.energy import SegmentEnergy
from evmdo_lapsim.loads import run_loads
from evmdo_lapsim.simulator import LapSim, Prepared

pytestmark = pytest.mark.skipif(not kernel.AVAILABLE, reason="numba is not importable")


def _random_design(seed: int):
    """``test_lapsim_kernel.random_design`` (the suite imports tests as files)."""
    spec = importlib.util.spec_from_file_location("_kernel_book_designs", Path(__file__).with_name("test_lapsim_kernel.py"))
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.random_design(seed)


CASES = [("fixed_600V", None), ("voltage_dependent", None), ("fixed_600V", 4), ("fixed_600V", 11), ("voltage_dependent", 7)]


def _assembly(voltage_model, seed):
    return baseline_assembly(motor_voltage_model=voltage_model) if seed is None else _random_design(seed)


@pytest.fixture(scope="module")
def simulator():
    return LapSim(kernel=True)


def _runs(simulator, assembly, record):
    """Acceleration, autocross, standing and running endurance laps, each on fresh lazy tables."""
    prepared = Prepared(assembly, simulator.settings, True, lazy=True)
    acceleration = ev.solve_run(prepared.events, simulator.track("acceleration"), 0.0, False, record=record)
    autocross = ev.solve_run(prepared.events, simulator.track("autocross", assembly.competition), 0.0, False, record=record)
    track = simulator.track("endurance", assembly.competition)
    standing = ev.solve_run(prepared.endurance, track, 0.0, True, record=record)
    running = ev.solve_run(prepared.endurance, track, float(standing.profile.speed_mps[-1]), True, merge=standing, record=record)
    return prepared, [acceleration, autocross, standing, running]


@pytest.mark.parametrize(("voltage_model", "seed"), CASES)
def test_the_one_pass_record_and_sums_are_the_two_passes(simulator, voltage_model, seed):
    prepared, runs = _runs(simulator, _assembly(voltage_model, seed), record=True)
    for run, performance in zip(runs[:3], (prepared.events, prepared.events, prepared.endurance)):
        speeds, _, _, wheels, segments, totals = run.kernel_arrays
        count = run.lengths_m.size
        old_wheels, old_segments = np.empty((count, 3, 4)), np.empty((count, kl.SEGMENT_ROWS))
        kernel.kernel_runs.segment_energy(kernel.vehicle_parameters(performance.vehicle), speeds, run.lengths_m,
                                          run.curvature_1pm, lapsim_runs.regeneration_cap_W(performance), old_wheels, old_segments, count)
        sag = kernel._run_arguments(performance)[8]
        if sag[4] <= 0.0:
            old_segments[:, kl.PACK_J] = 0.0
        old_totals = kl._totals(speeds, run.lengths_m, old_wheels, old_segments, sag, count)
        assert np.array_equal(wheels, old_wheels) and np.array_equal(segments, old_segments)
        assert np.array_equal(totals, old_totals)
    running, standing = runs[3], runs[2]
    speeds, _, _, head_wheels, head_segments, totals = running.kernel_arrays
    head = head_wheels.shape[0]
    wheels = np.concatenate([head_wheels, standing.kernel_arrays[3][head:]])
    segments = np.concatenate([head_segments, standing.kernel_arrays[4][head:]])
    assert np.array_equal(totals, kl._totals(speeds, running.lengths_m, wheels, segments, kernel._run_arguments(prepared.endurance)[8], 0))


@pytest.mark.parametrize(("voltage_model", "seed"), CASES)
def test_runs_solved_for_their_totals_are_the_recorded_runs(simulator, voltage_model, seed):
    assembly = _assembly(voltage_model, seed)
    prepared, recorded = _runs(simulator, assembly, record=True)
    _, totals_only = _runs(simulator, assembly, record=False)
    for full, lean in zip(recorded, totals_only):
        assert lean.kernel_arrays[3] is None and lean.kernel_arrays[4] is None  # no record written
        for k in (0, 1, 2, 5):  # speeds, caps, envelope, totals
            assert np.array_equal(full.kernel_arrays[k], lean.kernel_arrays[k])
        for name in ("speed_mps", "steady_state_mps", "braking_mps"):
            assert np.array_equal(getattr(full.profile, name), getattr(lean.profile, name))
        assert lean.time_s == full.time_s and lean.net_energy_Wh() == full.net_energy_Wh()
        assert run_loads(prepared.vehicle, lean) == run_loads(prepared.vehicle, full)
    standing, running = totals_only[2], totals_only[3]
    assert standing.book is not None and standing.book.shape == (standing.lengths_m.size, kl.BOOK_COLUMNS)
    assert totals_only[0].book is None and totals_only[1].book is None  # open runs: nothing merges into them
    assert running.joins is standing and running.book is not None and 0 < running.book.shape[0] < running.lengths_m.size
    # the record, when read, is the recorded run's, field by field (the running lap's joined with the standing lap's)
    for full, lean in zip(recorded, totals_only):
        for name in SegmentEnergy.__dataclass_fields__:
            expected, got = getattr(full.energy, name), getattr(lean.energy, name)
            assert (expected is None and got is None) or np.array_equal(expected, got), name
        assert all(np.array_equal(a, b) for a, b in zip(full.kernel_arrays, lean.recorded().kernel_arrays))
        assert lean.recorded() is lean.recorded()  # solved again once
        assert np.array_equal(full.trace().speed_mps, lean.trace().speed_mps)


def test_a_run_merging_into_a_merged_totals_run_reads_the_whole_book(simulator):
    prepared = Prepared(baseline_assembly(motor_voltage_model="voltage_dependent"), simulator.settings, True, lazy=True)
    track = simulator.track("endurance")
    chains = []
    for record in (True, False):
        standing = ev.solve_run(prepared.endurance, track, 0.0, True, record=record)
        running = ev.solve_run(prepared.endurance, track, float(standing.profile.speed_mps[-1]), True, merge=standing, record=record)
        third = ev.solve_run(prepared.endurance, track, float(running.profile.speed_mps[-1]) * 0.97, True, merge=running,
                             record=record)
        chains.append(third)
    full, lean = chains
    assert lean.kernel_arrays[3] is None and lean.joins is not None and lean.joins.joins is not None
    assert np.array_equal(full.kernel_arrays[0], lean.kernel_arrays[0]) and np.array_equal(full.kernel_arrays[5], lean.kernel_arrays[5])
    # a recorded run merging into a totals-only one merges into its record
    recorded_after = ev.solve_run(prepared.endurance, track, float(lean.profile.speed_mps[-1]), True, merge=lean)
    assert recorded_after.joins is lean.recorded() and recorded_after.kernel_arrays[3] is not None


@pytest.mark.parametrize(("voltage_model", "seed"), CASES[:3])
def test_simulate_without_traces_scores_what_it_scores_with_them(simulator, voltage_model, seed):
    assembly = _assembly(voltage_model, seed)
    lean, traced = simulator.simulate(assembly), simulator.simulate(assembly, traces=True)
    assert lean.model_dump(exclude={"traces", "energy_per_lap_Wh"}) == traced.model_dump(exclude={"traces", "energy_per_lap_Wh"})
    assert traced.traces and not lean.traces


@pytest.mark.parametrize("seed", range(4))
def test_the_ride_height_axis_search_is_the_reference_search(seed):
    """``kernel_aero._weights`` bisects the axis where it walked it: the same index and fraction as ``aero._axis_weights``."""
    from evmdo_lapsim.aero import _axis_weights
    from evmdo_lapsim.kernel_aero import _weights

    rng = np.random.default_rng(seed)
    for size in (1, 2, 3, 14, 21):
        axis = np.cumsum(rng.uniform(0.5, 3.0, size)) - 4.0
        values = np.concatenate([rng.uniform(axis[0] - 2.0, axis[-1] + 2.0, 200), axis, [axis[0] - 1.0, axis[-1] + 1.0]])
        flat = np.concatenate([[99.0, -99.0], axis, [-99.0]])  # the axis at an offset inside a longer vector
        index, fraction = _axis_weights(axis, values)
        for value, expected_index, expected_fraction in zip(values, index, fraction):
            low, high, got = _weights(flat, 2, size, float(value))
            assert (low, got) == (expected_index, expected_fraction)
            assert high == (0 if size == 1 else low + 1)


def test_steady_caps_computed_once_per_arc_are_every_segments_own(simulator):
    """``kernel_lap.steady_caps`` computes an arc's cap once for its segments: the same caps as segment by segment."""
    import math

    prepared = Prepared(baseline_assembly(), simulator.settings, True, lazy=True)
    capability, inverse_square = kernel._steady_arrays(prepared.endurance.steady)
    top = float(prepared.endurance.steady.top_speed_mps)
    for name in ("autocross", "endurance", "acceleration"):
        curvature = np.ascontiguousarray(simulator.track(name).curvature_1pm, dtype=float)
        assert name == "acceleration" or np.any(curvature[1:] == curvature[:-1])  # arcs: repeated curvatures to reuse
        per_segment = np.array([min(1.0 / math.sqrt(kl._interp_sorted(abs(k), capability, inverse_square)), top) for k in curvature])
        expected = np.concatenate([[per_segment[0]], np.minimum(per_segment[:-1], per_segment[1:]), [per_segment[-1]]])
        assert np.array_equal(kl.steady_caps(capability, inverse_square, top, curvature), expected)
