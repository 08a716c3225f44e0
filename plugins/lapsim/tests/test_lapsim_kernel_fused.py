"""The fused kernel run (``kernel_lap``) against the pieces it replaces, and the fallback without numba.

``test_lapsim_kernel.py`` holds whole simulations of the kernel to the numpy reference; here the
steady caps, the per-run sums and the per-run loads the kernel now computes in one call are held
to the Python they replaced on the same solved run, and a process without numba is shown to run
the reference (not the kernel as slow Python) after one warning.
"""

from __future__ import annotations

import dataclasses
import json
import subprocess
import sys

import numpy as np
import pytest

from evmdo_lapsim import events as ev, kernel, kernel_lap
from evmdo_lapsim.baseline import baseline_assembly
from evmdo_lapsim.loads import run_loads
from evmdo_lapsim.simulator import LapSim, Prepared
from evmdo_lapsim.solver import node_caps

pytestmark = pytest.mark.skipif(not kernel.AVAILABLE, reason="numba is not importable")


@pytest.fixture(scope="module")
def solved():
    simulator = LapSim(kernel=True)
    prepared = Prepared(baseline_assembly(motor_voltage_model="voltage_dependent"), simulator.settings, True)
    track = simulator.track("endurance")
    standing = ev.solve_run(prepared.endurance, track, 0.0, True)
    running = ev.solve_run(prepared.endurance, track, float(standing.profile.speed_mps[-1]), True, merge=standing)
    return prepared, standing, running


def test_steady_caps_are_node_caps_of_max_speed(solved):
    prepared, standing, _ = solved
    expected = node_caps(prepared.endurance.steady.max_speed(standing.curvature_1pm))
    np.testing.assert_allclose(standing.profile.steady_state_mps, expected, rtol=1e-12)


def test_interpolation_matches_numpy_on_plateaus():
    xp = np.array([0.1, 0.2, 0.2, 0.2, 0.5, 0.9, 0.9, 1.3])
    fp = np.linspace(5.0, 1.0, xp.size)
    x = np.concatenate([np.linspace(-0.1, 1.5, 97), xp])
    capability, inverse_square = xp, fp
    ours = [kernel_lap._interp_sorted(value, capability, inverse_square) for value in x]
    np.testing.assert_allclose(ours, np.interp(x, xp, fp), rtol=1e-14)


@pytest.mark.parametrize("which", ["standing", "running"])
def test_kernel_sums_and_loads_match_the_python_ones(solved, which):
    prepared, standing, running = solved
    run = standing if which == "standing" else running
    plain = dataclasses.replace(run, kernel_arrays=None)  # the same arrays, summed by the reference code
    assert run.time_s == pytest.approx(plain.time_s, rel=1e-12)
    assert run.net_energy_Wh() == pytest.approx(plain.net_energy_Wh(), rel=1e-12)
    assert run.drag_Wh() == pytest.approx(plain.drag_Wh(), rel=1e-12)
    fused, reference = run_loads(prepared.vehicle, run), run_loads(prepared.vehicle, plain)
    for field in dataclasses.fields(reference):
        assert getattr(fused, field.name) == pytest.approx(getattr(reference, field.name), rel=1e-9, abs=1e-9), field.name


def test_running_lap_reuses_the_standing_laps_segments(solved):
    _, standing, running = solved
    joined = int(np.nonzero(running.profile.speed_mps != standing.profile.speed_mps)[0][-1]) + 1
    assert 0 < joined < running.lengths_m.size
    np.testing.assert_array_equal(running.energy.battery_out_J[joined:], standing.energy.battery_out_J[joined:])
    assert running.energy.battery_out_J[:joined].sum() != standing.energy.battery_out_J[:joined].sum()


WITHOUT_NUMBA = """
import json, sys, warnings
sys.modules["numba"] = None  # import numba now raises ImportError
warnings.simplefilter("default")
from evmdo_lapsim.baseline import baseline_assembly
from evmdo_lapsim.simulator import LapSim
from evmdo_lapsim.synthetic import arcs
lap = arcs([(60, 0), (28.6, 9.1), (40, 0), (47.1, 15), (30, 0)], step_m=1.0, closed=True, name="short lap")
loader = lambda name, resolution_m=None: lap
results = [LapSim(track_loader=loader, kernel=flag).simulate(baseline_assembly(), ["autocross", "endurance"])
           for flag in (None, True, False)]
print(json.dumps([[r.events.autocross.time_s, r.events.endurance.energy_used_Wh] for r in results]
                 + [[LapSim(kernel=None).compiled, LapSim(kernel=True).compiled]]))
"""


def test_without_numba_the_reference_runs_after_one_warning():
    done = subprocess.run([sys.executable, "-c", WITHOUT_NUMBA], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    default, asked, reference, flags = json.loads(done.stdout.strip().splitlines()[-1])
    assert default == reference and asked == reference  # the reference itself, not the kernel run as Python
    assert flags == [False, False]
    warned = [line for line in done.stderr.splitlines() if "KernelUnavailableWarning" in line]
    assert len(warned) == 1 and "numba is not importable" in warned[0]


@pytest.mark.parametrize("voltage", [300.0, 450.0, 599.0])
def test_compiled_motor_map_move_is_the_reference(voltage):
    from evmdo_lapsim.motor import MotorModel
    from evmdo_lapsim.motor_voltage import motor_at_voltage
    from evmdo_lapsim.parameters import chassis_parameters

    motor = MotorModel.from_parameters(chassis_parameters({}).motor)
    fast, slow = (motor_at_voltage(motor, voltage, compiled=flag)._uniform_map() for flag in (True, False))
    np.testing.assert_array_equal(fast[0], slow[0])
    assert fast[1] == slow[1]
