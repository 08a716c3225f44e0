"""Checks of a course against the FSAE course-design limits (``data/tracks/fsae_course_rules.yaml``).

Each ``check_*`` returns a list of human-readable violations (empty when the
course complies). Straights, clearance and closure are read off the track's
curvature profile, so they apply to any Track; turn, corner and slalom sizes
are read off the layout elements they were designed from. Limits differ by event
(FSAE D.11.1.1 autocross, D.12.2.2 endurance).
"""

from __future__ import annotations

import math
from importlib import resources
from pathlib import Path

import numpy as np
import yaml

from .layout import Element
from .track import Track


def load_rules(path: str | Path | None = None) -> dict:
    """The course-rule limits (the shipped file unless ``path`` is given)."""
    path = path or Path(str(resources.files("evmdo_lapsim") / "data" / "tracks" / "fsae_course_rules.yaml"))
    return yaml.safe_load(Path(path).read_text(encoding="utf-8"))


def straight_runs(track: Track, min_radius_m: float) -> list[tuple[int, int, float]]:
    """Straight stretches as (first segment, last segment + 1, length m); a lap's runs wrap around."""
    straight = np.abs(track.curvature_1pm) * min_radius_m < 1.0
    edges = np.flatnonzero(np.diff(np.concatenate(([0], straight.astype(int), [0]))))
    runs = [(int(a), int(b), float(track.segment_length_m[a:b].sum())) for a, b in zip(edges[::2], edges[1::2])]
    if track.closed and len(runs) > 1 and runs[0][0] == 0 and runs[-1][1] == track.n_segments:
        last, first = runs.pop(), runs.pop(0)
        runs.append((last[0], first[1], last[2] + first[2]))
    return runs


def _end_turn_is_hairpin(track: Track, segment: int, step: int, rules: dict, event: str) -> bool:
    """Whether the curved stretch entered from ``segment`` going ``step`` (+1/-1) is a hairpin."""
    curved = np.abs(track.curvature_1pm) * rules["straight_min_radius_m"] >= 1.0
    order = np.roll(np.arange(track.n_segments), -segment)[:: step] if track.closed else (
        np.arange(segment, track.n_segments) if step > 0 else np.arange(segment, -1, -1))
    inside = curved[order]
    if not inside.size or not inside[0]:
        return False
    stop = np.argmin(inside) if not inside.all() else inside.size
    tightest_radius_m = 1.0 / np.abs(track.curvature_1pm[order[:stop]]).max()
    return 2.0 * tightest_radius_m < rules["constant_turn_diameter_m"][event][0]


def check_straights(track: Track, rules: dict, event: str) -> list[str]:
    """No straight longer than the event's limit (the longer limit needs hairpins at both ends)."""
    limits = rules["straight_max_m"][event]
    problems = []
    for first, stop, length_m in straight_runs(track, rules["straight_min_radius_m"]):
        if track.closed or first > 0:
            before = _end_turn_is_hairpin(track, (first - 1) % track.n_segments, -1, rules, event)
        else:
            before = True  # the start line of an open course
        after = _end_turn_is_hairpin(track, stop % track.n_segments, +1, rules, event) if (
            track.closed or stop < track.n_segments) else True
        limit = limits["hairpins_both_ends"] if (before and after) else limits["otherwise"]
        if length_m > limit:
            problems.append(f"straight at {track.node_distance_m[first]:.1f} m is {length_m:.1f} m long "
                            f"(limit {limit:.0f} m)")
    return problems


def _apex_problem(index: int, diameter_m: float, width_m: float | None, rules: dict, event: str) -> str | None:
    """Why a turn of this centreline diameter is neither a constant turn nor a hairpin (None: it is one)."""
    low, high = rules["constant_turn_diameter_m"][event]
    width_m = width_m or 0.0  # a course of unknown width: the hairpin rule on its centreline
    if diameter_m > high:
        return f"element {index}: turn of {diameter_m:.1f} m diameter exceeds {high:.0f} m"
    if diameter_m < low and diameter_m + width_m < rules["hairpin_outside_diameter_min_m"]:
        return (f"element {index}: hairpin outside diameter {diameter_m + width_m:.1f} m "
                f"< {rules['hairpin_outside_diameter_min_m']:.0f} m")
    return None


def check_turns(elements: list[Element], width_m: float | None, rules: dict, event: str) -> list[str]:
    """Constant turns within the event's diameter range; tighter turns are hairpins of at least 9 m outside diameter."""
    problems = [_apex_problem(index, 2.0 / abs(element.curvature_1pm), width_m, rules, event)
                for index, element in enumerate(elements) if element.kind == "arc"]
    return [problem for problem in problems if problem]


