"""Running a study: validation, baseline, NOMAD over the system variables, recording, resume, parallelism.

Everything is validated before anything is written: the study, its subsystems, the baseline
vehicle, the cluster, and the start point (evaluated once, isolated, and reused as NOMAD's
first point): a run directory appears only for a study that can run. Evaluations run in
worker processes (:mod:`evmdo.study.parallel`); the main process records each one as it
finishes, so a kill, a crash or Ctrl-C loses nothing that finished.
"""

from __future__ import annotations

import os
import signal
from collections.abc import Callable
from pathlib import Path

from .. import timeline
from ..atc import SystemEvaluation
from ..cli.util import plugin_call
from ..competition import competition_record
from ..contracts import CompetitionResult
from ..errors import InputError, Interrupted, RunError
from ..optimize.nomad import OptimizerDied, while_nomad_searches
from ..plugins import EvmdoPluginManager
from ..runs.capture import Session, collect
from ..runs.layout import remove_run
from .config import StudyConfig
from .encoded import EncodingEvaluator
from .fingerprint import plugin_versions, study_fingerprint
from .inline import InlineExecutor
from .journal import RunJournal, failed_evaluation
from .objectives import check_outputs
from .outcome import StudyOutcome, coupling_start, evaluate_baseline, final_best, vehicle_summary
from .parallel import Failure, make_executor
from .pareto import pareto_front, write_front
from .problem import build_problem, simulation_outputs, start_point
from .recorder import point_key
from .resume import check_resumable, finished_outcome, open_run, recorded_points

__all__ = ["StudyOutcome", "run_single", "run_study", "vehicle_summary"]

#: Points per free variable a Pareto study samples first by Latin hypercube (NOMAD's LH_SEARCH):
#: DMulti-MADS refines the front locally from what it has, so a front in separate pieces (a car
#: that finishes the endurance and one that does not) needs seeds in each. Not a share of the
#: budget: a run resumed with a larger budget must walk the same path.
PARETO_SAMPLES_PER_VARIABLE = 10


#: NOMAD 4.6 sorts every block's candidates by a quadratic model of its cache (EVAL_QUEUE_SORT
#: QUADRATIC_MODEL, a study's ``candidate_order: model``): it copies the cached points at each
#: sort, so its cost grows with the run. Measured on a free blackbox (6 variables, 4 constraints,
#: blocks of 4, NOMAD's CPU per point): 0.8 ms over the first 250 points, 2.7 ms at 500-1 000,
#: 6.9 ms at 1 500-2 000; sorting by the direction of the last success: 0.3, 0.7 and 1.0 ms (the
#: rest is the Nelder-Mead search's own scan of the cache).
CANDIDATE_ORDER = {"model": (), "last_success": ("EVAL_QUEUE_SORT DIR_LAST_SUCCESS",)}


def study_competition(config: StudyConfig, manager: EvmdoPluginManager) -> dict:
    """The study's competition as its fingerprint and provenance record it (the simulator's track files included)."""
    simulator = manager.simulator(config.simulator)
    track_files = plugin_call(f"simulator '{simulator.name}'", simulator.competition_files, config.competition)
    return competition_record(config.competition, track_files)


def _workers(requested: int | None, config: StudyConfig) -> int:
    """--workers, else the study's setting, else one worker per CPU core (never changes the result)."""
    return requested or config.workers or os.cpu_count() or 1


class _NoProgress:
    """The progress bar of a run that shows none (a sweep's member): no rich import, nothing per row."""

    def __enter__(self) -> _NoProgress:
        return self

    def __exit__(self, *exc) -> None:
        return None

    def update(self, task, **fields) -> None:
        return None


def _progress(enabled: bool, total: int, name: str):
    if not enabled:
        return _NoProgress(), None
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

    progress = Progress(TextColumn("[bold]{task.description}"), BarColumn(), MofNCompleteColumn(),
                        TextColumn("best {task.fields[best]}"), TimeElapsedColumn(), TimeRemainingColumn(),
                        console=Console(stderr=True), transient=False)
    task = progress.add_task(name, total=total, best="-")
    return progress, task


