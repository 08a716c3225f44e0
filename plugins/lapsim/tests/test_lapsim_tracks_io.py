"""Loading the shipped tracks and importing users' files, good and bad."""

import math

import numpy as np
import pytest

from evmdo.errors import InputError
from evmdo_lapsim.tracks import SHIPPED_TRACKS, load_track
from evmdo_lapsim.tracks.loader import shipped_track_path


def write(path, text):
    path.write_text(text, encoding="utf-8")
    return path


def circle_points(radius, count, phase=0.0):
    angle = phase + np.linspace(0, 2 * math.pi, count, endpoint=False)
    return radius * np.cos(angle), radius * np.sin(angle)


def test_acceleration_has_the_thesis_segments_and_is_never_resampled():
    track = load_track("acceleration")
    lengths = track.segment_length_m
    assert track.length_m == pytest.approx(75.0, abs=1e-9)
    assert np.sum(np.isclose(lengths, 0.005)) == 200 and lengths[:200].sum() == pytest.approx(1.0)
    assert np.sum(np.isclose(lengths, 0.01)) == 500 and lengths[200:700].sum() == pytest.approx(5.0)
    assert np.sum(np.isclose(lengths, 0.1)) == 690
    assert not track.closed and np.all(track.curvature_1pm == 0)
    assert load_track("acceleration", resolution_m=0.5).n_segments == track.n_segments


def test_skidpad_is_the_rule_circle():
    track = load_track("skidpad")
    assert track.closed
    np.testing.assert_allclose(track.radius_m, 9.125, rtol=1e-9)
    assert track.length_m == pytest.approx(2 * math.pi * 9.125, rel=1e-9)


@pytest.mark.parametrize("name, low_m, high_m, closed", [("autocross", 800, 900, False),
                                                          ("endurance", 1400, 1500, True)])
def test_stand_in_courses(name, low_m, high_m, closed):
    track = load_track(name)
    assert low_m <= track.length_m <= high_m
    assert track.closed is closed and track.is_stand_in
    assert "stand-in" in track.description.lower()
    np.testing.assert_allclose(track.segment_length_m, 0.5, rtol=0.01)  # shipped at 0.5 m
    finer = load_track(name, resolution_m=0.25)
    assert finer.segment_length_m.max() <= 0.25 and finer.length_m == pytest.approx(track.length_m)


def test_every_shipped_track_has_a_centreline_file():
    for name in SHIPPED_TRACKS:
        assert shipped_track_path(name).with_name(f"{name}_centreline.csv").is_file()


def test_shipped_centreline_reimports_to_the_same_track():
    shipped = load_track("endurance")
    path = shipped_track_path("endurance").with_name("endurance_centreline.csv")
    imported = load_track(path)  # racetrack-database format, closed
    assert imported.closed
    assert imported.length_m == pytest.approx(shipped.length_m, rel=1e-4)
    assert imported.heading_change_rad == pytest.approx(2 * math.pi, abs=1e-9)
    assert np.abs(imported.curvature_1pm).max() == pytest.approx(np.abs(shipped.curvature_1pm).max(), rel=0.02)
    open_course = load_track(path.with_name("autocross_centreline.csv"))
    assert not open_course.closed  # the file's "# closed: false" wins over the format's default


def test_distance_and_segment_curvature_files(tmp_path):
    segments = write(tmp_path / "seg.csv", "# closed: true\nsegment_length_m,curvature_1pm\n"
                     + "\n".join(f"{2 * math.pi * 5 / 100},{1 / 5}" for _ in range(100)) + "\n")
    track = load_track(segments)
    assert track.closed and track.closure_error()[0] < 1e-9
    stations = write(tmp_path / "st.csv", "distance_m,curvature_1pm\n0,0\n10,0\n10.5,0.1\n20,0.1\n")
    track = load_track(stations)
    np.testing.assert_allclose(track.segment_length_m, [10, 0.5, 9.5])
    np.testing.assert_allclose(track.curvature_1pm, [0, 0.05, 0.1])
    assert load_track(stations, resolution_m=1.0).n_segments == 20


@pytest.mark.parametrize("header, scale, extra", [("x_m,y_m", 1.0, ""), ("x_in,y_in", 1 / 0.0254, ""),
                                                  ("x,y", 1 / 0.0254, "# unit: in\n"), ("x,y", 1.0, "")])
