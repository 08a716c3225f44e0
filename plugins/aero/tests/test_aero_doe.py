"""The DOE CSV: documented columns, the shipped stand-in, and clear errors on malformed files."""

from pathlib import Path

import numpy as np
import pytest

from evmdo.errors import InputError
from evmdo_aero.doe import COLUMNS, INPUTS, STANDIN_RANGES, generate_standin_doe, latin_hypercube, read_doe, write_doe
from evmdo_aero.training import PACKAGED_CSV


def test_shipped_doe_is_the_labelled_stand_in_with_600_samples():
    text = PACKAGED_CSV.read_text()
    assert text.startswith("# STAND-IN")
    inputs, outputs = read_doe(PACKAGED_CSV)
    assert inputs.shape == (600, 6) and outputs.shape == (600, 3)


def test_shipped_doe_is_what_the_stand_in_generates():
    inputs, outputs = read_doe(PACKAGED_CSV)
    regenerated_inputs, regenerated_outputs = generate_standin_doe()
    assert inputs == pytest.approx(regenerated_inputs, abs=1e-6)
    assert outputs == pytest.approx(regenerated_outputs, abs=1e-7)


def test_latin_hypercube_puts_one_sample_in_every_stratum():
    points = latin_hypercube(50, STANDIN_RANGES, seed=3)
    for k, (lower, upper) in enumerate(STANDIN_RANGES.values()):
        strata = np.floor((points[:, k] - lower) / (upper - lower) * 50).astype(int)
        assert sorted(strata) == list(range(50))


def _write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "runs.csv"
    path.write_text(text)
    return path


def _valid_rows(n=12):
    inputs, outputs = generate_standin_doe(n_samples=n, seed=1)
    return inputs, outputs


def test_round_trip(tmp_path):
    inputs, outputs = _valid_rows()
    path = tmp_path / "runs.csv"
    write_doe(path, inputs, outputs, comments=["my CFD"])
    read_inputs, read_outputs = read_doe(path)
    assert read_inputs == pytest.approx(inputs, abs=1e-6) and read_outputs == pytest.approx(outputs, abs=1e-7)


def test_columns_may_come_in_any_order(tmp_path):
    inputs, outputs = _valid_rows()
    order = list(reversed(COLUMNS))
    rows = [",".join(order)] + [",".join(str(dict(zip(COLUMNS, [*x, *y]))[c]) for c in order) for x, y in zip(inputs, outputs)]
    read_inputs, _ = read_doe(_write(tmp_path, "\n".join(rows) + "\n"))
    assert read_inputs == pytest.approx(inputs)


def test_bad_cell_names_file_line_and_column(tmp_path):
    inputs, outputs = _valid_rows()
    path = tmp_path / "runs.csv"
    write_doe(path, inputs, outputs)
    lines = path.read_text().splitlines()
    cells = lines[3].split(",")
    cells[COLUMNS.index("drag_area_m2")] = "abc"
    lines[3] = ",".join(cells)
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(InputError, match=r"runs\.csv: line 4, column 'drag_area_m2': 'abc'"):
        read_doe(path)


def test_missing_column_and_short_row_are_named(tmp_path):
    header = ",".join(c for c in COLUMNS if c != "speed_mps")
    with pytest.raises(InputError, match="speed_mps"):
        read_doe(_write(tmp_path, header + "\n"))
    inputs, outputs = _valid_rows()
    path = tmp_path / "short.csv"
    write_doe(path, inputs, outputs)
    path.write_text(path.read_text() + "1,2,3\n")
    with pytest.raises(InputError, match=r"line 14: 3 values"):
        read_doe(path)


def test_missing_file_and_nan_are_errors(tmp_path):
    with pytest.raises(InputError, match="nope.csv"):
        read_doe(tmp_path / "nope.csv")
    inputs, outputs = _valid_rows()
    inputs[0, INPUTS.index("speed_mps")] = np.nan
    path = tmp_path / "nan.csv"
    write_doe(path, inputs, outputs)
    with pytest.raises(InputError, match="column 'speed_mps'"):
        read_doe(path)