def check_corners(elements: list[Element], width_m: float | None, rules: dict, event: str) -> list[str]:
    """Corners (decreasing-radius turns): the apex a constant turn or a hairpin, or a sweeping bend.

    A corner whose apex is wider than the constant-turn range is a sweeping bend and may change
    direction by at most ``bend_angle_max_deg`` (an evmdo convention; the rules size no
    "miscellaneous" feature).
    """
    high = rules["constant_turn_diameter_m"][event][1]
    most_deg = rules["bend_angle_max_deg"]
    problems = []
    for index, element in enumerate(elements):
        if element.kind != "corner":
            continue
        diameter_m, angle_deg = 2.0 / abs(element.curvature_1pm), math.degrees(abs(element.turn_rad))
        if diameter_m > high:
            if angle_deg > most_deg:
                problems.append(f"element {index}: sweeping bend of {diameter_m:.1f} m diameter turns "
                                f"{angle_deg:.0f} deg (at most {most_deg:.0f})")
        elif problem := _apex_problem(index, diameter_m, width_m, rules, event):
            problems.append(problem)
    return problems


def check_slaloms(elements: list[Element], rules: dict, event: str) -> list[str]:
    """Slalom cones the event's spacing apart (autocross 7.62-12.19 m, endurance 9-15 m), passed with room for the car."""
    low, high = rules["slalom_cone_spacing_m"][event]
    problems = []
    for index, element in enumerate(elements):
        if element.kind == "slalom" and not low <= element.spacing_m <= high:
            problems.append(f"element {index}: slalom cones {element.spacing_m:.2f} m apart, outside [{low}, {high}]")
        if element.kind == "slalom" and element.offset_m < rules["slalom_offset_min_m"]:
            problems.append(f"element {index}: slalom offset {element.offset_m:.2f} m too small for the car")
    return problems


def check_width(track: Track, rules: dict, event: str) -> list[str]:
    """Track at least the event's minimum width (autocross 3.5 m, endurance 4.5 m)."""
    minimum_m = rules["track_width_min_m"][event]
    if track.width_m is None or track.width_m < minimum_m:
        return [f"track width {track.width_m} m below {minimum_m} m"]
    return []


def check_closure(track: Track, tolerance_m: float = 1e-3, tolerance_rad: float = 1e-6) -> list[str]:
    """A lap ends where and heading the way it started; an open course ends away from its start."""
    gap_m, heading_rad = track.closure_error()
    if track.closed and (gap_m > tolerance_m or heading_rad > tolerance_rad):
        return [f"lap does not close: {gap_m:.4f} m and {heading_rad:.2e} rad apart"]
    return []


def check_open_ends(track: Track, rules: dict) -> list[str]:
    """An open course's finish is away from its start."""
    gap_m, _ = track.closure_error()
    if not track.closed and gap_m < rules["open_start_finish_gap_min_m"]:
        return [f"finish only {gap_m:.1f} m from the start"]
    return []


def check_self_clearance(track: Track, rules: dict, step_m: float = 1.0) -> list[str]:
    """Parts of the course far apart along it keep clear of each other (no crossing, room for cones)."""
    from scipy.spatial import cKDTree  # here: only a designed course is checked, not every course a study loads

    coarse = track.resampled(step_m)
    x, y = coarse.centreline()
    along = coarse.node_distance_m
    reach = track.width_m + rules["edge_clearance_m"]
    pairs = cKDTree(np.column_stack([x, y])).query_pairs(reach, output_type="ndarray")
    if not pairs.size:
        return []
    separation = np.abs(along[pairs[:, 0]] - along[pairs[:, 1]])
    if track.closed:
        separation = np.minimum(separation, coarse.length_m - separation)
    close = pairs[separation > rules["self_distance_along_m"]]
    if not close.size:
        return []
    first = close[0]
    return [f"course passes within {reach:.1f} m of itself at {along[first[0]]:.0f} m and {along[first[1]]:.0f} m"]


def check_course(track: Track, elements: list[Element], event: str, rules: dict | None = None) -> list[str]:
    """Every check above for one designed course."""
    rules = rules or load_rules()
    return (check_width(track, rules, event) + check_straights(track, rules, event)
            + check_turns(elements, track.width_m, rules, event) + check_corners(elements, track.width_m, rules, event)
            + check_slaloms(elements, rules, event) + check_closure(track) + check_open_ends(track, rules)
            + check_self_clearance(track, rules))
