"""Benchmark: the lap simulator's share of an evaluation, this tree's and a reference's in ONE process, point by point.

    python benchmarks/bench_lapsim_paired.py [--reference REV] [--evaluations N]

Across processes (``bench_lapsim_evaluation.py``) a few per cent drown in a shared machine's
noise. Here the reference tree's ``evmdo_lapsim`` (``bench_speed.reference_python`` exports it
once) is imported beside this tree's under another name, and both simulate the same
``LapSim.simulate`` calls of ``N`` random points of ``examples/studies/all_events_battery2.yaml``
(the EVALUATION_PROBE's), alternating which goes first, each on a freshly built lazy aero map of
the point's design (so both pay the map's node fills). It prints the medians of both and of the
pairs' differences (thread CPU time), after checking that both give the same results. The core
and the other plugins are this tree's: the reference must take the same contracts (a recent
revision; default the commit before round six).
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_speed import RANDOM_STUDY_POINTS, ROOT, STUDY_PROBE_IMPORTS, probe, reference_python  # noqa: E402

PAIRED_PROBE = STUDY_PROBE_IMPORTS + """
import importlib.util, pathlib
package = pathlib.Path(sys.argv[3])
spec = importlib.util.spec_from_file_location("evmdo_lapsim_reference", package / "__init__.py",
                                              submodule_search_locations=[str(package)])
sys.modules["evmdo_lapsim_reference"] = module = importlib.util.module_from_spec(spec)
spec.loader.exec_module(module)
from evmdo_lapsim_reference.simulator import LapSim as ReferenceLapSim
from evmdo_lapsim import simulator as lapsim
import evmdo_aero.aeromap as aeromap, evmdo_aero.subsystem as aero_subsystem
built = []  # (arguments, map) of each lazy aero map the aero subsystem builds
build = aeromap.build_aero_map
def recording_build(*args, **kwargs):
    built.append((args, kwargs, build(*args, **kwargs)))
    return built[-1][2]
aero_subsystem.build_aero_map = recording_build
calls = []
simulate = lapsim.LapSim.simulate
def recording_simulate(self, assembly, *args, **kwargs):
    calls.append((assembly, built[-1] if built else None, args, kwargs))
    return simulate(self, assembly, *args, **kwargs)
lapsim.LapSim.simulate = recording_simulate
""" + RANDOM_STUDY_POINTS + """
for point in points[1:]:
    coordinator.evaluate(point)
lapsim.LapSim.simulate = simulate
def fresh(assembly, recorded):  # the assembly with a new lazy map of the same design (its node fills not yet done)
    if recorded is None:
        return assembly
    arguments, keywords, old_map = recorded
    components = {role: component.model_copy(update={"aero_map": build(*arguments, **keywords)})
                  if getattr(component, "aero_map", None) is old_map else component
                  for role, component in assembly.components.items()}
    return assembly.model_copy(update={"components": components})
simulators = {"now": lapsim.LapSim(), "reference": ReferenceLapSim()}
for assembly, recorded, args, kwargs in calls[:3]:  # warm (the reference compiles once) and the same answers
    answers = [simulators[arm].simulate(fresh(assembly, recorded), *args, **kwargs).model_dump() for arm in ("now", "reference")]
    assert answers[0] == answers[1], "the two trees give different results"
spent = {"now": [], "reference": []}
for k, (assembly, recorded, args, kwargs) in enumerate(calls[3:]):
    for arm in (("now", "reference") if k % 2 else ("reference", "now")):
        given = fresh(assembly, recorded)
        started = time.thread_time()
        simulators[arm].simulate(given, *args, **kwargs)
        spent[arm].append(time.thread_time() - started)
differences = [old - new for old, new in zip(spent["reference"], spent["now"])]
print(json.dumps({"reference_ms": 1e3 * statistics.median(spent["reference"]), "now_ms": 1e3 * statistics.median(spent["now"]),
                  "difference_ms": 1e3 * statistics.median(differences), "mean_difference_ms": 1e3 * statistics.mean(differences),
                  "pairs": len(differences)}))
"""


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reference", default="83cbf0f")
    parser.add_argument("--evaluations", type=int, default=300)
    args = parser.parse_args()
    reference_tree = reference_python(args.reference).parents[2] / "src"
    package = reference_tree / "plugins" / "lapsim" / "evmdo_lapsim"
    study = ROOT / "examples/studies/all_events_battery2.yaml"
    result = probe(Path(sys.executable), PAIRED_PROBE, str(args.evaluations + 1), str(study), str(package), cwd=ROOT)
    print(f"reference {args.reference}; {result['pairs']} LapSim.simulate calls, both trees in one process, alternating; "
          f"thread CPU; load at end {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    print("| LapSim.simulate per evaluation (median) | reference | now | paired difference (median, mean) |\n|---|---|---|---|")
    print(f"| CPU | {result['reference_ms']:.3f} ms | {result['now_ms']:.3f} ms | "
          f"{result['difference_ms']:.3f} ms, {result['mean_difference_ms']:.3f} ms |")


if __name__ == "__main__":
    main()
