"""linear_solver="pardiso" (MKL PARDISO through the optional pypardiso, symmetric indefinite):
same solutions as SuperLU, the analysis kept per sparsity pattern, and "auto"'s choice and
fallback. Skipped where pypardiso is not installed, except the missing-package checks."""

from __future__ import annotations

import importlib.util
import sys

import numpy as np
import pytest
from scipy import sparse

from kfea.errors import InputError
from kfea.fem import linear
from kfea.fem.laws.neo_hookean import NeoHookean
from kfea.fem.laws.planar import plane_strain
from kfea.fem.solver import solve
from kfea.fem.strip import hinge_strip

needs_pardiso = pytest.mark.skipif(not linear.has_pardiso(), reason="pypardiso not installed")


def _indefinite(n=60, seed=0):
    """A symmetric indefinite saddle-point matrix (SPD block, constraint rows) and a rhs."""
    rng = np.random.default_rng(seed)
    M = sparse.random(n, n, density=0.1, random_state=rng) + sparse.eye(n)
    B = sparse.random(n, 6, density=0.3, random_state=rng) + sparse.eye(n, 6)
    K = sparse.bmat([[M @ M.T + sparse.eye(n), B], [B.T, -1e-3 * sparse.eye(6)]], format="csr")
    return K, rng.standard_normal(n + 6)


@needs_pardiso
def test_pardiso_matches_superlu_on_an_indefinite_matrix():
    K, b = _indefinite()
    x = linear.PardisoFactorizer(threads=1)(K)(b)
    assert np.abs(x - linear.superlu(K)(b)).max() <= 1e-10 * np.abs(x).max()
    assert np.linalg.norm(K @ x - b) <= 1e-12 * np.linalg.norm(b)


@needs_pardiso
def test_analysis_kept_while_the_pattern_is_unchanged():
    K, b = _indefinite()
    f = linear.PardisoFactorizer(threads=1)
    first = f(K)
    second = f(2.0 * K)  # same pattern, new values: numerical factorisation only
    assert (f.analyses, f.factorizations) == (1, 2)
    assert np.allclose(2.0 * K @ second(b), b, rtol=0, atol=1e-12 * np.abs(b).max())
    # the first closure refactorises its own matrix instead of using the second's factor
    assert np.linalg.norm(K @ first(b) - b) <= 1e-12 * np.linalg.norm(b)
    assert (f.analyses, f.factorizations) == (1, 3)
    K2 = K + sparse.eye(K.shape[0], k=3) + sparse.eye(K.shape[0], k=-3)  # new pattern
    x2 = f(K2)(b)
    assert f.analyses == 2 and np.linalg.norm(K2 @ x2 - b) <= 1e-10 * np.linalg.norm(b)


@needs_pardiso
def test_inertia_and_threads():
    K, _ = _indefinite()
    f = linear.PardisoFactorizer(threads=1)
    f(K)
    assert f.threads == 1 and f.inertia == (60, 6) and f.perturbed_pivots == 0
    with pytest.raises(InputError, match="threads"):
        linear.PardisoFactorizer(threads=0)


@needs_pardiso
def test_missing_diagonal_is_a_linear_solve_error():
    K = sparse.csr_matrix(np.array([[0.0, 1.0], [1.0, 0.0]]))  # no stored diagonal
    with pytest.raises(linear.LinearSolveError, match="diagonal"):
        linear.PardisoFactorizer(threads=1)(K)


@needs_pardiso
def test_hinge_fold_with_pardiso_equals_superlu():
    """The Q2 hinge strip under rotation control (3 increments): the same Newton path and
    converged displacements to 1e-10 of their size."""
    problem = hinge_strip(
        plane_strain(NeoHookean.from_E_nu(1.0, 0.3)), 10.0, 1.0, 10, 1, rotation=1.0
    )
    a = solve(problem, increments=3, linear_solver="pardiso").final
    b = solve(problem, increments=3, linear_solver="superlu").final
    assert a.moment == pytest.approx(b.moment, rel=1e-10)
    assert np.abs(a.u - b.u).max() <= 1e-10 * np.abs(b.u).max()


