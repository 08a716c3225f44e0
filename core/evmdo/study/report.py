"""``evmdo report RUN_DIR``: the Markdown, HTML and figure report of a recorded study or of a sweep of studies."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from ..plotting import DEFAULT_FORMATS
from ..plugins import EvmdoPluginManager
from .report_run import prepare_report, write_run_report
from .report_sweep import write_sweep_report


def write_report(run_dir: Path, manager: EvmdoPluginManager, output: Path | None = None,
                 formats: Sequence[str] = DEFAULT_FORMATS) -> Path:
    """Write ``report.md``, ``report.html`` and the figures (in ``formats``) into ``output`` (default:
    ``run_dir``, which is only read); returns the Markdown file's path."""
    run_dir = Path(run_dir)
    if (run_dir / "sweep.json").is_file():
        return write_sweep_report(run_dir, manager, output, formats=formats)
    return write_run_report(run_dir, manager, output, formats)


__all__ = ["prepare_report", "write_report"]
