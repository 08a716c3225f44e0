#!/usr/bin/env bash
# Install everything into .venv and run every test: the core's and all plugins'.
set -euo pipefail
cd "$(dirname "$0")/.."
# Compiled bytecode kept between the suite's processes (the xdist workers, and every CLI, Dask and
# read-only-user process a test starts): with PYTHONDONTWRITEBYTECODE set, each of them compiled the
# project again and redid the tests' assertion rewriting (collection alone 5.6-5.9 -> 2.9-3.2 s of CPU
# per worker once the files exist: the first process to import a module writes them). The .pyc files
# go to the git-ignored __pycache__ folders, where numba's cache already is.
unset PYTHONDONTWRITEBYTECODE
bash scripts/install.sh --tests
# Plugins must import on their own before their tests run (a smoke test of each distribution, one
# process each): the entry module, and what its hooks import and register when they are called.
smoke='import importlib, sys
module = importlib.import_module(f"evmdo_{sys.argv[1]}.plugin")
for hook in ("evmdo_register_subsystems", "evmdo_register_simulators", "evmdo_register_commands"):
    getattr(module, hook, lambda register: None)(lambda item: None)'
for plugin in aero accumulator geartrain lapsim cooling; do
  .venv/bin/python -c "$smoke" "$plugin" || { echo "plugin ${plugin} does not import"; exit 1; }
done
.venv/bin/evmdo plugins
# One pytest worker per core, whole files per worker: the module-scoped fixtures (recorded studies)
# then run once, the longest files first (evmdo_test_support.scheduling: a plugin of this tree's tests,
# so it is named here, not in pyproject.toml, which a plugin's tests run alone also read).
# `bash scripts/test.sh -n 0` runs in one process.
exec .venv/bin/python -m pytest -q -n auto --dist loadfile -p evmdo_test_support.scheduling "$@"
