"""The lapsim's figures drawn in a figure kept from another car's (``evmdo.plotting.reused_figure``, as
a sweep's member reports and a report's courses draw them) are the files a fresh figure gives, byte
for byte, in PNG and SVG."""

from __future__ import annotations

import pytest

import evmdo.plotting as plotting
from evmdo_lapsim.baseline import baseline_assembly
from evmdo_lapsim.simulator import LapSim
from evmdo_lapsim.synthetic import arcs, straight
from evmdo_lapsim.tracks import Track

LAP = arcs([(60, 0), (28.6, 9.1), (40, 0), (20, 15), (20, -15), (50, 0), (62.8, 20)], closed=True, name="short")
SHORT_LAP = Track(name="reused lap", segment_length_m=LAP.segment_length_m, curvature_1pm=LAP.curvature_1pm, closed=True)
FORMATS = ("png", "svg")


@pytest.fixture(scope="module")
def two_cars():
    simulator = LapSim(track_loader=lambda name, resolution_m=None: straight(75.0) if name == "acceleration" else SHORT_LAP)
    slower = baseline_assembly(power_limit_W=60000.0, endurance_power_limit_W=52000.0)
    pack = slower.components["accumulator"]
    heavier = pack.model_copy(update={"battery": pack.battery.model_copy(update={"mass_kg": 80.0})})
    cars = [baseline_assembly(), slower.model_copy(update={"components": {**slower.components, "accumulator": heavier}})]
    return simulator, [(car, simulator.simulate(car, None, traces=True)) for car in cars]


def _files(paths):
    return {(path.stem, path.suffix): path.read_bytes() for path in paths}


def test_a_figure_kept_from_another_car_draws_the_fresh_figures_file(two_cars, tmp_path, monkeypatch):
    simulator, [(first, first_result), (second, second_result)] = two_cars
    monkeypatch.setattr(plotting, "_KEPT_FIGURES", {})
    before = _files(simulator.write_plots(first, first_result, tmp_path / "first", formats=FORMATS))
    kept = dict(plotting._KEPT_FIGURES)
    reused = _files(simulator.write_plots(second, second_result, tmp_path / "reused", formats=FORMATS))
    assert len(kept) == 6 and plotting._KEPT_FIGURES == kept  # every figure drawn in the first car's
    monkeypatch.setattr(plotting, "REUSE_FIGURES", False)
    fresh = _files(simulator.write_plots(second, second_result, tmp_path / "fresh", formats=FORMATS))
    assert plotting._KEPT_FIGURES == kept  # nothing kept with reuse off
    assert set(reused) == set(fresh) == set(before) and len(fresh) == 12
    assert all(reused[name] == fresh[name] for name in fresh)
    assert [name for name in fresh if before[name] == fresh[name]] == []  # the second car's data, not the first's


def test_plot_jobs_draw_the_figures_of_write_plots_in_its_order(two_cars, tmp_path):
    simulator, [(car, result), _] = two_cars
    jobs = simulator.plot_jobs(car, result, tmp_path / "jobs")
    assert len(jobs) == 6 and all(job.cost > 0 for job in jobs)
    drawn = [path for job in jobs for path in job.draw()]
    assert [path.name for path in drawn] == [path.name for path in simulator.write_plots(car, result, tmp_path / "all")]
