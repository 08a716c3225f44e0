"""The ``evmdo`` executable ends without the interpreter's teardown (evmdo.cli.main.console), losing nothing.

Its exit code is main()'s, everything printed reaches a pipe, exit handlers run, and a thread
still running is waited for as an ordinary exit waits for it.
"""

from __future__ import annotations

import json
import subprocess
import sys


def _console(*words: str, before: str = "") -> subprocess.CompletedProcess:
    code = f"import sys\nfrom evmdo.cli.main import console\n{before}\nsys.argv = ['evmdo', *{list(words)!r}]\nconsole()\n"
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=180)


def test_the_exit_code_and_every_line_of_output_are_main_s():
    done = _console("schema", "--json")
    assert done.returncode == 0, done.stderr
    assert len(done.stdout) > 10_000 and isinstance(json.loads(done.stdout), dict)  # all of it, through the pipe
    done = _console("study", "no_such_study.yaml")
    assert done.returncode == 2 and done.stdout == ""
    assert done.stderr.strip().splitlines() == ["evmdo: error: no_such_study.yaml: file not found"]


def test_exit_handlers_run_and_a_running_thread_is_waited_for():
    handler = "import atexit\natexit.register(lambda: print('handler ran', flush=True))"
    done = _console("plugins", "--json", before=handler)
    assert done.returncode == 0, done.stderr
    assert done.stdout.rstrip().endswith("handler ran")
    thread = ("import threading, time\nimport evmdo.cli.main as cli\n"  # the thread prints once main() has returned
              "returned, inner = threading.Event(), cli.main\n"
              "cli.main = lambda: (inner(), returned.set())[0]\n"
              "threading.Thread(target=lambda: (returned.wait(), time.sleep(0.2), print('thread done', flush=True))).start()")
    done = _console("plugins", "--json", before=thread)
    assert done.returncode == 0, done.stderr
    assert done.stdout.rstrip().endswith("thread done")
