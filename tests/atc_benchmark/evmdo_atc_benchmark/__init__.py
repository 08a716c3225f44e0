"""Test plugins for evmdo: the Kim (2001) geometric-programming benchmark as three ATC elements.

Installed, it provides the entry points ``atc_gp_top``, ``atc_gp_child1`` and
``atc_gp_child2`` (group ``evmdo``), exactly as a department's plugin would.
"""

__version__ = "0.1.0"
