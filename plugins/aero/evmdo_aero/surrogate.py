"""The aero surrogate: one smt Kriging model per output, persisted as hyperparameters.

smt warns that multi-output Kriging fails, so each output gets its own ``KRG``. What is
persisted (``data/surrogate.json``) is small: each model's hyperparameters (theta, trend,
kernel, nugget), a reference to the training CSV with its SHA-256, the hold-out errors and
the versions that produced it. Loading reads the CSV and conditions each model on it with
those hyperparameters fixed: a Cholesky factorisation per output, no likelihood optimisation.

Two ways to rebuild give the same model. ``with_smt=True`` rebuilds the smt ``KRG``
objects (smt's ``NoOp`` hyperparameter optimizer) and takes their arrays; the default
repeats smt's ordinary-Kriging algebra (standardisation, Cholesky, QR least squares for the
trend) in numpy, because importing smt alone costs about 3 s of CPU (it pulls in
scikit-learn), more than the 2 s load budget. The tests hold the two equal.

Predictions use :class:`KrigingPredictor`, smt's predictor
(``y = mean + std * (f(x) beta + r(x) gamma)``) vectorised over many points and over tensor
grids; the tests hold it equal to smt's ``predict_values``.
"""

from __future__ import annotations

import hashlib
import json
import os
from functools import lru_cache
from pathlib import Path

import numpy as np

from evmdo.errors import InputError, PluginError

from .doe import INPUTS, OUTPUTS, read_doe
from .kriging import KERNELS, TRENDS, GridNodes, KrigingPredictor, condition_kriging
from .stacked import StackedKriging

FORMAT = "evmdo-aero-surrogate/1"
PACKAGED_JSON = Path(__file__).parent / "data" / "surrogate.json"
ENVIRONMENT_VARIABLE = "EVMDO_AERO_SURROGATE"


