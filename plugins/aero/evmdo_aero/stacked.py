"""The surrogate's outputs predicted together: one pass of array operations for all of them.

The three Kriging models of one DOE share their normalised training inputs and their kernel;
only theta, gamma and the output scaling differ. A single prediction (the subsystem's
evaluation at its reference state) or a map's fixed-input weights were three passes of some
fifty numpy operations on 600-element rows, dominated by each operation's call overhead.
:class:`StackedKriging` runs every elementwise step once over a leading output axis instead.
The numbers are the per-output code's bit for bit: every element sees the same operations in
the same order (the elementwise ufuncs round each element alone), and the sums over training
points stay one matrix product per output and row block, as before. The tests hold the two equal.

With numba the elementwise steps before and after each exponential are compiled loops (the same
operations per element, in the same order, without fast-math); the exponentials stay numpy's, so
that they round as before.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .kriging import PREDICTION_BLOCK_ROWS, SQRT5, KrigingPredictor, correlation_factor, matern52_of_scaled

try:
    import numba
except ImportError:  # the same numbers from numpy's array operations
    numba = None  # type: ignore[assignment]

FIVE_THIRDS = 5.0 / 3.0
MINUS_SQRT5 = -SQRT5

if numba is not None:
    @numba.njit(cache=True)
    def _matern52_parts(points, train_scaled, exponent, product):  # pragma: no cover - compiled
        """Per output, point and training point: -sqrt5 sum_k s_k and prod_k (1 + s_k (sqrt5 + 5/3 s_k)), s_k = |p_k - t_k|."""
        for output in range(points.shape[0]):
            for i in range(points.shape[1]):
                total, polynomials = exponent[output, i], product[output, i]
                total[:] = 0.0
                polynomials[:] = 1.0
                for k in range(points.shape[2]):  # input by input, as matern52_correlation's array passes
                    value, train = points[output, i, k], train_scaled[output, k]
                    for j in range(train.size):
                        scaled = abs(value - train[j])
                        total[j] += scaled
                        polynomials[j] *= (scaled * FIVE_THIRDS + SQRT5) * scaled + 1.0
                for j in range(total.size):
                    total[j] *= MINUS_SQRT5

    @numba.njit(cache=True)
    def _matern52_factor_parts(difference, theta, exponent, polynomial):  # pragma: no cover - compiled
        """correlation_factor's matern52 polynomial and exponent per output, input and training point."""
        for output in range(theta.shape[0]):
            for k in range(theta.shape[1]):
                for j in range(difference.shape[1]):
                    scaled = theta[output, k] * abs(difference[k, j])
                    polynomial[output, k, j] = 1.0 + SQRT5 * scaled + FIVE_THIRDS * (scaled * scaled)
                    exponent[output, k, j] = MINUS_SQRT5 * scaled

    @numba.njit(cache=True)
    def _weighted(gamma, polynomial, exponential):  # pragma: no cover - compiled
        """gamma times every fixed input's factor (polynomial x exponential), multiplied in input order."""
        weights = gamma.copy()
        for output in range(gamma.shape[0]):
            for k in range(polynomial.shape[1]):
                for j in range(gamma.shape[1]):
                    weights[output, j] *= polynomial[output, k, j] * exponential[output, k, j]
        return weights


