"""Run the chapter-5 studies and print the thesis-against-ours summary tables (Markdown).

    python examples/reproduce_chapter5.py [--runs runs] [--budget-scale 1.0] [--skip-relaxed]

Each study runs into RUNS/<name> (an existing run is resumed, so a second call only
re-reads it) and gets its report. The summary tables follow the thesis's tables 5.5, 5.6,
5.11 and 5.15.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from evmdo.plugins import get_plugin_manager
from evmdo.study.config import load_study
from evmdo.study.report import thesis_results, write_report
from evmdo.study.runner import run_study

HERE = Path(__file__).parent / "studies"
EVENTS = ["acceleration", "skidpad", "autocross", "endurance", "efficiency"]
SHORT = {"gear_ratio_front_target": "GR_F", "gear_ratio_rear_target": "GR_R", "alpha_f3_deg": "a_F3",
         "alpha_r2_deg": "a_R2", "alpha_r3_deg": "a_R3", "endurance_power_limit_W": "P_limit"}


def run(name: str, runs: Path, scale: float, manager):
    config, baseline = load_study(HERE / f"{name}.yaml")
    config = config.model_copy(update={"budget": max(20, int(config.budget * scale))})
    started = time.perf_counter()
    outcome = run_study(config, baseline, manager, runs / name, resume=True, progress=False)
    write_report(runs / name, manager)
    print(f"<!-- {name}: {outcome.evaluations} evaluations, {time.perf_counter() - started:.0f} s -->")
    return outcome


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--runs", type=Path, default=Path("runs"))
    parser.add_argument("--budget-scale", type=float, default=1.0)
    parser.add_argument("--skip-relaxed", action="store_true")
    args = parser.parse_args()
    manager = get_plugin_manager()
    thesis = thesis_results()
    outcomes = {}
    for event in EVENTS + ["all_events"]:
        for battery in (1, 2):
            name = f"{event}_battery{battery}"
            outcomes[name] = run(name, args.runs, args.budget_scale, manager)
    baseline = outcomes["all_events_battery2"].baseline

    print("\n### Single-event optimisation (table 5.5): points of the optimised event\n")
    print("| event | thesis baseline | our baseline | thesis w/ battery 1 | ours w/ battery 1 | thesis w/ battery 2 | ours w/ battery 2 |")
    print("|---|---|---|---|---|---|---|")
    for event in EVENTS:
        row = [event, thesis["baseline"]["scores"][event], baseline["events"][event]["score"]]
        for battery in (1, 2):
            name = f"{event}_battery{battery}"
            row += [thesis["studies"][name]["scores"][event], outcomes[name].best["events"][event]["score"]]
        print("| " + " | ".join(f"{v:.2f}" if isinstance(v, float) else str(v) for v in row) + " |")

    print("\n### Optimal variables of the better battery (table 5.6)\n")
    print("| event | battery | " + " | ".join(SHORT.values()) + " |")
    print("|---|---|" + "---|" * len(SHORT))
    for event in EVENTS:
        best = max((1, 2), key=lambda b: outcomes[f"{event}_battery{b}"].best["events"][event]["score"])
        variables = outcomes[f"{event}_battery{best}"].best["variables"]
        print(f"| {event} | {best} | " + " | ".join(f"{variables[k]:.4g}" for k in SHORT) + " |")

    print("\n### All events (table 5.11)\n")
    print("| design | " + " | ".join(EVENTS) + " | total |")
    print("|---|" + "---|" * (len(EVENTS) + 1))
    print("| thesis baseline | " + " | ".join(f"{thesis['baseline']['scores'][e]:.2f}" for e in EVENTS)
          + f" | {thesis['baseline']['scores']['total']:.2f} |")
    print("| our baseline | " + " | ".join(f"{baseline['events'][e]['score']:.2f}" for e in EVENTS)
          + f" | {baseline['total_score']:.2f} |")
    for battery in (1, 2):
        name = f"all_events_battery{battery}"
        scores = thesis["studies"][name]["scores"]
        best = outcomes[name].best
        print(f"| thesis w/ battery {battery} | " + " | ".join(f"{scores[e]:.2f}" for e in EVENTS) + f" | {scores['total']:.2f} |")
        print(f"| ours w/ battery {battery} | " + " | ".join(f"{best['events'][e]['score']:.2f}" for e in EVENTS)
              + f" | {best['total_score']:.2f} |")

    if not args.skip_relaxed:
        relaxed = run("all_events_relaxed", args.runs, args.budget_scale, manager)
        print("\n### Relaxed accumulator constraints, top 10 (table 5.15)\n")
        print("| design | " + " | ".join(EVENTS) + " | total |")
        print("|---|" + "---|" * (len(EVENTS) + 1))
        for member in relaxed.members[:10]:
            best = member.best
            label = member.name.split("-", 1)[1]
            print(f"| {label} | " + " | ".join(f"{best['events'][e]['score']:.2f}" for e in EVENTS)
                  + f" | {best['total_score']:.2f} |")


if __name__ == "__main__":
    main()
