"""The tangent's assembly pattern (kfea.fold.sparsity.BlockScatter) against a plain DOF-level
construction: the same CSR pattern, diagonal and, bit for bit, the same assembled entries —
each one summed over its element values in value order, as the sparse product of the pattern
built before the set-up speed-up did (so the Newton iterations see the same numbers)."""

import numpy as np
import pytest

from kfea.fold.blocks import BAR_PAIRS, PAIRS
from kfea.fold.sparsity import BlockScatter


def reference(n_nodes, groups, free=None):
    """Pattern and per group the (V, 2) data positions (direct, mirror; -1: none) of every
    value in (P, 3, 3, E) order, from the DOF pairs of every element."""
    n_dof = 3 * n_nodes
    entries = set()
    for nodes, _ in groups:
        dofs = (3 * nodes[:, :, None] + np.arange(3)).reshape(len(nodes), -1)
        for row in dofs:
            entries.update((int(r), int(c)) for r in row for c in row)
    if free is not None:
        index = {int(d): k for k, d in enumerate(free)}
        entries = {(index[r], index[c]) for r, c in entries if r in index and c in index}
        entries = {(r, c) for r, c in entries if r <= c}
        n_dof = len(free)
    else:
        index = {d: d for d in range(n_dof)}
    ordered = sorted(entries)
    position = {rc: k for k, rc in enumerate(ordered)}
    rows = np.array([r for r, _ in ordered], dtype=np.int64).reshape(-1)
    indices = np.array([c for _, c in ordered], dtype=np.int64).reshape(-1)
    indptr = np.concatenate([[0], np.cumsum(np.bincount(rows, minlength=n_dof))])
    targets = []
    for nodes, pairs in groups:
        t = []
        for a, b in pairs:
            for alpha in range(3):
                for beta in range(3):
                    for e in range(len(nodes)):
                        r, c = 3 * nodes[e, a] + alpha, 3 * nodes[e, b] + beta
                        d = position.get((index.get(r), index.get(c)), -1)
                        m = -1 if a == b else position.get((index.get(c), index.get(r)), -1)
                        if free is not None:  # one triangle: the kept one of the two
                            d, m = (d, -1) if d >= 0 else (m, -1)
                        t.append((d, m))
        targets.append(np.array(t))
    return indptr, indices, np.flatnonzero(rows == indices), targets


def sequential_sum(targets, blocks, nnz):
    """Each group's entries summed value by value (``np.add.at`` adds in index order), then
    the groups added."""
    out = np.zeros(nnz)
    for t, values in zip(targets, blocks, strict=True):
        pos = t.reshape(-1)  # (direct, mirror) of each value, in value order
        use = pos >= 0
        part = np.zeros(nnz)
        np.add.at(part, pos[use], np.repeat(values.reshape(-1), 2)[use])
        out += part
    return out


def random_groups(rng, n_nodes):
    bars = rng.integers(0, n_nodes, (40, 2))  # a repeated node too: a bar (p, p)
    bars[0, 1] = bars[0, 0]
    hinges = np.array([rng.choice(n_nodes, 4, replace=False) for _ in range(30)])
    return [(bars, BAR_PAIRS), (hinges, PAIRS)]


def miura_groups():
    import math

    from kfea.fold import from_pattern
    from kfea.fold.solvers import central_panel, support_dofs
    from kfea.pattern.generators.miura import miura_ori

    model = from_pattern(miura_ori(4, 3, gamma=math.radians(60)))
    fixed = support_dofs(model, central_panel(model))
    free = np.setdiff1d(np.arange(3 * model.n_nodes), fixed)
    return model.n_nodes, [(model.bars, BAR_PAIRS), (model.hinges, PAIRS)], free


@pytest.mark.parametrize("case", ["random", "miura"])
@pytest.mark.parametrize("upper_free", [False, True])
def test_block_scatter_matches_the_dof_level_assembly_bit_for_bit(case, upper_free):
    rng = np.random.default_rng(7)
    if case == "random":
        n_nodes = 25
        groups = random_groups(rng, n_nodes)
        free = np.sort(rng.choice(3 * n_nodes, 3 * n_nodes - 9, replace=False))
    else:
        n_nodes, groups, free = miura_groups()
    free = free if upper_free else None
    pattern = BlockScatter(n_nodes, groups, free)
    indptr, indices, diagonal, targets = reference(n_nodes, groups, free)
    assert pattern.indptr.dtype == pattern.indices.dtype == np.int32
    assert np.array_equal(pattern.indptr, indptr) and np.array_equal(pattern.indices, indices)
    assert np.array_equal(pattern.diagonal, diagonal) and pattern.nnz == len(indices)
    n = 3 * n_nodes if free is None else len(free)
    assert pattern.shape == (n, n)
    # values of very different sizes: a different summation order shows in the last bits
    blocks = [
        rng.standard_normal((len(p), 3, 3, len(nodes))) * 10.0 ** rng.integers(-8, 8, len(nodes))
        for nodes, p in groups
    ]
    got = pattern.data(blocks)
    assert np.array_equal(got, sequential_sum(targets, blocks, pattern.nnz))
    K = pattern.matrix(got)
    assert K.shape == (n, n) and K.has_sorted_indices and K.nnz == pattern.nnz
