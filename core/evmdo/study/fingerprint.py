"""A study's fingerprint: a hash of the validated problem, so that ``--resume`` continues only the same one.

A recorded evaluation answers one problem: its variables and bounds, objective, subsystem
links and fixed designs, vehicle settings, competition, seed, baseline vehicle and the plugin
versions that computed it. Replaying it into a changed problem would report a best that came
from the old one. Settings that do not change what an evaluation returns (budget, workers,
block size, timeouts, names and descriptions) are left out, so a run can be resumed with a
larger budget or on another machine.
"""

from __future__ import annotations

import functools
import hashlib
import json
from collections.abc import Mapping
from importlib import metadata
from pathlib import Path
from typing import Any

from ..plugins import EvmdoPluginManager
from .config import StudyConfig

RUN_CONTROL = {"name", "description", "budget", "workers", "block_size", "candidate_order", "evaluation_timeout_s",
               "scheduler_timeout_s", "thesis_reference", "reference", "sweep", "baseline"}


def _digest(value: Any) -> str:
    text = json.dumps(value, sort_keys=True, default=str, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def problem_parts(config: StudyConfig, fixed: Mapping[str, Any] | None = None) -> dict[str, str]:
    """One hash per section of the problem (which sections changed is what a refusal names)."""
    data = config.model_dump(mode="json")
    for variable in data["variables"]:
        variable.pop("description", None)
        # setup marks change nothing an evaluation returns unless a variable is per-event (runs from before them resume)
        variable.pop("setup", None), variable.pop("setup_events", None)
        if not variable.get("per_event"):
            variable.pop("per_event", None)
    data.pop("per_event", None)  # folded into the variables' own flags
    if not config.per_event_variables:
        data.pop("setup_search", None)
    if data.get("objectives") is None:  # a single-objective study hashes as it did before Pareto studies
        data.pop("objectives", None)
    parts = {key: _digest(value) for key, value in data.items() if key not in RUN_CONTROL}
    parts["fixed_designs"] = _digest(dict(fixed or {}))
    return parts


@functools.cache
def _packages_distributions() -> Mapping[str, list[str]]:
    """Top-level package -> distributions: a scan of every installed distribution (0.3 s), once per process."""
    return metadata.packages_distributions()


def _distribution_version(obj: object) -> str:
    top = type(obj).__module__.split(".")[0]
    try:  # a plugin's distribution is usually its package's name (evmdo_lapsim: evmdo-lapsim): no scan
        distribution = metadata.distribution(top)
        if top in (distribution.read_text("top_level.txt") or top).split():
            return f"{distribution.metadata['Name']} {distribution.version}"
    except metadata.PackageNotFoundError:
        pass
    for name in _packages_distributions().get(top, []):
        try:
            return f"{name} {metadata.version(name)}"
        except metadata.PackageNotFoundError:
            continue
    return "unversioned"


def plugin_versions(config: StudyConfig, manager: EvmdoPluginManager) -> dict[str, str]:
    """The version of every plugin the study's evaluations run."""
    from ..vehicle import plugin_for_role

    versions = {}
    for role, link in config.subsystems.items():
        subsystem = plugin_for_role(role, link.section(), manager, key=f"subsystems.{role}")
        versions[f"subsystems.{role}"] = f"{subsystem.spec.name} {subsystem.spec.version}"
    simulator = manager.simulator(config.simulator)
    versions["simulator"] = f"{simulator.name} ({_distribution_version(simulator)})"
    return versions


def study_fingerprint(config: StudyConfig, manager: EvmdoPluginManager, baseline_path: Path,
                      fixed: Mapping[str, Any] | None = None,
                      competition: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """``{"sha256": ..., "parts": {section: hash}}`` of the problem a run answers; ``competition``
    is the run's competition record (with the course files' hashes, so an edited course counts)."""
    parts = problem_parts(config, fixed)
    if competition is not None:
        parts["courses"] = _digest({event: item["sha256"] for event, item in competition.get("track_files", {}).items()})
    parts["baseline_vehicle"] = hashlib.sha256(Path(baseline_path).read_bytes()).hexdigest()[:16]
    parts["plugins"] = _digest(plugin_versions(config, manager))
    return {"sha256": _digest(parts), "parts": parts}


def changed_sections(recorded: Mapping[str, Any], current: Mapping[str, Any]) -> list[str]:
    """The sections whose hash differs (an old run without a section's hash counts it as changed)."""
    old, new = recorded.get("parts", {}), current["parts"]
    return sorted(key for key in set(old) | set(new) if old.get(key) != new.get(key))
