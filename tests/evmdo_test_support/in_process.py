"""``evmdo ARGS`` run in the test's own process: its output from pytest's ``capsys``, or captured directly."""

from __future__ import annotations

import contextlib
import io

from evmdo.cli.main import main


def in_process_cli(capsys):
    """A runner of ``evmdo ARGS`` in this process: returns (exit code, stdout, stderr)."""
    def run(*args: str) -> tuple[int, str, str]:
        capsys.readouterr()
        code = main(list(args))
        out, err = capsys.readouterr()
        return code, out, err
    return run


def run_in_process(*args: str) -> tuple[int, str, str]:
    """``evmdo ARGS`` in this process, stdout and stderr captured here (for module-scoped fixtures, which have no capsys)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(list(args))
    return code, out.getvalue(), err.getvalue()
