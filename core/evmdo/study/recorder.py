"""SQLite recorder: every system evaluation is written (and committed) as it happens.

A killed run loses nothing that finished; ``--resume`` replays the recorded points to NOMAD
without evaluating them again, so the same seed walks the same path and then goes on. A point
is marked in flight while it is evaluated: one that was in flight when two runs in a row died
is recorded as failed on the next resume instead of being tried a third time. Readers (the
report) open the database read-only, so a run on a read-only disk can still be reported. An
older run is migrated to the current schema on open (:mod:`evmdo.runs.schema`): in place when
opened for writing, in memory when read.
"""

from __future__ import annotations

import json
import sqlite3
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from ..atc import SystemEvaluation
from ..errors import InputError, RunError
from ..runs.schema import migrate, migrated_copy
from .encoded import EncodedEvaluation, encode

SCHEMA = """
CREATE TABLE IF NOT EXISTS evaluations (
    id INTEGER PRIMARY KEY AUTOINCREMENT,
    point TEXT UNIQUE NOT NULL,
    x TEXT NOT NULL,
    targets TEXT NOT NULL,
    responses TEXT NOT NULL,
    events TEXT,
    objective REAL,
    constraints TEXT NOT NULL,
    feasible INTEGER NOT NULL,
    score REAL,
    wall_s REAL NOT NULL,
    error TEXT,
    created REAL NOT NULL,
    objectives TEXT
);
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS inflight (point TEXT PRIMARY KEY, runs INTEGER NOT NULL);
"""
TABLES = ("evaluations", "meta")
POISON_RUNS = 2  # runs that died with a point in flight before it is given up


def point_key(point: list[float]) -> str:
    return json.dumps([float(v) for v in point])


INSERT_ROW = ("INSERT OR IGNORE INTO evaluations (point, x, targets, responses, events, objective, constraints, feasible,"
              " score, wall_s, error, created, objectives) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")


def _row(key: str, evaluation: EncodedEvaluation, constraint_names: list[str], created: float) -> tuple:
    failed = bool(evaluation.error)
    return (key, evaluation.x_json, evaluation.targets_json, evaluation.responses_json, evaluation.events_json,
            None if failed else evaluation.objective,
            json.dumps([evaluation.constraints.get(n, 0.0) for n in constraint_names]),
            int(evaluation.feasible), None if failed else -evaluation.objective,
            evaluation.wall_time_s, evaluation.error, created,
            json.dumps(evaluation.objectives) if evaluation.objectives is not None and not failed else None)


def _unreadable(path: Path, error: Exception | str) -> RunError:
    return RunError(f"{path}: not a readable evmdo run database ({error}); move it away or choose another --run-dir")


