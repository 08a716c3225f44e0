#!/usr/bin/env bash
# Install everything into .venv and run the team's main job: the coordinated all-events study.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install.sh
if [ -f examples/studies/all_events_battery2.yaml ]; then
  exec .venv/bin/evmdo study examples/studies/all_events_battery2.yaml --report "$@"
fi
exec .venv/bin/evmdo lapsim examples/baseline.yaml "$@"
