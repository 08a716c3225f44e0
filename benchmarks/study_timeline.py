"""Where a study's wall time goes, per process and per NOMAD block (issue 13, the study loop).

    python benchmarks/study_timeline.py [STUDY.yaml] [--workers 2] [--report] [--keep PATH]
    python benchmarks/study_timeline.py --read PATH

Runs ``evmdo study STUDY --workers N [--report]`` with ``EVMDO_TIMELINE`` set (see
:mod:`evmdo.timeline`), or reads a timeline kept earlier, and prints:

- the main process's phases (start-up, baseline, pool, probe, the search, the best, the report),
  wall and CPU each;
- each process's CPU, and the share of its life it computed;
- the critical chain of a block, as medians and sums over the run's blocks: NOMAD generating
  the block's points, the points reaching the main process, its dispatch, the evaluations (and
  how long each worker sat idle in them), the last result back, the answers reaching NOMAD;
  beside it, the recording, which overlaps NOMAD's next generation;
- the search's chain from CPU alone (each piece's CPU in place of its wall): what a quiet machine
  would wait for, measured on a shared one.
"""

from __future__ import annotations

import argparse
import bisect
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PHASES = ("imported", "cli.main", "study.start", "study.baseline", "study.pool", "study.probed", "study.recorder",
          "search", "study.searched", "study.best", "study.closing", "study.closed", "cli.report", "cli.reported", "cli.end")


Event = tuple  # (pid, role, wall ns, CPU ns, runqueue ns, name, value)


def read(path: Path) -> list[Event]:
    events = []
    for line in path.read_text().splitlines():
        pid, role, wall, cpu, runqueue, name, value = line.split()
        events.append((int(pid), role, int(wall), int(cpu), int(runqueue), name, int(value)))
    events.sort(key=lambda e: e[2])
    return events


def phases(events: list[Event], main_pid: int) -> list[tuple[str, float, float, float]]:
    """(phase ending at this stamp, wall, CPU, waiting for a core: ms since the previous stamp), main process."""
    mine: dict[str, Event] = {}
    for event in events:
        if event[0] == main_pid and event[5] not in mine:
            mine[event[5]] = event
    first_block = next((e for e in events if e[0] == main_pid and e[5] == "main.block"), None)
    if first_block is not None:
        mine["search"] = first_block
    rows, previous = [], None
    for name in PHASES:
        if name not in mine:
            continue
        if previous is not None:
            rows.append((name, *((mine[name][i] - previous[i]) / 1e6 for i in (2, 3, 4))))
        previous = mine[name]
    return rows


def processes(events: list[Event]) -> list[tuple[str, int, float, float, float]]:
    """(role, pid, life, CPU, waiting for a core: ms from its first stamp to its last)."""
    first: dict[int, Event] = {}
    last: dict[int, Event] = {}
    for event in events:
        first.setdefault(event[0], event)
        last[event[0]] = event
    return [(last[pid][1], pid, *((last[pid][i] - first[pid][i]) / 1e6 for i in (2, 3, 4))) for pid in first]


SEGMENTS = (  # (name, from stamp, to stamp); a stamp is (process, event, first or last in the block)
    ("NOMAD generates the block", ("nomad", "nomad.recv", "previous"), ("nomad", "nomad.send", "first")),
    ("points reach the main process", ("nomad", "nomad.send", "first"), ("main", "main.block", "first")),
    ("main: look-ups, in-flight mark, dispatch", ("main", "main.block", "first"), ("main", "main.send", "first")),
    ("first item reaches a worker", ("main", "main.send", "first"), ("worker", "worker.eval", "first")),
    ("evaluations, first start to last end", ("worker", "worker.eval", "first"), ("worker", "worker.done", "last")),
    ("last result reaches the main process", ("worker", "worker.done", "last"), ("main", "main.result", "last")),
    ("main: last result to answers", ("main", "main.result", "last"), ("main", "main.answer", "first")),
    ("answers reach NOMAD", ("main", "main.answer", "first"), ("nomad", "nomad.recv", "first")),
)


def _role(role: str) -> str:
    return {"evmdo-nomad": "nomad", "evmdo-worker": "worker"}.get(role, role)


