"""NOMAD (MADS) through PyNomadBBO, wrapped for evmdo.

PyNomadBBO 4.6 facts this wrapper designs around:

* the best feasible point is read from ``x_best_feas``;
* an exception inside the blackbox is swallowed by NOMAD and counted as a failed
  evaluation, so the wrapper catches, records and reports failures itself;
* repeated runs inside one process are not reproducible (NOMAD keeps global state), so each
  run happens in a forked child process while the blackbox is evaluated in the caller's
  process: the same seed gives the same result, and a blackbox may itself run NOMAD;
* ``QUAD_MODEL_SEARCH no`` cuts NOMAD's overhead severalfold for cheap blackboxes.

Constraints are returned in c <= 0 form and passed to NOMAD as progressive-barrier (PB)
constraints.
"""

from __future__ import annotations

import math
import multiprocessing
import traceback
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

Blackbox = Callable[[list[float]], tuple[float, Sequence[float]]]
"""Maps a point to (objective, constraints in c <= 0 form)."""

BatchBlackbox = Callable[[list[list[float]]], list[tuple[float, Sequence[float]] | None]]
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

    @property
    def feasible(self) -> bool:
        return self.x_best is not None


class _Evaluator:
    """Evaluates points for NOMAD and records what happened (runs in the calling process)."""

    def __init__(self, blackbox: Blackbox | None, batch: BatchBlackbox | None, n_constraints: int):
        self.blackbox, self.batch, self.n_constraints = blackbox, batch, n_constraints
        self.failures: list[str] = []
        self.evaluated: dict[tuple, tuple[float, list[float]]] = {}

    def _record(self, x: list[float], result) -> str | None:
        if result is None:
            self.failures.append(f"x={x}: evaluation failed")
            return None
        f, c = result
        c = [float(v) for v in c]
        if len(c) != self.n_constraints:
            self.failures.append(f"x={x}: blackbox returned {len(c)} constraints, expected {self.n_constraints}")
            return None
        if not math.isfinite(f) or not all(math.isfinite(v) for v in c):
            self.failures.append(f"x={x}: non-finite result f={f}, c={c}")
            return None
        self.evaluated[tuple(x)] = (float(f), c)
        return " ".join(repr(float(v)) for v in [f, *c])

    def __call__(self, points: list[list[float]]) -> list[str | None]:
        if self.batch is not None:
            try:
                results = self.batch(points)
            except Exception:
                self.failures.append(f"block of {len(points)}: {_last_line()}")
                return [None] * len(points)
            return [self._record(x, r) for x, r in zip(points, results)]
        texts = []
        for x in points:
            try:
                texts.append(self._record(x, self.blackbox(x)))
            except Exception:
                self.failures.append(f"x={x}: {_last_line()}")
                texts.append(None)
        return texts

    def result(self, raw: dict) -> NomadResult:
        x_best = raw.get("x_best_feas") or []
        x_infeasible = raw.get("x_best_infeas") or []
        best = list(x_best[0]) if x_best else None
        f_best, c_best = self.evaluated.get(tuple(best), (math.inf, [])) if best else (math.inf, [])
        least = list(x_infeasible[0]) if x_infeasible else None
        h = sum(max(0.0, v) for v in self.evaluated.get(tuple(least), (0, []))[1]) if least else math.inf
        return NomadResult(x_best=best, f_best=f_best, constraints_best=c_best, x_least_infeasible=least,
                           h_least_infeasible=h, evaluations=int(raw.get("nb_evals", len(self.evaluated))),
                           failures=self.failures, stop_reason=str(raw.get("stop_reason", "")))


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

    raw = PyNomad.optimize(block if blocks else single, x0, lower, upper, parameters)
    return {k: raw.get(k) for k in ("x_best_feas", "x_best_infeas", "nb_evals", "stop_reason")}


def _child(connection, x0, lower, upper, parameters, blocks) -> None:
    """NOMAD runs here; every blackbox call is a round trip to the parent, which evaluates it."""
    def evaluate(points):
        connection.send(("evaluate", points))
        return connection.recv()

    try:
        connection.send(("done", _drive_nomad(evaluate, x0, lower, upper, parameters, blocks)))
    except BaseException as error:  # report anything, including KeyboardInterrupt, to the parent
        connection.send(("error", f"{type(error).__name__}: {error}"))
    finally:
        connection.close()


def _isolated(evaluator: _Evaluator, x0, lower, upper, parameters, blocks) -> dict:
    # NOMAD keeps process-global state (cache, RNG), so it runs in a fresh forked child. The
    # blackbox stays in this process: it may itself run NOMAD (nested local optimizers), write
    # to a recorder, or talk to a Dask cluster, none of which a NOMAD-tainted child could do.
    context = multiprocessing.get_context("fork")
    parent, child = context.Pipe(duplex=True)
    process = context.Process(target=_child, args=(child, x0, lower, upper, parameters, blocks))
    process.start()
    child.close()
    try:
        while True:
            try:
                kind, payload = parent.recv()
            except EOFError:
                process.join()
                raise RuntimeError(f"NOMAD child process died with exit code {process.exitcode}") from None
            if kind == "evaluate":
                parent.send(evaluator(payload))
            elif kind == "done":
                return payload
            else:
                raise RuntimeError(f"NOMAD failed: {payload}")
    finally:
        parent.close()
        process.join(timeout=10)
        if process.is_alive():
            process.kill()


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
) -> NomadResult:
    """Minimise ``blackbox`` with NOMAD's MADS.

    :param input_types: per variable ``"R"`` (real), ``"I"`` (integer) or ``"B"`` (binary).
        Categorical variables must be encoded as integers by the caller.
    :param batch: evaluate blocks of up to ``block_size`` points at once (for parallel
        evaluation) instead of ``blackbox``.
    :param isolate: run in a forked child so that the same seed gives the same result.
    :param cheap_blackbox: use 2n orthogonal poll directions without quadratic models or
        Nelder-Mead search: NOMAD's overhead drops from ~3 ms to ~1 ms per point, but
        it converges worse on constrained problems (off by default).
    """
    if (blackbox is None) == (batch is None):
        raise ValueError("give exactly one of blackbox and batch")
    input_types = list(input_types or ["R"] * len(x0))
    if not len(x0) == len(lower) == len(upper) == len(input_types):
        raise ValueError("x0, lower, upper and input_types must have the same length")
    output_types = " ".join(["OBJ"] + ["PB"] * n_constraints)
    parameters = [
        f"DIMENSION {len(x0)}",
        f"BB_OUTPUT_TYPE {output_types}",
        f"BB_INPUT_TYPE ( {' '.join(input_types)} )",
        f"MAX_BB_EVAL {budget}",
        f"SEED {seed}",
        "DISPLAY_DEGREE 0",
        "QUAD_MODEL_SEARCH no",
        *(["DIRECTION_TYPE ORTHO 2N", "NM_SEARCH no"] if cheap_blackbox else []),
        *([f"BB_MAX_BLOCK_SIZE {block_size}"] if batch is not None and block_size > 1 else []),
        *extra_parameters,
    ]
    evaluator = _Evaluator(blackbox, batch, n_constraints)
    points = ([float(v) for v in x0], [float(v) for v in lower], [float(v) for v in upper])
    blocks = batch is not None and block_size > 1  # with blocks of one, NOMAD passes single points
    if isolate:
        raw = _isolated(evaluator, *points, parameters, blocks)
    else:
        raw = _drive_nomad(evaluator, *points, parameters, blocks)
    return evaluator.result(raw)
