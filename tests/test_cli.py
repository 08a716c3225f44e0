"""The CLI: --json prints only JSON, bad input is one line with exit code 2 and no traceback.

Most commands run in this process (their behaviour is the point); a few run as ``python -m
evmdo.cli.main`` to show the process boundary itself: only JSON on stdout, exit code 2, one
stderr line and no traceback from a real process.
"""

import json
import subprocess
import sys

import pytest

from evmdo.cli.main import main
from evmdo.io import apply_overrides
from evmdo_test_support.in_process import in_process_cli


def run_cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "evmdo.cli.main", *args], capture_output=True, text=True, timeout=300)


@pytest.fixture
def cli(capsys):
    """``evmdo ARGS`` in this process with the installed plugins: (exit code, stdout, stderr)."""
    return in_process_cli(capsys)


def test_plugins_json_is_machine_readable():
    result = run_cli("plugins", "--json")
    assert result.returncode == 0, result.stderr
    names = {row["name"] for row in json.loads(result.stdout)}
    assert {"aero", "accumulator", "geartrain", "lapsim"} <= names


def test_schema_exports_every_contract(tmp_path, cli):
    code, out, err = cli("schema", "--json")
    assert code == 0, err
    schemas = json.loads(out)
    for name in ("SubsystemSpec", "Targets", "Response", "AeroMap", "MotorLoadSpectrum", "StudyConfig"):
        assert schemas[name]["additionalProperties"] is False
        assert all("description" in field for field in schemas[name]["properties"].values()), name
    assert main(["schema", "Targets", "--output", str(tmp_path)]) == 0
    assert json.loads((tmp_path / "Targets.schema.json").read_text())["title"] == "Targets"


@pytest.mark.parametrize("content, expected", [
    (None, "file not found"),
    ("aero: [unclosed", "malformed YAML"),
    ("- a list", "expected a mapping"),
])
def test_bad_files_are_one_line_errors(tmp_path, cli, content, expected):
    path = tmp_path / "vehicle.yaml"
    if content is not None:
        path.write_text(content)
    code, _, err = cli("lapsim", str(path))
    assert code == 2
    assert err.count("\n") == 1 and expected in err and "Traceback" not in err
    assert str(path) in err


def test_a_bad_file_from_a_real_process_is_one_line_with_exit_2(tmp_path):
    path = tmp_path / "vehicle.yaml"
    path.write_text("aero: [unclosed")
    result = run_cli("lapsim", str(path))
    assert result.returncode == 2 and result.stdout == ""
    assert result.stderr.count("\n") == 1 and "malformed YAML" in result.stderr and "Traceback" not in result.stderr
    assert str(path) in result.stderr


def test_unknown_subsystem_is_one_line(cli):
    code, _, err = cli("subsystem", "suspension", "spec")
    assert code == 2 and "no subsystem 'suspension'" in err and err.count("\n") == 1


def test_study_errors_name_file_key_and_value(tmp_path, cli):
    study = tmp_path / "study.yaml"
    study.write_text("name: s\nbaseline: nowhere.yaml\nobjective: {acceleration: 1}\nvariables: []\nsubsystems: {}\nbugdet: 3\n")
    code, _, err = cli("study", str(study))
    assert code == 2 and str(study) in err and "bugdet" in err


def test_study_wrong_type_names_the_key(tmp_path):
    study = tmp_path / "study.yaml"
    study.write_text("extends: %s\nbudget: many\n" % (
        __import__("pathlib").Path(__file__).parent / "data" / "toy_study.yaml"))
    result = run_cli("study", str(study))  # a study's bad input from a real process: exit 2, the key and value named
    assert result.returncode == 2 and "budget" in result.stderr and "'many'" in result.stderr


def test_overrides_set_nested_keys():
    data = {"aero": {"alpha_f3_deg": 0}}
    apply_overrides(data, ["aero.alpha_f3_deg=4", "powertrain.endurance_power_limit_W=70000"])
    assert data == {"aero": {"alpha_f3_deg": 4}, "powertrain": {"endurance_power_limit_W": 70000}}


def test_bad_override_is_an_input_error():
    assert main(["lapsim", "examples/baseline.yaml", "--set", "novalue"]) == 2


