"""Run the toy study in its own process (the resume test kills it with SIGKILL)."""

import sys
from pathlib import Path

from evmdo.study.config import load_study
from evmdo.study.runner import run_study
from evmdo.testing import blocked_plugin_manager
from evmdo_test_support import toy_vehicle

if __name__ == "__main__":
    study, run_dir, resume = sys.argv[1], Path(sys.argv[2]), sys.argv[3] == "resume"
    config, baseline = load_study(study)
    run_study(config, baseline, blocked_plugin_manager(toy_vehicle), run_dir, resume=resume, progress=False)
