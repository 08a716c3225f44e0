"""NOMAD (MADS) through PyNomadBBO, wrapped for evmdo.

PyNomadBBO 4.6 facts this wrapper designs around:

* the best feasible point is read from ``x_best_feas``;
* an exception inside the blackbox is swallowed by NOMAD and counted as a failed
  evaluation, so the wrapper catches, records and reports failures itself (a batch blackbox
  answers failures with None: an exception it raises is a bug, and ends the run);
* repeated runs inside one process are not reproducible (NOMAD keeps global state), so each
  run happens in a forked child process while the blackbox is evaluated in the caller's
  process: the same seed gives the same result, and a blackbox may itself run NOMAD;
* ``QUAD_MODEL_SEARCH no`` cuts NOMAD's overhead severalfold for cheap blackboxes;
* with blocks, NOMAD overshoots ``MAX_BB_EVAL`` by up to a block, so the wrapper evaluates
  exactly ``budget`` points and answers the rest as not evaluated;
* NOMAD rejects a variable with equal bounds (and its child then crashes), and infinite
  bounds crash it: the wrapper holds equal-bound variables fixed and refuses infinite ones;
* the child writes its own messages to standard output, so its stdout goes nowhere, and it
  dies with its parent (see :mod:`evmdo.lifeline`).

Constraints are returned in c <= 0 form and passed to NOMAD as progressive-barrier (PB)
constraints. With several objectives (``n_objectives > 1``) the blackbox returns a sequence of
objective values and NOMAD runs DMulti-MADS, which in 4.6 requires ``DIRECTION_TYPE ORTHO 2N``
and refuses ``MEGA_SEARCH_POLL``; its non-dominated points are ``NomadResult.front``.
"""

from __future__ import annotations

import contextlib
import contextvars
import math
import multiprocessing
import os
import traceback
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field

from .. import timeline
from ..lifeline import die_with_parent, exit_reason, freeze_heap, name_process, quiet_child

Blackbox = Callable[[list[float]], "tuple[float | Sequence[float], Sequence[float]] | None"]
"""Maps a point to (objective or objectives, constraints in c <= 0 form); None marks a failed evaluation."""

BatchBlackbox = Callable[[list[list[float]]], "list[tuple[float | Sequence[float], Sequence[float]] | None]"]
"""Maps a block of points to their results (None marks a failed evaluation)."""


@dataclass
class NomadResult:
    """What a NOMAD run found."""

    x_best: list[float] | None
    f_best: float
    constraints_best: list[float]
    x_least_infeasible: list[float] | None
    h_least_infeasible: float
    evaluations: int
    failures: list[str] = field(default_factory=list)
    stop_reason: str = ""
    front: list[tuple[list[float], list[float]]] = field(default_factory=list)
    """With several objectives: NOMAD's non-dominated feasible points as (x, objectives)."""

    @property
    def feasible(self) -> bool:
        return self.x_best is not None


