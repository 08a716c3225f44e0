"""Saving figures: the file formats a team asks for (``--format png,svg,pdf``) at review resolution.

The core and the plugins save every figure through :func:`save_figure`, so one option gives the
same formats everywhere and every raster figure is sharp enough to project in a design review.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable, Sequence
from functools import cache
from pathlib import Path
from typing import Any, NamedTuple, TypeVar

from .errors import InputError

FIGURE_FORMATS = ("png", "svg", "pdf")
DEFAULT_FORMATS: tuple[str, ...] = ("png",)
RASTER_DPI = 160  # PNG resolution: a 7 in wide figure is 1120 px, sharp on a projector
# zlib level of PNG files (lossless at any level): 3 instead of Pillow's 6 saves about a third of a
# figure's save time (25 of 88 ms for a 1280 x 800 figure) for files about a fifth larger
PNG_COMPRESS_LEVEL = 3

# Colours with a meaning, shared by every figure so a reviewer reads them once.
BASELINE_COLOUR = "#7f7f7f"
OPTIMUM_COLOUR = "#1f77b4"



class PlotJob(NamedTuple):
    """One figure to draw: ``draw()`` writes its files and returns them; ``cost`` (relative) lets a report
    that draws figures on two cores start the costliest first."""

    cost: float
    draw: Callable[[], list[Path]]


Parts = TypeVar("Parts")
#: Whether :func:`reused_figure` keeps figures for the next one of their kind (tests switch it off
#: to draw the reference: a fresh figure for every call)
REUSE_FIGURES = True
MAX_KEPT_FIGURES = 32  # kinds kept per process, the least recently drawn dropped first (a figure is a few MB)
_KEPT_FIGURES: dict[Hashable, Any] = {}

@cache
def pyplot():
    """matplotlib's pyplot on the file backend, with the house style; imported on first use. Modules
    that draw take pyplot from here, so that their first figure has the house style too.

    A command that draws nothing (a study without ``--report``, ``--version``, a one-line error) then
    never pays matplotlib's import, about half a second per process.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.rcParams.update({"axes.spines.top": False, "axes.spines.right": False, "axes.titleweight": "bold",
                         "svg.hashsalt": "evmdo",  # stable SVG ids: the same figure twice is the same file
                         # laid out at the resolution its files are drawn at: tight_layout then measures
                         # the texts the PNG draws (at 100 dpi it measured them once more, at another size)
                         "figure.dpi": RASTER_DPI})
    return plt


def reused_figure(kind: Hashable, build: Callable[[], Parts]) -> Parts:
    """The figure of ``kind`` this process built before (its axes, labels and fixed artists, from
    ``build()``), else a new one: the caller then sets the data and texts that change.

    A sweep's member reports and a report's figures of one kind (the speed difference of each event)
    have the same axes, labels and legends: building them once saves a new figure's axes, its ticks
    (each tick is four artists, copied from the axis' first) and its fixed artists, a third of such a
    figure's cost. ``kind`` must name everything ``build`` depends on. The caller resets what the last
    one changed (:func:`tight_layout`, ``relim``), so the file is byte for byte the fresh figure's (tested).
    """
    if not REUSE_FIGURES:
        return build()
    parts = _KEPT_FIGURES.pop(kind) if kind in _KEPT_FIGURES else build()
    _KEPT_FIGURES[kind] = parts  # the most recently drawn last
    while len(_KEPT_FIGURES) > MAX_KEPT_FIGURES:
        del _KEPT_FIGURES[next(iter(_KEPT_FIGURES))]
    return parts


def remove_artists(artists: list) -> None:
    """Take the last figure's artists off a kept figure (those still on it: a drawing that failed half
    way may have removed some) and empty the list."""
    for artist in artists:
        if artist.axes is not None:
            artist.remove()
    artists.clear()


def new_figure(**subplots: Any):
    """A figure outside pyplot's registry (it stays alive while a caller keeps it) and its axes:
    ``plt.subplots``' figure, drawn the same, with the house style."""
    from matplotlib.figure import Figure

    pyplot()  # the house style, before the figure reads it
    figsize = subplots.pop("figsize", None)
    figure = Figure(figsize=figsize)
    return figure, figure.subplots(**subplots)