def _probe(executor, coordinator, x0: list[float], source: str | None) -> SystemEvaluation:
    """Evaluate the start point before the run exists: bad options, chassis or designs stop here.

    The evaluation is kept and recorded as NOMAD's first point, so the probe costs nothing."""
    [evaluation] = executor.map([coordinator.decode(x0)])
    if isinstance(evaluation, Failure):  # a crash or a hang is the point's own failure
        return failed_evaluation(coordinator, x0, evaluation.reason)
    if evaluation.error is not None and evaluation.input_error:
        raise InputError(f"the start point cannot be evaluated: {evaluation.error}", source=source)
    return evaluation


def run_single(config: StudyConfig, baseline_path: Path, manager: EvmdoPluginManager, run_dir: Path, *,
               resume: bool = False, force: bool = False, workers: int | None = None, scheduler: str | None = None,
               progress: bool = True, fixed: dict[str, dict] | None = None, source: str | None = None,
               overwrite: bool = False, overrides: dict | None = None,
               scored_baseline: tuple[dict, CompetitionResult] | None = None, in_process: bool = False,
               before_workers: Callable[[], None] | None = None) -> StudyOutcome:
    """Run one study (no sweep) into ``run_dir``; ``overrides`` (the command line's) go into its provenance;
    ``scored_baseline`` is :func:`evaluate_baseline`'s summary and result when the caller has them (a sweep's members);
    ``in_process`` evaluates in this process (:mod:`evmdo.study.inline`: a sweep's member, isolated as a whole);
    ``before_workers`` is called once the baseline is scored, before any worker starts (the study command
    forks its report's process there, with every model loaded)."""
    timeline.stamp("study.start")
    session = Session.start(overrides)
    run_dir = Path(run_dir)
    competition = study_competition(config, manager)
    fingerprint = study_fingerprint(config, manager, baseline_path, fixed, competition)
    forced = check_resumable(run_dir, resume, force, fingerprint, overwrite)
    if resume and not forced:
        done = finished_outcome(run_dir, config)
        if done is not None:  # nothing left to do: the recorded result, not a replay
            return done
    baseline, baseline_result = scored_baseline or evaluate_baseline(config, baseline_path, manager, with_result=True)
    timeline.stamp("study.baseline")
    if before_workers is not None:
        before_workers()
    start = coupling_start(config, baseline_result)
    coordinator = build_problem(config, manager, fixed, start, source)
    if config.objectives is not None:  # an objective no plugin or simulator provides stops here
        check_outputs(config.objectives, {link.role: [o.name for o in link.subsystem.spec.outputs] for link in coordinator.links},
                      list(simulation_outputs(baseline_result)), source)
    if in_process and not scheduler:
        executor = InlineExecutor(coordinator.evaluate, timeout_s=config.evaluation_timeout_s)
    else:
        # a worker answers with the row's columns encoded, not the evaluation's models (evmdo.study.encoded)
        executor = make_executor(EncodingEvaluator(coordinator.evaluate), _workers(workers, config), scheduler,
                                 timeout_s=config.evaluation_timeout_s, scheduler_timeout_s=config.scheduler_timeout_s)
    timeline.stamp("study.pool")
    recorder = None
    try:
        x0 = coordinator.encode(start_point(config))
        recorded = set() if overwrite else recorded_points(run_dir)
        probes = {} if point_key(x0) in recorded else {point_key(x0): _probe(executor, coordinator, x0, source)}
        timeline.stamp("study.probed")
        if overwrite and run_dir.exists():
            remove_run(run_dir)  # the new run is valid: only now does the old one go
        recorder = open_run(run_dir, config, baseline_path, fixed, coordinator, baseline, fingerprint, forced)
        recorder.set_meta("competition", competition)
        recorder.set_meta("coupling_start", start)
        if recorder.meta("provenance") is None:
            recorder.set_meta("provenance", collect(config, manager, study_file=source, baseline_path=baseline_path,
                                                    overrides=overrides, competition=competition,
                                                    plugin_versions=plugin_versions(config, manager),
                                                    started_utc=session.started_utc))
        session.begin(recorder)
        timeline.stamp("study.recorder")
        journal = RunJournal(coordinator, executor, recorder, probes, _progress(progress, config.budget, config.name),
                             write_at_once=isinstance(executor, InlineExecutor))
        return _optimize(config, coordinator, journal, manager, baseline, session)
    finally:
        timeline.stamp("study.closing")
        executor.close()
        timeline.stamp("study.closed")
        if recorder is not None:
            session.record(run_dir)  # after the workers are gone, so their CPU time counts


