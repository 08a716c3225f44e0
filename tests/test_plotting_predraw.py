"""save_figure skips the draw matplotlib's savefig makes before saving a figure already laid out by
``tight_layout()`` (a layout with nothing left to do): the same files, byte for byte, with one draw
per file instead of two. A figure with a live layout engine is still laid out when saved."""

import numpy as np
import pytest
from matplotlib.figure import Figure
from matplotlib.layout_engine import ConstrainedLayoutEngine

from evmdo.plotting import RASTER_DPI, _metadata, pyplot, save_figure


def _figure():
    """The kinds of figure the reports draw: a coloured track beside a trace, twin axes, a shared axis,
    a legend placed at the best spot, bar labels."""
    plt = pyplot()
    figure, axes = plt.subplots(2, 2, figsize=(9, 6), gridspec_kw={"width_ratios": [1.6, 1]})
    distance = np.linspace(0, 1500, 3000)
    axes[0, 0].plot(distance, 60 + 50 * np.sin(distance / 30), label="speed")
    axes[0, 0].fill_between(distance, np.sin(distance / 7), 0, where=np.sin(distance / 7) > 0, alpha=0.6, label="faster")
    axes[0, 0].legend(loc="upper center", ncol=2)
    angle = np.linspace(0, 2 * np.pi, 400)
    points = np.column_stack([np.cos(angle), np.sin(2 * angle)]).reshape(-1, 1, 2)
    from matplotlib.collections import LineCollection

    lines = LineCollection(np.concatenate([points[:-1], points[1:]], axis=1), cmap="plasma", linewidths=3)
    lines.set_array(angle[1:])
    axes[0, 1].add_collection(lines)
    figure.colorbar(lines, ax=axes[0, 1], label="speed, km/h")
    axes[0, 1].plot(1, 0, "k>", label="start")
    axes[0, 1].legend(loc="best")
    axes[0, 1].set_aspect("equal")
    axes[0, 1].autoscale_view()
    bars = axes[1, 0].bar(np.arange(1, 9), np.linspace(300, 340, 8))
    axes[1, 0].bar_label(bars, fmt="%.0f", fontsize=7)
    twin = axes[1, 0].twinx()
    twin.plot(np.arange(0, 9), np.linspace(100, 20, 9), "o-")
    axes[1, 1].scatter(*np.random.default_rng(0).normal(size=(2, 500)), s=3, rasterized=True)
    axes[1, 1].set_title("a title\non two lines")
    figure.tight_layout()
    return figure


def _draws(monkeypatch) -> list[int]:
    counted = [0]
    draw = Figure.draw

    def counting(self, renderer):
        counted[0] += 1
        return draw(self, renderer)

    monkeypatch.setattr(Figure, "draw", counting)
    return counted


@pytest.mark.parametrize("file_format", ["png", "svg", "pdf"])
def test_the_same_file_as_matplotlibs_savefig_with_one_draw(tmp_path, monkeypatch, file_format):
    reference = _figure()
    reference.savefig(tmp_path / f"reference.{file_format}", dpi=RASTER_DPI, format=file_format,
                      metadata=_metadata(file_format),
                      **({"pil_kwargs": {"compress_level": 3}} if file_format == "png" else {}))
    pyplot().close(reference)
    draws = _draws(monkeypatch)
    [saved] = save_figure(_figure(), tmp_path, "saved", [file_format])
    assert draws[0] == 1  # savefig's own draw before saving (two in all) is skipped
    assert saved.read_bytes() == (tmp_path / f"reference.{file_format}").read_bytes()


def test_a_live_layout_engine_still_lays_the_figure_out(tmp_path, monkeypatch):
    figure, axis = pyplot().subplots(figsize=(5, 3), layout="constrained")
    axis.plot([0, 1], [0, 1e6])
    axis.set_ylabel("a long label, to move the axes")
    draws = _draws(monkeypatch)
    save_figure(figure, tmp_path, "constrained")
    assert isinstance(figure.get_layout_engine(), ConstrainedLayoutEngine) and draws[0] == 2


def test_a_reports_figures_are_the_same_files_as_with_the_extra_draw(tmp_path, monkeypatch):
    from evmdo.study.report import write_report
    from evmdo_test_support.report_pages import recorded_toy_run, toy_manager

    run = recorded_toy_run(tmp_path / "run")
    faster = write_report(run, toy_manager(), tmp_path / "faster").parent
    monkeypatch.setattr("evmdo.plotting._drop_finished_layout", lambda figure: None)
    former = write_report(run, toy_manager(), tmp_path / "former").parent
    figures = sorted(path.relative_to(faster) for path in faster.rglob("*.png"))
    assert figures and figures == sorted(path.relative_to(former) for path in former.rglob("*.png"))
    assert all((faster / name).read_bytes() == (former / name).read_bytes() for name in figures)
