"""What a run was computed with: versions, data files with their SHA-256, overrides, seed, machine, times.

Written into the run (metadata ``provenance``) when it is created, before the first
evaluation; a run that ends (finished, stopped or interrupted) adds its wall and CPU time.
The layout is documented in :mod:`evmdo.runs`.
"""

from __future__ import annotations

import functools
import hashlib
import os
import platform
import resource
import sys
import time
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from importlib import metadata
from pathlib import Path
from typing import Any

from ..plugins import EvmdoPluginManager

FORMAT = "evmdo-provenance/1"
LIBRARIES = ("numpy", "scipy", "PyNomadBBO", "pydantic", "smt", "pluggy", "distributed")
ENVIRONMENT_PREFIX = "EVMDO_"  # settings by environment variable (the aero surrogate, the lap kernel, ...)
CHUNK = 1 << 20


def sha256_of(path: Path) -> str:
    """The file's SHA-256, read again only when its size or modification time changed (a sweep's 50
    members record the same data files: the sweep hashes them once, before its members fork)."""
    status = os.stat(path)
    return _sha256(os.path.realpath(path), (status.st_ino, status.st_size, status.st_mtime_ns, status.st_ctime_ns))


@functools.lru_cache(maxsize=4096)
def _sha256(path: str, version: tuple[int, int, int, int]) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as handle:
        for block in iter(lambda: handle.read(CHUNK), b""):
            digest.update(block)
    return digest.hexdigest()


def utc_now() -> str:
    return time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())


def cpu_seconds() -> float:
    """CPU time of this process and of every child it has waited for (the evaluation workers)."""
    own, children = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


# Installed distributions do not change while a process runs; reading their metadata costs
# about 25 ms of CPU per run, paid by each of a sweep's members (50 in the relaxed sweep).
@functools.lru_cache(maxsize=None)
def _version(name: str) -> str | None:
    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:
        return None


def distributions() -> dict[str, str]:
    """evmdo and every distribution that registers evmdo plugins, with its version."""
    return dict(_distributions())  # the caller's own copy


@functools.lru_cache(maxsize=1)
def _distributions() -> tuple[tuple[str, str], ...]:
    found = {"evmdo": _version("evmdo") or "unknown"}
    for entry in metadata.entry_points(group="evmdo"):
        dist = getattr(entry, "dist", None)
        if dist is not None:
            found[dist.metadata["Name"]] = dist.version
    return tuple(sorted(found.items()))


def _named_files(data: Any, key: str = "") -> Iterator[tuple[str, Path]]:
    """(dotted key, path) of every string in ``data`` that names an existing file."""
    if isinstance(data, Mapping):
        for k, v in data.items():
            yield from _named_files(v, f"{key}.{k}" if key else str(k))
    elif isinstance(data, list):
        for i, v in enumerate(data):
            yield from _named_files(v, f"{key}[{i}]")
    elif isinstance(data, str) and len(data) < 4096 and Path(data).suffix and Path(data).is_file():
        yield key, Path(data).resolve()


def _entry(kind: str, key: str, path: Path) -> dict[str, Any]:
    return {"kind": kind, "key": key, "path": str(path), "sha256": sha256_of(path), "bytes": path.stat().st_size}


def _shipped(component: object) -> list[tuple[str, Path]]:
    """The data files shipped in the package of a plugin component (what it reads by default)."""
    package = sys.modules.get(type(component).__module__.split(".")[0])
    folder = Path(getattr(package, "__file__", "") or ".").parent
    found = []
    for data in sorted(p for p in folder.rglob("data") if p.is_dir() and "tests" not in p.relative_to(folder).parts):
        found += [(f"{folder.name}/{f.relative_to(folder)}", f) for f in sorted(data.rglob("*")) if f.is_file()]
    return found


def data_files(config, manager: EvmdoPluginManager, documents: Mapping[str, Any],
               competition: Mapping[str, Any] | None) -> list[dict[str, Any]]:
    """Every data file the run reads, each once, with its SHA-256 (see :mod:`evmdo.runs`)."""
    from ..vehicle import plugin_for_role

    entries: dict[Path, dict[str, Any]] = {}

    def add(kind: str, key: str, path: Path) -> None:
        if path.resolve() not in entries:
            entries[path.resolve()] = _entry(kind, key, path.resolve())

    components: list[tuple[str, object]] = []
    for role, link in config.subsystems.items():  # what a plugin says it reads is the most precise label: first
        subsystem = plugin_for_role(role, link.section(), manager, key=f"subsystems.{role}")
        components.append((f"subsystems.{role}", subsystem))
        for label, path in subsystem.data_files().items():
            add("used", f"subsystems.{role}.{label}", Path(path))
    components.append(("simulator", manager.simulator(config.simulator)))
    for event, item in (competition or {}).get("track_files", {}).items():
        add("course", f"competition.tracks.{event}", Path(item["path"]))
    for document, data in documents.items():
        for key, path in _named_files(data):
            add("named", f"{document}:{key}", path)
    for name, value in sorted(os.environ.items()):
        if name.startswith(ENVIRONMENT_PREFIX) and value and Path(value).is_file():
            add("environment", name, Path(value))
    for owner, component in components:
        for label, path in _shipped(component):
            add("shipped", f"{owner}:{label}", path)
    return list(entries.values())


