"""The warm-up kept on disk: a later process reads the numbers it would compute, and anything they depend on names another file."""

from __future__ import annotations

import json
import os
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from evmdo_geartrain import warm_cache, warmup
from evmdo_geartrain.candidates import table_from_tooth_sets
from evmdo_geartrain.exact import FaceWidthMemo
from evmdo_geartrain.model import durability_context
from evmdo_geartrain.options import GearTrainOptions
from evmdo_geartrain.subsystem import WARM_AFTER_CALLS, GeartrainSubsystem, _table

SLACK = 0.5


@pytest.fixture
def folder(tmp_path, monkeypatch) -> Path:
    monkeypatch.setenv("EVMDO_CACHE_DIR", str(tmp_path / "cache"))
    return tmp_path / "cache" / "geartrain"


def small_table(options: GearTrainOptions, every: int = 9):
    """Every ``every``-th tooth set of the options' table: a warm-up of a few tenths of a second."""
    table = _table(options)
    return table_from_tooth_sets(table.tooth_sets[:, ::every], table.planets, table.face_width_tolerance_in)


def warm(table, options: GearTrainOptions, slack: float = SLACK):
    """A new subsystem and memo through the warm-up: the memo and the evaluations it seeded."""
    subsystem, memo = GeartrainSubsystem(), FaceWidthMemo.for_table(table)
    problem = SimpleNamespace(options=options)
    for _ in range(WARM_AFTER_CALLS):
        subsystem._warm(problem, table, memo, durability_context(options), slack)  # type: ignore[arg-type]
    return memo, dict(subsystem._evaluation_cache()._entries)


def assert_same_memo(memo: FaceWidthMemo, expected: FaceWidthMemo) -> None:
    for name in ("fw1_in", "fw2_in", "mass_kg", "sorted_mass_kg"):
        np.testing.assert_array_equal(getattr(memo, name), getattr(expected, name), err_msg=name)  # NaN == NaN here


def test_a_warm_up_read_from_disk_is_the_one_computed(folder, monkeypatch):
    options = GearTrainOptions.thesis()
    table = small_table(options)
    computed, seeded = warm(table, options)
    assert len(list(folder.glob("*.npz"))) == 1 and len(seeded) > 10
    monkeypatch.setattr(warmup, "fill_face_widths", lambda *args: pytest.fail("a hit analyses nothing"))
    read, reseeded = warm(table, options)
    assert_same_memo(read, computed)
    assert reseeded == seeded  # the same designs, outputs and constraints, value for value
    fresh = GeartrainSubsystem()
    for (design, parsed), evaluation in list(reseeded.items())[::5]:
        assert fresh.evaluate(dict(design), options=parsed) == evaluation  # one design at a time gives them too


def test_rows_known_before_the_warm_up_are_kept_and_the_rest_filled_in(folder):
    options = GearTrainOptions.thesis()
    table = small_table(options)
    computed, _ = warm(table, options)
    memo = FaceWidthMemo.for_table(table)
    known = np.flatnonzero(~np.isnan(computed.mass_kg))[::7]
    memo.write(known, computed.fw1_in[known], computed.fw2_in[known], computed.mass_kg[known])
    record = warm_cache.load(warm_cache.warm_key(table, durability_context(options), options, SLACK), len(table))
    assert record is not None
    record.fill(memo)
    assert_same_memo(memo, computed)


