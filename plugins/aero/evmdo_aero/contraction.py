"""Grid nodes of the Kriging contraction, rounded exactly as the full grid's BLAS product rounds them.

A full aero-map grid sums ``partial[row, i] * last[column, i]`` over the training points in one
matrix product (OpenBLAS ``dgemm``), and the weights (~1e6, alternating signs) cancel, so a
node summed in any other order differs from the grid's by ~1e-9 of the output: enough for the
lap simulator's fixed point to stop one iteration earlier or later (event results then move by
up to ~1e-6). The product's own order is a fused-multiply-add chain over blocks of the summed
axis, the blocks added at the end; which blocks depends on the BLAS build and the CPU. So
:func:`dgemm_blocks` finds them once per process and shape, by checking candidate block lists
against the product itself on every grid node, and :func:`blocked_dots` repeats that order for
any nodes. Where no candidate reproduces the product bit for bit (another BLAS, no numba),
there is no order to repeat and callers compute the full grid instead.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

try:
    import numba
    from llvmlite import ir  # type: ignore[import-untyped]
    from numba.core import cgutils
    from numba.extending import intrinsic
except ImportError:  # no node path: lazy maps compute their grids in full
    numba = None  # type: ignore[assignment]

#: OpenBLAS splits the summed axis of dgemm into blocks of GEMM_Q, halving (rounded up to
#: GEMM_UNROLL) a remainder between GEMM_Q and 2 GEMM_Q; candidate (GEMM_Q, GEMM_UNROLL) pairs.
BLOCK_SIZES = (256, 384, 512, 320, 192, 128, 640, 768)
UNROLLS = (8, 16, 4, 24, 32, 2, 6, 1)
_KNOWN: dict[tuple[int, ...], np.ndarray | None] = {}

if numba is not None:
    @intrinsic
    def _fma(typingctx, a, b, c):
        """LLVM's fused multiply-add (a * b + c, rounded once), as BLAS kernels use it."""
        def codegen(context, builder, signature, arguments):
            double = ir.DoubleType()
            function = cgutils.get_or_insert_function(builder.module, ir.FunctionType(double, [double] * 3), "llvm.fma.f64")
            return builder.call(function, arguments)
        return numba.types.float64(numba.types.float64, numba.types.float64, numba.types.float64), codegen

    @numba.njit(cache=True)
    def _blocked_dots(rows, others, blocks):  # pragma: no cover - compiled
        length, count = rows.shape
        total = np.zeros(count)
        block_sum = np.empty(count)
        for b in range(blocks.size - 1):
            block_sum[:] = 0.0
            for i in range(blocks[b], blocks[b + 1]):
                for m in range(count):  # independent chains: vectorised across the nodes
                    block_sum[m] = _fma(rows[i, m], others[i, m], block_sum[m])
            for m in range(count):
                total[m] = block_sum[m] if b == 0 else total[m] + block_sum[m]
        return total

    @numba.njit(cache=True)
    def _blocked_grid(partial, last_t, blocks):  # pragma: no cover - compiled
        rows, columns = partial.shape[0], last_t.shape[1]
        total = np.zeros((rows, columns))
        block_sum = np.empty(columns)
        for row in range(rows):
            for b in range(blocks.size - 1):
                block_sum[:] = 0.0
                for i in range(blocks[b], blocks[b + 1]):
                    for c in range(columns):
                        block_sum[c] = _fma(partial[row, i], last_t[i, c], block_sum[c])
                for c in range(columns):
                    total[row, c] = block_sum[c] if b == 0 else total[row, c] + block_sum[c]
        return total

    @numba.njit(cache=True)
    def _tensor_nodes(weights, first, second, last, flat, blocks):  # pragma: no cover
        grids, length, count = weights.shape[0], weights.shape[1], flat.size
        row_nodes = second.shape[1] * last.shape[1]  # the flat index in C order: (first * second + second) * last + last
        first_index, second_index, last_index = flat // row_nodes, (flat // last.shape[1]) % second.shape[1], flat % last.shape[1]
        total = np.zeros((grids, count))
        products = np.empty((4, length))
        nodes = np.empty(4, dtype=np.int64)
        rows = np.empty(4, dtype=np.int64)  # which products each node of a group uses: nodes of one row share them
        for g in range(grids):
            weight = weights[g]
            for start in range(0, count, 4):  # four nodes at once: four independent fused chains
                distinct = 0
                for k in range(4):
                    node = min(start + k, count - 1)
                    nodes[k] = node
                    if k > 0 and first_index[node] == first_index[nodes[k - 1]] and \
                            second_index[node] == second_index[nodes[k - 1]]:
                        rows[k] = rows[k - 1]
                        continue
                    a, b = first[g, first_index[node]], second[g, second_index[node]]
                    for i in range(length):  # the grid's products (weight * first) * second, vectorised
                        products[distinct, i] = (weight[i] * a[i]) * b[i]
                    rows[k] = distinct
                    distinct += 1
                p0, p1, p2, p3 = products[rows[0]], products[rows[1]], products[rows[2]], products[rows[3]]
                c0, c1, c2, c3 = (last[g, last_index[nodes[0]]], last[g, last_index[nodes[1]]], last[g, last_index[nodes[2]]],
                                  last[g, last_index[nodes[3]]])
                t0 = t1 = t2 = t3 = 0.0
                for b in range(blocks.size - 1):
                    s0 = s1 = s2 = s3 = 0.0
                    for i in range(blocks[b], blocks[b + 1]):
                        s0 = _fma(p0[i], c0[i], s0)
                        s1 = _fma(p1[i], c1[i], s1)
                        s2 = _fma(p2[i], c2[i], s2)
                        s3 = _fma(p3[i], c3[i], s3)
                    if b == 0:
                        t0, t1, t2, t3 = s0, s1, s2, s3
                    else:
                        t0, t1, t2, t3 = t0 + s0, t1 + s1, t2 + s2, t3 + s3
                total[g, nodes[0]], total[g, nodes[1]], total[g, nodes[2]], total[g, nodes[3]] = t0, t1, t2, t3
        return total