class Recorder:
    """One run's evaluations and metadata in ``run.sqlite``."""

    FILE = "run.sqlite"

    def __init__(self, run_dir: Path, *, read_only: bool = False):
        run_dir = Path(run_dir)
        self.path = run_dir / self.FILE
        self.read_only = read_only
        try:
            self._db = self._open_read_only() if read_only else self._open_for_writing(run_dir)
            names = {row[0] for row in self._db.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
        except sqlite3.DatabaseError as error:
            raise _unreadable(self.path, error) from None
        missing = [t for t in TABLES if t not in names]
        if missing:
            self._db.close()
            raise _unreadable(self.path, f"no table {missing[0]}")

    def _open_for_writing(self, run_dir: Path) -> sqlite3.Connection:
        try:
            run_dir.mkdir(parents=True, exist_ok=True)
        except FileExistsError:
            raise InputError("exists and is not a directory; choose another --run-dir", source=str(run_dir)) from None
        except OSError as error:
            raise InputError(f"cannot create the run directory ({error.strerror})", source=str(run_dir)) from None
        try:
            db = sqlite3.connect(self.path, isolation_level=None)  # autocommit: each row is durable at once
            db.execute("PRAGMA journal_mode=WAL")
            db.execute("PRAGMA synchronous=NORMAL")
            db.executescript(SCHEMA)
            columns = {row[1] for row in db.execute("PRAGMA table_info(evaluations)")}
            if "objectives" not in columns:  # a run recorded before Pareto studies existed
                db.execute("ALTER TABLE evaluations ADD COLUMN objectives TEXT")
            migrate(db)
        except sqlite3.OperationalError as error:
            if self.path.is_file() and "not a database" not in str(error):
                raise RunError(f"{self.path}: cannot write the run database ({error})") from None
            raise InputError(f"cannot record a run here ({error})", source=str(run_dir)) from None
        return db

    def _open_read_only(self) -> sqlite3.Connection:
        if not self.path.is_file():
            raise InputError("no recorded run here (expected run.sqlite)", source=str(self.path.parent))
        uri = self.path.resolve().as_uri()
        try:
            db = sqlite3.connect(f"{uri}?mode=ro", uri=True)
            db.execute("SELECT COUNT(*) FROM sqlite_master").fetchone()
            return migrated_copy(db)
        except sqlite3.OperationalError:
            # A read-only directory: SQLite cannot create the write-ahead log's index there. With
            # no log left over (a run that closed), the file alone is the whole database.
            wal = self.path.with_name(self.FILE + "-wal")
            if wal.is_file() and wal.stat().st_size > 0:
                raise RunError(f"{self.path}: the run did not close and its directory is read-only; "
                               "copy the run directory somewhere writable to read it") from None
            return migrated_copy(sqlite3.connect(f"{uri}?immutable=1", uri=True))

    @classmethod
    def exists(cls, run_dir: Path) -> bool:
        return (Path(run_dir) / cls.FILE).is_file()

    def close(self) -> None:
        if not self.read_only:  # a closed run is one self-contained file, readable from a read-only disk
            try:
                self._db.execute("PRAGMA journal_mode=DELETE")
            except sqlite3.Error:
                pass
        self._db.close()

    def _write(self, sql: str, rows: list[tuple] | tuple = (), many: bool = False) -> None:
        try:
            (self._db.executemany if many else self._db.execute)(sql, rows)
        except sqlite3.Error as error:  # a full disk, a vanished directory: stop, keep what is recorded
            raise RunError(f"{self.path}: cannot record ({error}); what finished before is kept: "
                           "resume with --resume once the disk is fixed") from None

    def set_meta(self, key: str, value: Any) -> None:
        self._write("INSERT OR REPLACE INTO meta VALUES (?, ?)", (key, json.dumps(value, default=str)))

    def meta(self, key: str, default: Any = None) -> Any:
        row = self._db.execute("SELECT value FROM meta WHERE key = ?", (key,)).fetchone()
        if row is None:
            return default
        try:
            return json.loads(row[0])
        except ValueError as error:
            raise _unreadable(self.path, f"meta '{key}': {error}") from None

    def record(self, point: list[float], evaluation: SystemEvaluation | EncodedEvaluation,
               constraint_names: list[str]) -> None:
        self.record_many([(point, evaluation)], constraint_names)

    def record_many(self, finished: list[tuple[list[float], SystemEvaluation | EncodedEvaluation]],
                    constraint_names: list[str], keys: list[str] | None = None, start: Sequence[list[float]] = ()) -> None:
        """Write ``finished`` (point, evaluation) rows, in order, and take them off the in-flight list: in one
        transaction (one commit for a block, not two per row), so a failed write records none of them. Points in
        ``start`` are marked in flight in the same transaction (:meth:`start`: the next block's, whose evaluations
        in this process must not begin before the finished ones are durable)."""
        keys = keys or [point_key(point) for point, _ in finished]
        created = time.time()
        rows = [_row(key, encode(evaluation, keep=False), constraint_names, created)
                for key, (_, evaluation) in zip(keys, finished)]
        try:
            self._db.execute("BEGIN")
            try:
                self._db.executemany(INSERT_ROW, rows)
                self._db.executemany("DELETE FROM inflight WHERE point = ?", [(key,) for key in keys])
                if start:
                    self._mark(start)
                self._db.execute("COMMIT")
            except BaseException:
                if self._db.in_transaction:  # (SQLite may have rolled back already, e.g. on a full disk)
                    self._db.execute("ROLLBACK")
                raise
        except sqlite3.Error as error:  # a full disk, a vanished directory: stop, keep what is recorded
            raise RunError(f"{self.path}: cannot record ({error}); what finished before is kept: "
                           "resume with --resume once the disk is fixed") from None

    def clear_inflight(self) -> None:
        """Forget what was in flight (the run stops of its own accord: nothing running killed it)."""
        self._write("DELETE FROM inflight")

    def start(self, points: list[list[float]]) -> list[int]:
        """Mark ``points`` in flight; returns, per point, how many runs had it in flight before."""
        try:
            return self._mark(points)
        except sqlite3.Error as error:  # a full disk, a vanished directory: stop, keep what is recorded
            raise RunError(f"{self.path}: cannot record ({error}); what finished before is kept: "
                           "resume with --resume once the disk is fixed") from None

    def _mark(self, points: Sequence[list[float]]) -> list[int]:
        keys = [point_key(p) for p in points]
        previous = dict(self._db.execute(f"SELECT point, runs FROM inflight WHERE point IN ({','.join('?' * len(keys))})",
                                         keys).fetchall()) if keys else {}
        self._db.executemany("INSERT OR REPLACE INTO inflight VALUES (?, ?)", [(k, previous.get(k, 0) + 1) for k in keys])
        return [previous.get(k, 0) for k in keys]

    def inflight(self) -> dict[str, int]:
        """point key -> how many runs had the point in flight when they died (or stopped)."""
        return dict(self._db.execute("SELECT point, runs FROM inflight").fetchall())

    def recorded(self) -> dict[str, tuple[float | list[float] | None, list[float], str | None]]:
        """point key -> (objective, or the objectives of a Pareto study; constraints; error) of every
        recorded evaluation."""
        rows = self._db.execute("SELECT point, objective, constraints, error, objectives FROM evaluations")
        return {point: (json.loads(objectives) if objectives is not None else objective, json.loads(constraints), error)
                for point, objective, constraints, error, objectives in rows}

    def rows(self, where: str = "") -> list[dict[str, Any]]:
        cursor = self._db.execute(f"SELECT * FROM evaluations {where} ORDER BY id")
        names = [c[0] for c in cursor.description]
        out = []
        for row in cursor:
            item = dict(zip(names, row))
            for key in ("x", "targets", "responses", "events", "constraints", "objectives"):
                if item.get(key) is not None:
                    item[key] = json.loads(item[key])
            out.append(item)
        return out

    def scores(self) -> list[dict[str, Any]]:
        """``score`` and ``feasible`` of every recorded evaluation, in order: what a convergence plot reads,
        without parsing each row's JSON columns (most of :meth:`rows`' time on a long run)."""
        cursor = self._db.execute("SELECT score, feasible FROM evaluations ORDER BY id")
        return [{"score": score, "feasible": feasible} for score, feasible in cursor]

    def failures(self) -> list[dict[str, Any]]:
        """Every failed evaluation: its id, its variables and why it failed."""
        return [{"id": r["id"], "x": r["x"], "error": r["error"]} for r in self.rows("WHERE error IS NOT NULL")]

    def best(self) -> dict[str, Any] | None:
        cursor = self._db.execute("SELECT id FROM evaluations WHERE feasible = 1 AND error IS NULL"
                                  " ORDER BY objective ASC, id ASC LIMIT 1").fetchone()
        if cursor is None:
            return None
        return self.rows(f"WHERE id = {int(cursor[0])}")[0]

    def counts(self) -> tuple[int, int]:
        total, failed = self._db.execute("SELECT COUNT(*), SUM(error IS NOT NULL) FROM evaluations").fetchone()
        return int(total), int(failed or 0)
