"""``evmdo report RUN_DIR``: the Markdown, HTML and figure report of a recorded study or of a sweep of studies."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from ..plotting import DEFAULT_FORMATS
from ..plugins import EvmdoPluginManager
from .report_run import write_run_report
from .report_sweep import write_sweep_report


def write_report(run_dir: Path, manager: EvmdoPluginManager, output: Path | None = None,
                 formats: Sequence[str] = DEFAULT_FORMATS) -> Path:
    """Write ``report.md``, ``report.html`` and the figures (in ``formats``) into ``output`` (default:
    ``run_dir``, which is only read); returns the Markdown file's path."""
    run_dir = Path(run_dir)
    if (run_dir / "sweep.json").is_file():
        return write_sweep_report(run_dir, manager, output, formats=formats)
    return write_run_report(run_dir, manager, output, formats)


def prepare_report() -> None:
    """Load now what a process's first report would load on its way: plotly and its template (for
    report.html's interactive figures), matplotlib's Agg renderer and the fonts (a small figure
    drawn into memory). ``evmdo study --report``'s report process calls it while the study runs, so
    that after the study its report costs what a second report in a process costs (tested: the same files)."""
    from ..plotting import warm_up
    from .report_interactive import prepare_interactive

    prepare_interactive()
    warm_up()