def machine() -> dict[str, Any]:
    return {"platform": platform.platform(), "machine": platform.machine(), "cores": os.cpu_count(),
            "python": platform.python_version(), "implementation": platform.python_implementation(),
            "host": platform.node()}


def collect(config, manager: EvmdoPluginManager, *, study_file: str | None, baseline_path: Path,
            overrides: Mapping[str, Any] | None, competition: Mapping[str, Any] | None,
            plugin_versions: Mapping[str, str], started_utc: str | None = None) -> dict[str, Any]:
    """The provenance of a run about to start."""
    from ..vehicle import load_vehicle_file

    documents: dict[str, Any] = {"study": config.model_dump(mode="json")}
    try:
        documents["baseline"] = load_vehicle_file(baseline_path)
    except Exception:  # the baseline was read moments ago: a file that changed since is only not listed
        pass
    inputs = [_entry("study", "study_file", Path(study_file))] if study_file and Path(study_file).is_file() else []
    inputs.append(_entry("baseline", "baseline", Path(baseline_path)))
    return {
        "format": FORMAT,
        "started_utc": started_utc or utc_now(),
        "command": " ".join([Path(sys.argv[0]).name, *sys.argv[1:]]),
        "overrides": dict(overrides or {}),
        "seed": config.seed,
        "budget": config.budget,
        "versions": {"python": platform.python_version(), "distributions": distributions(),
                     "libraries": {name: v for name in LIBRARIES if (v := _version(name)) is not None}},
        "plugins": dict(plugin_versions),
        "inputs": inputs,
        "data_files": data_files(config, manager, documents, competition),
        "environment": {k: v for k, v in sorted(os.environ.items()) if k.startswith(ENVIRONMENT_PREFIX)},
        "machine": machine(),
    }


@dataclass
class Session:
    """One ``evmdo study`` process working on a run: when it started, its overrides, its wall and CPU time."""

    overrides: dict[str, Any] = field(default_factory=dict)
    started_utc: str = field(default_factory=utc_now)
    wall_start: float = field(default_factory=time.perf_counter)
    cpu_start: float = field(default_factory=cpu_seconds)
    index: int | None = None  # this session's entry in the run's ``sessions``

    @classmethod
    def start(cls, overrides: Mapping[str, Any] | None = None) -> Session:
        return cls(dict(overrides or {}))

    def wall_s(self) -> float:
        return time.perf_counter() - self.wall_start

    @staticmethod
    def earlier_wall_s(recorder) -> float:
        """The wall time of the sessions that worked on the run before this one."""
        return sum(s.get("wall_s") or 0.0 for s in recorder.meta("sessions", []) if s is not None)

    def begin(self, recorder) -> None:
        """Note the session in the run as it starts: one that is killed (SIGKILL) stays listed, without times."""
        sessions = recorder.meta("sessions", [])
        self.index = len(sessions)
        sessions.append({"started_utc": self.started_utc, "ended_utc": None, "overrides": self.overrides})
        recorder.set_meta("sessions", sessions)

    def record(self, run_dir: Path) -> None:
        """Complete this session's entry (times, outcome); never masks the run's own error."""
        from ..errors import EvmdoError
        from ..study.recorder import Recorder

        try:
            recorder = Recorder(run_dir)
        except EvmdoError:
            return
        try:
            finished = recorder.meta("finished") or {}
            sessions = recorder.meta("sessions", [])
            entry = {"started_utc": self.started_utc, "ended_utc": utc_now(), "wall_s": round(self.wall_s(), 3),
                     "cpu_s": round(cpu_seconds() - self.cpu_start, 3), "overrides": self.overrides,
                     "stop_reason": finished.get("stop_reason"), "complete": finished.get("complete", False),
                     "replayed": finished.get("replayed", 0), "evaluations": recorder.counts()[0]}
            if self.index is not None and self.index < len(sessions):
                sessions[self.index] = entry
            else:
                sessions.append(entry)
            recorder.set_meta("sessions", sessions)
        except EvmdoError:
            pass
        finally:
            recorder.close()


def run_provenance(reader) -> dict[str, Any]:
    """A run's provenance as recorded, with every session and the study's total wall and CPU time."""
    recorded = dict(reader.meta("provenance") or {})
    if not recorded:
        recorded["note"] = "recorded before evmdo kept provenance (schema version 0): versions and data files unknown"
    sessions = reader.meta("sessions", []) or []
    finished = reader.meta("finished") or {}
    wall = sum(s.get("wall_s") or 0.0 for s in sessions) if sessions else finished.get("wall_s")
    cpu = sum(s.get("cpu_s") or 0.0 for s in sessions) if sessions else None
    recorded["sessions"] = sessions
    recorded["times"] = {"wall_s": wall, "cpu_s": cpu, "sessions": len(sessions),
                         "note": "CPU time of this machine's processes (a Dask cluster's workers are not counted)"}
    return recorded
