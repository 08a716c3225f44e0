"""Ordinary/universal Kriging as smt's ``KRG`` computes it, at fixed hyperparameters.

:func:`condition_kriging` repeats smt's algebra (standardisation, Cholesky, QR least squares
for the trend); :class:`KrigingPredictor` is smt's predictor
``y = mean + std * (f(x) beta + r(x) gamma)``, vectorised over many points and tensor grids.
Kernels: smt's ``squar_exp`` and ``matern52``, both products of one factor per input; trends:
``constant``, ``linear``, ``quadratic`` (smt's regression terms, in smt's order).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from evmdo.cache import BoundedCache

from .contraction import blocked_dots, dgemm_blocks, tensor_nodes, tensor_nodes_flat

KERNELS = ("squar_exp", "matern52")
TRENDS = ("constant", "linear", "quadratic")
SQRT5 = np.sqrt(5.0)
#: Rows of prediction points per correlation block: ~250 x 600 matrices stay in cache (about
#: 1.7x faster than one 1 000 x 600 block on the benchmark machine).
PREDICTION_BLOCK_ROWS = 256
AXIS_FACTOR_GRIDS = 8  # tensor grids whose axis factors a predictor keeps


def correlation_factor(difference: np.ndarray, theta: float | np.ndarray, corr: str) -> np.ndarray:
    """smt's one-input factor of the product kernel at normalised ``difference``."""
    if corr == "squar_exp":
        return np.exp(-theta * difference**2)
    scaled = theta * np.abs(difference)  # smt's matern52: theta multiplies |d|
    return (1.0 + SQRT5 * scaled + 5.0 / 3.0 * scaled**2) * np.exp(-SQRT5 * scaled)


def matern52_correlation(points: np.ndarray, train: np.ndarray, theta: np.ndarray) -> np.ndarray:
    """smt's matern52 correlation of normalised ``points`` (n x d) with ``train`` (nt x d).

    The product of the per-input factors is taken as one product of polynomials times a
    single exponential of the summed scaled distances, in place: one exp per matrix, not one
    per input (what makes 1 000 predictions fast).
    """
    # theta > 0: theta |a - b| = |theta a - theta b|
    return matern52_of_scaled(points * theta, (train * theta).T)


def matern52_of_scaled(points: np.ndarray, train_by_input: np.ndarray) -> np.ndarray:
    """The matern52 correlation of theta-scaled ``points`` (... x n x d) with theta-scaled training inputs
    given input by input (... x d x nt): ... x n x nt, leading axes broadcast (one per output when stacked)."""
    shape = np.broadcast_shapes(points.shape[:-1] + (1,), train_by_input.shape[:-2] + (1, train_by_input.shape[-1]))
    total = np.zeros(shape)
    product = np.ones_like(total)
    scaled, polynomial = np.empty_like(total), np.empty_like(total)
    for k in range(points.shape[-1]):
        np.subtract(points[..., :, k, None], train_by_input[..., None, k, :], out=scaled)
        np.abs(scaled, out=scaled)
        total += scaled
        np.multiply(scaled, 5.0 / 3.0, out=polynomial)  # 1 + s (sqrt5 + 5/3 s)
        polynomial += SQRT5
        polynomial *= scaled
        polynomial += 1.0
        product *= polynomial
    total *= -SQRT5
    return product * np.exp(total, out=total)


def trend_terms(normalised: list[np.ndarray], poly: str) -> list[np.ndarray]:
    """smt's regression terms ``[1, x_k, x_k x_l (l >= k)]`` of broadcastable normalised inputs."""
    terms = [np.ones_like(np.asarray(normalised[0], float))]
    if poly in ("linear", "quadratic"):
        terms += list(normalised)
    if poly == "quadratic":
        terms += [normalised[k] * normalised[m] for k in range(len(normalised)) for m in range(k, len(normalised))]
    return terms