def tight_layout(figure) -> None:
    """``figure.tight_layout()`` from a new figure's subplot parameters, so that a kept figure
    (:func:`reused_figure`) is laid out where a fresh one would be, not from its last layout."""
    from matplotlib.figure import SubplotParams

    defaults = SubplotParams()  # rcParams' figure.subplot.*, as a new figure reads them
    figure.subplots_adjust(left=defaults.left, right=defaults.right, bottom=defaults.bottom, top=defaults.top,
                           wspace=defaults.wspace, hspace=defaults.hspace)
    figure.tight_layout()


def warm_up() -> None:
    """Draw a small figure into memory: loads the Agg renderer and the regular and bold fonts,
    which a process's first saved figure would otherwise load."""
    import io

    figure, axes = new_figure(figsize=(2.0, 1.5))
    axes.plot([0.0, 1.0], [0.0, 1.0], label="a line")
    axes.set_title("a title")
    axes.legend(fontsize=8)
    figure.tight_layout()
    figure.savefig(io.BytesIO(), format="png", dpi=RASTER_DPI, pil_kwargs={"compress_level": PNG_COMPRESS_LEVEL})


def __getattr__(name: str) -> Any:
    """``from evmdo.plotting import plt`` still works, importing pyplot then."""
    if name == "plt":
        return pyplot()
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def parse_formats(raw: str | Sequence[str] | None, key: str = "--format") -> tuple[str, ...]:
    """``"png,svg"`` (or a list) as a checked tuple of formats; the default (PNG) when empty."""
    if raw is None:
        return DEFAULT_FORMATS
    items = raw.split(",") if isinstance(raw, str) else list(raw)
    formats = tuple(dict.fromkeys(item.strip().lower().lstrip(".") for item in items if item.strip()))
    unknown = [f for f in formats if f not in FIGURE_FORMATS]
    if unknown:
        given = raw if isinstance(raw, str) else ",".join(raw)
        raise InputError(f"unknown figure format {unknown[0]!r} in {given!r}; formats are {', '.join(FIGURE_FORMATS)}",
                         key=key, value=given)
    return formats or DEFAULT_FORMATS


def save_figure(figure, directory: Path, stem: str, formats: Sequence[str] = DEFAULT_FORMATS) -> list[Path]:
    """Save ``figure`` as ``directory/stem.<format>`` in every format, close it, return the files."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    _drop_finished_layout(figure)
    written = []
    for file_format in formats or DEFAULT_FORMATS:
        path = directory / f"{stem}.{file_format}"
        options = {"pil_kwargs": {"compress_level": PNG_COMPRESS_LEVEL}} if file_format == "png" else {}
        figure.savefig(path, dpi=RASTER_DPI, format=file_format, metadata=_metadata(file_format), **options)
        written.append(path)
    pyplot().close(figure)
    return written


def _drop_finished_layout(figure) -> None:
    """Drop the placeholder layout engine ``figure.tight_layout()`` leaves behind.

    While a figure has any layout engine, ``savefig`` first draws the whole figure without rendering
    it, to run the engine; the placeholder's layout does nothing (``tight_layout`` has already placed
    the axes), so that draw, a quarter to a third of a save, is wasted. Without it the file is byte for
    byte the same (tested). A live engine (``layout="constrained"``) is kept: it still lays out.
    """
    import matplotlib
    from matplotlib.layout_engine import PlaceHolderLayoutEngine

    automatic = matplotlib.rcParams["figure.autolayout"] or matplotlib.rcParams["figure.constrained_layout.use"]
    if isinstance(figure.get_layout_engine(), PlaceHolderLayoutEngine) and not automatic:
        figure.set_layout_engine(None)  # with neither rc setting, None is "no engine"


def _metadata(file_format: str) -> dict[str, str | None]:
    """No creation date in the file, so a figure that did not change is byte for byte the same file."""
    if file_format == "svg":
        return {"Date": None}
    if file_format == "pdf":
        return {"CreationDate": None}
    return {}