def _optimize(config: StudyConfig, coordinator, journal: RunJournal, manager, baseline, session: Session) -> StudyOutcome:
    recorder = journal.recorder
    stopped: BaseException | None = None
    previous_handler = signal.getsignal(signal.SIGINT)
    try:
        with journal.bar, while_nomad_searches(journal.while_searching):  # a block's rows are written while NOMAD searches
            nomad = coordinator.optimize(start_point(config), budget=config.budget, seed=config.seed,
                                         evaluate_batch=journal.evaluate, block_size=config.block_size, journal=journal,
                                         extra_parameters=_search_parameters(config))
            journal.flush()
        timeline.stamp("study.searched")
    except KeyboardInterrupt:
        signal.signal(signal.SIGINT, signal.SIG_IGN)  # a second Ctrl-C must not cut the clean-up short
        stopped = Interrupted("interrupted; resume with --resume")
    except OptimizerDied as error:
        journal.flush()  # before counting what is recorded
        stopped = RunError(f"{error}; the {recorder.counts()[0]} finished evaluations are recorded "
                           "(evmdo report shows them)")
    except BaseException as error:  # a lost cluster, an unwritable record, a bug: stop, keep what finished
        stopped = error
    finally:
        journal.close()
    wall = session.wall_s()
    study_wall = session.earlier_wall_s(recorder) + wall  # a resumed study's time is every session's, not the last one's
    if stopped is not None:
        try:
            journal.flush()  # what finished is recorded
            recorder.clear_inflight()  # what was running did not kill the run
            recorder.set_meta("finished", {"wall_s": study_wall, "session_wall_s": wall, "stop_reason": f"stopped: {stopped}",
                                           "replayed": journal.replayed, "complete": False})
        finally:
            recorder.close()
            signal.signal(signal.SIGINT, previous_handler)
        raise stopped
    pareto = None
    if config.pareto:  # the knee of the front stands for the optimum
        rows = recorder.rows()
        pareto = pareto_front(config, rows)
        recorder.set_meta("pareto", pareto)
        write_front(recorder.path.parent, config, pareto, rows)
        by_id = {r["id"]: r for r in rows}
        row = None if pareto["knee"] is None else by_id[pareto["front"][pareto["knee"]]["evaluation_id"]]
    else:
        row = recorder.best()
    best = None if row is None else final_best(config, coordinator, row, manager, journal.evaluation(row["point"]))
    recorder.set_meta("best", best)
    timeline.stamp("study.best")
    total, failed = recorder.counts()
    recorder.set_meta("finished", {"wall_s": study_wall, "session_wall_s": wall, "stop_reason": nomad.stop_reason,
                                   "replayed": journal.replayed,
                                   "nomad_failures": nomad.failures[:20], "complete": True})
    recorder.close()
    return StudyOutcome(config.name, recorder.path.parent, baseline, best, total, failed, wall, journal.replayed,
                        nomad.stop_reason, pareto=pareto)


def _search_parameters(config: StudyConfig) -> list[str]:
    if config.pareto:  # DMulti-MADS refuses MEGA_SEARCH_POLL
        return [f"LH_SEARCH {PARETO_SAMPLES_PER_VARIABLE * len(config.free_variables)} 0"]
    # search and poll points in one block keep every worker busy
    return [*CANDIDATE_ORDER[config.candidate_order], *(["MEGA_SEARCH_POLL yes"] if config.block_size > 1 else [])]


def run_study(config: StudyConfig, baseline_path: Path, manager: EvmdoPluginManager, run_dir: Path, *,
              resume: bool = False, force: bool = False, workers: int | None = None, scheduler: str | None = None,
              progress: bool = True, source: str | None = None, overwrite: bool = False,
              overrides: dict | None = None, before_workers: Callable[[], None] | None = None) -> StudyOutcome:
    """Run a study; a sweep runs one member study per fixed design, in parallel across workers
    (``before_workers``: see :func:`run_single`; a sweep does not call it)."""
    if config.sweep is not None:
        from .sweep import run_sweep
        return run_sweep(config, baseline_path, manager, Path(run_dir), resume=resume, force=force,
                         workers=_workers(workers, config), scheduler=scheduler, source=source, overwrite=overwrite,
                         overrides=overrides)
    return run_single(config, baseline_path, manager, run_dir, resume=resume, force=force, workers=workers,
                      scheduler=scheduler, progress=progress, source=source, overwrite=overwrite, overrides=overrides,
                      before_workers=before_workers)