def condition_kriging(inputs: np.ndarray, values: np.ndarray, theta, poly: str, nugget: float,
                      corr: str = "squar_exp") -> KrigingPredictor:
    """smt's ordinary/universal Kriging conditioned on (inputs, values) at fixed ``theta``, in numpy."""
    from scipy import linalg

    x_offset, x_scale = inputs.mean(axis=0), inputs.std(axis=0, ddof=1)
    x_scale[np.abs(x_scale) < 100.0 * np.finfo(float).eps] = 1.0
    y_mean, y_std = float(values.mean()), float(values.std(ddof=1)) or 1.0
    normalised, y_normalised = (inputs - x_offset) / x_scale, (values - y_mean) / y_std
    theta = np.asarray(theta, float)
    if corr == "matern52":
        correlation = matern52_correlation(normalised, normalised, theta)
    else:
        correlation = np.ones((len(normalised), len(normalised)))
        for k, column in enumerate(normalised.T):  # one input at a time: no nt x nt x d temporary
            correlation *= correlation_factor(column[:, None] - column[None, :], theta[k], corr)
    np.fill_diagonal(correlation, 1.0 + nugget)
    cholesky = linalg.cholesky(correlation, lower=True)
    regression = np.column_stack(trend_terms(list(normalised.T), poly))
    trend = linalg.solve_triangular(cholesky, regression, lower=True)
    y_whitened = linalg.solve_triangular(cholesky, y_normalised, lower=True)
    q, r = linalg.qr(trend, mode="economic")
    beta = linalg.solve_triangular(r, q.T @ y_whitened)
    gamma = linalg.solve_triangular(cholesky.T, y_whitened - trend @ beta)
    return KrigingPredictor(x_offset, x_scale, normalised, y_mean, y_std, theta, beta, gamma, poly, corr)


