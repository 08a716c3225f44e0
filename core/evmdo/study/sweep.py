"""A sweep: one member study per fixed design of a role (the thesis's relaxed accumulator study).

Members run in isolated worker processes, each recording into its own run directory and
evaluating in its own process (:mod:`evmdo.study.inline`); a member that fails (bad input for
its design, a crash, an evaluation stuck past its timeout) is reported by label and reason
while the others finish. ``sweep.json`` lists the members for ``evmdo report``.
"""

from __future__ import annotations

import functools
import json
import math
import time
from pathlib import Path

from ..errors import InputError, Interrupted
from ..plugins import EvmdoPluginManager
from ..runs.capture import collect
from ..runs.layout import evmdo_artefacts, remove_run
from .config import StudyConfig
from .fingerprint import plugin_versions
from .outcome import evaluate_baseline
from .parallel import Failure, make_executor
from .problem import build_problem
from .recorder import Recorder
from .runner import StudyOutcome, run_single, study_competition

SWEEP_FILE = "sweep.json"
MEMBER_STOP_GRACE_S = 10.0  # an interrupted member gets this long to record that it stopped
MEMBERS_EVALUATE_IN_PROCESS = True  # False: each member evaluates in a forked worker of its own (the tests compare both)


def _member(manager: EvmdoPluginManager, args) -> StudyOutcome:
    config, baseline_path, run_dir, resume, force, fixed, source, overwrite, overrides, baseline, in_process = args
    return run_single(config, baseline_path, manager, run_dir, resume=resume, force=force, workers=1, progress=False,
                      fixed=fixed, source=source, overwrite=overwrite, overrides=overrides,
                      scored_baseline=baseline, in_process=in_process)


def run_sweep(config: StudyConfig, baseline_path: Path, manager: EvmdoPluginManager, run_dir: Path, *,
              resume: bool, force: bool, workers: int, scheduler: str | None, source: str | None,
              overwrite: bool = False, overrides: dict | None = None) -> StudyOutcome:
    started = time.perf_counter()
    sweep = config.sweep
    assert sweep is not None, "run_sweep runs a study that sweeps"
    labels = sweep.labels or [f"design_{i + 1}" for i in range(len(sweep.designs))]
    if len(labels) != len(sweep.designs) or len(set(labels)) != len(labels):
        raise InputError("needs one distinct label per design", source=source, key="sweep.labels")
    recorded = (run_dir / SWEEP_FILE).is_file() or any(Recorder.exists(run_dir / label) for label in labels)
    if recorded and overwrite:
        evmdo_artefacts(run_dir)  # raises for a directory that is no evmdo run
    elif recorded and not resume:
        raise InputError("holds a recorded sweep; pass --resume to continue it, --overwrite to replace it, "
                         "or choose another --run-dir", source=str(run_dir))
    member_config = config.model_copy(update={"sweep": None, "workers": 1})
    for label, design in zip(labels, sweep.designs):  # every design is checked before any member runs
        try:
            build_problem(member_config, manager, {sweep.role: design}, source=source)
        except InputError as error:
            raise InputError(f"sweep design '{label}': {error}", source=source) from None
    # The baseline is every member's (it depends on no swept design): scored once, here, before the
    # members fork, so they also inherit the simulator's loaded kernel and the plugins' data.
    baseline = evaluate_baseline(member_config, baseline_path, manager, with_result=True)
    # A member in the local pool is an isolated process of its own: it evaluates in that process
    # (evmdo.study.inline), a third faster than through one more forked worker. On a Dask cluster
    # a member shares its Dask worker's process, so its evaluations keep their forked worker.
    in_process = scheduler is None and MEMBERS_EVALUATE_IN_PROCESS
    jobs = [(member_config.model_copy(update={"name": f"{config.name}-{label}"}), baseline_path, run_dir / label,
             resume, force, {sweep.role: design}, source, overwrite, overrides, baseline, in_process)
            for label, design in zip(labels, sweep.designs)]
    # what every member's provenance reads (installed distributions, the data files' SHA-256), once for all
    try:
        collect(member_config, manager, study_file=source, baseline_path=baseline_path, overrides=overrides,
                competition=study_competition(member_config, manager), plugin_versions=plugin_versions(member_config, manager))
    except Exception:  # only a warm-up: each member reports what stops it
        pass
    executor = make_executor(functools.partial(_member, manager), workers, scheduler, timeout_s=None,
                             scheduler_timeout_s=config.scheduler_timeout_s, stop_grace_s=MEMBER_STOP_GRACE_S,
                             max_chunk=1)  # a member is long: an idle worker takes the next one
    if overwrite and recorded:
        remove_run(run_dir)  # every design is valid: the old sweep goes (evmdo's files only)
    try:
        outcomes = executor.map(jobs)
    except KeyboardInterrupt:
        raise Interrupted("interrupted; resume with --resume") from None
    finally:
        executor.close()
    members = [m for m in outcomes if not isinstance(m, Failure)]
    failed = {label: m.reason for label, m in zip(labels, outcomes) if isinstance(m, Failure)}
    if not members:
        first = next(iter(failed.items()))
        raise InputError(f"every member study failed; {first[0]}: {first[1]}", source=source, key="sweep")
    ranked = sorted(members, key=lambda m: -(m.best["objective_score"] if m.best else -math.inf))
    run_dir.mkdir(parents=True, exist_ok=True)
    already_finished = not failed and all(m.already_finished for m in members)
    previous = _recorded_wall(run_dir) if already_finished else None
    wall = previous if previous is not None else time.perf_counter() - started
    (run_dir / SWEEP_FILE).write_text(json.dumps({"study": config.name, "labels": labels, "members": [str(run_dir / label) for label in labels],
                                                  "failed": failed, "wall_s": wall}))
    top = ranked[0]
    return StudyOutcome(config.name, run_dir, top.baseline, top.best, sum(m.evaluations for m in members),
                        sum(m.failed_evaluations for m in members), wall,
                        sum(m.replayed for m in members), "sweep finished", members=ranked, failed_members=failed,
                        already_finished=already_finished)


def _recorded_wall(run_dir: Path) -> float | None:
    try:
        return float(json.loads((run_dir / SWEEP_FILE).read_text())["wall_s"])
    except (OSError, ValueError, KeyError, TypeError):
        return None
