"""Child processes that never outlive their parent, the words for how a process ended, and
long-lived heaps kept out of full garbage collections (:func:`freeze_heap`).

evmdo forks helpers (the NOMAD child of every optimisation, the workers that evaluate designs).
A ``kill -9`` of the parent cannot run any clean-up, so each helper asks the kernel to kill it
when its parent dies (Linux ``prctl(PR_SET_PDEATHSIG)``) and, where that is not available,
watches its parent's pid from a thread. The pipe to the parent cannot serve: other forked
helpers inherit copies of its far end, so it need not reach end-of-file when the parent dies.
"""

from __future__ import annotations

import ctypes
import faulthandler
import gc
import os
import signal
import sys
import threading
import time
import traceback
from collections.abc import Iterator
from contextlib import contextmanager

from . import timeline

PR_SET_PDEATHSIG = 1  # linux/prctl.h
PR_SET_NAME = 15
POLL_INTERVAL_S = 0.5


def _libc():
    return ctypes.CDLL(None, use_errno=True)


def name_process(name: str) -> None:
    """Show ``name`` for this process in ``ps``/``top`` (Linux; a no-op elsewhere), and in the timeline."""
    timeline.set_role(name)
    if sys.platform.startswith("linux"):
        try:
            _libc().prctl(PR_SET_NAME, ctypes.c_char_p(name.encode()[:15]), 0, 0, 0)
        except (OSError, AttributeError):
            pass


def die_with_parent(parent_pid: int) -> None:
    """Make this freshly forked process exit when ``parent_pid`` (its parent) dies."""
    if sys.platform.startswith("linux"):
        try:
            if _libc().prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0) == 0:
                if os.getppid() != parent_pid:  # the parent died before the request took effect
                    os._exit(1)
                return
        except (OSError, AttributeError):
            pass
    threading.Thread(target=_watch_parent, args=(parent_pid,), daemon=True, name="evmdo-lifeline").start()


def _watch_parent(parent_pid: int) -> None:
    while os.getppid() == parent_pid:
        time.sleep(POLL_INTERVAL_S)
    os._exit(1)


def quiet_child(stdout_to_stderr: bool = True) -> None:
    """Settings of a forked helper: Ctrl-C is the parent's to handle, stdout stays the parent's.

    SIGTERM raises KeyboardInterrupt: that is how a parent asks a helper to stop cleanly.

    Under ``--json`` nothing but the parent's JSON may reach standard output, so a helper's
    file descriptor 1 goes to standard error (a plugin's print stays visible) or nowhere.
    The Python streams are replaced too: a lock held by another thread of the parent at the
    fork would otherwise stay locked in the child forever.
    """
    # Blocked rather than ignored: NOMAD installs its own SIGINT handler when it starts, and a
    # NOMAD that stopped itself on Ctrl-C would pass a cut-short run off as a finished one.
    signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    faulthandler.disable()  # a crash is reported by the parent in one line, not as a dump on stderr
    signal.signal(signal.SIGTERM, _stop)  # how a parent asks a helper to stop cleanly
    target = os.dup(2) if stdout_to_stderr else os.open(os.devnull, os.O_WRONLY)
    os.dup2(target, 1)
    os.close(target)
    sys.stdout = open(1, "w", buffering=1, closefd=False)
    sys.stderr = open(2, "w", buffering=1, closefd=False)


_stopping = False


def _stop(signum, frame) -> None:
    global _stopping
    _stopping = True
    raise KeyboardInterrupt


def stopping() -> bool:
    """True once this helper's parent has asked it to stop (SIGTERM), whatever the code made of it."""
    return _stopping


def exit_reason(exitcode: int | None) -> str:
    """How a child process ended, for a failure record ("killed by SIGSEGV", "exited with code 3")."""
    if exitcode is None:
        return "still running"
    if exitcode < 0:
        try:
            name = signal.Signals(-exitcode).name
        except ValueError:
            name = f"signal {-exitcode}"
        return f"killed by {name}"
    return f"exited with code {exitcode}"


def describe_exception(error: BaseException) -> str:
    """``Type: message at file:line`` of the innermost frame, the one-line record of an exception."""
    frames = traceback.extract_tb(error.__traceback__)
    # package/module.py:line names the place without the install prefix
    where = f" at {'/'.join(frames[-1].filename.split(os.sep)[-2:])}:{frames[-1].lineno}" if frames else ""
    message = " ".join(str(error).split())
    return f"{type(error).__name__}: {message}{where}" if message else f"{type(error).__name__}{where}"


# Keeping Python's full garbage collections off a study's long-lived objects (gc.freeze).
#
# A study's processes hold large heaps that live as long as the process does: plugins, the
# compiled kernel's types, pydantic schemas, the subsystems' warmed-up tables and caches. A full
# (generation-2) collection visits every one of them; with the main job's heap that is about
# 130 ms, every ~500 evaluations, in each worker and in the main process (measured in the issue-13
# rounds), and in NOMAD's child, which inherits the whole main process by fork. None of these
# objects becomes garbage before the process ends, so each process freezes them: moved to the
# collector's permanent generation (an O(1) list splice), they are no longer scanned. Collections
# go on as before for everything made later, so garbage made by the evaluations is still freed.
#
# FreezeSchedule freezes again after the 1st, 2nd, 4th, 8th, ... item a process handles:
# what the first items build (caches, the gear trains' warm-up tables, the recorder's and NOMAD's
# growing state) joins the frozen heap, at a cost that grows with the logarithm of the items. A
# young collection (generations 0 and 1) runs first, so the garbage of the item that just finished
# is freed rather than frozen; a cycle that had already reached generation 2 before a freeze is
# kept until the process ends (a bounded leak: at most the handful of freezes' worth).


def freeze_heap() -> None:
    """Free the young generations' garbage, then exempt every object alive now from later collections."""
    gc.collect(1)
    gc.freeze()


@contextmanager
def frozen_heap() -> Iterator[None]:
    """The objects alive when a report starts kept out of its full garbage collections, then given back.

    A report makes a few hundred thousand short-lived matplotlib objects, enough for one or two full
    collections, and each visits the whole heap: after a study, or in a sweep's report process, that
    is 0.15-0.3 s of CPU (measured) for objects that outlive the report anyway. Frozen, they are not
    visited, and the forked figure child, which inherits the frozen heap, does not write to (and so
    copy) their pages either. The report's own garbage is collected as before. A heap already frozen
    by its process (a pool worker's :class:`FreezeSchedule`) stays frozen afterwards.
    """
    already_frozen = gc.get_freeze_count() > 0
    freeze_heap()
    try:
        yield
    finally:
        if not already_frozen:
            gc.unfreeze()


class FreezeSchedule:
    """Call :meth:`item_done` after each item; it freezes the heap after items 1, 2, 4, 8, ..."""

    def __init__(self) -> None:
        self.items = 0
        self.freezes = 0

    def item_done(self) -> None:
        self.items += 1
        if self.items & (self.items - 1) == 0:  # a power of two
            freeze_heap()
            self.freezes += 1
