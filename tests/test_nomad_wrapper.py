"""The NOMAD wrapper: reproducible by seed, failures recorded, constraints honoured."""

import math

from evmdo.optimize import nomad_minimize


def rosenbrock_in_disc(x):
    f = (1 - x[0]) ** 2 + 100 * (x[1] - x[0] ** 2) ** 2
    return f, [x[0] ** 2 + x[1] ** 2 - 1.5]


def test_same_seed_same_result():
    runs = [nomad_minimize(rosenbrock_in_disc, [-1.0, 0.5], [-2, -2], [2, 2], n_constraints=1, budget=150, seed=4)
            for _ in range(2)]
    assert runs[0].x_best == runs[1].x_best and runs[0].f_best == runs[1].f_best


def test_constrained_optimum_is_feasible_and_close():
    result = nomad_minimize(rosenbrock_in_disc, [-1.0, 0.5], [-2, -2], [2, 2], n_constraints=1, budget=600, seed=1)
    assert result.feasible
    x = result.x_best
    assert x[0] ** 2 + x[1] ** 2 <= 1.5 + 1e-9
    # the constrained optimum lies on the circle near (0.907, 0.822): f* ~ 0.0088
    assert result.f_best < 0.05


def test_blackbox_exceptions_are_recorded_not_swallowed():
    def fragile(x):
        if x[0] > 0.5:
            raise ValueError("model diverged")
        return (x[0] - 1) ** 2, []

    result = nomad_minimize(fragile, [0.0], [-2], [2], budget=60, seed=0)
    assert result.failures and any("model diverged" in f for f in result.failures)
    assert result.x_best[0] <= 0.5


def test_integer_variables_stay_integer():
    result = nomad_minimize(lambda x: ((x[0] - 3.3) ** 2 + (x[1] - 0.25) ** 2, []), [0, 0], [-10, -10], [10, 10],
                            input_types=["I", "R"], budget=200, seed=0)
    assert result.x_best[0] == 3 and math.isclose(result.x_best[1], 0.25, abs_tol=0.05)


def test_batch_blackbox_evaluates_blocks():
    sizes = []

    def batch(points):
        sizes.append(len(points))
        return [((p[0] - 1) ** 2 + (p[1] + 1) ** 2, []) for p in points]

    result = nomad_minimize(None, [0, 0], [-3, -3], [3, 3], batch=batch, block_size=4, budget=80, seed=0, isolate=False)
    assert max(sizes) > 1 and result.f_best < 1e-2
