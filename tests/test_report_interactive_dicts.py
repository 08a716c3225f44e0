"""report.html's interactive figures are built as plain figure dictionaries and serialised without
plotly's validation: the JSON in the page equals what the former ``go.Figure`` path wrote."""

import json
from types import SimpleNamespace

import numpy as np
import pytest

from evmdo.plotting import BASELINE_COLOUR, OPTIMUM_COLOUR
from evmdo.study import report_interactive

go = pytest.importorskip("plotly.graph_objects", reason="plotly (a dependency of evmdo) is not installed")
pio = pytest.importorskip("plotly.io")

# The former go.Figure path, verbatim: the reference the dictionaries must reproduce.
OLD_LAYOUT = {"template": "plotly_white", "margin": {"l": 60, "r": 20, "t": 50, "b": 50},
              "legend": {"orientation": "h", "y": -0.2}, "hovermode": "x unified"}


def old_convergence(context):
    scores = np.array([r["score"] if r["feasible"] and r["score"] is not None else np.nan for r in context.rows], float)
    best = np.fmax.accumulate(np.nan_to_num(scores, nan=-np.inf)) if scores.size else scores
    evaluations = np.arange(1, scores.size + 1)
    figure = go.Figure()
    figure.add_scatter(x=evaluations, y=scores, mode="markers", name="feasible evaluation",
                       marker={"color": BASELINE_COLOUR, "size": 5})
    figure.add_scatter(x=evaluations, y=np.where(np.isfinite(best), best, np.nan), mode="lines",
                       name="best feasible so far", line={"color": OPTIMUM_COLOUR, "width": 2.5})
    figure.update_layout(title=f"Convergence: {context.config.name}", xaxis_title="evaluation number",
                         yaxis_title="objective, points", **OLD_LAYOUT)
    return figure


def old_speed(event, baseline, optimum):
    figure = go.Figure()
    for trace, name, colour, width in ((baseline, "baseline", BASELINE_COLOUR, 3.5), (optimum, "optimum", OPTIMUM_COLOUR, 1.5)):
        figure.add_scatter(x=np.round(trace.distance_m, 2), y=np.round(np.asarray(trace.speed_mps) * 3.6, 2),
                           mode="lines", name=name, line={"color": colour, "width": width}, opacity=0.75 if width > 2 else 1)
    figure.update_layout(title=f"{event}: speed along the course (drag to zoom, double-click to reset)",
                         xaxis_title="distance, m", yaxis_title="speed, km/h", **OLD_LAYOUT)
    return figure


def trace(rng, points):
    distance = np.cumsum(rng.uniform(0.2, 0.8, points))
    return SimpleNamespace(distance_m=list(distance), speed_mps=list(rng.uniform(5.0, 30.0, points)))


@pytest.fixture
def context():
    rng = np.random.default_rng(3)
    rows = [{"score": float(rng.uniform(-600, -500)) if i % 7 else None, "feasible": i % 5 != 0} for i in range(300)]
    baseline = SimpleNamespace(traces={"endurance": trace(rng, 900), "acceleration": trace(rng, 150),
                                       "skidpad": SimpleNamespace(distance_m=[0.0, 1.0], speed_mps=[12.0, 12.0])})
    optimum = SimpleNamespace(traces={name: trace(rng, len(t.distance_m)) if name != "skidpad" else t
                                      for name, t in baseline.traces.items()})
    return SimpleNamespace(rows=rows, config=SimpleNamespace(name="toy"), best={"total_score": 1.0},
                           simulated=lambda: (baseline, optimum))


def as_json(figure) -> dict:
    return json.loads(pio.to_json(figure, validate=False))


def test_the_figures_equal_the_go_figure_paths_json(context):
    figures = dict(report_interactive.interactive_figures(context))
    baseline, optimum = context.simulated()
    assert list(figures) == ["convergence", "speed_endurance", "speed_acceleration"]  # constant-speed skid pad left out
    assert as_json(figures["convergence"]) == json.loads(pio.to_json(old_convergence(context)))
    for event in ("endurance", "acceleration"):
        expected = json.loads(pio.to_json(old_speed(event, baseline.traces[event], optimum.traces[event])))
        assert as_json(figures[f"speed_{event}"]) == expected


def test_a_run_without_an_optimum_has_the_convergence_only(context):
    context.best = None
    assert [name for name, _ in report_interactive.interactive_figures(context)] == ["convergence"]


def test_the_blocks_hold_each_figure_once_after_plotlyjs(context):
    blocks = report_interactive.interactive_blocks(context)
    assert blocks[0].startswith("<script>") and len(blocks) == 4
    assert [b.count("Plotly.newPlot") for b in blocks[1:]] == [1, 1, 1]
    assert 'data-interactive="speed_endurance"' in blocks[2] and '"plotly_white"' not in blocks[2]  # the template resolved