def test_centreline_csv_of_a_circle(tmp_path, header, scale, extra):
    x, y = circle_points(15.0, 90)
    rows = "\n".join(f"{a * scale:.9f},{b * scale:.9f}" for a, b in zip(x, y))
    track = load_track(write(tmp_path / "c.csv", f"# closed: true\n{extra}{header}\n{rows}\n"))
    assert track.length_m == pytest.approx(2 * math.pi * 15.0, rel=1e-5)
    np.testing.assert_allclose(track.curvature_1pm, 1 / 15.0, rtol=1e-3)
    assert track.segment_length_m.max() <= 0.5  # default spline resolution


def test_unit_argument_and_open_centreline(tmp_path):
    angle = np.linspace(0, math.pi / 2, 40)
    rows = "\n".join(f"{a:.9f},{b:.9f}" for a, b in zip(1000 * np.cos(angle), 1000 * np.sin(angle)))
    track = load_track(write(tmp_path / "quarter.csv", f"x,y\n{rows}\n"), unit="mm", resolution_m=0.05)
    assert not track.closed
    assert track.length_m == pytest.approx(math.pi / 2, rel=1e-5)
    np.testing.assert_allclose(track.curvature_1pm, 1.0, rtol=2e-3)


def test_noisy_centreline_needs_and_gets_smoothing(tmp_path):
    rng = np.random.default_rng(3)
    x, y = circle_points(20.0, 125)
    x, y = x + rng.normal(0, 0.05, x.size), y + rng.normal(0, 0.05, y.size)
    path = write(tmp_path / "gps.csv", "# closed: true\nx_m,y_m\n"
                 + "\n".join(f"{a},{b}" for a, b in zip(x, y)) + "\n")
    rough = load_track(path)
    smooth = load_track(path, smoothing_m=0.05)
    assert np.std(smooth.curvature_1pm) * 20 < 0.15 and np.std(rough.curvature_1pm) * 20 > 1.0
    assert np.mean(smooth.curvature_1pm) == pytest.approx(1 / 20.0, rel=1e-3)


def test_racetrack_database_format(tmp_path):
    x, y = circle_points(100.0, 126, phase=0.3)  # about 5 m apart, like the database
    rows = "\n".join(f"{a:.6f},{b:.6f},5.0,4.5" for a, b in zip(x, y))
    path = write(tmp_path / "Oval.csv", f"# x_m,y_m,w_tr_right_m,w_tr_left_m\n{rows}\n")
    track = load_track(path)
    assert track.closed and track.name == "Oval" and track.width_m == pytest.approx(9.5)
    assert track.length_m == pytest.approx(2 * math.pi * 100, rel=1e-5)
    np.testing.assert_allclose(track.curvature_1pm, 0.01, rtol=1e-3)
    x0, y0 = track.centreline()
    assert math.hypot(x0[0] - x[0], y0[0] - y[0]) < 1e-6  # placed where the file puts it
    assert not load_track(path, closed=False).closed


@pytest.mark.parametrize("text, fragment", [
    ("segment_length_m,curvature_1pm\n1,0\n1,abc\n", "row 3: 'abc' is not a number"),
    ("segment_length_m,curvature_1pm\n1,0\n-1,0\n", "row 3: segment length must be > 0"),
    ("distance_m,curvature_1pm\n0,0\n5,0\n5,0\n", "row 4: distance must increase"),
    ("segment_length_m,curvature_1pm\n1,0\n1\n", "row 3: expected 2 values"),
    ("a,b\n1,2\n", "header a,b is none of"),
    ("x_m,y_m\n0,0\n1,1\n", "at least 4 distinct points"),
    ("# closed: maybe\nsegment_length_m,curvature_1pm\n1,0\n", "metadata 'closed' must be true or false"),
    ("# unit: furlong\nx,y\n0,0\n1,0\n2,1\n3,3\n", "unknown unit 'furlong'"),
    ("# only a comment\n", "no header line and data rows"),
])
def test_bad_files_name_file_row_and_column(tmp_path, text, fragment):
    path = write(tmp_path / "bad.csv", text)
    with pytest.raises(InputError) as caught:
        load_track(path)
    message = str(caught.value)
    assert str(path) in message and fragment in message
    if "not a number" in fragment:
        assert "curvature_1pm" in message


def test_unknown_name_and_bad_resolution():
    with pytest.raises(InputError, match="shipped: acceleration"):
        load_track("no-such-track")
    with pytest.raises(InputError, match="resolution_m"):
        load_track("endurance", resolution_m=0)
