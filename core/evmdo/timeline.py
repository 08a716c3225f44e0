"""A diagnostic timeline of a study's processes: ``EVMDO_TIMELINE=PATH evmdo study ...``.

Each process of a study (the main process, NOMAD's child, the workers, the report's process)
appends one line per event to ``PATH``: its pid, its role, the monotonic clock, its own CPU clock
and the time it has spent runnable but waiting for a core (Linux ``/proc/self/schedstat``; 0
elsewhere), in nanoseconds, then the event's name and an optional number (a block's size, an
item's index). The clock is ``time.perf_counter_ns``, the same ``CLOCK_MONOTONIC`` in every
process of the machine, so the lines of all processes sort into one timeline. Between two stamps
of a process, wall = CPU + waiting for a core (the machine's other load) + blocked (waiting for
another process): on a shared machine the second says how much of a chain the load added.
``python benchmarks/study_timeline.py --read PATH`` prints where the time went per process and the
critical chain of a block.

Each line is one ``write`` to a file opened with ``O_APPEND`` (atomic for lines this short), so a
process killed at any point leaves whole lines, and nothing is buffered in a forked copy. Unset,
:func:`stamp` is one global read and a return (about 50 ns), so the calls stay in the loop.
"""

from __future__ import annotations

import os
import time

_FD: int | None = None
_ROLE = "main"
_SCHEDSTAT: tuple[int, int] | None = None  # (pid, descriptor): opened again in a forked child


def _open() -> None:
    global _FD
    path = os.environ.get("EVMDO_TIMELINE")
    if path:
        _FD = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o644)


_open()


def enabled() -> bool:
    """True when ``EVMDO_TIMELINE`` named a file when this module was imported."""
    return _FD is not None


def set_role(role: str) -> None:
    """Name this process in the timeline (a forked child calls it first: it inherits its parent's role)."""
    global _ROLE
    _ROLE = role


def stamp(event: str, value: int = -1) -> None:
    """Append ``event`` (and ``value``) at this moment to the timeline, if one is kept."""
    if _FD is None:
        return
    pid = os.getpid()
    line = f"{pid} {_ROLE} {time.perf_counter_ns()} {time.process_time_ns()} {_runqueue_ns(pid)} {event} {value}\n"
    os.write(_FD, line.encode())


def _runqueue_ns(pid: int) -> int:
    """Nanoseconds this process has been runnable without a core (the second field of its schedstat)."""
    global _SCHEDSTAT
    try:
        if _SCHEDSTAT is None or _SCHEDSTAT[0] != pid:
            _SCHEDSTAT = (pid, os.open("/proc/self/schedstat", os.O_RDONLY))
        return int(os.pread(_SCHEDSTAT[1], 100, 0).split()[1])
    except (OSError, IndexError, ValueError):
        return 0


stamp("imported")  # how long the interpreter and the first imports took: the CPU clock at this line
