"""Round five's per-evaluation cuts hold the model: the same nodes asked for, the same tables, bit for bit.

The ride-height kernel lists each missing aero-map node once, sorted (what ``np.unique`` made of
its list before), so the map's memo skips its own sorting out (``fill_nodes(distinct=True)``);
the steady cornering capability at two power limits bisects each speed once for both.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pytest

from evmdo.contracts import AeroMap
from evmdo.contracts.aero_map import GRIDS
from evmdo_lapsim import kernel
from evmdo_lapsim.aero import solve_aero_table
from evmdo_lapsim.baseline import baseline_assembly
from evmdo_lapsim.parameters import chassis_parameters
from evmdo_lapsim.simulator import LapSim
from evmdo_lapsim.vehicle import build_vehicle

pytestmark = pytest.mark.skipif(not kernel.AVAILABLE, reason="numba is not importable")


def _load(name: str):
    """A sibling test module, by path (the suite imports tests as files)."""
    spec = importlib.util.spec_from_file_location(f"_evaluation_cost_{name}", Path(__file__).with_name(f"{name}.py"))
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


_LAZY, _KERNEL = _load("test_lapsim_lazy_aero"), _load("test_lapsim_kernel")


class RecordingSource(_LAZY.GridSource):
    """A node source that keeps every list of nodes it is asked for."""

    def __init__(self, grids):
        super().__init__(grids)
        self.lists: list[np.ndarray] = []

    def nodes(self, flat_indices):
        self.lists.append(np.array(flat_indices))
        return super().nodes(flat_indices)


@pytest.mark.parametrize("seed", range(6))
def test_the_kernel_lists_each_missing_node_once_sorted(seed):
    axes, grids = _LAZY.smooth_map(np.random.default_rng(seed))
    scalars = dict(static_ride_height_front_mm=35.0, static_ride_height_rear_mm=40.0)
    source = RecordingSource(grids)
    lazy = AeroMap.lazy(axes, source, **scalars)
    speeds = np.linspace(0.0, 33.0, 34)
    table = solve_aero_table(lazy, chassis_parameters(), speeds, compiled=True)
    full = solve_aero_table(AeroMap.from_arrays(axes, grids, **scalars), chassis_parameters(), speeds, compiled=True)
    assert len(source.lists) >= 2  # the fixed point crossed cells
    asked = np.concatenate(source.lists)
    for listed in source.lists:
        assert listed.size and np.array_equal(listed, np.unique(listed))  # distinct and sorted, as np.unique gave them
    assert np.unique(asked).size == asked.size  # never a node known already
    for name in _LAZY.TABLE:
        assert np.array_equal(getattr(table, name), getattr(full, name)), name


def test_a_distinct_fill_keeps_the_same_memo():
    axes, grids = _LAZY.smooth_map(np.random.default_rng(9))
    scalars = dict(static_ride_height_front_mm=35.0, static_ride_height_rear_mm=40.0)
    vouched, filtered = (AeroMap.lazy(axes, _LAZY.GridSource(grids), **scalars) for _ in range(2))
    nodes = np.array([3, 17, 400, 401, 6000])
    vouched.fill_nodes(nodes, distinct=True)
    filtered.fill_nodes(np.concatenate([nodes[::-1], nodes]))
    (values, known), (other_values, other_known) = vouched.node_buffers(), filtered.node_buffers()
    assert np.array_equal(known, other_known) and np.array_equal(values[:, known], other_values[:, known])  # unknown: never read
    vouched.fill_nodes(np.array([17, 17, 5]), distinct=True)  # a wrong vouch costs a recomputation, never a value
    full = np.stack([grids[name].ravel() for name in GRIDS])
    values, known = vouched.node_buffers()
    assert np.array_equal(np.flatnonzero(known), [3, 5, 17, 400, 401, 6000])
    assert np.array_equal(values[:, known], full[:, known])


@pytest.mark.parametrize("seed", [None, *range(_KERNEL.DESIGNS)])
def test_the_steady_capability_at_two_limits_is_each_limits_own(seed):
    assembly = baseline_assembly() if seed is None else _KERNEL.random_design(seed)
    settings = LapSim(kernel=True).settings
    vehicle = build_vehicle(assembly, settings.aero_speed_step_mps, compiled=True)
    speeds = np.arange(60) * settings.speed_step_mps
    limits = (vehicle.battery.discharge_power_W, 0.12 * vehicle.battery.discharge_power_W)  # the second binds on straights
    pair = kernel.steady_lateral_pair(vehicle, speeds, *limits)
    for lateral, limit in zip(pair, limits):
        assert np.array_equal(lateral, kernel.steady_lateral(vehicle, speeds, limit))
    if seed is None:
        assert not np.array_equal(pair[0], pair[1])  # the limits differ somewhere: the test can tell them apart


@pytest.mark.parametrize("voltage_model", ["fixed_600V", "voltage_dependent"])
def test_a_merged_run_keeps_its_head_and_sums_as_the_copied_arrays_did(voltage_model):
    """The running lap's segments from its join on are the standing lap's: not copied, read in place, the same sums."""
    from dataclasses import replace

    from evmdo_lapsim import events as ev, kernel_lap as kl, runs as lapsim_runs
    from evmdo_lapsim.energy import JoinedEnergy, SegmentEnergy
    from evmdo_lapsim.simulator import Prepared

    simulator = LapSim(kernel=True)
    prepared = Prepared(baseline_assembly(motor_voltage_model=voltage_model), simulator.settings, True, lazy=True)
    track = simulator.track("endurance")
    standing = ev.solve_run(prepared.endurance, track, 0.0, True)
    running = ev.solve_run(prepared.endurance, track, float(standing.profile.speed_mps[-1]), True, merge=standing)
    assert running.kernel_arrays is not None and running.joins is standing
    speeds, _, _, head_wheels, head_segments, totals = running.kernel_arrays
    head = head_wheels.shape[0]
    assert 0 < head < running.lengths_m.size and head_segments.shape[0] == head
    # what the kernel did before: the head's arrays, the standing lap's copied after them, summed over the copy
    wheels = np.concatenate([head_wheels, standing.kernel_arrays[3][head:]])
    segments = np.concatenate([head_segments, standing.kernel_arrays[4][head:]])
    sag = kernel._run_arguments(prepared.endurance)[8]
    assert np.array_equal(totals, kl._totals(speeds, running.lengths_m, wheels, segments.copy(), sag, 0))
    assert isinstance(running.energy, JoinedEnergy)
    copied = lapsim_runs._segment_arrays(running)
    assert np.array_equal(copied[0], wheels) and np.array_equal(copied[1], segments)
    for name in SegmentEnergy.__dataclass_fields__:  # the lazily joined record: the old full arrays' views
        value = getattr(running.energy, name)
        if name == "pack_loss_J" and voltage_model == "fixed_600V":
            assert value is None
            continue
        rows = {"wheel_force_N": wheels[:, 0].T, "motor_torque_Nm": wheels[:, 1].T, "motor_speed_rpm": wheels[:, 2].T}
        column = {"time_s": kl.TIME, "ax_mps2": kl.AX, "ay_mps2": kl.AY, "battery_out_J": kl.OUT_J, "battery_in_J": kl.IN_J,
                  "drag_J": kl.DRAG_J, "rolling_J": kl.ROLLING_J, "friction_brake_J": kl.FRICTION_J, "pack_loss_J": kl.PACK_J}
        expected = rows[name] if name in rows else segments[:, column[name]]
        assert np.array_equal(value, expected), name
    plain = replace(running.energy, drag_J=running.energy.drag_J * 2)  # every field passed: an ordinary record
    assert np.array_equal(plain.drag_J, 2 * running.energy.drag_J) and np.array_equal(plain.time_s, running.energy.time_s)
    # a run merging into a merged one gets the merged run's segments in full
    again = ev.solve_run(prepared.endurance, track, float(running.profile.speed_mps[-1]), True, merge=running)
    whole = replace(running, kernel_arrays=(*running.kernel_arrays[:3], wheels, segments, totals), joins=None)
    same = ev.solve_run(prepared.endurance, track, float(running.profile.speed_mps[-1]), True, merge=whole)
    assert again.kernel_arrays is not None and same.kernel_arrays is not None
    assert all(np.array_equal(a, b) for a, b in zip(again.kernel_arrays, same.kernel_arrays))
