"""The default candidate tooth sets shipped as a data file, used only while their inputs still hold.

Enumerating the tooth sets is the slowest part of a process's first optimization (tens of ms),
so the sets for the default settings are stored in ``data/tooth_sets_<N>_planets_<d>_in.npz``
(18 kB) together with everything they were derived from: the rule constants, the planet
count, the diameter limit, the mass model's constants and a hash of the enumerating code. A
file whose recorded inputs differ from the current ones is ignored and the sets are enumerated
afresh, so a stale file costs time, never a wrong result; the plugin's tests fail on a stale
file. Regenerate with ``evmdo subsystem geartrain tooth-sets``.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import numpy as np

from .data import data_path, packaged_json
from .mass import MASS_MODEL
from .tooth_sets import DIAMETRAL_PITCHES, TEETH_MAX, TEETH_MIN, enumerate_tooth_sets

SHIPPED_SETTINGS = ((3, 5.5),)  # (planets, max outer diameter in) whose sets are shipped
ENUMERATING_CODE = ("tooth_sets.py", "kinematics.py")


def tooth_set_path(planets: int, max_outer_diameter_in: float) -> Path:
    """Where the shipped tooth sets of these settings live."""
    return data_path(f"tooth_sets_{planets}_planets_{max_outer_diameter_in:g}_in.npz")


def recorded_inputs(planets: int, max_outer_diameter_in: float) -> str:
    """Everything the tooth sets depend on, as canonical JSON."""
    code = hashlib.sha256()
    for name in ENUMERATING_CODE:
        code.update((Path(__file__).parent / name).read_bytes())
    return json.dumps({
        "planets": planets, "max_outer_diameter_in": max_outer_diameter_in,
        "diametral_pitches": list(DIAMETRAL_PITCHES), "teeth": [TEETH_MIN, TEETH_MAX],
        "mass_model": packaged_json(MASS_MODEL), "code_sha256": code.hexdigest(),
    }, sort_keys=True)


def read_tooth_sets(path: Path, inputs: str) -> np.ndarray | None:
    """The (6, sets) rows stored at ``path`` (small unsigned integers) if it was made from ``inputs``, else None."""
    try:
        with np.load(path, allow_pickle=False) as stored:
            if str(stored["inputs"]) != inputs:
                return None
            return stored["tooth_sets"]
    except (OSError, KeyError, ValueError):
        return None


def tooth_sets(planets: int, max_outer_diameter_in: float) -> np.ndarray:
    """The tooth sets of these settings: the shipped file when it is current, else enumerated."""
    if (planets, max_outer_diameter_in) in SHIPPED_SETTINGS:
        stored = read_tooth_sets(tooth_set_path(planets, max_outer_diameter_in),
                                 recorded_inputs(planets, max_outer_diameter_in))
        if stored is not None:
            return stored
    return enumerate_tooth_sets(planets, max_outer_diameter_in)


def write_tooth_sets(planets: int, max_outer_diameter_in: float, path: Path | None = None) -> dict:
    """Enumerate and store the tooth sets of these settings with their inputs; returns a summary."""
    path = path or tooth_set_path(planets, max_outer_diameter_in)
    sets = enumerate_tooth_sets(planets, max_outer_diameter_in)
    np.savez_compressed(path, tooth_sets=sets.astype(np.min_scalar_type(sets.max())),
                        inputs=np.array(recorded_inputs(planets, max_outer_diameter_in)))
    return {"output": str(path), "tooth_sets": int(sets.shape[1]), "bytes": path.stat().st_size}
