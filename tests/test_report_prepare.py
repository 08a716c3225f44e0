"""``prepare_report`` (what ``evmdo study --report``'s report process calls while the study runs) loads
what a process's first report would load on its way: plotly and its template, the Agg renderer
and the fonts (by drawing a small figure). (That a report written after it is the same report is
``test_study_report_ahead.py``'s: the forked process's report is ``evmdo report``'s, byte for byte.)"""

from __future__ import annotations

import json
import subprocess
import sys

PROBE = """
import json, sys
import evmdo.study.report as report
loaded = lambda: {name for name in ("plotly.io", "matplotlib.backends.backend_agg", "PIL.PngImagePlugin") if name in sys.modules}
before = loaded()
report.prepare_report()
print(json.dumps([sorted(before), sorted(loaded())]))
"""


def test_prepare_report_loads_what_a_first_report_would():
    done = subprocess.run([sys.executable, "-c", PROBE], capture_output=True, text=True, check=True)
    before, after = json.loads(done.stdout.strip().splitlines()[-1])
    assert "plotly.io" not in before and "matplotlib.backends.backend_agg" not in before  # importing the report loads neither
    assert after == ["PIL.PngImagePlugin", "matplotlib.backends.backend_agg", "plotly.io"]