@pytest.mark.parametrize("change", ["option", "slack", "spectrum", "table", "model"])
def test_a_changed_option_table_or_model_misses_the_cache(folder, monkeypatch, tmp_path, change):
    options = GearTrainOptions.thesis()
    table, context = small_table(options), durability_context(options)
    key = warm_cache.warm_key(table, context, options, SLACK)
    warm(table, options)
    assert warm_cache.load(key, len(table)) is not None
    slack = SLACK
    if change == "option":
        options = GearTrainOptions.thesis(overload_factor=1.25)
        context = durability_context(options)
    elif change == "slack":
        slack = 0.4
    elif change == "spectrum":  # the same file's content changed: the bins, not the path, are the key
        spectrum = json.loads((warm_cache.PACKAGE / "data" / "autocross_x440_spectrum.json").read_text())
        spectrum["time_s"] = [[1.01 * t for t in row] for row in spectrum["time_s"]]
        path = tmp_path / "spectrum.json"
        path.write_text(json.dumps(spectrum))
        options = GearTrainOptions.thesis(spectrum_path=str(path))
        context = durability_context(options)
    elif change == "table":
        table = small_table(options, every=11)
    else:
        copy = tmp_path / "package"
        copy.mkdir()
        for path in warm_cache.PACKAGE.glob("*.py"):
            (copy / path.name).write_bytes(path.read_bytes())
        (copy / "data").symlink_to(warm_cache.PACKAGE / "data")
        (copy / "durability.py").write_text((copy / "durability.py").read_text() + "\n# a changed line of the model\n")
        monkeypatch.setattr(warm_cache, "PACKAGE", copy)
        warm_cache.model_digest.cache_clear()
    try:
        changed = warm_cache.warm_key(table, context, options, slack)
        assert changed != key
        assert warm_cache.load(changed, len(table)) is None
    finally:
        warm_cache.model_digest.cache_clear()


def test_an_unwritable_folder_or_an_unreadable_file_is_skipped(tmp_path, monkeypatch):
    options = GearTrainOptions.thesis()
    table = small_table(options)
    blocker = tmp_path / "a_file"
    blocker.write_text("not a folder")
    monkeypatch.setenv("EVMDO_CACHE_DIR", str(blocker / "cache"))  # cannot be created, even by root
    computed, seeded = warm(table, options)
    assert np.count_nonzero(~np.isnan(computed.mass_kg)) > 0 and seeded  # warmed up all the same
    folder = tmp_path / "cache"
    monkeypatch.setenv("EVMDO_CACHE_DIR", str(folder))
    key = warm_cache.warm_key(table, durability_context(options), options, SLACK)
    target = folder / "geartrain" / f"{key}.npz"
    target.parent.mkdir(parents=True)
    for content in (b"", b"PK\x03\x04 truncated", b"garbage" * 100):
        target.write_bytes(content)
        assert warm_cache.load(key, len(table)) is None
    np.savez(target, rows=np.array([len(table) + 5]), fw1_in=np.ones(1), fw2_in=np.ones(1), mass_kg=np.ones(1),
             optima=np.zeros(0, dtype=np.int64))  # rows outside the table: not a record of it
    assert warm_cache.load(key, len(table)) is None
    again, reseeded = warm(table, options)  # computed again, and the bad file replaced
    assert_same_memo(again, computed) and reseeded == seeded
    assert warm_cache.load(key, len(table)) is not None
    assert [path.name for path in target.parent.iterdir()] == [target.name]  # no temporary file left


def test_the_folder_setting(monkeypatch, tmp_path):
    monkeypatch.setenv("EVMDO_CACHE_DIR", str(tmp_path))
    assert warm_cache.cache_folder() == tmp_path / "geartrain"
    monkeypatch.setenv("EVMDO_CACHE_DIR", "")
    assert warm_cache.cache_folder() is None
    assert not warm_cache.store("key", warm_cache.WarmRecord(*(np.zeros(0),) * 5, {}, {}))
    monkeypatch.delenv("EVMDO_CACHE_DIR")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert warm_cache.cache_folder() == tmp_path / "xdg" / "evmdo" / "geartrain"


def test_only_the_most_recent_warm_ups_are_kept(folder, monkeypatch):
    monkeypatch.setattr(warm_cache, "KEPT_FILES", 3)
    record = warm_cache.WarmRecord(np.arange(2), np.ones(2), np.ones(2), np.ones(2), np.arange(1), {"mass_kg": np.ones(1)}, {})
    for k in range(5):
        assert warm_cache.store(f"key{k}", record)
        os.utime(folder / f"key{k}.npz", (1e9 + k, 1e9 + k))
    assert sorted(path.name for path in folder.glob("*.npz")) == ["key2.npz", "key3.npz", "key4.npz"]
    loaded = warm_cache.load("key4", 10)
    assert loaded is not None and loaded.outputs["mass_kg"].tolist() == [1.0]