@dataclass(frozen=True)
class KrigingPredictor:
    """The arrays of one trained smt KRG (a kernel of :data:`KERNELS`, a trend of :data:`TRENDS`)."""

    x_offset: np.ndarray
    x_scale: np.ndarray
    x_train_normalised: np.ndarray
    y_mean: float
    y_std: float
    theta: np.ndarray
    beta: np.ndarray
    gamma: np.ndarray
    poly: str = "constant"
    corr: str = "squar_exp"

    @classmethod
    def from_smt(cls, model) -> KrigingPredictor:
        corr, poly = model.options["corr"], model.options["poly"]
        if corr not in KERNELS or poly not in TRENDS:
            raise ValueError(f"KrigingPredictor supports kernels {KERNELS} and trends {TRENDS}, not {corr!r} / {poly!r}")
        return cls(np.asarray(model.X_offset, float), np.asarray(model.X_scale, float), np.asarray(model.X_norma, float),
                   float(np.ravel(model.y_mean)[0]), float(np.ravel(model.y_std)[0]), np.asarray(model.optimal_theta, float),
                   np.ravel(model.optimal_par["beta"]), np.ravel(model.optimal_par["gamma"]), poly, corr)

    def _trend(self, normalised: list[np.ndarray]):
        return sum(b * term for b, term in zip(self.beta, trend_terms(normalised, self.poly)))

    def _correlation(self, normalised: np.ndarray) -> np.ndarray:
        """Correlation of ``normalised`` points (n x d) with every training point (n x nt)."""
        if self.corr == "squar_exp":
            # sum_k theta_k (a_k - b_k)^2 expanded into matrix products: no n x nt x d temporary
            weighted = (normalised**2) @ self.theta
            distance = weighted[:, None] + ((self.x_train_normalised**2) @ self.theta)[None, :] \
                - 2.0 * (normalised * self.theta) @ self.x_train_normalised.T
            return np.exp(-np.maximum(distance, 0.0))
        return matern52_correlation(normalised, self.x_train_normalised, self.theta)

    def predict(self, points: np.ndarray) -> np.ndarray:
        """Predictions at ``points`` (n x d)."""
        normalised = (np.atleast_2d(points) - self.x_offset) / self.x_scale
        trend = self._trend(list(normalised.T))
        correlated = np.concatenate([self._correlation(normalised[start:start + PREDICTION_BLOCK_ROWS]) @ self.gamma
                                     for start in range(0, len(normalised), PREDICTION_BLOCK_ROWS)])
        return self.y_mean + self.y_std * (trend + correlated)

    def _axis_factors(self, n_fixed: int, axes: list[np.ndarray]) -> tuple[list[np.ndarray], list[np.ndarray]]:
        """Per axis, its correlation factors with the training points and its normalised values.

        They depend on the grid only, not on the design: a study asks for the same grid at every
        evaluation, so they are kept (a few grids; the frozen dataclass's ``__dict__`` holds them).
        """
        key = (n_fixed, *(np.asarray(axis, float).tobytes() for axis in axes))
        kept = self.__dict__.setdefault("_axis_factor_cache", BoundedCache(AXIS_FACTOR_GRIDS))
        found = kept.get(key)
        if found is None:
            factors, axes_normalised = [], []
            for j, axis in enumerate(axes, start=n_fixed):
                normalised = (np.asarray(axis, float) - self.x_offset[j]) / self.x_scale[j]
                axes_normalised.append(normalised)
                factors.append(correlation_factor(normalised[:, None] - self.x_train_normalised[None, :, j], self.theta[j],
                                                  self.corr))
            found = (factors, axes_normalised)
            kept.put(key, found)
        return found

    def fixed_weight(self, fixed: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The normalised ``fixed`` first inputs and gamma times their correlation factors (one weight per training point)."""
        count = len(fixed)
        fixed_normalised = (np.asarray(fixed, float) - self.x_offset[:count]) / self.x_scale[:count]
        # every fixed input's factors in one array pass (elementwise the same numbers), multiplied in input order
        factors = correlation_factor(fixed_normalised[:, None] - self.x_train_normalised[:, :count].T,
                                     self.theta[:count, None], self.corr)
        weight = self.gamma.copy()
        for factor in factors:
            weight *= factor
        return fixed_normalised, weight

    def predict_grid(self, fixed: np.ndarray, axes: list[np.ndarray]) -> np.ndarray:
        """Predictions on the tensor grid of ``axes`` (the last inputs) at ``fixed`` first inputs.

        The kernel is a product over inputs, so the correlation with each training point is
        the product of one factor per fixed input and one vector per axis: the grid costs one
        contraction instead of a distance matrix over every grid point.
        """
        return self.grid_nodes(fixed, axes).grid()

    def grid_nodes(self, fixed: np.ndarray, axes: list[np.ndarray]) -> GridNodes:
        """The tensor grid of :meth:`predict_grid`, to evaluate at chosen nodes or in full."""
        fixed_normalised, weight = self.fixed_weight(fixed)
        factors, axes_normalised = self._axis_factors(len(fixed_normalised), axes)
        return GridNodes(self, fixed_normalised, weight, factors, axes_normalised)


@dataclass(frozen=True)
class GridNodes:
    """One predictor's tensor grid at fixed first inputs: :meth:`grid` in full, :meth:`at` any nodes.

    Both give the same values bit for bit: the same trend and weights, and the nodes' sums over
    the training points in the order of the grid's matrix product (:mod:`evmdo_aero.contraction`,
    which verifies that order on this machine once; where it cannot, :meth:`at` reads the full grid).
    """

    predictor: KrigingPredictor
    fixed_normalised: np.ndarray
    weight: np.ndarray
    factors: list[np.ndarray]
    axes_normalised: list[np.ndarray]

    @property
    def shape(self) -> tuple[int, ...]:
        return tuple(len(axis) for axis in self.axes_normalised)

    def _partial(self) -> np.ndarray:
        """The weights times every axis factor but the last, one row per node of the other axes (rows x training points)."""
        partial = self.weight
        for factor in self.factors[:-1]:
            partial = partial[..., None, :] * factor
        return partial.reshape(-1, len(self.weight))

    def grid(self) -> np.ndarray:
        """Predictions on the whole grid (what :meth:`KrigingPredictor.predict_grid` returns)."""
        full = self.__dict__.get("_grid")
        if full is None:
            # broadcast all axes but the last, then one matrix product over the training points
            correlated = (self._partial() @ self.factors[-1].T).reshape(self.shape)
            # the trend's terms broadcast (scalars for the fixed inputs, one array axis per grid axis): the
            # same products in the same order as on full grids, without building them (a constant trend is a scalar)
            count = len(self.axes_normalised)
            axes_broadcast = [normalised.reshape([-1 if j == k else 1 for j in range(count)])
                              for k, normalised in enumerate(self.axes_normalised)]
            full = self._predicted(axes_broadcast, correlated)
            full.setflags(write=False)
            self.__dict__["_grid"] = full  # frozen dataclass: a memo, not state
        return full

    def _blocks(self) -> np.ndarray | None:
        """The grid product's summation blocks on this machine (found on the first grid of this shape), or None."""
        return dgemm_blocks(math.prod(self.shape[:-1]), self.factors[-1], self._partial)

    def at(self, indices: tuple[np.ndarray, ...]) -> np.ndarray:
        """Predictions at the nodes ``indices`` (one integer array per axis, as ``np.unravel_index`` gives)."""
        blocks = self._blocks() if "_grid" not in self.__dict__ else None
        if blocks is None:  # no node order on this machine, or the grid is there anyway
            return self.grid()[tuple(indices)]
        if len(self.factors) == 3:  # an aero map's grid: compiled
            first, second, last = (factor[None] for factor in self.factors)
            correlated = tensor_nodes(self.weight[None], (first, second, last), indices, blocks)[0]
        else:
            transposed = [np.ascontiguousarray(factor.T) for factor in self.factors]
            rows = self.weight[:, None] * transposed[0][:, indices[0]]  # the grid's products, node by node, transposed
            for factor, index in zip(transposed[1:-1], indices[1:-1]):
                rows *= factor[:, index]
            correlated = blocked_dots(rows, transposed[-1][:, indices[-1]], blocks)
        return self._predicted([normalised[index] for normalised, index in zip(self.axes_normalised, indices)], correlated)

    def constant_trend(self) -> float | None:
        """The trend where it is one number (a constant trend), exactly as the grid adds it; else None."""
        if self.predictor.poly != "constant":
            return None
        return self.predictor._trend(list(self.fixed_normalised))

    def _predicted(self, axes_values: list[np.ndarray], correlated: np.ndarray) -> np.ndarray:
        predictor = self.predictor
        trend = predictor._trend(list(self.fixed_normalised) + axes_values)
        return predictor.y_mean + predictor.y_std * (trend + correlated)


