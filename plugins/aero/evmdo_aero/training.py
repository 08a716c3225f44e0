"""Fit the aero Kriging models to a DOE CSV and persist them (``evmdo subsystem aero train``).

The hyperparameters of each output's model are fitted (maximum likelihood) on a random
training split; the held-out rows measure the error; the persisted model conditions on
every row with those hyperparameters. With ``holdout_fraction = 0`` the hyperparameters
are fitted on every row and no hold-out error is reported.
"""

from __future__ import annotations

import datetime
import json
import os
from importlib import metadata
from pathlib import Path

import numpy as np

from evmdo.errors import InputError

from .doe import INPUTS, OUTPUTS, read_doe
from .kriging import KERNELS, TRENDS
from .surrogate import FORMAT, PACKAGED_JSON, build_krg, file_sha256

PACKAGED_CSV = PACKAGED_JSON.parent / "doe_standin.csv"


def default_output_path(csv_path: Path) -> Path:
    """The packaged CSV trains the packaged model; any other CSV gets ``<stem>.surrogate.json`` beside it."""
    if csv_path.resolve() == PACKAGED_CSV.resolve():
        return PACKAGED_JSON
    return csv_path.with_name(f"{csv_path.stem}.surrogate.json")


def holdout_split(n_rows: int, fraction: float, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Random (train, hold-out) row indices."""
    order = np.random.default_rng(seed).permutation(n_rows)
    n_holdout = int(round(fraction * n_rows))
    return np.sort(order[n_holdout:]), np.sort(order[:n_holdout])


def error_report(predicted: np.ndarray, actual: np.ndarray, output_range: float) -> dict[str, float]:
    """RMS and maximum absolute hold-out error, absolute and as a fraction of the output's range."""
    error = predicted - actual
    rmse, worst = float(np.sqrt(np.mean(error**2))), float(np.max(np.abs(error)))
    return {"rmse": rmse, "max_abs": worst, "rmse_fraction_of_range": rmse / output_range,
            "max_fraction_of_range": worst / output_range}


def _version(distribution: str) -> str:
    try:
        return metadata.version(distribution)
    except metadata.PackageNotFoundError:
        return "unknown"


def train(csv_path: str | Path | None = None, output_path: str | Path | None = None, *, holdout_fraction: float = 0.2,
          seed: int = 0, n_start: int = 1, poly: str = "constant", corr: str = "matern52") -> dict:
    """Fit, measure and write the surrogate JSON; return the JSON document.

    ``corr`` is smt's kernel (``matern52`` by default: on the stand-in DOE it halves the worst
    hold-out error of the squared exponential, see the README), ``poly`` its regression trend.
    """
    csv_path = Path(csv_path or PACKAGED_CSV)
    output_path = Path(output_path) if output_path else default_output_path(csv_path)
    if corr not in KERNELS:
        raise InputError(f"kernel must be one of {list(KERNELS)}, got {corr!r}", key="corr")
    if poly not in TRENDS:
        raise InputError(f"trend must be one of {list(TRENDS)}, got {poly!r}", key="poly")
    if not 0.0 <= holdout_fraction < 0.9:
        raise InputError(f"holdout fraction must be in [0, 0.9), got {holdout_fraction}", key="holdout")
    inputs, outputs = read_doe(csv_path)
    fit_rows, holdout_rows = holdout_split(len(inputs), holdout_fraction, seed)
    models, holdout = {}, {}
    for j, name in enumerate(OUTPUTS):
        fitted = build_krg(inputs[fit_rows], outputs[fit_rows, j], poly=poly, corr=corr, n_start=n_start, seed=seed)
        models[name] = {"theta": [float(t) for t in np.ravel(fitted.optimal_theta)], "poly": poly, "corr": corr,
                        "nugget": float(fitted.options["nugget"])}
        if len(holdout_rows):
            output_range = float(np.ptp(outputs[:, j])) or 1.0
            predicted = np.ravel(fitted.predict_values(inputs[holdout_rows]))
            holdout[name] = error_report(predicted, outputs[holdout_rows, j], output_range)
    try:
        relative_csv = os.path.relpath(csv_path.resolve(), output_path.resolve().parent)
    except ValueError:  # another drive on Windows
        relative_csv = str(csv_path.resolve())
    document = {
        "format": FORMAT,
        "note": "Hyperparameters of one smt KRG per output; loading rebuilds each model on the training CSV without re-optimising.",
        "inputs": list(INPUTS),
        "input_ranges": {name: [float(inputs[:, k].min()), float(inputs[:, k].max())] for k, name in enumerate(INPUTS)},
        "training_data": {"path": relative_csv, "sha256": file_sha256(csv_path), "rows": int(len(inputs))},
        "models": models,
        "holdout": {"fraction": holdout_fraction, "seed": seed, "rows": int(len(holdout_rows)), "errors": holdout},
        "versions": {"evmdo-aero": _version("evmdo-aero"), "smt": _version("smt"), "numpy": _version("numpy")},
        "trained": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
    }
    output_path.write_text(json.dumps(document, indent=2) + "\n")
    return {**document, "written": str(output_path)}
