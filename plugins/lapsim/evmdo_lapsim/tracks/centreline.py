"""Curvature of a measured x, y centreline, from a smoothing spline (scipy's splprep).

Measured maps (GPS traces, surveyed cone positions, the racetrack-database
centrelines) are points, not curvature. A parametric cubic smoothing spline is
fitted through them (periodic for a closed lap); the curvature of each output
segment is the spline's heading change across it divided by its arc length, so
the total turning of the lap is kept exactly and noise does not blow up a
second derivative.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from .track import Track

#: Dense spline evaluations per output segment when measuring arc length and heading.
OVERSAMPLING = 8


def remove_repeated_points(x_m: np.ndarray, y_m: np.ndarray, closed: bool) -> tuple[np.ndarray, np.ndarray]:
    """Drop consecutive duplicates and, for a lap, a last point that repeats the first."""
    keep = np.concatenate(([True], np.hypot(np.diff(x_m), np.diff(y_m)) > 1e-9))
    x_m, y_m = x_m[keep], y_m[keep]
    if closed and x_m.size > 1 and math.hypot(x_m[-1] - x_m[0], y_m[-1] - y_m[0]) <= 1e-9:
        x_m, y_m = x_m[:-1], y_m[:-1]
    return x_m, y_m


def fit_centreline_spline(x_m: np.ndarray, y_m: np.ndarray, closed: bool, smoothing_m: float):
    """Fit the parametric smoothing spline; returns scipy's ``tck`` and the end parameter.

    ``smoothing_m`` is the RMS distance the spline may pass from the points
    (scipy's ``s = n * smoothing_m**2``); 0 interpolates.
    """
    from scipy.interpolate import splprep  # here: a study's courses are segments already, and scipy.interpolate is 0.5 s

    if closed:  # splprep's periodic mode expects the first point repeated at the end
        x_m, y_m = np.append(x_m, x_m[0]), np.append(y_m, y_m[0])
    chord_m = np.concatenate(([0.0], np.cumsum(np.hypot(np.diff(x_m), np.diff(y_m)))))
    tck, _ = splprep([x_m, y_m], u=chord_m, s=x_m.size * smoothing_m**2, k=3, per=int(closed), quiet=2)
    return tck, float(chord_m[-1])


def arc_length_and_heading(tck, parameter_end: float, count: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Arc length, unwrapped heading and parameter at ``count`` dense spline points."""
    from scipy.interpolate import splev

    parameter = np.linspace(0.0, parameter_end, count)
    dx, dy = splev(parameter, tck, der=1)
    speed = np.hypot(dx, dy)
    arc_m = np.concatenate(([0.0], np.cumsum(0.5 * (speed[1:] + speed[:-1]) * np.diff(parameter))))
    return arc_m, np.unwrap(np.arctan2(dy, dx)), parameter


def track_from_centreline(x_m: np.ndarray, y_m: np.ndarray, *, name: str, closed: bool, resolution_m: float,
                          smoothing_m: float = 0.0, **track_fields: Any) -> Track:
    """A Track of equal segments of at most ``resolution_m`` along a smoothed x, y centreline (m)."""
    x_m, y_m = remove_repeated_points(np.asarray(x_m, float), np.asarray(y_m, float), closed)
    if x_m.size < 4:
        raise ValueError(f"a centreline needs at least 4 distinct points, got {x_m.size}")
    tck, parameter_end = fit_centreline_spline(x_m, y_m, closed, smoothing_m)
    rough_length_m = parameter_end
    count = max(4 * x_m.size, OVERSAMPLING * math.ceil(rough_length_m / resolution_m)) + 1
    arc_m, heading_rad, _ = arc_length_and_heading(tck, parameter_end, count)
    length_m = float(arc_m[-1])
    segments = max(1, math.ceil(length_m / resolution_m - 1e-9))
    nodes_m = np.linspace(0.0, length_m, segments + 1)
    node_heading = np.interp(nodes_m, arc_m, heading_rad)
    if closed:  # the periodic spline turns by a whole number of turns; pin it against round-off
        turns = round((heading_rad[-1] - heading_rad[0]) / (2.0 * math.pi))
        node_heading[-1] = node_heading[0] + 2.0 * math.pi * turns
    segment_m = np.diff(nodes_m)
    from scipy.interpolate import splev

    start_x, start_y = splev(0.0, tck)
    return Track(name=name, segment_length_m=segment_m, curvature_1pm=np.diff(node_heading) / segment_m,
                 closed=closed, origin_m=(float(start_x), float(start_y)),
                 start_heading_rad=float(heading_rad[0]), **track_fields)