class _Evaluator:
    """Evaluates points for NOMAD and records what happened (runs in the calling process)."""

    def __init__(self, blackbox: Blackbox | None, batch: BatchBlackbox | None, n_constraints: int, budget: int,
                 n_objectives: int = 1):
        self.blackbox, self.batch, self.n_constraints = blackbox, batch, n_constraints
        self.n_objectives = n_objectives
        self.remaining = budget
        self.attempted = 0
        self.failures: list[str] = []
        self.evaluated: dict[tuple, tuple[list[float], list[float]]] = {}

    def _record(self, x: list[float], result) -> str | None:
        if result is None:
            self.failures.append(f"x={x}: evaluation failed")
            return None
        f, c = result
        f = [float(v) for v in (f if isinstance(f, Sequence) else [f])]
        c = [float(v) for v in c]
        if len(f) != self.n_objectives:
            self.failures.append(f"x={x}: blackbox returned {len(f)} objectives, expected {self.n_objectives}")
            return None
        if len(c) != self.n_constraints:
            self.failures.append(f"x={x}: blackbox returned {len(c)} constraints, expected {self.n_constraints}")
            return None
        if not all(math.isfinite(v) for v in [*f, *c]):
            self.failures.append(f"x={x}: non-finite result f={f}, c={c}")
            return None
        self.evaluated[tuple(x)] = (f, c)
        return " ".join(repr(v) for v in [*f, *c])

    def __call__(self, points: list[list[float]]) -> list[str | None]:
        allowed = max(0, min(len(points), self.remaining))
        self.remaining -= allowed
        self.attempted += allowed
        beyond: list[str | None] = [None] * (len(points) - allowed)  # past the budget: not evaluated, NOMAD stops
        return self._evaluate(points[:allowed]) + beyond if allowed else beyond

    def _evaluate(self, points: list[list[float]]) -> list[str | None]:
        if self.batch is not None:  # a batch answers its failures with None; what it raises stops the run
            results = self.batch(points)
            return [self._record(x, r) for x, r in zip(points, results)]
        texts = []
        blackbox = self.blackbox
        assert blackbox is not None, "a NOMAD run has a blackbox or a batch"
        for x in points:
            try:
                texts.append(self._record(x, blackbox(x)))
            except Exception:
                self.failures.append(f"x={x}: {_last_line()}")
                texts.append(None)
        return texts

    def result(self, raw: dict) -> NomadResult:
        x_best = raw.get("x_best_feas") or []
        x_infeasible = raw.get("x_best_infeas") or []
        best = list(x_best[0]) if x_best else None
        f_best, c_best = self.evaluated.get(tuple(best), ([math.inf], [])) if best else ([math.inf], [])
        least = list(x_infeasible[0]) if x_infeasible else None
        h = sum(max(0.0, v) for v in self.evaluated.get(tuple(least), ([0.0], []))[1]) if least else math.inf
        front = [(list(x), self.evaluated[tuple(x)][0]) for x in x_best if tuple(x) in self.evaluated] \
            if self.n_objectives > 1 else []
        return NomadResult(x_best=best, f_best=f_best[0], constraints_best=c_best, x_least_infeasible=least,
                           h_least_infeasible=h, evaluations=self.attempted,
                           failures=self.failures, stop_reason=str(raw.get("stop_reason", "")), front=front)


def _last_line() -> str:
    return traceback.format_exc(limit=3).strip().splitlines()[-1]


def _drive_nomad(evaluate: Callable[[list[list[float]]], list[str | None]], x0, lower, upper, parameters,
                 blocks: bool) -> dict:
    """Run PyNomad, asking ``evaluate`` for the blackbox outputs of each point or block."""
    import PyNomad

    def coordinates(point) -> list[float]:
        return [point.get_coord(i) for i in range(point.size())]

    def single(point) -> int:
        text = evaluate([coordinates(point)])[0]
        if text is None:
            return 0
        point.setBBO(text.encode())
        return 1

    def block(points) -> list[int]:
        members = [points.get_x(k) for k in range(points.size())]
        texts = evaluate([coordinates(p) for p in members])
        for point, text in zip(members, texts):
            if text is not None:
                point.setBBO(text.encode())
        return [0 if t is None else 1 for t in texts]

    timeline.stamp("nomad.start")
    raw = PyNomad.optimize(block if blocks else single, x0, lower, upper, parameters)
    timeline.stamp("nomad.end")
    return {k: raw.get(k) for k in ("x_best_feas", "x_best_infeas", "nb_evals", "stop_reason")}


def _child(connection, parent_pid, x0, lower, upper, parameters, blocks) -> None:
    """NOMAD runs here; every blackbox call is a round trip to the parent, which evaluates it."""
    die_with_parent(parent_pid)
    name_process("evmdo-nomad")
    timeline.stamp("nomad.child")
    quiet_child(stdout_to_stderr=False)  # NOMAD's own messages would break the parent's --json
    freeze_heap()  # the parent's whole heap, copied by the fork: a full collection here would scan it all

    def evaluate(points):
        timeline.stamp("nomad.send", len(points))
        connection.send(("evaluate", points))
        answers = connection.recv()
        timeline.stamp("nomad.recv", len(points))
        return answers

    try:
        connection.send(("done", _drive_nomad(evaluate, x0, lower, upper, parameters, blocks)))
    except BaseException as error:  # report anything, including KeyboardInterrupt, to the parent
        try:
            connection.send(("error", f"{type(error).__name__}: {error}"))
        except OSError:  # the parent is gone
            pass
    finally:
        connection.close()


_WHILE_SEARCHING: contextvars.ContextVar[Callable[[], None] | None] = contextvars.ContextVar("while_searching",
                                                                                           default=None)