_STACKED: BoundedCache[tuple[list[np.ndarray], tuple[np.ndarray, ...], np.ndarray, np.ndarray, np.ndarray]] = \
    BoundedCache(AXIS_FACTOR_GRIDS)


class StackedGrids:
    """Several outputs' grids of one design and shape, evaluated together at nodes (:meth:`at`).

    One compiled call for all of them where they can (three axes, constant trends, a node order
    on this machine), else each grid's :meth:`GridNodes.at`: the same values either way.
    """

    def __init__(self, grids: list[GridNodes]):
        self.grids = grids
        self.shape = grids[0].shape
        self._compiled: tuple | None = None
        if all(len(g.factors) == 3 and g.shape == self.shape and g.predictor.poly == "constant" for g in grids):
            blocks = grids[0]._blocks()
            if blocks is not None:
                key = tuple(id(factor) for grid in grids for factor in grid.factors)  # the predictors' kept axis factors
                stacked = _STACKED.get(key)
                if stacked is None:
                    # everything but the weights depends on the predictors and the grid only: once per process,
                    # the constant trends included (a constant trend does not depend on the design)
                    stacked = ([factor for grid in grids for factor in grid.factors],  # held: their ids stay theirs
                               tuple(np.stack([grid.factors[k] for grid in grids]) for k in range(3)),
                               np.array([grid.predictor.y_mean for grid in grids])[:, None],
                               np.array([grid.predictor.y_std for grid in grids])[:, None],
                               np.array([grid.constant_trend() for grid in grids], dtype=float)[:, None])
                    _STACKED.put(key, stacked)
                _, factors, y_mean, y_std, trend = stacked
                self._compiled = (np.stack([grid.weight for grid in grids]), factors, blocks, y_mean, y_std, trend)

    def at(self, indices: tuple[np.ndarray, ...]) -> np.ndarray:
        """The grids at the nodes ``indices`` (one index array per axis): one row per grid."""
        if self._compiled is None:
            return np.stack([grid.at(indices) for grid in self.grids])
        weights, factors, blocks, y_mean, y_std, trend = self._compiled
        return y_mean + y_std * (trend + tensor_nodes(weights, factors, indices, blocks))

    def at_flat(self, flat_indices: np.ndarray) -> np.ndarray:
        """:meth:`at` of flat node indices (C order over :attr:`shape`): what a lazy map's memo asks for."""
        if self._compiled is None:
            return self.at(np.unravel_index(flat_indices, self.shape))
        weights, factors, blocks, y_mean, y_std, trend = self._compiled
        return y_mean + y_std * (trend + tensor_nodes_flat(weights, factors, flat_indices, blocks))