def test_plugins_add_top_level_command_groups():
    from pathlib import Path
    from types import SimpleNamespace

    from evmdo.cli.commands_core import plugin_command
    from evmdo.cli.parser import build_parser, parse
    from evmdo.commands import PluginCommand
    from evmdo.errors import InputError
    from evmdo.hookspecs import hookimpl
    from evmdo.testing import blocked_plugin_manager

    def add_who(parser):
        parser.add_argument("who")

    @hookimpl
    def evmdo_register_commands(register):
        register(PluginCommand(group="greet", name="say", help="say hello", run=lambda a: {"hello": a.who},
                               add_arguments=add_who, top_level=True))
        register(PluginCommand(group="lapsim", name="x", help="may not shadow a core command",
                               run=lambda a: None, top_level=True))
        register(PluginCommand(group="greet", name="nested", help="under evmdo subsystem", run=lambda a: None))

    manager = blocked_plugin_manager(SimpleNamespace(evmdo_register_commands=evmdo_register_commands))
    args = parse(build_parser(manager), ["greet", "say", "world", "--json"])
    assert plugin_command(args, manager)[0] == {"hello": "world"}
    assert build_parser(manager).parse_args(["lapsim", "car.yaml"]).vehicle == Path("car.yaml")  # still the core's
    with pytest.raises(InputError, match="invalid choice: 'nested'"):  # a subsystem command is not top-level
        parse(build_parser(manager), ["greet", "nested"])


ACCUMULATOR_BASELINE = ("cell: TP6000\nn_parallel: 2\nn_bundles_width: 3\nn_bundles_length: 8\n"
                        "n_modules_width: 2\nn_modules_length: 3\n")
THESIS_GEARS = ("dp1: 24\ndp2: 24\nn1: 21\nn2: 51\nn3: 18\nn4: 90\nfw1_in: 0.33\nfw2_in: 0.52\nring_output: false\n"
                "options: {overload_factor: 1, reliability_factor: 1, bending_safety_factor: 1, contact_safety_factor: 1}\n")


def test_evaluate_takes_the_options_an_optimize_file_sends(tmp_path, capsys):
    design = tmp_path / "pack.yaml"
    design.write_text(ACCUMULATOR_BASELINE)
    assert main(["subsystem", "accumulator", "evaluate", str(design), "--json"]) == 0
    ruled = json.loads(capsys.readouterr().out)
    design.write_text(ACCUMULATOR_BASELINE + "options: {rules: none}\n")
    assert main(["subsystem", "accumulator", "evaluate", str(design), "--json"]) == 0
    free = json.loads(capsys.readouterr().out)
    assert "segment_voltage_V" in ruled["constraints"] and "segment_voltage_V" not in free["constraints"]
    gears = tmp_path / "gears.yaml"
    gears.write_text(THESIS_GEARS)
    assert main(["subsystem", "geartrain", "evaluate", str(gears), "--json"]) == 0
    nominal = json.loads(capsys.readouterr().out)
    gears.write_text(THESIS_GEARS.split("options")[0])
    assert main(["subsystem", "geartrain", "evaluate", str(gears), "--json"]) == 0
    default = json.loads(capsys.readouterr().out)
    assert nominal["feasible"] and not default["feasible"]  # table 5.7 acceleration lacks the default margins
    assert nominal["outputs"]["worst_damage_pct"] < default["outputs"]["worst_damage_pct"]


@pytest.mark.parametrize("subsystem, design, options, key", [
    ("accumulator", ACCUMULATOR_BASELINE, "{rules: fsae_1999}", "rules"),
    ("accumulator", ACCUMULATOR_BASELINE, "{include_non_cell_mass: true, non_cell_mass_per_module_kg: -1}",
     "non_cell_mass_per_module_kg"),
    ("geartrain", THESIS_GEARS.split("options")[0], "{overload_factor: 0.9}", "overload_factor"),
    ("geartrain", THESIS_GEARS.split("options")[0], "{contact_safety_factor: 0.5}", "contact_safety_factor"),
    ("aero", "alpha_f3_deg: 0\nalpha_r2_deg: 0\nalpha_r3_deg: 0\n", "{objective: most_drag}", "objective"),
    ("accumulator", ACCUMULATOR_BASELINE, "[rules]", "options"),
])
def test_bad_options_are_one_line_with_exit_2(tmp_path, capsys, subsystem, design, options, key):
    path = tmp_path / "design.yaml"
    path.write_text(design + f"options: {options}\n")
    assert main(["subsystem", subsystem, "evaluate", str(path)]) == 2
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and str(path) in error and key in error and "Traceback" not in error
    targets = tmp_path / "targets.yaml"
    if subsystem != "aero" and not options.startswith("["):
        targets.write_text(f"values: {{}}\noptions: {options}\n")
        assert main(["subsystem", subsystem, "optimize", str(targets)]) == 2
        error = capsys.readouterr().err
        assert error.count("\n") == 1 and str(targets) in error and key in error
