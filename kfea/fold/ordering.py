"""Geometric nested-dissection ordering of the nodes for the sparse direct solves.

Bar-and-hinge models of sheets are planar graphs, for which nested dissection keeps the fill of
a Cholesky-like factor near ``O(N log N)`` (George 1973). The nodes are bisected recursively at
the median of their longer coordinate extent in the flat pattern; the nodes of one half that
have a neighbour in the other form the separator, numbered after both halves. SuperLU then
factorises in this order (``permc_spec="NATURAL"``, symmetric mode).
"""

from __future__ import annotations

import numpy as np


def nested_dissection(xy: np.ndarray, edges: np.ndarray, *, leaf: int = 16) -> np.ndarray:
    """A permutation (N,) of the nodes: halves first, separators last, recursively.

    Parameters
    ----------
    xy
        (N, 2) node coordinates.
    edges
        (E, 2) node pairs that share a matrix block (bars and hinge-element node pairs).
    leaf
        Parts of at most this many nodes are not split further (16: the 30,603-DOF tangent
        of a 100 × 100 Miura sheet factorises 11 % faster than with 64, with 9 % less fill).
    """
    from scipy.sparse import coo_matrix

    n = len(xy)
    a = coo_matrix((np.ones(len(edges)), (edges[:, 0], edges[:, 1])), shape=(n, n))
    adj = (a + a.T).tocsr()
    out: list[np.ndarray] = []
    stack: list[tuple[np.ndarray, bool]] = [(np.arange(n), False)]
    side = np.zeros(n, dtype=bool)
    while stack:
        nodes, is_separator = stack.pop()
        if is_separator or len(nodes) <= leaf:
            out.append(nodes)
            continue
        pts = xy[nodes]
        axis = int(np.argmax(np.ptp(pts, axis=0)))
        left = pts[:, axis] <= np.median(pts[:, axis])
        if left.all() or not left.any():
            out.append(nodes)
            continue
        side[:] = False
        side[nodes[~left]] = True
        lnodes = nodes[left]
        # the left nodes with a neighbour on the right: gathered from the CSR rows directly
        # (scipy's row indexing costs 70 µs a split)
        start = adj.indptr[lnodes]
        count = adj.indptr[lnodes + 1] - start
        at = np.repeat(start - np.cumsum(count) + count, count) + np.arange(count.sum())
        cross = np.zeros(len(lnodes), dtype=bool)
        cross[np.repeat(np.arange(len(lnodes)), count)[side[adj.indices[at]]]] = True
        # popped depth first: left half, right half, then the separator (post-order)
        stack.append((lnodes[cross], True))
        stack.append((nodes[~left], False))
        stack.append((lnodes[~cross], False))
    return np.concatenate(out) if out else np.zeros(0, dtype=np.int64)