@dataclass(frozen=True)
class StackedKriging:
    """Kriging predictors on the same normalised training inputs and kernel, evaluated together.

    :ivar theta: per output, the kernel's theta (outputs x inputs).
    :ivar train_scaled: per output and input, theta times the normalised training inputs
        (outputs x inputs x training points): what every matern52 prediction multiplies out first.
    :ivar gamma: per output, the weights of the training points (outputs x training points).
    """

    predictors: tuple[KrigingPredictor, ...]
    theta: np.ndarray
    train_scaled: np.ndarray
    gamma: np.ndarray
    compiled: bool = numba is not None  # the compiled elementwise loops (False: numpy's array operations)

    @classmethod
    def of(cls, predictors: Sequence[KrigingPredictor]) -> StackedKriging | None:
        """The predictors stacked, or None when they do not share their training inputs and kernel."""
        first = predictors[0]
        if not all(p.corr == first.corr and p.x_train_normalised.shape == first.x_train_normalised.shape
                   and np.array_equal(p.x_offset, first.x_offset) and np.array_equal(p.x_scale, first.x_scale)
                   and np.array_equal(p.x_train_normalised, first.x_train_normalised) for p in predictors):
            return None
        theta = np.stack([p.theta for p in predictors])
        # each predictor's ``train * theta``, as its matern52_correlation computes it, stored input by input
        train_scaled = np.stack([np.ascontiguousarray((p.x_train_normalised * p.theta).T) for p in predictors])
        return cls(tuple(predictors), theta, train_scaled, np.stack([p.gamma for p in predictors]))

    @property
    def first(self) -> KrigingPredictor:
        return self.predictors[0]

    def normalise(self, values: np.ndarray, count: int | None = None) -> np.ndarray:
        """Inputs (the first ``count`` of them, all when None) normalised as every predictor normalises them."""
        count = self.first.x_offset.size if count is None else count
        return (values - self.first.x_offset[:count]) / self.first.x_scale[:count]

    def predict(self, points: np.ndarray) -> list[np.ndarray] | None:
        """Every output at ``points`` (n x d), each equal to its :meth:`KrigingPredictor.predict`; None unless matern52."""
        if self.first.corr != "matern52":
            return None
        normalised = self.normalise(np.atleast_2d(points))
        correlated = [np.empty(len(normalised)) for _ in self.predictors]
        for start in range(0, len(normalised), PREDICTION_BLOCK_ROWS):
            block = self._matern52(normalised[start:start + PREDICTION_BLOCK_ROWS])
            for output, gamma in enumerate(self.gamma):  # one product per output and block, as each predictor's
                correlated[output][start:start + len(block[output])] = block[output] @ gamma
        columns = list(normalised.T)
        return [p.y_mean + p.y_std * (p._trend(columns) + c) for p, c in zip(self.predictors, correlated)]

    def _matern52(self, normalised: np.ndarray) -> np.ndarray:
        """:func:`evmdo_aero.kriging.matern52_correlation` of ``normalised`` for every output: outputs x n x nt."""
        points = normalised[None] * self.theta[:, None, :]  # each output's ``points * theta``
        shape = (len(self.predictors), len(normalised), self.train_scaled.shape[2])
        if self.compiled:
            exponent, product = np.empty(shape), np.empty(shape)
            _matern52_parts(np.ascontiguousarray(points), self.train_scaled, exponent, product)
            return product * np.exp(exponent, out=exponent)
        return matern52_of_scaled(points, self.train_scaled)

    def fixed_weights(self, fixed: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The normalised ``fixed`` first inputs and, per output, :meth:`KrigingPredictor.fixed_weight`'s weight."""
        count = len(fixed)
        fixed_normalised = self.normalise(np.asarray(fixed, float), count)
        difference = fixed_normalised[:, None] - self.first.x_train_normalised[:, :count].T
        if self.compiled and self.first.corr == "matern52":
            theta = np.ascontiguousarray(self.theta[:, :count])
            shape = (len(self.predictors), count, difference.shape[1])
            exponent, polynomial = np.empty(shape), np.empty(shape)
            _matern52_factor_parts(np.ascontiguousarray(difference), theta, exponent, polynomial)
            return fixed_normalised, _weighted(self.gamma, polynomial, np.exp(exponent, out=exponent))
        factors = correlation_factor(difference[None], self.theta[:, :count, None], self.first.corr)
        weights = self.gamma.copy()
        for k in range(count):  # multiplied in input order, as each predictor's
            weights *= factors[:, k]
        return fixed_normalised, weights