def tensor_nodes(weights: np.ndarray, factors: tuple[np.ndarray, np.ndarray, np.ndarray], indices: tuple[np.ndarray, ...],
                 blocks: np.ndarray) -> np.ndarray:
    """Correlation sums at nodes of three-axis grids in dgemm's order for ``blocks``: grids x nodes.

    ``weights``: grids x training points; ``factors``: per axis, grids x axis nodes x training
    points; ``indices``: one index array per axis.
    """
    shape = tuple(factor.shape[1] for factor in factors)
    flat = np.ravel_multi_index(tuple(np.asarray(index, dtype=np.int64) for index in indices), shape)
    return tensor_nodes_flat(weights, factors, flat, blocks)


def tensor_nodes_flat(weights: np.ndarray, factors: tuple[np.ndarray, np.ndarray, np.ndarray], flat: np.ndarray,
                      blocks: np.ndarray) -> np.ndarray:
    """:func:`tensor_nodes` at flat node indices (C order over the factors' axis nodes): no index arrays per axis to build."""
    return _tensor_nodes(weights, factors[0], factors[1], factors[2], np.asarray(flat, dtype=np.int64), blocks)


def blocked_dots(rows_t: np.ndarray, others_t: np.ndarray, blocks: np.ndarray) -> np.ndarray:
    """Sum over the first axis of ``rows_t * others_t`` (length x nodes) in dgemm's order for ``blocks``."""
    return _blocked_dots(np.ascontiguousarray(rows_t), np.ascontiguousarray(others_t), blocks)


def candidate_blocks(length: int) -> list[np.ndarray]:
    """Block boundaries OpenBLAS may use for a summed axis of ``length``, most likely first (one block first)."""
    candidates = [np.array([0, length])]
    for block_size in BLOCK_SIZES:
        for unroll in UNROLLS:
            bounds, start = [0], 0
            while start < length:
                size = length - start
                if size >= 2 * block_size:
                    size = block_size
                elif size > block_size:
                    size = -(-(size // 2) // unroll) * unroll
                start += size
                bounds.append(start)
            candidate = np.array(bounds)
            if not any(np.array_equal(candidate, known) for known in candidates):
                candidates.append(candidate)
    return candidates


def dgemm_blocks(rows: int, last: np.ndarray, partial: Callable[[], np.ndarray]) -> np.ndarray | None:
    """The blocks that make :func:`blocked_dots` give ``partial() @ last.T`` (``rows`` rows) on every node; None if none do.

    Found once per process and shape, on the first grid of that shape (``partial`` is called
    then only) and checked on every one of its nodes: the order depends on the shapes (a small
    product takes another kernel), not on the values.
    """
    key = (rows, *last.shape)
    if key not in _KNOWN:
        _KNOWN[key] = None
        if numba is not None:
            first = np.ascontiguousarray(partial())
            product, last_t = first @ last.T, np.ascontiguousarray(last.T)  # the product exactly as the grid computes it
            for blocks in candidate_blocks(first.shape[1]):
                if np.array_equal(_blocked_grid(first[:4], last_t, blocks), product[:4]) and \
                        np.array_equal(_blocked_grid(first, last_t, blocks), product):  # cheap rejection, then every node
                    _KNOWN[key] = blocks
                    break
    return _KNOWN[key]
