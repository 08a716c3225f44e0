#!/usr/bin/env bash
# Install everything into .venv and run every test: the core's and all plugins'.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install.sh --tests
# Plugins must import on their own before their tests run (a smoke test of each distribution).
for plugin in aero accumulator geartrain lapsim cooling; do
  .venv/bin/python -c "import evmdo_${plugin}.plugin" || { echo "plugin ${plugin} does not import"; exit 1; }
done
.venv/bin/evmdo plugins
# One pytest worker per core, whole files per worker: the module-scoped fixtures (recorded studies)
# then run once. `bash scripts/test.sh -n 0` runs in one process.
exec .venv/bin/python -m pytest -q -n auto --dist loadfile "$@"
