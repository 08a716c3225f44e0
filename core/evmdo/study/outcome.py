"""What a study found: the outcome ``evmdo study`` prints, and the summaries of designs it reports."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..contracts import EVENTS, CompetitionResult, EventName
from ..errors import InputError
from ..plugins import EvmdoPluginManager
from .config import StudyConfig
from .problem import baseline_assembly, simulation_outputs, start_point, weighted_score


@dataclass
class StudyOutcome:
    """What a finished study found; ``as_json`` is what ``evmdo study --json`` prints."""

    name: str
    run_dir: Path
    baseline: dict[str, Any]
    best: dict[str, Any] | None
    evaluations: int
    failed_evaluations: int
    wall_s: float
    replayed: int = 0
    stop_reason: str = ""
    members: list[StudyOutcome] = field(default_factory=list)
    failed_members: dict[str, str] = field(default_factory=dict)
    pareto: dict[str, Any] | None = None  # a Pareto study's front and knee (evmdo.study.pareto.pareto_front)
    already_finished: bool = False  # a --resume that found the run finished: the recorded result, nothing replayed

    def as_json(self) -> dict[str, Any]:
        data: dict[str, Any] = {"study": self.name, "run_dir": str(self.run_dir), "baseline": self.baseline, "best": self.best,
                "evaluations": self.evaluations, "failed_evaluations": self.failed_evaluations,
                "replayed_evaluations": self.replayed, "wall_s": round(self.wall_s, 3), "stop_reason": self.stop_reason}
        if self.members:
            data["members"] = [m.as_json() for m in self.members]
        if self.failed_members:
            data["failed_members"] = self.failed_members
        if self.pareto is not None:
            data["pareto"] = [{"variables": p["variables"], "objectives": p["objectives"]} for p in self.pareto["front"]]
            data["pareto_knee"] = self.pareto["knee"]  # index into pareto; best is that design
        if self.already_finished:
            data["already_finished"] = True
        return data


def vehicle_summary(variables: dict[str, Any], result, weights: Mapping[EventName, float]) -> dict[str, Any]:
    events = result.model_dump(exclude={"traces", "energy_per_lap_Wh"})["events"]
    return {"variables": variables, "events": {k: v for k, v in events.items() if v is not None},
            "total_score": result.total_score, "objective_score": weighted_score(result, weights)}


def evaluate_baseline(config: StudyConfig, baseline_path: Path, manager: EvmdoPluginManager,
                      with_result: bool = False):
    """The baseline vehicle's summary (and, with ``with_result``, its :class:`CompetitionResult`)."""
    # scored as every point of the study: its options, powertrain, chassis and competition
    try:
        result = manager.simulator(config.simulator).simulate(baseline_assembly(config, baseline_path, manager), None)
    except InputError as error:  # the study's settings, rejected before anything is written
        raise InputError(f"the baseline vehicle cannot be scored at the study's start point: {error}") from None
    summary = vehicle_summary({**config.fix, **start_point(config)}, result, config.objective)
    return (summary, result) if with_result else summary


def coupling_start(config: StudyConfig, baseline_result) -> dict[str, float]:
    """Starting value of every coupled source: the study's, else the baseline vehicle's output."""
    outputs = simulation_outputs(baseline_result)
    start = {}
    for role, link in config.subsystems.items():
        for target, source in link.targets.items():
            if not (isinstance(source, str) and source in config.coupled_sources):
                continue
            if source not in outputs:
                raise InputError(f"{source!r} is not a simulation output; the simulator gives "
                                 + ", ".join(sorted(outputs)), key=f"subsystems.{role}.targets.{target}", value=source)
            start[source] = float(config.coupling.start.get(source, outputs[source]))
    return start


def final_best(config: StudyConfig, coordinator, row: dict[str, Any], manager: EvmdoPluginManager,
               evaluation=None) -> dict[str, Any]:
    """A recorded point on all five events, with its subsystem designs, for the report.

    ``evaluation`` is the point's evaluation when the caller still has it (the study that just
    recorded it): it is used as it is. Without it (a resumed run's earlier session, a report of a
    run that did not finish) the point is evaluated again, which gives the same evaluation."""
    if evaluation is None:
        evaluation = coordinator.evaluate(row["x"])
    result = evaluation.details
    if set(config.events) != set(EVENTS) or not isinstance(result, CompetitionResult):  # the study skipped events
        result = coordinator.analysis.resimulate(evaluation)
    summary = vehicle_summary(row["x"], result, config.objective)
    setups = getattr(result, "setups", None)
    if setups is not None:  # a per-event study: each event's setup (evmdo.study.per_event)
        summary["setups"] = setups
    summary["subsystems"] = {role: {"design": r.design, "outputs": r.outputs, "feasible": r.feasible,
                                    "constraints": r.constraints} for role, r in evaluation.responses.items()}
    summary["evaluation_id"] = row["id"]
    if evaluation.coupling is not None:
        summary["coupling"] = evaluation.coupling
    return summary
