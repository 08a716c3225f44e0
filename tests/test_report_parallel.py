"""A report's slow sections in a forked child: the same blocks in the same order, built here if the child fails."""

from __future__ import annotations

import os

from evmdo.study.report_parallel import build_sections

PARENT = os.getpid()


class Context:
    """What build_sections reads of a report's context: the optimum, and its simulation (once, before the fork)."""

    def __init__(self, best):
        self.best, self.simulations = best, 0

    def simulated(self):
        self.simulations += 1


def first(context):
    return ["first"]


def in_child(context):
    return ["drawn in the child" if os.getpid() != PARENT else "drawn here"]


def dies_in_child(context):
    if os.getpid() != PARENT:
        os._exit(3)
    return ["drawn here after the child died"]


def last(context):
    return ["last"]


def test_the_child_builds_its_sections_and_the_order_stays():
    context = Context(best={"variables": {}})
    blocks = build_sections(context, [first, in_child, last], in_child=[in_child])
    assert blocks == [["first"], ["drawn in the child"], ["last"]] and context.simulations == 1


def test_a_child_that_dies_leaves_its_sections_to_this_process():
    blocks = build_sections(Context(best={"variables": {}}), [first, dies_in_child, last], in_child=[dies_in_child])
    assert blocks == [["first"], ["drawn here after the child died"], ["last"]]


def test_without_an_optimum_nothing_forks():
    context = Context(best=None)
    assert build_sections(context, [first, in_child], in_child=[in_child]) == [["first"], ["drawn here"]]
    assert context.simulations == 0
