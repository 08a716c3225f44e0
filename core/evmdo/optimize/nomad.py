"""NOMAD (MADS) through PyNomadBBO, wrapped for evmdo.

PyNomadBBO 4.6 facts this wrapper designs around:

* the best feasible point is read from ``x_best_feas``;
* an exception inside the blackbox is swallowed by NOMAD and counted as a failed
  evaluation, so the wrapper catches, records and reports failures itself;
* repeated runs inside one process are not reproducible (NOMAD keeps global state), so each
  run happens in a forked child process: the same seed gives the same result;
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


def _run_nomad(blackbox: Blackbox | None, batch: BatchBlackbox | None, x0: list[float], lower: list[float],
               upper: list[float], input_types: Sequence[str], n_constraints: int, budget: int, seed: int,
               block_size: int, extra_parameters: Sequence[str]) -> NomadResult:
    import PyNomad

    failures: list[str] = []
    evaluated: dict[tuple, tuple[float, list[float]]] = {}

    def record(x: list[float], result) -> str | None:
        if result is None:
            return None
        f, c = result
        c = [float(v) for v in c]
        if len(c) != n_constraints:
            failures.append(f"x={x}: blackbox returned {len(c)} constraints, expected {n_constraints}")
            return None
        if not math.isfinite(f) or not all(math.isfinite(v) for v in c):
            failures.append(f"x={x}: non-finite result f={f}, c={c}")
            return None
        evaluated[tuple(x)] = (float(f), c)
        return " ".join(repr(float(v)) for v in [f, *c])

    def single(point) -> int:
        x = [point.get_coord(i) for i in range(point.size())]
        try:
            text = record(x, blackbox(x))
        except Exception:
            failures.append(f"x={x}: {traceback.format_exc(limit=3).strip().splitlines()[-1]}")
            return 0
        if text is None:
            return 0
        point.setBBO(text.encode())
        return 1

    def block(points) -> list[int]:
        xs = [[points.get_x(k).get_coord(i) for i in range(points.get_x(k).size())] for k in range(points.size())]
        try:
            results = batch(xs)
        except Exception:
            failures.append(f"block of {len(xs)}: {traceback.format_exc(limit=3).strip().splitlines()[-1]}")
            return [0] * len(xs)
        flags = []
        for k, (x, result) in enumerate(zip(xs, results)):
            text = record(x, result)
            if text is None:
                if result is None:
                    failures.append(f"x={x}: evaluation failed")
                flags.append(0)
            else:
                points.get_x(k).setBBO(text.encode())
                flags.append(1)
        return flags

    output_types = " ".join(["OBJ"] + ["PB"] * n_constraints)
    parameters = [
        f"DIMENSION {len(x0)}",
        f"BB_OUTPUT_TYPE {output_types}",
        f"BB_INPUT_TYPE ( {' '.join(input_types)} )",
        f"MAX_BB_EVAL {budget}",
        f"SEED {seed}",
        "DISPLAY_DEGREE 0",
        "QUAD_MODEL_SEARCH no",
        *([f"BB_MAX_BLOCK_SIZE {block_size}"] if batch is not None else []),
        *extra_parameters,
    ]
    raw = PyNomad.optimize(block if batch is not None else single, list(x0), list(lower), list(upper), parameters)
    x_best = raw.get("x_best_feas") or []
    x_infeasible = raw.get("x_best_infeas") or []
    best = list(x_best[0]) if x_best else None
    f_best, c_best = evaluated.get(tuple(best), (math.inf, [])) if best else (math.inf, [])
    least = list(x_infeasible[0]) if x_infeasible else None
    h = sum(max(0.0, v) for v in evaluated.get(tuple(least), (0, []))[1]) if least else math.inf
    return NomadResult(
        x_best=best, f_best=f_best, constraints_best=c_best, x_least_infeasible=least, h_least_infeasible=h,
        evaluations=int(raw.get("nb_evals", len(evaluated))), failures=failures, stop_reason=str(raw.get("stop_reason", "")),
    )


def _child(connection, args) -> None:
    try:
        connection.send(("ok", _run_nomad(*args)))
    except BaseException as error:  # report anything, including KeyboardInterrupt, to the parent
        connection.send(("error", f"{type(error).__name__}: {error}"))
    finally:
        connection.close()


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
) -> NomadResult:
    """Minimise ``blackbox`` with NOMAD's MADS.

    :param input_types: per variable ``"R"`` (real), ``"I"`` (integer) or ``"B"`` (binary).
        Categorical variables must be encoded as integers by the caller.
    :param batch: evaluate blocks of up to ``block_size`` points at once (for parallel
        evaluation) instead of ``blackbox``.
    :param isolate: run in a forked child so that the same seed gives the same result.
    """
    if (blackbox is None) == (batch is None):
        raise ValueError("give exactly one of blackbox and batch")
    input_types = list(input_types or ["R"] * len(x0))
    if not len(x0) == len(lower) == len(upper) == len(input_types):
        raise ValueError("x0, lower, upper and input_types must have the same length")
    args = (blackbox, batch, [float(v) for v in x0], [float(v) for v in lower], [float(v) for v in upper],
            input_types, n_constraints, budget, seed, block_size, list(extra_parameters))
    if not isolate or multiprocessing.current_process().daemon:  # daemons may not fork children
        return _run_nomad(*args)
    context = multiprocessing.get_context("fork")
    parent, child = context.Pipe(duplex=False)
    process = context.Process(target=_child, args=(child, args), daemon=False)
    process.start()
    child.close()
    try:
        status, payload = parent.recv()
    except EOFError:
        process.join()
        raise RuntimeError(f"NOMAD child process died with exit code {process.exitcode}") from None
    finally:
        parent.close()
    process.join()
    if status != "ok":
        raise RuntimeError(f"NOMAD failed: {payload}")
    return payload
