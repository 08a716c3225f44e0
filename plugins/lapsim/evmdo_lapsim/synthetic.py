"""Simple analytic tracks (straights, circles, chains of arcs) with the track module's interface.

Useful for analytic tests and studies; the shipped event tracks come from
:mod:`evmdo_lapsim.tracks`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class SyntheticTrack:
    """Segment lengths and signed curvatures, duck-typed like :class:`evmdo_lapsim.tracks.Track`."""

    segment_length_m: np.ndarray
    curvature_1pm: np.ndarray
    name: str = "synthetic"
    closed: bool = False
    is_stand_in: bool = True
    description: str = field(default="synthetic analytic track")


def straight(length_m: float, step_m: float = 0.1, name: str = "straight") -> SyntheticTrack:
    count = max(1, int(round(length_m / step_m)))
    return SyntheticTrack(np.full(count, length_m / count), np.zeros(count), name=name)


def arcs(pieces: list[tuple[float, float]], step_m: float = 0.5, closed: bool = False, name: str = "arcs") -> SyntheticTrack:
    """A chain of (length m, radius m; 0 for straight, negative for right turns) pieces."""
    lengths, curvatures = [], []
    for length_m, radius_m in pieces:
        count = max(1, int(round(length_m / step_m)))
        lengths.append(np.full(count, length_m / count))
        curvatures.append(np.full(count, 0.0 if radius_m == 0 else 1.0 / radius_m))
    return SyntheticTrack(np.concatenate(lengths), np.concatenate(curvatures), name=name, closed=closed)
