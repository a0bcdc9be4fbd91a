"""The public summation matrices of the tangent pattern (kfea.fold.sparsity.BlockScatter
``summation``) and the evaluation's use of them (kfea.fold.assembly.FoldSystem): the
evaluation folds the bar blocks and signs into copies of these matrices, so a pattern that
exposes only ``summation`` and ``matrix`` (no ``data``) gives the same tangent, bit for bit.
The system's kept work arrays do not stop it from being pickled or deep-copied."""

import math

import numpy as np
import pytest
from scipy import sparse

from kfea.fold import FoldSystem, Stiffness, from_pattern
from kfea.fold.solvers import support_dofs
from kfea.pattern.generators.miura import miura_ori


@pytest.fixture(scope="module")
def sheet():
    model = from_pattern(miura_ori(3, 2, gamma=math.radians(60)), triangulation="N5B8")
    system = FoldSystem(model, Stiffness(modulus=3e9, thickness=2e-4, fold="linear", fold_k=0.1))
    rng = np.random.default_rng(4)
    x = model.nodes + 1e-3 * rng.standard_normal(model.nodes.shape)
    theta0 = system.theta_flat + 0.2 * rng.standard_normal(len(model.hinges))
    free = np.setdiff1d(np.arange(system.n_dof), support_dofs(model))
    return system, x, theta0, free


@pytest.mark.parametrize("upper_free", [False, True])
def test_summation_matrices_sum_the_blocks_into_the_data(sheet, upper_free):
    """``data(blocks) = Σ_g summation[g] @ blocks[g].ravel()`` bit for bit, one (nnz, 9 P E)
    CSR 0/1 matrix per element group."""
    system, _, _, free = sheet
    pattern = system.tangent_pattern(free if upper_free else None)
    rng = np.random.default_rng(1)
    pairs = (3, 10)  # bar blocks pp, qq, pq; hinge blocks of PAIRS
    counts = (len(system.model.bars), len(system.model.hinges))
    blocks = [rng.standard_normal((p, 3, 3, e)) for p, e in zip(pairs, counts, strict=True)]
    assert len(pattern.summation) == 2
    total = np.zeros(pattern.nnz)
    for matrix, values in zip(pattern.summation, blocks, strict=True):
        assert sparse.issparse(matrix) and matrix.format == "csr"
        assert matrix.shape == (pattern.nnz, values.size)
        assert np.array_equal(matrix.data, np.ones(matrix.nnz))
        total += matrix @ values.ravel()
    assert np.array_equal(pattern.data(blocks), total)


class _SummationOnly:
    """A pattern seen through ``summation`` and ``matrix`` alone."""

    def __init__(self, pattern):
        self.summation, self.matrix = pattern.summation, pattern.matrix


def test_evaluation_reads_the_public_summation_matrices(sheet):
    system, x, theta0, free = sheet
    pattern = system.tangent_pattern(free)
    expected = system.evaluate(x, theta0, pattern=pattern).stiffness
    got = system.evaluate(x, theta0, pattern=_SummationOnly(pattern)).stiffness
    assert np.array_equal(got.indptr, expected.indptr)
    assert np.array_equal(got.indices, expected.indices)
    assert np.array_equal(got.data, expected.data)


def test_a_system_pickles_and_deep_copies_without_its_work_arrays(sheet):
    """A FoldSystem goes to worker processes (pickle) and is deep-copied: its kept work array,
    lock and scatter caches are left behind and rebuilt, and the copy evaluates the same."""
    import copy
    import pickle

    system, x, theta0, free = sheet
    pattern = system.tangent_pattern(free)
    expected = system.evaluate(x, theta0, pattern=pattern)  # the caches are filled
    for other in (pickle.loads(pickle.dumps(system)), copy.deepcopy(system)):
        got = other.evaluate(x, theta0, pattern=other.tangent_pattern(free))
        assert np.array_equal(got.force, expected.force)
        assert np.array_equal(got.stiffness.data, expected.stiffness.data)
        full = other.evaluate(x, theta0).stiffness
        assert np.array_equal(full.data, system.evaluate(x, theta0).stiffness.data)
