"""Evaluations in the calling process, for a sweep's member study (itself an isolated process).

A sweep runs each member study in a forked worker of its own pool (:mod:`evmdo.study.sweep`),
so a member that crashes costs that member only: the sweep reports it by label and reason
while the others finish, and ``--resume`` continues it from what it recorded. A second layer
of isolation inside the member (one more forked process per member, a pipe round trip and a
pickled result per evaluation) cost a third of a member's time. The member therefore evaluates
in its own process, with the same answers for what a model can do:

* an exception is that evaluation's :class:`~evmdo.study.parallel.Failure`, as in a worker;
* an evaluation still running after ``timeout_s`` is stopped by SIGALRM (a Python exception
  raised where the model is) and recorded as timed out; one stuck where no signal handler runs
  (compiled code) is ended ``HARD_GRACE_S`` later by :func:`faulthandler.dump_traceback_later`,
  which exits the member: the sweep then reports that member as failed, as it does a crash;
* a crash (a segfault, ``os._exit``) ends the member, recorded as the sweep's failure of it;
  the point it was evaluating stays marked in flight, so a resume that dies on it again gives
  it up (:data:`evmdo.study.recorder.POISON_RUNS`);
* SIGTERM (the sweep stopping its members on Ctrl-C) raises KeyboardInterrupt in the member,
  which records that it was interrupted.
"""

from __future__ import annotations

import faulthandler
import os
import signal
import threading
from collections.abc import Sequence
from typing import Any

from ..lifeline import describe_exception
from .parallel import Failure, OnDone

HARD_GRACE_S = 10.0  # after the soft timeout, how long an evaluation stuck in compiled code has before the member exits


class _TimedOut(BaseException):
    """Raised by SIGALRM in a running evaluation (a BaseException: a model's ``except Exception`` does not swallow it)."""


class InlineExecutor:
    """``map`` evaluates each item here, in order, answering failures as :class:`Failure` (see the module)."""

    def __init__(self, function, timeout_s: float | None = None):
        self.function = function
        self.timeout_s = timeout_s
        self._running = False
        self._soft = timeout_s is not None and threading.current_thread() is threading.main_thread()
        self._previous_handler: Any = signal.signal(signal.SIGALRM, self._alarm) if self._soft else None
        self._devnull = open(os.devnull, "w") if timeout_s is not None else None  # the hard stop's traceback goes nowhere

    def _alarm(self, signum, frame) -> None:
        if self._running:
            raise _TimedOut

    def _call(self, item) -> Any:
        if self.timeout_s is None or self._devnull is None:
            return self.function(item)
        faulthandler.dump_traceback_later(self.timeout_s + HARD_GRACE_S, exit=True, file=self._devnull)
        if self._soft:
            signal.setitimer(signal.ITIMER_REAL, self.timeout_s)
        self._running = True
        try:
            return self.function(item)
        finally:
            self._running = False
            self._disarm()

    def _disarm(self) -> None:
        """Stop both clocks (again, when the one alarm interrupted the first time: it cannot fire twice)."""
        self._running = False
        if self._soft:
            signal.setitimer(signal.ITIMER_REAL, 0)
        if self.timeout_s is not None:
            faulthandler.cancel_dump_traceback_later()

    def map(self, items: Sequence, on_done: OnDone | None = None) -> list:
        results: list = []
        for index, item in enumerate(items):
            try:
                result = self._call(item)
            except _TimedOut:
                self._disarm()
                result = Failure(f"timed out after {self.timeout_s:g} s (evaluation stopped)")
            except KeyboardInterrupt:  # SIGTERM or Ctrl-C: the run stops and records so
                self._disarm()
                raise
            except BaseException as error:  # anything else a model raises is that item's failure, as in a worker
                result = Failure(describe_exception(error))
            results.append(result)
            if on_done is not None:
                on_done(index, result)
        return results

    def close(self) -> None:
        self._disarm()
        if self._soft:
            signal.signal(signal.SIGALRM, self._previous_handler)
            self._soft = False
        if self._devnull is not None:
            self._devnull.close()
            self._devnull = None