@contextlib.contextmanager
def while_nomad_searches(work: Callable[[], None]) -> Iterator[None]:
    """Run ``work`` in this process each time the (isolated) NOMAD run started inside the block has its
    answers and searches for the next points: the caller's bookkeeping (a study records its
    evaluations) then overlaps NOMAD's own time instead of adding to it or taking a core from the
    workers. Only the outermost run calls it: a NOMAD run inside the blackbox does not."""
    token = _WHILE_SEARCHING.set(work)
    try:
        yield
    finally:
        _WHILE_SEARCHING.reset(token)


class OptimizerDied(RuntimeError):
    """The NOMAD child process died (NOMAD itself crashed); what the blackbox did stands."""


def _isolated(evaluator: _Evaluator, x0, lower, upper, parameters, blocks) -> dict:
    # NOMAD keeps process-global state (cache, RNG), so it runs in a fresh forked child. The
    # blackbox stays in this process: it may itself run NOMAD (nested local optimizers), write
    # to a recorder, or talk to a Dask cluster, none of which a NOMAD-tainted child could do.
    context = multiprocessing.get_context("fork")
    parent, child = context.Pipe(duplex=True)
    process = context.Process(target=_child, args=(child, os.getpid(), x0, lower, upper, parameters, blocks),
                              daemon=False)
    process.start()
    child.close()
    timeline.stamp("main.nomad_forked")
    finished = False
    searching = _WHILE_SEARCHING.get()
    token = _WHILE_SEARCHING.set(None)  # a run inside the blackbox is not the one the work waits on
    try:
        while True:
            try:
                kind, payload = parent.recv()
            except EOFError:
                process.join()
                raise OptimizerDied(f"NOMAD's process died ({exit_reason(process.exitcode)})") from None
            if kind == "evaluate":
                timeline.stamp("main.block", len(payload))
                answers = evaluator(payload)
                timeline.stamp("main.answer", len(payload))  # before the send: NOMAD may run first
                parent.send(answers)
                if searching is not None:  # NOMAD searches for the next block now
                    searching()
                    timeline.stamp("main.flushed")
            elif kind == "done":
                finished = True
                return payload
            else:
                raise RuntimeError(f"NOMAD failed: {payload}")
    finally:
        _WHILE_SEARCHING.reset(token)
        parent.close()
        if finished:
            process.join(timeout=10)
        if process.is_alive():  # interrupted, or an error: the child has nothing left to do
            process.kill()
            process.join()


