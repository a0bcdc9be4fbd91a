"""The fixed CSR pattern of the tangent and the map that scatters element matrices into it.

Every node carries 3 DOFs, so the pattern is built on node pairs (one entry per 3 × 3 block:
16 per hinge element instead of 144 DOF pairs) and expanded. Row ``3P + a`` holds, for each
block ``(P, Q)`` of node row ``P`` in column order, the columns ``3Q, 3Q + 1, 3Q + 2``; the
data slot of DOF entry ``(3P + a, 3Q + b)`` is therefore
``9 bptr[P] + 3 a nb[P] + 3 (blk − bptr[P]) + b`` with ``blk`` the block's index, ``bptr`` the
node-row pointer and ``nb[P]`` the number of blocks of row ``P``.

:class:`BlockScatter` computes these slots per block (:class:`NodeBlocks`: int32 node-pair
keys, each block's first slot and row stride) for the blocks the element groups give, and
sorts the values' data positions once, stably, straight into the rows of its summation matrix
(100 × 100 Miura sheet, free-DOF upper triangle: 0.15 s and 130 MB at peak, was 0.34 s and
290 MB, whose fresh pages cost up to 1.5 s more of system time on first use).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np


class NodeBlocks:
    """The node-pair blocks of element groups and the whole DOF-level CSR pattern they span.

    Parameters
    ----------
    n_nodes
        Number of nodes (3 DOFs each).
    elements
        Groups of elements as (E, n) node indices; every node pair of an element is a block.

    Attributes
    ----------
    indptr, indices
        The CSR pattern of the (3N, 3N) matrix (sorted column indices; ``indices`` int32,
        ``indptr`` int64).
    block_of
        Per group, (E, n, n) block index of each element's node pair ``(a, b)``.
    first, stride
        Per block ``(P, Q)``: data slot of entry ``(3P, 3Q)`` and the slot step from row
        ``3P + α`` to ``3P + α + 1`` (``3 nb[P]``); entry ``(3P + α, 3Q + β)`` is at
        ``first + α stride + β``.
    """

    def __init__(self, n_nodes: int, elements: Sequence[np.ndarray]) -> None:
        key_type = np.int32 if n_nodes * n_nodes < 2**31 else np.int64
        keys = []
        for nodes in elements:
            nodes = np.asarray(nodes, dtype=key_type)
            keys.append((nodes[:, :, None] * key_type(n_nodes) + nodes[:, None, :]).ravel())
        blocks, inverse = np.unique(np.concatenate(keys), return_inverse=True)
        block_row = blocks // n_nodes
        nb = np.bincount(block_row, minlength=n_nodes)
        bptr = np.concatenate([[0], np.cumsum(nb)])
        index_type = np.int32 if 9 * len(blocks) < 2**31 else np.int64
        local = np.arange(len(blocks)) - bptr[block_row]  # a block's place in its node row
        self.first = (9 * bptr[block_row] + 3 * local).astype(index_type)
        self.stride = (3 * nb[block_row]).astype(index_type)
        row_length = np.repeat(3 * nb, 3)
        self.indptr = np.concatenate([[0], np.cumsum(row_length)])
        # row 3P + α: the 3-wide column runs of the blocks of node row P (the same for every α)
        runs = (3 * (blocks % n_nodes)[:, None] + np.arange(3)).astype(np.int32).ravel()
        skip = np.repeat(3 * bptr[:-1], 3) - self.indptr[:-1]  # run position − entry position
        self.indices = runs[np.repeat(skip, row_length) + np.arange(self.indptr[-1])]
        self.block_of = []
        at = 0
        for nodes in elements:
            e, n = np.shape(nodes)
            self.block_of.append(inverse[at : at + e * n * n].reshape(e, n, n))
            at += e * n * n

    def slots(self, blk: np.ndarray, mirror: bool = False) -> np.ndarray:
        """(P, 3, 3, E) data slots of the entries ``(3P + α, 3Q + β)`` of the blocks ``blk``
        (P, E) at ``[:, α, β]``, or (``mirror``) of the entries ``(3P + β, 3Q + α)``."""
        a = np.arange(3, dtype=self.first.dtype)
        row, col = (a[None, :], a[:, None]) if mirror else (a[:, None], a[None, :])
        first, stride = self.first[blk][:, None, None, :], self.stride[blk][:, None, None, :]
        return first + row[None, :, :, None] * stride + col[None, :, :, None]


def block_pattern(
    n_nodes: int, elements: Sequence[np.ndarray]
) -> tuple[np.ndarray, np.ndarray, list[np.ndarray]]:
    """CSR ``indptr``, ``indices`` and per element group the data slot of each matrix entry.

    Parameters
    ----------
    n_nodes
        Number of nodes (3 DOFs each).
    elements
        Groups of elements as (E, n) node indices; their element matrices are (E, 3n, 3n) with
        DOFs ordered node by node.

    Returns
    -------
    indptr, indices
        The CSR pattern (sorted column indices).
    slots
        Per group, (E · 9n²,) data positions of the entries of ``matrices.ravel()``.
    """
    pattern = NodeBlocks(n_nodes, elements)
    out = []
    for blk in pattern.block_of:
        e, n, _ = blk.shape
        slot = pattern.slots(blk.reshape(e, n * n).T)  # (n·n, 3, 3, E): (a, b), α, β, e
        out.append(slot.reshape(n, n, 3, 3, e).transpose(4, 0, 2, 1, 3).astype(np.int64).ravel())
    return pattern.indptr, pattern.indices, out


class BlockScatter:
    """Assembly of symmetric element matrices, given as node-pair blocks, into a fixed CSR
    pattern: the whole matrix, or (``free``) only the upper triangle of its free-DOF part
    ``K_ff`` — what the LDLᵀ/Cholesky factorisations read.

    Parameters
    ----------
    n_nodes
        Number of nodes (3 DOFs each).
    groups
        Per element group ``(elements, pairs)``: (E, n) node indices and the node pairs
        ``(a, b)``, ``a ≤ b``, whose blocks ``∂²/∂x_a∂x_b`` are given, (len(pairs), 3, 3, E)
        (element axis last, :mod:`kfea.fold.blocks`); the blocks ``(b, a)`` are their
        transposes.
    free
        Sorted free DOFs; ``None`` for the whole matrix.

    Attributes
    ----------
    indptr, indices
        The pattern (int32); rows and columns are the free DOFs in order when ``free`` is
        given.
    nnz, shape
        Number of stored entries and the matrix shape.
    diagonal
        Data positions of the diagonal entries.
    summation
        Per element group, the sparse (nnz, 9 P E) 0/1 CSR matrix adding the group's blocks,
        raveled in their (P, 3, 3, E) layout, to their data positions (each row lists its
        values in value order): :meth:`data` is ``Σ_g summation[g] @ blocks[g].ravel()``. An
        assembly may fold signs or repeated blocks into a copy of it
        (:class:`kfea.fold.assembly.FoldSystem`).
    """

    def __init__(self, n_nodes: int, groups, free: np.ndarray | None = None) -> None:
        pattern = NodeBlocks(n_nodes, [nodes for nodes, _ in groups])
        n_dof = 3 * n_nodes
        indptr, indices = pattern.indptr, pattern.indices
        rows = np.repeat(np.arange(n_dof, dtype=np.int32), np.diff(indptr))
        target = None  # whole-pattern slot -> data position (nnz: dropped); None: the same
        if free is not None:
            index = np.full(n_dof, -1, dtype=np.int32)
            index[free] = np.arange(len(free))
            fr, fc = index[rows], index[indices]
            keep = (fr >= 0) & (fc >= 0) & (fr <= fc)
            rows, indices = fr[keep], fc[keep]
            indptr = np.concatenate([[0], np.cumsum(np.bincount(rows, minlength=len(free)))])
            target = np.full(len(keep), len(indices), dtype=pattern.first.dtype)
            target[keep] = np.arange(len(indices))
        self.nnz = len(indices)
        self.shape = (n_dof if free is None else len(free),) * 2
        self.indptr, self.indices = indptr.astype(np.int32), indices
        self.diagonal = np.flatnonzero(rows == indices)
        self.summation = []
        for (_, pairs), blk in zip(groups, pattern.block_of, strict=True):
            a, b = np.array(pairs).T
            direct = pattern.slots(blk[:, a, b].T)  # (P, 3, 3, E): entry (3P+α, 3Q+β)
            mirror = pattern.slots(blk[:, b, a].T, mirror=True)  # entry (3Q+β, 3P+α)
            if target is not None:
                direct, mirror = target[direct], target[mirror]
            mirror[a == b] = self.nnz  # a diagonal block holds both triangles itself
            if free is None:
                flat = np.stack([direct.ravel(), mirror.ravel()], axis=1).ravel()
            else:  # one triangle: the one of the two entries that is kept
                flat = np.where(direct < self.nnz, direct, mirror).ravel()
            self.summation.append(_summation(flat, direct.size, self.nnz))

    def data(self, blocks) -> np.ndarray:
        """The matrix entries (nnz,) from each group's (P, 3, 3, E) blocks."""
        out = self.summation[0] @ blocks[0].reshape(-1)
        for values, scatter in zip(blocks[1:], self.summation[1:], strict=True):
            out += scatter @ values.reshape(-1)
        return out

    def matrix(self, data: np.ndarray):
        """A CSR matrix of this pattern with entries ``data`` (shares the pattern arrays)."""
        from scipy.sparse import csr_matrix

        K = csr_matrix((data, self.indices, self.indptr), shape=self.shape)
        K.has_sorted_indices = True
        return K


def _summation(targets: np.ndarray, n_values: int, nnz: int):
    """The sparse (nnz, n_values) 0/1 matrix adding each value (P, 3, 3, E layout, raveled) to
    its data positions: ``targets`` holds 1 or 2 per value, value by value (``nnz``: dropped).
    A CSR product sums them 1.5-3x faster than ``np.bincount``; its rows list their values in
    order (a stable sort by position), so each entry is summed in value order."""
    from scipy.sparse import csr_matrix

    per = len(targets) // n_values if n_values else 1  # a group without elements: no values
    counts = np.bincount(targets, minlength=nnz + 1)
    order = np.argsort(targets, kind="stable")[: len(targets) - counts[nnz]]
    values = (order // per if per > 1 else order).astype(np.int32)
    indptr = np.concatenate([[0], np.cumsum(counts[:nnz])]).astype(np.int32)
    return csr_matrix((np.ones(len(values)), values, indptr), shape=(nnz, n_values))
