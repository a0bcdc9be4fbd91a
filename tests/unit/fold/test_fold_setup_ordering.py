"""The geometric nested-dissection order (kfea.fold.ordering.nested_dissection): a permutation
whose Cholesky factor of a grid Laplacian fills far less than the natural row-by-row order's
(George 1973: O(N log N) against the band's O(N^1.5))."""

import numpy as np

from kfea.fold.ordering import nested_dissection


def _grid(k):
    i, j = np.meshgrid(np.arange(k), np.arange(k), indexing="ij")
    xy = np.column_stack([i.ravel(), j.ravel()]).astype(float)
    node = np.arange(k * k).reshape(k, k)
    edges = np.vstack(
        [
            np.column_stack([node[:-1].ravel(), node[1:].ravel()]),
            np.column_stack([node[:, :-1].ravel(), node[:, 1:].ravel()]),
            np.column_stack([node[:-1, :-1].ravel(), node[1:, 1:].ravel()]),  # triangulated
        ]
    )
    return xy, edges


def _factor_nonzeros(edges, n, order):
    """Entries of the Cholesky factor of the graph Laplacian (+ I) in ``order``."""
    a = np.eye(n)
    np.add.at(a, (edges[:, 0], edges[:, 0]), 1.0)
    np.add.at(a, (edges[:, 1], edges[:, 1]), 1.0)
    np.add.at(a, (edges[:, 0], edges[:, 1]), -1.0)
    np.add.at(a, (edges[:, 1], edges[:, 0]), -1.0)
    lower = np.linalg.cholesky(a[np.ix_(order, order)])
    return int(np.sum(np.abs(lower) > 1e-13))


def test_nested_dissection_is_a_permutation_that_cuts_the_fill():
    k = 30
    xy, edges = _grid(k)
    rng = np.random.default_rng(1)
    shuffle = rng.permutation(k * k)  # node numbers scrambled: the order comes from xy alone
    inverse = np.argsort(shuffle)
    order = nested_dissection(xy[shuffle], inverse[edges])
    assert np.array_equal(np.sort(order), np.arange(k * k))
    nd = _factor_nonzeros(inverse[edges], k * k, order)
    natural = _factor_nonzeros(edges, k * k, np.arange(k * k))  # banded: ~ k per row
    assert nd < 0.65 * natural  # measured 15,547 against 27,710


def test_small_parts_are_left_in_their_order():
    xy, edges = _grid(4)
    assert np.array_equal(nested_dissection(xy, edges, leaf=16), np.arange(16))
    assert len(nested_dissection(np.zeros((0, 2)), np.zeros((0, 2), dtype=int))) == 0
