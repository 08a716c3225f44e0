"""The parser (issue 15): help at every level lists its commands and options, options in any
order, one naming scheme, --set accepted or rejected (never ignored), --version, human output."""

import json

import pytest

from evmdo.cli.main import main
from evmdo.cli.parser import build_parser, parse
from evmdo.plugins import get_plugin_manager


def help_text(capsys, *words: str) -> str:
    with pytest.raises(SystemExit) as exit_info:
        main([*words, "--help"])
    assert exit_info.value.code == 0
    return capsys.readouterr().out


def test_lapsim_help_lists_every_option_and_load_spectrum(capsys):
    text = help_text(capsys, "lapsim")
    for option in ("--plot", "--events", "--track", "--log", "--log-event", "--simulator", "--set", "--json", "load-spectrum"):
        assert option in text, option
    spectrum = help_text(capsys, "lapsim", "load-spectrum")
    assert "--repeat" in spectrum and "--output" in spectrum and "usage: evmdo lapsim load-spectrum" in spectrum


def test_subsystem_help_lists_its_commands_with_their_options(capsys):
    text = help_text(capsys, "subsystem", "accumulator")
    for word in ("spec", "evaluate", "optimize", "sweep", "--energy-targets", "--relaxed"):
        assert word in text, word
    aero = help_text(capsys, "subsystem", "aero")
    assert "train" in aero and "--holdout" in aero and "plot" in aero
    assert "--holdout" in help_text(capsys, "subsystem", "aero", "train")
    assert "accumulator" in help_text(capsys, "subsystem")


def test_plugin_group_help_lists_its_commands(capsys):
    text = help_text(capsys, "track")
    assert "show" in text and "check" in text and "plot" in text


def test_options_in_any_order():
    parser = build_parser(get_plugin_manager())
    before = parse(parser, ["lapsim", "--events", "endurance", "--set", "aero.alpha_f3_deg=1", "car.yaml"])
    after = parse(parser, ["--set", "aero.alpha_f3_deg=1", "lapsim", "car.yaml", "--events", "endurance"])
    assert before.events == after.events == "endurance" and str(before.vehicle) == str(after.vehicle) == "car.yaml"
    assert before.overrides == after.overrides == ["aero.alpha_f3_deg=1"]
    spectrum = parse(parser, ["lapsim", "--repeat", "3", "load-spectrum", "car.yaml"])
    assert spectrum._command == "lapsim load-spectrum" and spectrum.repeat == 3
    both = parse(parser, ["--set", "a=1", "study", "s.yaml", "--set", "b=2", "--budget", "4"])
    assert both.overrides == ["a=1", "b=2"] and both.budget == 4  # every level's --set, in order


def test_event_is_a_deprecated_alias_of_events(capsys):
    args = parse(build_parser(get_plugin_manager()), ["lapsim", "load-spectrum", "car.yaml", "--event", "endurance"])
    assert args.events == "endurance"
    assert "--event is deprecated; use --events" in capsys.readouterr().err


@pytest.mark.parametrize("words", [["plugins"], ["schema"], ["subsystem", "aero", "spec"], ["report", "run"],
                                   ["subsystem", "accumulator", "sweep"], ["track", "show", "x.csv"], ["init", "dir"]])
def test_set_is_rejected_where_no_yaml_is_read(capsys, words):
    assert main([*words, "--set", "a.b=1"]) == 2
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and "--set has no meaning there" in error and "'a.b=1'" in error


def test_usage_errors_are_one_line_with_exit_2(capsys):
    assert main(["lapsim", "--events"]) == 2
    assert main(["study"]) == 2
    assert main(["subsystem", "accumulator", "bogus"]) == 2
    errors = capsys.readouterr().err.splitlines()
    assert len(errors) == 3 and "invalid choice: 'bogus'" in errors[2] and "spec" in errors[2]
    assert all(line.startswith("evmdo: error: ") for line in errors)
    assert main(["bogus"]) == 2
    error = capsys.readouterr().err
    assert error.startswith("evmdo: error: argument COMMAND: invalid choice: 'bogus'") and "load-spectrum" not in error


