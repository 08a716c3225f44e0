"""The window search on the ratio order's slices (issue 13) gives the branch and bound's result on the window's rows."""

import dataclasses

import numpy as np

from evmdo_geartrain.exact import FaceWidthMemo, branch_and_bound, window_search
from evmdo_geartrain.model import durability_context
from evmdo_geartrain.options import GearTrainOptions
from evmdo_geartrain.subsystem import _table


def test_window_search_equals_the_branch_and_bound_of_the_window_rows():
    options = GearTrainOptions.thesis()
    table, context = _table(options), durability_context(options)
    sliced, gathered = FaceWidthMemo.for_table(table), FaceWidthMemo.empty(len(table))
    rng = np.random.default_rng(41)
    cases = [(float(t), float(s)) for t, s in zip(rng.uniform(4.0, 21.0, 120), np.exp(rng.uniform(np.log(0.002), np.log(1.0), 120)))]
    cases += [(1.5, 0.05), (50.0, 0.5), (13.947, 0.5), (13.947, 0.5)]  # nothing in the window; a repeated window
    for target, slack in cases:
        expected = branch_and_bound(table, gathered, table.window_rows(target, slack), context)
        assert dataclasses.asdict(window_search(table, sliced, target, slack, context)) == dataclasses.asdict(expected)
        # the sorted masses are the row masses in ratio order, unknown rows (NaN) included
        assert np.array_equal(sliced.sorted_mass_kg, sliced.mass_kg[table.ratio_order], equal_nan=True)
    assert np.array_equal(sliced.mass_kg, gathered.mass_kg, equal_nan=True)


def test_a_memo_without_the_ratio_order_still_searches_windows():
    options = GearTrainOptions.thesis()
    table, context = _table(options), durability_context(options)
    plain, sliced = FaceWidthMemo.empty(len(table)), FaceWidthMemo.for_table(table)
    for target in (6.0, 9.5, 17.25):
        assert window_search(table, plain, target, 0.2, context) == window_search(table, sliced, target, 0.2, context)


def test_the_window_span_holds_the_window_rows():
    table = _table(GearTrainOptions.thesis())
    for target, slack in ((7.0, 0.3), (12.0, 1e-3), (30.0, 0.5)):
        start, stop, inside = table.window_span(target, slack)
        rows = table.window_rows(target, slack)
        assert np.array_equal(table.ratio_order[start:stop][inside], rows)
        assert np.all(np.abs(table.gear_ratio[rows] - target) <= slack)
        assert np.array_equal(table.sorted_lightest_mass_kg[start:stop], table.lightest_mass_kg[table.ratio_order[start:stop]])


def test_a_rows_design_is_the_tables_columns_of_that_row():
    table = _table(GearTrainOptions.thesis())
    rows = np.arange(len(table))
    columns = table.rows(rows)
    for row in np.random.default_rng(5).choice(rows, 200, replace=False).tolist() + [0, len(table) - 1]:
        design = table.row_design(row)
        assert design == {name: values[row].item() for name, values in columns.items()}
        assert all(type(value) is (bool if name == "ring_output" else int) for name, value in design.items())