def nomad_minimize(
    blackbox: Blackbox | None,
    x0: Sequence[float],
    lower: Sequence[float],
    upper: Sequence[float],
    *,
    input_types: Sequence[str] | None = None,
    n_constraints: int = 0,
    budget: int = 200,
    seed: int = 0,
    batch: BatchBlackbox | None = None,
    block_size: int = 1,
    extra_parameters: Sequence[str] = (),
    isolate: bool = True,
    cheap_blackbox: bool = False,
    n_objectives: int = 1,
) -> NomadResult:
    """Minimise ``blackbox`` with NOMAD's MADS (DMulti-MADS with ``n_objectives > 1``).

    :param input_types: per variable ``"R"`` (real), ``"I"`` (integer) or ``"B"`` (binary).
        Categorical variables must be encoded as integers by the caller.
    :param batch: evaluate blocks of up to ``block_size`` points at once (for parallel
        evaluation) instead of ``blackbox``.
    :param isolate: run in a forked child so that the same seed gives the same result.
    :param cheap_blackbox: use 2n orthogonal poll directions without quadratic models or
        Nelder-Mead search: NOMAD's overhead drops from ~3 ms to ~1 ms per point, but
        it converges worse on constrained problems (off by default).
    :param n_objectives: objectives the blackbox returns (as a sequence when more than one).
    """
    if (blackbox is None) == (batch is None):
        raise ValueError("give exactly one of blackbox and batch")
    input_types = list(input_types or ["R"] * len(x0))
    if not len(x0) == len(lower) == len(upper) == len(input_types):
        raise ValueError("x0, lower, upper and input_types must have the same length")
    for index, (start, low, high) in enumerate(zip(x0, lower, upper)):
        if not all(math.isfinite(v) for v in (start, low, high)):
            raise ValueError(f"variable {index}: bounds and start must be finite, got [{low}, {high}] from {start}")
        if not low <= start <= high:
            raise ValueError(f"variable {index}: start {start} is outside [{low}, {high}]")
    free = [i for i, (low, high) in enumerate(zip(lower, upper)) if low < high]
    if len(free) < len(x0):
        return _with_fixed_variables(free, blackbox, x0, lower, upper, input_types=input_types,
                                     n_constraints=n_constraints, budget=budget, seed=seed, batch=batch,
                                     block_size=block_size, extra_parameters=extra_parameters, isolate=isolate,
                                     cheap_blackbox=cheap_blackbox, n_objectives=n_objectives)
    if n_objectives < 1:
        raise ValueError(f"n_objectives must be at least 1, got {n_objectives}")
    multi = n_objectives > 1
    output_types = " ".join(["OBJ"] * n_objectives + ["PB"] * n_constraints)
    parameters = [
        f"DIMENSION {len(x0)}",
        f"BB_OUTPUT_TYPE {output_types}",
        f"BB_INPUT_TYPE ( {' '.join(input_types)} )",
        f"MAX_BB_EVAL {budget}",
        f"SEED {seed}",
        "DISPLAY_DEGREE 0",
        "QUAD_MODEL_SEARCH no",
        *(["DIRECTION_TYPE ORTHO 2N", "NM_SEARCH no"] if cheap_blackbox else []),
        *(["DMULTIMADS_OPTIMIZATION yes"] + ([] if cheap_blackbox else ["DIRECTION_TYPE ORTHO 2N"]) if multi else []),
        *([f"BB_MAX_BLOCK_SIZE {block_size}"] if batch is not None and block_size > 1 else []),
        *extra_parameters,
    ]
    if multi:  # DMulti-MADS refuses the combined search-and-poll step
        parameters = [p for p in parameters if not p.upper().startswith("MEGA_SEARCH_POLL")]
    evaluator = _Evaluator(blackbox, batch, n_constraints, budget, n_objectives)
    points = ([float(v) for v in x0], [float(v) for v in lower], [float(v) for v in upper])
    blocks = batch is not None and block_size > 1  # with blocks of one, NOMAD passes single points
    if isolate:
        raw = _isolated(evaluator, *points, parameters, blocks)
    else:
        raw = _drive_nomad(evaluator, *points, parameters, blocks)
    return evaluator.result(raw)


def _with_fixed_variables(free: list[int], blackbox, x0, lower, upper, *, input_types, batch, **options) -> NomadResult:
    """NOMAD over the free variables only; the fixed ones (lower == upper) are put back into every point."""
    full = [float(v) for v in lower]

    def expand(point: Sequence[float]) -> list[float]:
        x = list(full)
        for index, value in zip(free, point):
            x[index] = value
        return x

    if not free:  # nothing to search: the one possible point
        result = blackbox(full) if blackbox is not None else batch([full])[0]
        feasible = result is not None and all(c <= 0 for c in result[1])
        objectives = [] if result is None else [float(v) for v in (result[0] if isinstance(result[0], Sequence)
                                                                   else [result[0]])]
        return NomadResult(x_best=full if feasible else None, f_best=objectives[0] if feasible else math.inf,
                           front=[(full, objectives)] if feasible and len(objectives) > 1 else [],
                           constraints_best=list(result[1]) if feasible else [],
                           x_least_infeasible=None if feasible else full, h_least_infeasible=0.0 if feasible else math.inf,
                           evaluations=1, failures=[] if result is not None else [f"x={full}: evaluation failed"],
                           stop_reason="every variable is fixed")
    pick = [x0[i] for i in free], [lower[i] for i in free], [upper[i] for i in free]
    wrapped_blackbox = (lambda point: blackbox(expand(point))) if blackbox is not None else None
    wrapped_batch = (lambda points: batch([expand(p) for p in points])) if batch is not None else None
    result = nomad_minimize(wrapped_blackbox, *pick, input_types=[input_types[i] for i in free],
                            batch=wrapped_batch, **options)
    result.x_best = expand(result.x_best) if result.x_best is not None else None
    result.x_least_infeasible = expand(result.x_least_infeasible) if result.x_least_infeasible is not None else None
    result.front = [(expand(x), f) for x, f in result.front]
    return result
