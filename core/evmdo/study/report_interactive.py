"""Interactive figures of report.html (plotly, its script inlined): zoom into the convergence and
into any corner of the baseline's and optimum's speed traces.

``report.md`` says where they are; ``report.html`` puts them in place of that paragraph. Without
plotly installed the section says so and the static figures stand alone.

Each figure is written as the plain figure dictionary plotly's own ``go.Figure(...).to_plotly_json()``
gives (arrays as plotly.js typed arrays, the ``plotly_white`` template resolved once per process),
and serialised without plotly's validation: the same JSON in the page, without the validators'
imports, deep copies of the template and checks per figure (tested against the ``go.Figure`` path).
"""

from __future__ import annotations

from functools import cache
from typing import Any

import numpy as np

from ..plotting import BASELINE_COLOUR, OPTIMUM_COLOUR
from .report_context import ReportContext

MARKER = "Zoomable versions of the convergence and of the speed traces are in report.html."
HEIGHT = "430px"
TEMPLATE = "plotly_white"
LAYOUT: dict[str, Any] = {"margin": {"l": 60, "r": 20, "t": 50, "b": 50}, "legend": {"orientation": "h", "y": -0.2},
                          "hovermode": "x unified"}


@cache
def _template() -> dict[str, Any]:
    """The template's full dictionary, as a validated figure carries it (resolved once per process)."""
    import plotly.io

    return plotly.io.templates[TEMPLATE].to_plotly_json()


def _array(values) -> Any:
    """An array as plotly's validators write it: a plotly.js typed array (plotly 6 on), else the array."""
    try:
        from _plotly_utils.utils import to_typed_array_spec
    except ImportError:  # plotly 5 validated arrays stay arrays, written as JSON lists
        return np.asarray(values)
    return to_typed_array_spec(np.asarray(values))


def _figure(data: list[dict[str, Any]], title: str, xaxis: str, yaxis: str) -> dict[str, Any]:
    layout = {**LAYOUT, "template": _template(), "title": {"text": title}, "xaxis": {"title": {"text": xaxis}},
              "yaxis": {"title": {"text": yaxis}}}
    return {"data": data, "layout": layout}


def _convergence(context: ReportContext) -> dict[str, Any]:
    # ReportContext.scores, without parsing the rows; any other context (its rows) works too
    rows = context.scores if hasattr(context, "scores") else context.rows
    scores = np.array([r["score"] if r["feasible"] and r["score"] is not None else np.nan for r in rows], float)
    best = np.fmax.accumulate(np.nan_to_num(scores, nan=-np.inf)) if scores.size else scores
    evaluations = np.arange(1, scores.size + 1)
    data = [{"type": "scatter", "x": _array(evaluations), "y": _array(scores), "mode": "markers",
             "name": "feasible evaluation", "marker": {"color": BASELINE_COLOUR, "size": 5}},
            {"type": "scatter", "x": _array(evaluations), "y": _array(np.where(np.isfinite(best), best, np.nan)),
             "mode": "lines", "name": "best feasible so far", "line": {"color": OPTIMUM_COLOUR, "width": 2.5}}]
    return _figure(data, f"Convergence: {context.config.name}", "evaluation number", "objective, points")


def _speed(event: str, baseline, optimum) -> dict[str, Any]:
    data = []
    for trace, name, colour, width in ((baseline, "baseline", BASELINE_COLOUR, 3.5), (optimum, "optimum", OPTIMUM_COLOUR, 1.5)):
        data.append({"type": "scatter", "x": _array(np.round(trace.distance_m, 2)),
                     "y": _array(np.round(np.asarray(trace.speed_mps) * 3.6, 2)), "mode": "lines", "name": name,
                     "line": {"color": colour, "width": width}, "opacity": 0.75 if width > 2 else 1})
    return _figure(data, f"{event}: speed along the course (drag to zoom, double-click to reset)",
                   "distance, m", "speed, km/h")


def interactive_figures(context: ReportContext) -> list[tuple[str, dict[str, Any]]]:
    """(name, plotly figure dictionary) of each interactive figure: the convergence, then each event's speed."""
    figures = [("convergence", _convergence(context))]
    if context.best is not None:
        baseline, optimum = context.simulated()
        for event, trace in (baseline.traces or {}).items():
            other = (optimum.traces or {}).get(event)
            if other is not None and np.ptp(trace.speed_mps) > 0:
                figures.append((f"speed_{event}", _speed(event, trace, other)))
    return figures


def prepare_interactive() -> None:
    """Import plotly and resolve its template now (a third of a second the first report would pay)."""
    try:
        import plotly.io  # noqa: F401
        from plotly.offline import get_plotlyjs  # noqa: F401
    except ImportError:
        return
    _template()
    _array([0.0])


def interactive_blocks(context: ReportContext) -> list[str]:
    """The HTML of each interactive figure, plotly.js first (inlined once: the page stays offline)."""
    try:
        import plotly.io
        from plotly.offline import get_plotlyjs
    except ImportError:
        return []
    blocks = [f"<script>{get_plotlyjs()}</script>"]
    blocks += [f'<div class="interactive" data-interactive="{name}">'
               + plotly.io.to_html(figure, full_html=False, include_plotlyjs=False, div_id=f"interactive-{name}",
                                   default_height=HEIGHT, config={"displaylogo": False}, validate=False)
               + "</div>" for name, figure in interactive_figures(context)]
    return blocks


def interactive_section(context: ReportContext) -> list[str]:
    """A section builder: the heading and the paragraph report.html replaces by the figures."""
    context.html_blocks = interactive_blocks(context)
    if not context.html_blocks:
        return ["## Interactive figures", "plotly is not installed: report.html shows the static figures only."]
    return ["## Interactive figures", MARKER]
