"""The warm-up's results kept on disk, so that a fresh process reads them instead of computing them again.

Every process that runs a study (each pool worker, each sweep member, many test processes) warms
the exact search up once per options set and slack (``warmup``): 0.6-1.5 s of CPU that gives the
same numbers every time. The result, the lightest durable face widths and masses of every row the
process has analysed and the output and constraint arrays of the windows' optima, is written once to
a file named by a digest of everything it depends on:

* every option (the slack included) and the durability context (steel, spectrum bins, factors);
* the candidate table (tooth sets, planets, face-width tolerance);
* the model: every source and data file of this package;
* the arithmetic: Python's, numpy's and scipy's versions and the CPU features numpy's kernels
  dispatch on (exp, BLAS sums).

A changed option, spectrum or line of the model names another file; nothing is changed in place.
The folder is ``$EVMDO_CACHE_DIR/geartrain`` (``$XDG_CACHE_HOME/evmdo/geartrain``, else
``~/.cache/evmdo/geartrain``, when unset; an empty ``EVMDO_CACHE_DIR`` turns the cache off). Files are
written under a temporary name and renamed into place, so two workers writing at once leave one
whole file and a reader never sees half of one. A folder that cannot be written, or a file that
cannot be read, is skipped silently: the warm-up is then computed as it was.
"""

from __future__ import annotations

import contextlib
import hashlib
import importlib
import os
import platform
import sys
import tempfile
import zipfile
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np
import scipy

from .candidates import CandidateTable
from .exact import FaceWidthMemo
from .model import DurabilityContext
from .options import GearTrainOptions

PACKAGE = Path(__file__).parent
KEPT_FILES = 32  # the most recently written warm-ups kept; older ones (other options, an older model) are removed
OUTPUT, CONSTRAINT = "output.", "constraint."  # prefixes of the optima's arrays in a file


def cache_folder() -> Path | None:
    """Where warm-ups are kept (None: the cache is off)."""
    configured = os.environ.get("EVMDO_CACHE_DIR")
    if configured is not None:
        return Path(configured) / "geartrain" if configured else None
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "evmdo" / "geartrain"


def _cpu_features() -> str:
    """The CPU features numpy dispatches its kernels on (its exp, and the BLAS it loads, differ by them)."""
    for module in ("numpy._core._multiarray_umath", "numpy.core._multiarray_umath"):  # numpy 2, numpy 1
        with contextlib.suppress(ImportError):
            features = getattr(importlib.import_module(module), "__cpu_features__", None)
            if features:
                return ",".join(sorted(name for name, enabled in features.items() if enabled))
    return platform.processor()


@lru_cache(maxsize=1)
def model_digest() -> str:
    """A digest of this package's source and data files and of the arithmetic that runs them (once per process)."""
    digest = hashlib.blake2b(digest_size=16)
    for path in sorted([*PACKAGE.glob("*.py"), *(PACKAGE / "data").rglob("*")]):
        if path.is_file():
            digest.update(path.relative_to(PACKAGE).as_posix().encode() + b"\0" + path.read_bytes() + b"\0")
    versions = (sys.version_info[:2], np.__version__, scipy.__version__)  # scipy interpolates the J factors
    digest.update(f"{versions}\0{platform.machine()}\0{_cpu_features()}".encode())
    return digest.hexdigest()


def warm_key(table: CandidateTable, context: DurabilityContext, options: GearTrainOptions, slack: float) -> str:
    """The file name of a warm-up: a digest of everything its numbers depend on."""
    digest = hashlib.blake2b(model_digest().encode(), digest_size=20)
    scalars = (options.model_dump_json(), repr(float(slack)), repr(context.steel), context.planets, context.design_bending,
               context.design_contact, context.required_bending, context.required_contact, table.planets,
               table.face_width_tolerance_in)
    digest.update("\0".join(map(repr, scalars)).encode())
    bins = context.bins
    for array in (table.tooth_sets, bins.torque_Nm, bins.speed_rpm, bins.time_s, bins.flank_masks):
        array = np.ascontiguousarray(array)
        digest.update(f"\0{array.dtype.str}{array.shape}\0".encode() + array.tobytes())
    return digest.hexdigest()


