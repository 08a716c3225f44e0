"""What loading the plugins imports: the heavy libraries only the paths that use them load.

A study, ``evmdo plugins`` and every command's plugin discovery import the lap simulator and the
subsystems. scipy.interpolate (0.3-0.5 s) is used by a course built from a measured centreline and
by the gear train's AGMA chart (computed once per process, on the first gear analysed);
scipy.spatial by the rules check of a designed course; matplotlib by figures and reports. Each is
imported where it is used, so a process that takes none of those paths never pays for it. Contract
tests, in a fresh interpreter: nothing here times anything.
"""

from __future__ import annotations

import json
import subprocess
import sys

HEAVY = ("scipy.interpolate", "scipy.spatial", "scipy.optimize", "matplotlib")


def _imported(code: str) -> dict[str, bool]:
    probe = f"import json, sys\n{code}\nprint(json.dumps({{name: name in sys.modules for name in {HEAVY!r}}}))"
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, timeout=180)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout.strip().splitlines()[-1])


def test_the_lap_simulator_imports_no_interpolation_geometry_or_plotting():
    assert _imported("import evmdo_lapsim.simulator") == dict.fromkeys(HEAVY, False)


def test_loading_every_plugin_imports_none_of_them():
    code = ("from evmdo.plugins import EvmdoPluginManager\n"
            "manager = EvmdoPluginManager()\n"
            "manager.subsystems(), manager.simulators(), manager.commands()\n"
            "assert not [info for info in manager.infos if info.error], manager.infos")
    assert _imported(code) == dict.fromkeys(HEAVY, False)


def test_the_paths_that_need_them_still_import_them():
    """The deferred imports are really made where they are used (a centreline course, a gear analysis)."""
    code = ("import numpy as np\n"
            "from evmdo_lapsim.tracks.centreline import track_from_centreline\n"
            "angle = np.linspace(0.0, 2.0 * np.pi, 40, endpoint=False)\n"
            "track = track_from_centreline(30.0 * np.cos(angle), 20.0 * np.sin(angle), name='oval', closed=True,"
            " resolution_m=1.0)\n"
            "assert track.length_m > 100.0\n")
    assert _imported(code)["scipy.interpolate"]
    code = ("from evmdo_geartrain.agma import bending_geometry_factor\n"
            "assert 0.2 < float(bending_geometry_factor(20, 60)) < 0.5\n")
    assert _imported(code)["scipy.interpolate"]
