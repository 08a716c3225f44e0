"""The Track dataclass: geometry from curvature, resampling, invariants."""

import math

import numpy as np
import pytest

from evmdo_lapsim.tracks import Track


def circle(radius_m=10.0, segments=400, closed=True):
    length = 2 * math.pi * radius_m
    return Track(name="circle", segment_length_m=np.full(segments, length / segments),
                 curvature_1pm=np.full(segments, 1 / radius_m), closed=closed)


def test_arrays_are_read_only_and_validated():
    track = circle()
    with pytest.raises(ValueError):
        track.curvature_1pm[0] = 1.0
    with pytest.raises(ValueError, match="> 0"):
        Track(name="bad", segment_length_m=[1.0, 0.0], curvature_1pm=[0.0, 0.0])
    with pytest.raises(ValueError, match="equally many"):
        Track(name="bad", segment_length_m=[1.0], curvature_1pm=[0.0, 0.0])
    with pytest.raises(ValueError, match="finite"):
        Track(name="bad", segment_length_m=[1.0], curvature_1pm=[np.nan])


def test_distances_are_segment_ends_and_centres():
    track = Track(name="s", segment_length_m=[1.0, 2.0, 3.0], curvature_1pm=[0, 0, 0])
    assert track.length_m == 6.0
    np.testing.assert_allclose(track.distance_m, [1, 3, 6])
    np.testing.assert_allclose(track.node_distance_m, [0, 1, 3, 6])
    np.testing.assert_allclose(track.midpoint_distance_m, [0.5, 2, 4.5])
    assert np.all(np.isinf(track.radius_m))


def test_circle_centreline_is_exact_and_closes():
    track = circle(radius_m=9.125, segments=7)  # coarse on purpose: arcs are integrated exactly
    x, y = track.centreline()
    np.testing.assert_allclose(np.hypot(x, y - 9.125), 9.125, rtol=1e-12)
    gap_m, heading_rad = track.closure_error()
    assert gap_m < 1e-9 and heading_rad < 1e-12
    assert track.heading_change_rad == pytest.approx(2 * math.pi)


def test_straight_centreline():
    track = Track(name="s", segment_length_m=[2.0, 3.0], curvature_1pm=[0, 0], start_heading_rad=math.pi / 2,
                  origin_m=(1.0, 1.0))
    x, y = track.centreline()
    np.testing.assert_allclose(x, 1.0, atol=1e-12)
    np.testing.assert_allclose(y, [1, 3, 6])


def test_resampling_keeps_length_and_turning():
    rng = np.random.default_rng(0)
    track = Track(name="r", segment_length_m=rng.uniform(0.1, 2.0, 300), curvature_1pm=rng.normal(0, 0.05, 300))
    fine = track.resampled(0.3)
    assert fine.length_m == pytest.approx(track.length_m, rel=1e-12)
    assert fine.heading_change_rad == pytest.approx(track.heading_change_rad, abs=1e-10)
    assert fine.segment_length_m.max() <= 0.3 + 1e-12
    np.testing.assert_allclose(fine.segment_length_m, fine.segment_length_m[0])
    # Where the old segments are long, the resampled curvature equals the old one.
    x_old, y_old = track.centreline()
    x_new, y_new = fine.centreline()
    assert math.hypot(x_old[-1] - x_new[-1], y_old[-1] - y_new[-1]) < 0.02 * track.length_m


def test_resampled_circle_stays_a_circle():
    track = circle(radius_m=20.0, segments=50).resampled(0.5)
    np.testing.assert_allclose(track.curvature_1pm, 1 / 20.0, rtol=1e-9)
    assert track.closure_error()[0] < 1e-8


def test_reversed_retraces_the_centreline():
    track = Track(name="s", segment_length_m=[5.0, 3.0, 4.0], curvature_1pm=[0.0, 0.2, -0.1])
    back = track.reversed()
    x, y = track.centreline()
    xb, yb = back.centreline()
    np.testing.assert_allclose(xb, x[::-1], atol=1e-12)
    np.testing.assert_allclose(yb, y[::-1], atol=1e-12)
    assert back.heading_change_rad == pytest.approx(-track.heading_change_rad)