def file_sha256(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def build_krg(inputs: np.ndarray, values: np.ndarray, *, theta: list[float] | None = None, poly: str = "constant",
              corr: str = "squar_exp", nugget: float | None = None, n_start: int = 1, seed: int = 0):
    """An smt ``KRG`` trained on one output; with ``theta`` its hyperparameters are fixed, not optimised."""
    try:
        from smt.surrogate_models import KRG  # slow import: only when a model is built
    except ImportError:
        raise PluginError("fitting or rebuilding smt models needs smt: pip install 'evmdo-aero[train]' "
                          "(the packaged surrogate runs without it)") from None

    options = dict(poly=poly, corr=corr, print_global=False, seed=seed)
    if nugget is not None:
        options["nugget"] = nugget
    if theta is None:
        options.update(theta0=[1e-1] * inputs.shape[1], n_start=n_start)
    else:
        options.update(theta0=list(theta), hyper_opt="NoOp", n_start=1)
    model = KRG(**options)
    model.set_training_values(inputs, values)
    model.train()
    return model


class AeroSurrogate:
    """The three per-output Kriging models of one DOE, rebuilt from a persisted JSON."""

    def __init__(self, predictors: dict[str, KrigingPredictor], document: dict, training_csv: Path,
                 smt_models: dict | None = None):
        self.predictors = predictors
        self.document = document
        self.training_csv = training_csv
        self.smt_models = smt_models or {}
        self._stacked: StackedKriging | None | bool = False  # False: not tried yet

    @property
    def stacked(self) -> StackedKriging | None:
        """The outputs' predictors evaluated together (None when they share no training inputs and kernel)."""
        if self._stacked is False:
            self._stacked = StackedKriging.of(list(self.predictors.values()))
        return self._stacked  # type: ignore[return-value]

    @classmethod
    def load(cls, path: str | Path | None = None, *, with_smt: bool = False) -> AeroSurrogate:
        """Rebuild from ``path`` (default: ``$EVMDO_AERO_SURROGATE`` or the packaged model), cached per file.

        ``with_smt`` also rebuilds the smt ``KRG`` objects (:attr:`smt_models`) and predicts with their arrays.
        """
        path = surrogate_path(path)
        return _load_cached(path, path.stat().st_mtime_ns if path.exists() else 0, with_smt)

    @property
    def source(self) -> str:
        data = self.document["training_data"]
        return f"Kriging (smt {self.document['versions']['smt']}) on {data['path']} ({data['rows']} rows, sha256 {data['sha256'][:12]})"

    def predict(self, points: np.ndarray) -> dict[str, np.ndarray]:
        """Outputs at ``points`` (n x 6, columns as :data:`evmdo_aero.doe.INPUTS`)."""
        points = np.atleast_2d(np.asarray(points, float))
        together = self.stacked.predict(points) if self.stacked is not None else None
        if together is not None:
            return dict(zip(self.predictors, together))
        return {name: predictor.predict(points) for name, predictor in self.predictors.items()}

    def predict_grid(self, angles_deg, speed_mps, ride_height_front_mm, ride_height_rear_mm) -> dict[str, np.ndarray]:
        """Outputs of one design over the speed x front x rear ride-height tensor grid."""
        axes = [np.asarray(speed_mps, float), np.asarray(ride_height_front_mm, float), np.asarray(ride_height_rear_mm, float)]
        return {name: nodes.grid() for name, nodes in self.grid_nodes(angles_deg, *axes).items()}

    def grid_nodes(self, angles_deg, speed_mps, ride_height_front_mm, ride_height_rear_mm) -> dict[str, GridNodes]:
        """The grids of :meth:`predict_grid`, per output, to evaluate at chosen nodes or in full."""
        axes = [np.asarray(speed_mps, float), np.asarray(ride_height_front_mm, float), np.asarray(ride_height_rear_mm, float)]
        stacked = self.stacked
        if stacked is None:
            return {name: p.grid_nodes(np.asarray(angles_deg, float), axes) for name, p in self.predictors.items()}
        fixed_normalised, weights = stacked.fixed_weights(np.asarray(angles_deg, float))
        return {name: GridNodes(p, fixed_normalised, weights[output], *p._axis_factors(len(fixed_normalised), axes))
                for output, (name, p) in enumerate(self.predictors.items())}


def surrogate_path(path: str | Path | None = None) -> Path:
    """The surrogate file in use: ``path``, else ``$EVMDO_AERO_SURROGATE``, else the packaged one."""
    return Path(path or os.environ.get(ENVIRONMENT_VARIABLE) or PACKAGED_JSON).resolve()


def resolve_surrogate(name: object) -> Path:
    """A surrogate a study or vehicle file names: a path (made absolute beside its YAML by the loader), else a
    file shipped in ``evmdo_aero/data`` by name (``surrogate`` or ``surrogate.json``)."""
    if not isinstance(name, str) or not name.strip():
        raise InputError("must be the path or shipped name of a surrogate JSON", key="data.surrogate", value=name)
    given = Path(name).expanduser()
    if given.is_file():
        return given.resolve()
    shipped = [PACKAGED_JSON.parent / candidate for candidate in (name, f"{name}.json")]
    for candidate in shipped:
        if "/" not in name and candidate.is_file():
            return candidate.resolve()
    names = sorted(p.stem for p in PACKAGED_JSON.parent.glob("*.json") if _is_surrogate(p))
    raise InputError(f"no such surrogate file (relative to the YAML that names it), nor a shipped one ({', '.join(names)})",
                     key="data.surrogate", value=name)


def _is_surrogate(path: Path) -> bool:
    try:
        return json.loads(path.read_text()).get("format") == FORMAT
    except (OSError, ValueError, AttributeError):
        return False


@lru_cache(maxsize=4)
def _load_cached(path: Path, _mtime_ns: int, with_smt: bool) -> AeroSurrogate:
    try:
        document = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as error:
        raise InputError(f"cannot read the aero surrogate: {error}", source=str(path)) from None
    if document.get("format") != FORMAT:
        raise InputError(f"format is {document.get('format')!r}, expected {FORMAT!r}", source=str(path), key="format")
    csv_path = (path.parent / document["training_data"]["path"]).resolve()
    if not csv_path.exists():
        raise InputError(f"training data {csv_path} is missing", source=str(path), key="training_data.path")
    if file_sha256(csv_path) != document["training_data"]["sha256"]:
        raise InputError(f"{csv_path.name} changed since the surrogate was trained; run `evmdo subsystem aero train {csv_path}`",
                         source=str(path), key="training_data.sha256")
    inputs, outputs = read_doe(csv_path)
    smt_models, predictors = {}, {}
    for j, name in enumerate(OUTPUTS):
        spec = document["models"][name]
        if spec["corr"] not in KERNELS or spec["poly"] not in TRENDS:
            raise InputError(f"unsupported kernel {spec['corr']!r} / trend {spec['poly']!r}", source=str(path), key=f"models.{name}")
        if with_smt:
            model = build_krg(inputs, outputs[:, j], theta=spec["theta"], poly=spec["poly"], corr=spec["corr"], nugget=spec["nugget"])
            smt_models[name], predictors[name] = model, KrigingPredictor.from_smt(model)
        else:
            predictors[name] = condition_kriging(inputs, outputs[:, j], spec["theta"], spec["poly"], spec["nugget"], spec["corr"])
    return AeroSurrogate(predictors, document, csv_path, smt_models)


__all__ = ["AeroSurrogate", "KrigingPredictor", "build_krg", "INPUTS", "OUTPUTS", "PACKAGED_JSON"]
