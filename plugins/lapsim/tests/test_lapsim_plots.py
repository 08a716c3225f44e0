"""The lapsim's figures: one file per figure and format, maps coloured by speed, the g-g envelope
from the car's own tables, and `evmdo lapsim --plot` saying where the files went."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from evmdo.cli.main import main
from evmdo_lapsim import events as ev
from evmdo_lapsim.baseline import baseline_assembly
from evmdo_lapsim.plots_vehicle import STANDARD_GRAVITY, friction_envelope
from evmdo_lapsim.simulator import LapSim, Prepared
from evmdo_lapsim.synthetic import arcs, straight
from evmdo_lapsim.tracks import Track

LAP = arcs([(60, 0), (28.6, 9.1), (40, 0), (20, 15), (20, -15), (50, 0), (62.8, 20)], closed=True, name="short")
SHORT_LAP = Track(name="short lap", segment_length_m=LAP.segment_length_m, curvature_1pm=LAP.curvature_1pm, closed=True)
BASELINE = str(Path(__file__).resolve().parents[3] / "examples" / "baseline.yaml")
FIGURES = {"speed_acceleration", "skidpad", "speed_autocross", "speed_endurance", "gg_diagram", "endurance_energy_per_lap"}


@pytest.fixture(scope="module")
def simulated():
    simulator = LapSim(track_loader=lambda name, resolution_m=None: straight(75.0) if name == "acceleration" else SHORT_LAP)
    assembly = baseline_assembly()
    return simulator, assembly, simulator.simulate(assembly, None, traces=True)


@pytest.fixture(scope="module")
def written(simulated, tmp_path_factory):
    """Every figure in every format, drawn once for the tests that read them (each figure is drawn
    once and saved in each format, so an SVG here is the one a write of SVGs alone makes)."""
    simulator, assembly, result = simulated
    folder = tmp_path_factory.mktemp("plots")
    return folder, simulator.write_plots(assembly, result, folder, formats=("png", "svg", "pdf"))


def test_every_figure_in_every_format(written):
    _, paths = written
    assert {(p.stem, p.suffix) for p in paths} == {(name, suffix) for name in FIGURES for suffix in (".png", ".svg", ".pdf")}
    assert all(path.stat().st_size > 5000 for path in paths)


def test_course_figures_carry_a_map_coloured_by_speed(simulated, written):
    _, _, result = simulated
    folder, _ = written
    endurance = (folder / "speed_endurance.svg").read_text()
    assert "coloured by speed, running lap" in endurance and "speed, km/h" in endurance
    assert "cornering limit" in endurance and "eq. 3." not in endurance  # legends in words
    skidpad = (folder / "skidpad.svg").read_text()
    assert f"{result.events.skidpad.speed_kmh:.1f} km/h held constant" in skidpad
    assert f"lap {result.events.skidpad.time_s:.3f} s" in skidpad
    energy = (folder / "endurance_energy_per_lap.svg").read_text()
    assert "state of charge" in energy and "Wh left" in energy


def test_the_envelope_reaches_the_skidpad_point():
    """The envelope at the skid-pad speed ends at the lateral acceleration the skid pad runs at."""
    assembly = baseline_assembly()
    simulator = LapSim()
    prepared = Prepared(assembly, simulator.settings, simulator.compiled)
    skidpad, _ = ev.skidpad(prepared.events, simulator.settings.skidpad_radius_m)
    speed = skidpad.speed_kmh / 3.6
    lateral, longitudinal = friction_envelope(prepared.events, speed)
    assert lateral.max() == pytest.approx(speed**2 / simulator.settings.skidpad_radius_m / STANDARD_GRAVITY, rel=0.02)
    assert lateral.min() == pytest.approx(-lateral.max())
    assert longitudinal.max() > 1.0 and longitudinal.min() < -1.0  # drives and brakes at over 1 g on slicks
    assert np.allclose(longitudinal[:lateral.size // 2], longitudinal[lateral.size // 2:][::-1])  # left = right


def test_lapsim_plot_says_where_the_files_went(tmp_path, capsys):
    folder = tmp_path / "plots"
    assert main(["lapsim", BASELINE, "--events", "acceleration,skidpad", "--plot", str(folder),
                 "--format", "png,svg"]) == 0
    out = capsys.readouterr().out
    assert f"6 plots written to {folder}: speed_acceleration.png, speed_acceleration.svg, skidpad.png" in out
    assert (folder / "gg_diagram.svg").is_file()


def test_an_unknown_format_is_one_line_exit_2(tmp_path, capsys):
    assert main(["lapsim", BASELINE, "--plot", str(tmp_path), "--format", "png,tiff"]) == 2
    assert "'tiff'" in capsys.readouterr().err
