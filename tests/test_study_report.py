"""`evmdo report`: Markdown tables and PNG figures of a recorded run, and of a sweep."""

from pathlib import Path

import pytest

from evmdo.errors import InputError
from evmdo.study.config import load_study
from evmdo.study.report import write_report
from evmdo.study.runner import run_study
from evmdo.testing import blocked_plugin_manager
from evmdo_test_support import toy_vehicle
from evmdo_test_support.report_pages import page_census

STUDY = Path(__file__).parent / "data" / "toy_study.yaml"
REFERENCE = STUDY.parent / "toy_reference.yaml"  # --set paths are relative to the working directory


@pytest.fixture
def manager():
    return blocked_plugin_manager(toy_vehicle)


@pytest.fixture(scope="module")
def sweep_report(tmp_path_factory) -> Path:
    """A recorded two-member sweep and its report (report.md and report.html, each member's beside), for the tests
    that read it."""
    run = tmp_path_factory.mktemp("sweep")
    config, baseline = load_study(STUDY, ["budget=15"])
    config = config.model_validate({**config.model_dump(), "sweep": {
        "role": "gear", "designs": [{"ratio": 14.0}, {"ratio": 11.9}], "labels": ["r14", "r119"]}})
    run_study(config, baseline, blocked_plugin_manager(toy_vehicle), run, progress=False, workers=1)
    return write_report(run, blocked_plugin_manager(toy_vehicle))


def test_report_of_a_sweep_ranks_its_members(sweep_report):
    text = sweep_report.read_text()
    assert text.index("| r119 |") < text.index("| r14 |")  # 11.9 is the better ratio
    assert (sweep_report.parent / "r14" / "report.md").is_file()


def test_a_sweep_gets_a_page_linking_its_members_pages(sweep_report):
    page = sweep_report.with_suffix(".html").read_text()
    assert page_census(page).tables == 3
    assert 'href="r14/report.html"' in page and (sweep_report.parent / "r14" / "report.html").is_file()


def test_report_of_an_empty_folder_is_an_input_error(manager, tmp_path):
    with pytest.raises(InputError, match="run.sqlite"):
        write_report(tmp_path, manager)


def test_a_named_reference_is_compared_in_the_report(manager, tmp_path):
    config, baseline = load_study(STUDY, ["budget=20", f"reference.path={REFERENCE}", "reference.study=toy_study"])
    run_study(config, baseline, manager, tmp_path, progress=False)
    text = write_report(tmp_path, manager).read_text()
    section = text[text.index("## Against last year's car"):]
    assert "| score | 2025 car baseline | our baseline | 2025 car optimum | our optimum |" in section
    assert "| acceleration | 60 |" in section and "| total | 290.00 |" in section
    assert "| ratio_target | 12.5 |" in section
    assert "Measured at the 2025 event." in section and "**Why they differ.** the toy models nothing real." in section


@pytest.mark.parametrize("override, key", [("reference.path=no_such_file.yaml", "reference.path"),
                                           (f"reference.path={REFERENCE}", "reference.study")])
def test_a_missing_reference_is_an_input_error_at_load(override, key):
    with pytest.raises(InputError, match=key):
        load_study(STUDY, [override, "reference.study=other_study"])


def test_a_sweeps_member_reports_written_on_every_core_are_those_written_one_by_one(manager, tmp_path, monkeypatch):
    from evmdo.study import report_sweep
    from evmdo.study.report_run import write_run_report

    config, baseline = load_study(STUDY, ["budget=15"])
    labels = ["r14", "r119", "r12"]
    config = config.model_validate({**config.model_dump(), "sweep": {
        "role": "gear", "designs": [{"ratio": 14.0}, {"ratio": 11.9}, {"ratio": 12.0}], "labels": labels}})
    run_study(config, baseline, manager, tmp_path / "sweep", progress=False, workers=2)
    monkeypatch.setattr(report_sweep.os, "cpu_count", lambda: 2)
    write_report(tmp_path / "sweep", manager, tmp_path / "parallel")
    for label in labels:
        one_by_one = write_run_report(tmp_path / "sweep" / label, manager, tmp_path / "serial" / label)
        parallel = tmp_path / "parallel" / label
        assert (parallel / "report.md").read_text() == one_by_one.read_text()
        assert (parallel / "report.html").read_bytes() == one_by_one.with_suffix(".html").read_bytes()
        assert sorted(p.name for p in parallel.rglob("*.png")) == sorted(p.name for p in one_by_one.parent.rglob("*.png"))