def blocks(events: list[Event], main_pid: int) -> list[dict[str, float]]:
    """Per block (from NOMAD's sending it to its next send): the critical chain's segments, in ms, and beside it
    the recording, each worker's idle time in the evaluations, and the CPU and core waits of the processes."""
    starts = [e[2] for e in events if e[0] == main_pid and e[5] == "main.block"]
    sends = [e for e in events if e[5] == "nomad.send"]
    marks: list[dict] = [{} for _ in starts]
    for event in events:
        pid, role, wall, _, _, name, _ = event
        role = "main" if pid == main_pid else _role(role)
        # a block's events lie between its main.block and the next one; NOMAD's send just before it
        k = bisect.bisect_right(starts, wall) - (0 if name == "nomad.send" else 1)
        if not 0 <= k < len(starts):
            continue
        marks[k].setdefault((role, name, "first"), event)
        marks[k][(role, name, "last")] = event
        if name in ("worker.eval", "worker.done"):
            marks[k].setdefault(("busy", pid), []).append(event)
    rows = []
    for k in range(1, len(starts)):
        block, previous = marks[k], marks[k - 1]
        try:
            ends = [(previous if where == "previous" else block)[(who, what, "first" if where == "previous" else where)]
                    for _, a, b in SEGMENTS for who, what, where in (a, b)]
        except KeyError:
            continue
        row = {"points": float(block[("nomad", "nomad.send", "first")][6])}
        for index, (name, _, _) in enumerate(SEGMENTS):
            row[name] = (ends[2 * index + 1][2] - ends[2 * index][2]) / 1e6
        row["block"] = sum(row[name] for name, _, _ in SEGMENTS)
        generated = (previous[("nomad", "nomad.recv", "first")], block[("nomad", "nomad.send", "first")])
        row["  of it NOMAD's CPU"] = (generated[1][3] - generated[0][3]) / 1e6
        row["  of it NOMAD waiting for a core"] = (generated[1][4] - generated[0][4]) / 1e6
        span = row["evaluations, first start to last end"]
        busy = []
        for key, stamps in block.items():
            if key[0] == "busy":
                evals = [e for e in stamps if e[5] == "worker.eval"]
                dones = [e for e in stamps if e[5] == "worker.done"]
                busy.append(sum((d[2] - e[2]) / 1e6 for e, d in zip(evals, dones)))
                row.setdefault("  worker CPU in the evaluations", 0.0)
                row["  worker CPU in the evaluations"] += sum((d[3] - e[3]) / 1e6 for e, d in zip(evals, dones))
                row.setdefault("  workers waiting for a core", 0.0)
                row["  workers waiting for a core"] += sum((d[4] - e[4]) / 1e6 for e, d in zip(evals, dones))
        row["  worker idle inside the evaluations (both)"] = sum(max(0.0, span - b) for b in busy) + span * max(0, 2 - len(busy))
        answered = block.get(("main", "main.answer", "first"))
        flushed = block.get(("main", "main.flushed", "first"))
        row["beside: recording, after the answers"] = (flushed[2] - answered[2]) / 1e6 if answered and flushed else 0.0
        main_from, main_to = block[("main", "main.block", "first")], block[("main", "main.answer", "first")]
        row["beside: main CPU, block to answers"] = (main_to[3] - main_from[3]) / 1e6
        row["beside: main waiting for a core, same"] = (main_to[4] - main_from[4]) / 1e6
        rows.append(row)
    del sends
    return rows


# What the CPU model charges for a pipe message between processes: a round trip measured 15 us (median of
# 3 000, load 9) where the two hand off on one core; waking a process on an idle core of this VM costs more.
HOP_MS = 0.05
HANDOFF_MS = 0.1  # a worker's next item after its last result: a hop each way and the main process's dispatch


