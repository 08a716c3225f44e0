"""The ``evmdo`` command line.

Every command takes ``--json`` (machine-readable output only on stdout; human output otherwise)
and, where it reads YAML, ``--set dotted.key=value`` (elsewhere ``--set`` is an error). The
parser is :mod:`evmdo.cli.parser`. Bad input and failures of the environment (files, databases,
clusters) print one line naming the file, key and value and exit with code 2; an internal error
prints one line and exits with code 1 (``--debug`` shows its traceback); Ctrl-C exits with 130.
"""

from __future__ import annotations

import atexit
import json
import os
import sqlite3
import sys
import threading
import traceback
import warnings
from collections.abc import Sequence
from typing import Any

from pydantic import ValidationError

from .. import timeline
from ..errors import CheckFailed, EvmdoError, InputError, Interrupted, shorten
from ..io import validation_message
from ..plugins import get_plugin_manager
from .format import human
from .parser import build_parser, core_command, parse, plugin_groups  # noqa: F401  (build_parser, plugin_groups: public API)

EXIT_INTERNAL = 1
EXIT_BAD_INPUT = 2
EXIT_INTERRUPTED = 130
MESSAGE_CHARS = 400  # one line on a terminal, however long the offending value


def emit(result: Any, as_json: bool, render=None) -> None:
    """JSON with ``--json``; otherwise the command's renderer, or the generic key: value lines."""
    if as_json:
        json.dump(result, sys.stdout, indent=2, default=str)
        sys.stdout.write("\n")
    else:
        print(render(result) if render is not None else human(result))


def run(argv: Sequence[str] | None = None) -> int:
    manager = get_plugin_manager()
    words = list(sys.argv[1:] if argv is None else argv)
    command = core_command(words)
    args = parse(build_parser(manager) if command is None else build_parser(only=command), words)
    try:
        result, render = args._handler(args, manager)
    except CheckFailed as failed:  # the report first, then main()'s one line naming what failed (exit 2)
        emit(failed.result, args.json, failed.render)
        raise
    if result is not None:
        emit(result, args.json, render)
    return 0


def _one_line_warnings() -> None:
    """evmdo's own warnings (a simulator ignoring a contributed quantity) as one line on stderr."""
    default = warnings.showwarning

    def show(message, category, filename, lineno, file=None, line=None):
        from ..subsystem import IgnoredQuantityWarning  # here: the parser of most commands imports no contract

        if issubclass(category, IgnoredQuantityWarning):
            print(f"evmdo: warning: {message}", file=sys.stderr)
        else:
            default(message, category, filename, lineno, file, line)
    warnings.showwarning = show


def _one_line(error: BaseException) -> str:
    if isinstance(error, ValidationError):
        error = validation_message(error)
    elif isinstance(error, FileNotFoundError) and not isinstance(error, EvmdoError):
        error = InputError("file not found", source=str(error.filename))
    if isinstance(error, OSError) and not isinstance(error, EvmdoError):
        where = f"{error.filename}: " if error.filename else ""
        return shorten(f"{where}{error.strerror or error}", MESSAGE_CHARS)
    if isinstance(error, sqlite3.Error):
        return shorten(f"run database: {error}", MESSAGE_CHARS)
    if isinstance(error, UnicodeDecodeError):  # a plugin reading a binary file as text
        return f"an input file is not UTF-8 text (byte {error.start} is {error.object[error.start]:#04x})"
    return shorten(str(error), MESSAGE_CHARS)


def main(argv: Sequence[str] | None = None) -> int:
    timeline.stamp("cli.main")
    _one_line_warnings()
    arguments = list(sys.argv[1:] if argv is None else argv)
    debug = "--debug" in arguments or bool(os.environ.get("EVMDO_DEBUG"))
    if debug:
        os.environ["EVMDO_DEBUG"] = "1"  # helpers (the Dask client's logging) follow it
    try:
        return run(arguments)
    except Interrupted as error:
        print(f"evmdo: {_one_line(error)}", file=sys.stderr)
        return EXIT_INTERRUPTED
    except KeyboardInterrupt:
        print("evmdo: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except BrokenPipeError:  # output piped into `head` and the like
        sys.stderr.close()
        return 0
    except (EvmdoError, ValidationError, OSError, sqlite3.Error, UnicodeDecodeError) as error:
        if debug:
            traceback.print_exc()
        print(f"evmdo: error: {_one_line(error)}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except Exception as error:  # a bug: one line, and the traceback on request
        if debug:
            traceback.print_exc()
        hint = "" if debug else " (run with --debug for the traceback)"
        print(f"evmdo: internal error: {type(error).__name__}: {_one_line(error)}{hint}", file=sys.stderr)
        return EXIT_INTERNAL


def console() -> None:
    """The ``evmdo`` executable: :func:`main`, then the process ends without the interpreter's teardown.

    Tearing down a study's process (freeing numba's, scipy's and every model's objects, module by
    module) cost 0.2-0.4 s of CPU after the last line was printed. The exit handlers still run
    (``atexit``: multiprocessing's children, logging, temporary directories) and the standard streams
    are flushed; a process with another thread still running exits the ordinary way, which waits for it.
    """
    code = main()
    timeline.stamp("cli.end")
    if threading.active_count() > 1:
        sys.exit(code)
    atexit._run_exitfuncs()
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError):  # a closed pipe (`| head`) or stream: nothing more can reach it
            pass
    os._exit(code)


if __name__ == "__main__":
    console()