@needs_pardiso
def test_auto_prefers_qdldl_where_it_pays_else_pardiso():
    auto = linear.AutoFactorizer()
    n, per_row = 7000, 101  # ldl_pays looks at the shape and the entries per row only
    dense_rows = sparse.csr_matrix(
        (
            np.ones(n * per_row),
            np.tile(np.arange(per_row), n),
            np.arange(0, n * per_row + 1, per_row),
        ),
        shape=(n, n),
    )
    expected = "qdldl" if importlib.util.find_spec("qdldl") else "pardiso"
    assert auto.backend(sparse.eye(n).tocsr()) == expected
    assert auto.backend(dense_rows) == "pardiso"
    if importlib.util.find_spec("qdldl"):  # shell-like rows (61-100 entries): PARDISO if there
        shell_rows = dense_rows[:, : n - 1][:, :70]
        shell_rows = sparse.csr_matrix(sparse.hstack([shell_rows, sparse.csr_matrix((n, n - 70))]))
        assert auto.backend(shell_rows) == "pardiso"
        assert linear.AutoFactorizer(pardiso=False).backend(shell_rows) == "multifrontal"
        assert linear.AutoFactorizer(pardiso=False, frontal=False).backend(shell_rows) == "qdldl"
    assert linear.AutoFactorizer(ldl=False).backend() == "pardiso"
    assert linear.AutoFactorizer(pardiso=False, ldl=False).backend() == "fallback"


@needs_pardiso
def test_auto_falls_back_on_an_inaccurate_solve():
    K, b = _indefinite()
    calls = []

    def spy(A):
        calls.append(A.shape)
        return linear.superlu(A)

    auto = linear.AutoFactorizer(spy, ldl=False, threads=1, residual_tol=0.0, backward_tol=0.0)
    x = auto(K)(b)
    assert calls == [K.shape] and auto.fallbacks == 1
    assert np.linalg.norm(K @ x - b) <= 1e-12 * np.linalg.norm(b)


def test_without_pypardiso(monkeypatch):
    monkeypatch.setitem(sys.modules, "pypardiso", None)  # import fails as if not installed
    assert not linear.has_pardiso()
    with pytest.raises(InputError, match="pip install pypardiso"):
        linear.get_linear_solver("pardiso")
    assert linear.AutoFactorizer(ldl=False).backend() == "fallback"


@needs_pardiso
def test_factor_memory_released_with_the_factorizer():
    """PARDISO holds its factor in MKL memory until phase -1 (40 unreleased 20k-row
    factorisations grew the process by 390 MB); dropping the factoriser releases it."""
    import gc

    K, b = _indefinite()
    f = linear.PardisoFactorizer(threads=1)
    f(K)(b)
    released = []
    solver = f._solver
    free = solver.free_memory
    solver.free_memory = lambda everything=False: (released.append(everything), free(everything))
    del f
    gc.collect()
    assert released == [True]


@needs_pardiso
def test_direct_call_equals_pypardisos_own_and_keeps_the_one_based_pattern():
    """The direct MKL call (kept 1-based indices) and pypardiso's ``_call_pardiso`` (the route
    for a pypardiso without the internals it uses) give the same solution; the 1-based copies
    are made once per pattern."""
    from kfea.fem.pardiso import PardisoFactorizer

    K, b = _indefinite()
    direct, own = PardisoFactorizer(threads=1), PardisoFactorizer(threads=1)
    own._direct = False
    x = direct(K)(b)
    assert np.array_equal(x, own(K)(b))
    kept = direct._indices
    direct(K)(2 * b)
    assert direct._indices is kept  # same pattern: the 1-based copies are kept
    K2 = K + sparse.eye(K.shape[0], k=3)  # a new pattern: new copies
    direct(K2)(b)
    assert direct._indices is not kept
    assert np.allclose(K @ x, b, atol=1e-10 * np.abs(b).max())