def cpu_model(events: list[Event], main_pid: int, rows: list[dict[str, float]]) -> dict[str, float]:
    """The search's chain with each piece's CPU in place of its wall (seconds), i.e. without the machine's load:
    each block's evaluations list-scheduled on two workers in dispatch order, NOMAD's generation, the main
    process's own segments, four hops a block. On a shared machine it says what a quiet one would wait for."""
    starts = [e[2] for e in events if e[0] == main_pid and e[5] == "main.block"]
    items: dict[int, list[tuple[int, float]]] = {}
    running: dict[int, Event] = {}
    for event in events:
        if event[5] == "worker.eval":
            running[event[0]] = event
        elif event[5] == "worker.done" and event[0] in running:
            began = running.pop(event[0])
            k = bisect.bisect_right(starts, began[2]) - 1
            items.setdefault(k, []).append((began[2], (event[3] - began[3]) / 1e6))
    scheduled = halves = 0.0
    for k, costs in items.items():
        if k < 1:  # the probe and the start point's block
            continue
        busy = [0.0, 0.0]
        for _, cost in sorted(costs):
            busy[busy.index(min(busy))] += cost + HANDOFF_MS
        scheduled += max(busy)
        halves += sum(cost for _, cost in costs) / 2
    model = {"evaluations, list-scheduled on 2 workers": scheduled / 1e3,
             "  (perfect halves)": halves / 1e3,
             "NOMAD's CPU generating": sum(r["  of it NOMAD's CPU"] for r in rows) / 1e3,
             "main process's own segments": sum(r["main: look-ups, in-flight mark, dispatch"]
                                                + r["main: last result to answers"] for r in rows) / 1e3,
             f"hops, 4 a block at {HOP_MS} ms": len(rows) * 4 * HOP_MS / 1e3}
    model["chain"] = sum(v for k, v in model.items() if not k.startswith("  "))
    return model


def print_tables(path: Path) -> None:
    events = read(path)
    main_pid = next((e[0] for e in events if e[5] == "cli.main"), None) or next(e[0] for e in events if e[5] == "main.block")
    print(f"timeline {path}: {len(events)} stamps")
    print("\n| main process, phase up to | wall ms | CPU ms | waiting for a core ms |\n|---|---|---|---|")
    for name, wall, cpu, runqueue in phases(events, main_pid):
        print(f"| {name} | {wall:.1f} | {cpu:.1f} | {runqueue:.1f} |")
    print("\n| process | pid | life ms | CPU ms | waiting for a core ms | blocked ms |\n|---|---|---|---|---|---|")
    for role, pid, life, cpu, runqueue in sorted(processes(events), key=lambda r: r[1]):
        print(f"| {role} | {pid} | {life:.1f} | {cpu:.1f} | {runqueue:.1f} | {life - cpu - runqueue:.1f} |")
    rows = blocks(events, main_pid)
    if not rows:
        return
    points = sum(r["points"] for r in rows)
    print(f"\n| per block ({len(rows)} blocks, {points:.0f} points) | median ms | mean ms | sum s |\n|---|---|---|---|")
    for key in rows[0]:
        if key == "points":
            continue
        values = [r.get(key, 0.0) for r in rows]
        print(f"| {key} | {statistics.median(values):.3f} | {statistics.fmean(values):.3f} | {sum(values) / 1e3:.3f} |")
    print("\n| the search's chain from CPU alone (no load) | s |\n|---|---|")
    for key, value in cpu_model(events, main_pid, rows).items():
        print(f"| {key} | {value:.2f} |")
    sizes = sorted({int(r["points"]) for r in rows})
    print("\n| block size | blocks | median block ms | median evaluations ms |\n|---|---|---|---|")
    for size in sizes:
        chosen = [r for r in rows if r["points"] == size]
        print(f"| {size} | {len(chosen)} | {statistics.median(r['block'] for r in chosen):.3f} | "
              f"{statistics.median(r['evaluations, first start to last end'] for r in chosen):.3f} |")


def run(study: str, workers: int, report: bool, keep: Path | None) -> Path:
    path = keep or Path(tempfile.mkdtemp(prefix="evmdo-timeline-")) / "timeline.txt"
    path.unlink(missing_ok=True)
    run_dir = Path(tempfile.mkdtemp(prefix="evmdo-timeline-run-"))
    command = [str(Path(sys.executable).with_name("evmdo")), "study", study, "--workers", str(workers), "--no-progress",
               "--run-dir", str(run_dir), "--overwrite", *(["--report"] if report else [])]
    started = time.perf_counter()
    done = subprocess.run(command, cwd=ROOT, env={**os.environ, "EVMDO_TIMELINE": str(path)}, capture_output=True, text=True)
    if done.returncode:
        raise SystemExit(done.stderr[-2000:])
    print(done.stdout.splitlines()[0])
    print(f"wall {time.perf_counter() - started:.2f} s, load {os.getloadavg()[0]:.1f}")
    return path


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("study", nargs="?", default="examples/studies/all_events_battery2.yaml")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--report", action="store_true")
    parser.add_argument("--keep", type=Path, help="write the timeline here (kept)")
    parser.add_argument("--read", type=Path, help="print the tables of a timeline kept earlier")
    args = parser.parse_args()
    print_tables(args.read or run(args.study, args.workers, args.report, args.keep))


if __name__ == "__main__":
    main()