def test_version_names_the_core_and_every_plugin(capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(["--version"])
    assert exit_info.value.code == 0
    out = capsys.readouterr().out
    for distribution in ("evmdo ", "evmdo-aero", "evmdo-accumulator", "evmdo-geartrain", "evmdo-lapsim"):
        assert distribution in out, distribution


def test_spec_is_human_unless_json(capsys):
    assert main(["subsystem", "accumulator", "spec"]) == 0
    text = capsys.readouterr().out
    assert not text.lstrip().startswith("{") and "n_parallel" in text and "values:" in text
    assert main(["subsystem", "accumulator", "spec", "--json"]) == 0
    document = json.loads(capsys.readouterr().out)
    assert document["example_targets_file"] == {"values": document["example_targets"]}


def test_spec_example_targets_file_is_what_optimize_reads(tmp_path, capsys):
    import yaml

    assert main(["subsystem", "geartrain", "spec", "--json"]) == 0
    targets = tmp_path / "targets.yaml"
    targets.write_text(yaml.safe_dump(json.loads(capsys.readouterr().out)["example_targets_file"]))
    assert main(["subsystem", "geartrain", "optimize", str(targets), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["feasible"]


def test_schema_is_human_unless_json(capsys):
    assert main(["schema", "Targets"]) == 0
    text = capsys.readouterr().out
    assert "Targets" in text and not text.lstrip().startswith("{")


def test_lapsim_says_where_the_plots_went(tmp_path, capsys):
    assert main(["lapsim", "--plot", str(tmp_path), "--events", "acceleration", "examples/baseline.yaml"]) == 0
    line = capsys.readouterr().out.splitlines()[-1]
    assert "plots written to" in line and str(tmp_path) in line and ".png" in line


def test_only_words_that_need_the_plugins_load_them_to_parse():
    from evmdo.cli.parser import plugins_needed

    for argv in (["study", "s.yaml"], ["--json", "--debug", "report", "run"], ["lapsim", "load-spectrum", "car.yaml"],
                 ["--set", "budget=3", "study", "s.yaml"], ["runs", "list"], ["plugins"]):
        assert not plugins_needed(argv), argv
    for argv in (["subsystem", "aero", "spec"], ["track", "check"], ["--version"], ["-h", "study"], [], ["--set"]):
        assert plugins_needed(argv), argv


@pytest.mark.parametrize("words", [["study"], ["report"], ["lapsim"], ["lapsim load-spectrum"], ["runs"], ["runs", "show"],
                                   ["init"], ["sensitivity"], ["schema"], ["plugins"]])
def test_a_core_command_alone_parses_and_helps_as_the_whole_parser(words, capsys):
    def help_of(parser):
        with pytest.raises(SystemExit):
            parser.parse_args([*words, "--help"])
        return capsys.readouterr().out

    whole = build_parser(get_plugin_manager())
    alone = build_parser(only=words[0].split()[0])
    assert help_of(alone) == help_of(whole)
    if words == ["study"]:
        argv = ["study", "s.yaml", "--workers", "2", "--budget", "9", "--json", "--track", "endurance=lap.csv"]
        assert vars(parse(alone, argv)) == vars(parse(whole, argv))


def test_a_core_commands_help_imports_no_plugin():
    import subprocess
    import sys

    probe = ("import contextlib, io, sys\nfrom evmdo.cli.main import main\n"
             "with contextlib.redirect_stdout(io.StringIO()) as out, contextlib.suppress(SystemExit):\n"
             "    main(['study', '--help'])\n"
             "assert 'usage: evmdo study' in out.getvalue()\n"
             "print(sorted({name.split('.')[0] for name in sys.modules if name.startswith('evmdo_')}),"
             " 'evmdo.contracts' in sys.modules)")
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "[] False"  # no plugin module, no contract: the parser of a core command needs none