@dataclass
class WarmRecord:
    """A warm-up's numbers: the analysed rows' face widths and masses, and the optima's output and constraint arrays."""

    rows: np.ndarray
    fw1_in: np.ndarray
    fw2_in: np.ndarray
    mass_kg: np.ndarray
    optima: np.ndarray
    outputs: dict[str, np.ndarray]
    constraints: dict[str, np.ndarray]

    @classmethod
    def of(cls, memo: FaceWidthMemo, optima: np.ndarray, outputs: dict[str, np.ndarray],
           constraints: dict[str, np.ndarray]) -> WarmRecord:
        """Every row ``memo`` knows, and the optima's arrays."""
        rows = np.flatnonzero(~np.isnan(memo.mass_kg))
        return cls(rows, memo.fw1_in[rows], memo.fw2_in[rows], memo.mass_kg[rows], optima, outputs, constraints)

    def fill(self, memo: FaceWidthMemo) -> None:
        """Write the rows ``memo`` lacks (a row's analysis is the same in any batch: the others already hold these numbers)."""
        todo = np.isnan(memo.mass_kg[self.rows])
        memo.write(self.rows[todo], self.fw1_in[todo], self.fw2_in[todo], self.mass_kg[todo])

    def arrays(self) -> dict[str, np.ndarray]:
        named = {f"{OUTPUT}{k}": v for k, v in self.outputs.items()} | {f"{CONSTRAINT}{k}": v for k, v in self.constraints.items()}
        return {"rows": self.rows, "fw1_in": self.fw1_in, "fw2_in": self.fw2_in, "mass_kg": self.mass_kg,
                "optima": self.optima, **named}

    @classmethod
    def from_arrays(cls, arrays: dict[str, np.ndarray], size: int) -> WarmRecord | None:
        """The record held by a file's arrays, None when they are not a record of a ``size``-row table."""
        rows, optima = arrays.get("rows"), arrays.get("optima")
        per_row = [arrays.get(k) for k in ("fw1_in", "fw2_in", "mass_kg")]
        if rows is None or optima is None or any(a is None or a.shape != rows.shape for a in per_row):
            return None
        if rows.ndim != 1 or optima.ndim != 1 or not all(a.size == 0 or (0 <= a.min() and a.max() < size) for a in (rows, optima)):
            return None
        outputs = {k[len(OUTPUT):]: v for k, v in arrays.items() if k.startswith(OUTPUT)}
        constraints = {k[len(CONSTRAINT):]: v for k, v in arrays.items() if k.startswith(CONSTRAINT)}
        if any(v.shape[:1] != optima.shape for v in (*outputs.values(), *constraints.values())):
            return None
        fw1_in, fw2_in, mass_kg = per_row
        assert fw1_in is not None and fw2_in is not None and mass_kg is not None  # checked above
        return cls(rows, fw1_in, fw2_in, mass_kg, optima, outputs, constraints)


def load(key: str, size: int) -> WarmRecord | None:
    """The record kept under ``key``, None when there is none or it cannot be read."""
    folder = cache_folder()
    if folder is None:
        return None
    try:
        with np.load(folder / f"{key}.npz", allow_pickle=False) as data:
            arrays = {name: data[name] for name in data.files}
    except (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile):
        return None
    return WarmRecord.from_arrays(arrays, size)


def store(key: str, record: WarmRecord) -> bool:
    """Keep ``record`` under ``key``: written to a temporary file, then renamed into place. False when it cannot be."""
    folder = cache_folder()
    if folder is None:
        return False
    temporary = None
    try:
        folder.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile(dir=folder, prefix=f".{key}.", suffix=".tmp", delete=False) as handle:
            temporary = Path(handle.name)
            arrays: dict[str, Any] = record.arrays()  # names as given (numpy's stubs type **kwds as allow_pickle too)
            np.savez(handle, **arrays)
        os.replace(temporary, folder / f"{key}.npz")
    except OSError:
        if temporary is not None:
            with contextlib.suppress(OSError):
                temporary.unlink(missing_ok=True)
        return False
    _prune(folder)
    return True


def _prune(folder: Path) -> None:
    """Remove all but the KEPT_FILES most recently written warm-ups (a reader that has one open keeps reading it)."""
    with contextlib.suppress(OSError):
        files = sorted(folder.glob("*.npz"), key=lambda path: path.stat().st_mtime, reverse=True)
        for path in files[KEPT_FILES:]:
            path.unlink(missing_ok=True)
