"""The report's cost: one recorded study's report rendered N times, per figure and per section.

    python benchmarks/bench_report.py RUN_DIR [--repeats 5] [--against TREE]

``RUN_DIR`` is a finished study's run (e.g. ``evmdo study examples/studies/all_events_battery2.yaml
--run-dir /tmp/run``). Each repeat runs in a fresh process and writes the whole report four times,
each into a new folder: first as ``evmdo study --report`` does after a study (the simulator loaded,
the report's modules not yet imported); then warm, with its forked figure child (wall, and CPU with
the child's, and the child's alone); then as a sweep writes a member's report (in a process that has written one, and
without a figure child where the tree's ``write_run_report`` takes ``fork=False``); then serially
in the same process, timing the CPU of every section and figure function. Prints medians. With
``--against TREE`` (a checkout of another commit, e.g. ``git worktree add --detach /tmp/main main``)
the same repeats alternate with ``TREE``'s core and lap simulator, in the same invocation, and the
table gains the ratio.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # as the evmdo CLI does

import argparse  # noqa: E402
import json  # noqa: E402
import statistics  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
from pathlib import Path  # noqa: E402

# The probe a fresh process runs: argv is the run directory; it prints one JSON object of seconds.
PROBE = r"""
import functools, json, resource, sys, tempfile, time
from collections import defaultdict
from pathlib import Path

from evmdo.plugins import get_plugin_manager

def children_cpu():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime

manager = get_plugin_manager()
manager.simulator(None)  # as in a study's process: the simulator is loaded, the report's modules are not
run = Path(sys.argv[1])
seconds = {}
start, cpu_start, children_start = time.perf_counter(), time.process_time(), children_cpu()
from evmdo.study.report import write_report
write_report(run, manager, Path(tempfile.mkdtemp()))  # the first in a process: imports, fonts, the trace kernel
seconds["first report, wall"] = time.perf_counter() - start
seconds["first report, CPU (with its child)"] = time.process_time() - cpu_start + children_cpu() - children_start
from evmdo.study import figures, report_run, report_sections
start, cpu_start, children_start = time.perf_counter(), time.process_time(), children_cpu()
write_report(run, manager, Path(tempfile.mkdtemp()))
seconds["report, wall (forked child)"] = time.perf_counter() - start
seconds["report, CPU (with its child)"] = time.process_time() - cpu_start + children_cpu() - children_start
seconds["report, CPU of its figure child"] = children_cpu() - children_start  # the two processes' balance
# a sweep's member report: written as the sweep writes it, in a process that has written one that way
# before it (a tree whose write_run_report has no ``fork`` keyword forks its figure child there too)
import inspect
member = ({"fork": False} if "fork" in inspect.signature(report_run.write_run_report).parameters else {})
report_run.write_run_report(run, manager, Path(tempfile.mkdtemp()), **member)  # the member before it
start, cpu_start, children_start = time.perf_counter(), time.process_time(), children_cpu()
report_run.write_run_report(run, manager, Path(tempfile.mkdtemp()), **member)
seconds["sweep member report, wall"] = time.perf_counter() - start
seconds["sweep member report, CPU (with any child)"] = time.process_time() - cpu_start + children_cpu() - children_start

cpu = defaultdict(float)
def timed(module, name, key):
    function = getattr(module, name)
    @functools.wraps(function)
    def wrapper(*args, **kwargs):
        start = time.process_time()
        try:
            return function(*args, **kwargs)
        finally:
            cpu[key] += time.process_time() - start
    setattr(module, name, wrapper)
    return wrapper

report_sections.SECTIONS[:] = [timed(report_sections, b.__name__, "section " + b.__name__)
                               if getattr(report_sections, b.__name__, None) is b else b for b in report_sections.SECTIONS]
for name in ("convergence", "score_bars", "speed_differences"):
    timed(figures, name, "figure " + name)
try:
    from evmdo_lapsim import plots, plots_vehicle
    for name in ("course_speed", "acceleration_run"):
        timed(plots, name, "lapsim " + name)
    for name in ("gg_diagram", "skidpad_point", "lap_energy"):
        timed(plots_vehicle, name, "lapsim " + name)
except ImportError:
    pass
timed(report_run, "write_html", "write_html")
report_run.build_sections = lambda context, builders, in_child: [builder(context) for builder in builders]
start = time.process_time()
write_report(run, manager, Path(tempfile.mkdtemp()))
seconds["report, CPU serial"] = time.process_time() - start
seconds.update(cpu)
print(json.dumps(seconds))
"""


def probe(run_dir: Path, tree: Path | None) -> dict[str, float]:
    env = dict(os.environ)
    if tree is not None:
        env["PYTHONPATH"] = os.pathsep.join([str(tree / "core"), str(tree / "plugins" / "lapsim")])
    done = subprocess.run([sys.executable, "-c", PROBE, str(run_dir)], env=env, capture_output=True, text=True, check=True)
    return json.loads(done.stdout.strip().splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir", type=Path)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--against", type=Path, help="another checkout (e.g. a worktree of main) measured alternately")
    args = parser.parse_args()
    trees: dict[str, Path | None] = {"this tree": None, **({"against": args.against.resolve()} if args.against else {})}
    samples: dict[str, dict[str, list[float]]] = {name: {} for name in trees}
    for _ in range(args.repeats):
        for name, tree in trees.items():
            for key, value in probe(args.run_dir, tree).items():
                samples[name].setdefault(key, []).append(value)
    print(f"load: {os.getloadavg()[0]:.2f} (1 min); medians of {args.repeats}, ms")
    keys = list(dict.fromkeys(k for name in trees for k in samples[name]))
    header = f"{'':44s}" + "".join(f"{name:>12s}" for name in trees) + ("       ratio" if args.against else "")
    print(header)
    for key in keys:
        medians = [statistics.median(samples[name][key]) * 1000 if key in samples[name] else float("nan") for name in trees]
        line = f"{key:44s}" + "".join(f"{m:12.0f}" for m in medians)
        if args.against and medians[0] > 0:
            line += f"{medians[1] / medians[0]:11.2f}x"
        print(line)


if __name__ == "__main__":
    main()
