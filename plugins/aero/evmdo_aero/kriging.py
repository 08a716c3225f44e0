"""Ordinary/universal Kriging with a squared-exponential kernel, as smt's ``KRG`` computes it.

:func:`condition_kriging` repeats smt's algebra at fixed hyperparameters (standardisation,
Cholesky, QR least squares for the trend); :class:`KrigingPredictor` is smt's predictor
``y = mean + std * (f(x) beta + r(x) gamma)``, vectorised over many points and tensor grids.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def _trend_matrix(normalised: np.ndarray, poly: str) -> np.ndarray:
    ones = np.ones((len(normalised), 1))
    return ones if poly == "constant" else np.hstack([ones, normalised])


def condition_kriging(inputs: np.ndarray, values: np.ndarray, theta, poly: str, nugget: float) -> "KrigingPredictor":
    """smt's ordinary/universal Kriging conditioned on (inputs, values) at fixed ``theta``, in numpy."""
    from scipy import linalg

    x_offset, x_scale = inputs.mean(axis=0), inputs.std(axis=0, ddof=1)
    x_scale[np.abs(x_scale) < 100.0 * np.finfo(float).eps] = 1.0
    y_mean, y_std = float(values.mean()), float(values.std(ddof=1)) or 1.0
    normalised, y_normalised = (inputs - x_offset) / x_scale, (values - y_mean) / y_std
    theta = np.asarray(theta, float)
    distance = np.zeros((len(normalised), len(normalised)))
    for k, column in enumerate(normalised.T):  # one input at a time: no nt x nt x d temporary
        distance += theta[k] * (column[:, None] - column[None, :]) ** 2
    correlation = np.exp(-distance)
    np.fill_diagonal(correlation, 1.0 + nugget)
    cholesky = linalg.cholesky(correlation, lower=True)
    trend = linalg.solve_triangular(cholesky, _trend_matrix(normalised, poly), lower=True)
    y_whitened = linalg.solve_triangular(cholesky, y_normalised, lower=True)
    q, r = linalg.qr(trend, mode="economic")
    beta = linalg.solve_triangular(r, q.T @ y_whitened)
    gamma = linalg.solve_triangular(cholesky.T, y_whitened - trend @ beta)
    return KrigingPredictor(x_offset, x_scale, normalised, y_mean, y_std, theta, beta, gamma)


@dataclass(frozen=True)
class KrigingPredictor:
    """The arrays of one trained smt KRG (squared-exponential kernel, constant or linear trend)."""

    x_offset: np.ndarray
    x_scale: np.ndarray
    x_train_normalised: np.ndarray
    y_mean: float
    y_std: float
    theta: np.ndarray
    beta: np.ndarray
    gamma: np.ndarray

    @classmethod
    def from_smt(cls, model) -> "KrigingPredictor":
        if model.options["corr"] != "squar_exp" or model.options["poly"] not in ("constant", "linear"):
            raise ValueError("KrigingPredictor supports squar_exp kernels with a constant or linear trend")
        return cls(np.asarray(model.X_offset, float), np.asarray(model.X_scale, float), np.asarray(model.X_norma, float),
                   float(np.ravel(model.y_mean)[0]), float(np.ravel(model.y_std)[0]), np.asarray(model.optimal_theta, float),
                   np.ravel(model.optimal_par["beta"]), np.ravel(model.optimal_par["gamma"]))

    def _trend(self, normalised: list[np.ndarray]):
        trend = self.beta[0]
        for k, x in enumerate(normalised if len(self.beta) > 1 else []):
            trend = trend + self.beta[1 + k] * x
        return trend

    def predict(self, points: np.ndarray) -> np.ndarray:
        """Predictions at ``points`` (n x d)."""
        normalised = (np.atleast_2d(points) - self.x_offset) / self.x_scale
        # sum_k theta_k (a_k - b_k)^2 expanded into matrix products: no n x nt x d temporary
        weighted = (normalised**2) @ self.theta
        distance = weighted[:, None] + ((self.x_train_normalised**2) @ self.theta)[None, :] \
            - 2.0 * (normalised * self.theta) @ self.x_train_normalised.T
        correlation = np.exp(-np.maximum(distance, 0.0))
        trend = self._trend(list(normalised.T))
        return self.y_mean + self.y_std * (trend + correlation @ self.gamma)

    def predict_grid(self, fixed: np.ndarray, axes: list[np.ndarray]) -> np.ndarray:
        """Predictions on the tensor grid of ``axes`` (the last inputs) at ``fixed`` first inputs.

        The kernel is a product over inputs, so the correlation with each training point is
        the product of one factor per fixed input and one vector per axis: the grid costs one
        contraction instead of a distance matrix over every grid point.
        """
        n_fixed = len(fixed)
        fixed_normalised = (np.asarray(fixed, float) - self.x_offset[:n_fixed]) / self.x_scale[:n_fixed]
        weight = self.gamma * np.exp(-((fixed_normalised - self.x_train_normalised[:, :n_fixed]) ** 2) @ self.theta[:n_fixed])
        factors, axes_normalised = [], []
        for j, axis in enumerate(axes, start=n_fixed):
            normalised = (np.asarray(axis, float) - self.x_offset[j]) / self.x_scale[j]
            axes_normalised.append(normalised)
            factors.append(np.exp(-self.theta[j] * (normalised[:, None] - self.x_train_normalised[None, :, j]) ** 2))
        # broadcast all axes but the last, then one matrix product over the training points
        partial = weight
        for factor in factors[:-1]:
            partial = partial[..., None, :] * factor
        shape = tuple(len(axis) for axis in axes)
        correlated = (partial.reshape(-1, len(weight)) @ factors[-1].T).reshape(shape)
        grids = np.meshgrid(*axes_normalised, indexing="ij")
        trend = self._trend([np.full(grids[0].shape, v) for v in fixed_normalised] + list(grids))
        return self.y_mean + self.y_std * (trend + correlated)
