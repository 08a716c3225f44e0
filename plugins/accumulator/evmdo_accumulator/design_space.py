"""The whole discrete design space (5 cells x 5 x 24 x 24 x 6 x 6 = 518 400 designs), tabulated once."""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from .cells import CellTable
from .pack import pack_outputs
from .problem import PROBLEM, AccumulatorOptions, constraint_scales, design_constraints

COUNT_NAMES = ("n_parallel", "n_bundles_width", "n_bundles_length", "n_modules_width", "n_modules_length")
VARIABLE_NAMES = ("cell", *COUNT_NAMES)
BOUNDS: dict[str, tuple[int, int]] = {name: tuple(PROBLEM["bounds"][name]) for name in COUNT_NAMES}


class DesignSpace:
    """Every design of problem 4.6 with its outputs, as flat numpy arrays in C order of the variables."""

    def __init__(self, cells: CellTable):
        self.cells = cells
        self.levels = [np.arange(len(cells.names))] + [np.arange(BOUNDS[n][0], BOUNDS[n][1] + 1) for n in COUNT_NAMES]
        self.shape = tuple(len(level) for level in self.levels)
        grids = np.meshgrid(*self.levels, indexing="ij")
        self.cell_index = grids[0].ravel()
        self.counts = {name: grid.ravel().astype(float) for name, grid in zip(COUNT_NAMES, grids[1:])}
        c = self.counts
        self.outputs = pack_outputs(cells, self.cell_index, c["n_parallel"], c["n_bundles_width"], c["n_bundles_length"],
                                    c["n_modules_width"], c["n_modules_length"])
        self.size = self.cell_index.size
        self._masks: dict[AccumulatorOptions, tuple[np.ndarray, np.ndarray]] = {}
        self.exhaustive_tables: dict = {}  # the exhaustive solver's target-free tables (see .exhaustive)

    def index_of(self, design: dict) -> int:
        """Flat index of a validated design."""
        position = [self.cells.index(design["cell"])] + [int(design[n]) - BOUNDS[n][0] for n in COUNT_NAMES]
        return int(np.ravel_multi_index(position, self.shape))

    def design(self, index: int) -> dict:
        """The design at a flat index, as a mapping of variable names to values."""
        design: dict = {"cell": self.cells.names[int(self.cell_index[index])]}
        design.update({name: int(self.counts[name][index]) for name in COUNT_NAMES})
        return design

    def outputs_at(self, index) -> dict[str, np.ndarray]:
        return {name: values[index] for name, values in self.outputs.items()}

    def counts_at(self, index) -> dict[str, np.ndarray]:
        return {name: values[index] for name, values in self.counts.items()}

    def design_screen(self, options: AccumulatorOptions) -> tuple[np.ndarray, np.ndarray]:
        """(mask of designs meeting every target-free constraint, their normalised violation), cached."""
        if options not in self._masks:
            g = design_constraints(self.outputs, self.counts, options)
            scales = constraint_scales({}, options)
            violation = sum(np.maximum(values, 0.0) / scales[name] for name, values in g.items())
            if len(self._masks) > 16:  # many option sets only in parameter studies: keep memory bounded
                self._masks.clear()
            self._masks[options] = (violation == 0.0, violation)
        return self._masks[options]


@lru_cache(maxsize=4)
def design_space(cells: CellTable) -> DesignSpace:
    """The tabulated space of a cell database, built on first use (about 0.2 s)."""
    return DesignSpace(cells)
