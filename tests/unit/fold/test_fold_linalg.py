"""The fold Newton's linear algebra: the upper-triangle free-DOF tangent assembled from node-pair
blocks (against the whole tangent sliced), its factorisations (PARDISO Cholesky, LDLᵀ once a
tangent is indefinite, SuperLU) against dense solves, the backward-difference predictor (exact
on polynomials of its degree), and the one-pass lookup of fold elements."""

import numpy as np
import pytest
from scipy import sparse

from kfea.errors import PatternError
from kfea.fem.linear import has_pardiso
from kfea.fold import FoldSystem, Stiffness, from_pattern
from kfea.fold.blocks import expand_blocks
from kfea.fold.geometry import dihedral_all, dihedral_gradient
from kfea.fold.kinematics import miura_pattern
from kfea.fold.linalg import TangentFactorizer, symmetric_from_upper, upper_matvec
from kfea.fold.sequence import extrapolate
from kfea.fold.solvers import support_dofs


def _system(n=3):
    model = from_pattern(miura_pattern(n, n, a=0.01, b=0.012, gamma=1.0))
    stiffness = Stiffness(modulus=3e9, thickness=2e-4, fold="linear", fold_k=0.1)
    return model, FoldSystem(model, stiffness)


def _state(model, system, seed=0):
    rng = np.random.default_rng(seed)
    x = model.nodes + 1e-3 * rng.normal(size=model.nodes.shape)
    theta0 = system.theta_flat + 0.3 * rng.normal(size=len(model.hinges))
    return x, theta0


def test_upper_free_tangent_is_the_upper_triangle_of_the_sliced_tangent():
    model, system = _system()
    x, theta0 = _state(model, system)
    fixed = support_dofs(model)
    free = np.setdiff1d(np.arange(system.n_dof), fixed)
    K = system.evaluate(x, theta0).stiffness
    U = system.evaluate(x, theta0, pattern=system.tangent_pattern(free)).stiffness
    ref = sparse.triu(K[free][:, free]).toarray()
    assert U.shape == (len(free), len(free))
    assert np.abs(U.toarray() - ref).max() <= 1e-13 * np.abs(ref).max()
    v = np.random.default_rng(1).normal(size=len(free))
    assert np.allclose(upper_matvec(U, v), K[free][:, free] @ v, rtol=1e-12, atol=0)
    assert np.allclose(symmetric_from_upper(U).toarray(), K[free][:, free].toarray())


def test_hessian_blocks_expand_to_the_symmetric_hessian():
    """The expanded blocks of every hinge of a perturbed Miura sheet against central
    differences of the gradient (each hinge on its own copy of its 4 nodes, so all hinges are
    differenced at once), symmetric, and with zero block-row sums (translation invariance)."""
    model, _ = _system(2)
    x = model.nodes + 1e-3 * np.random.default_rng(4).normal(size=model.nodes.shape)
    _, _, blocks = dihedral_all(x, model.hinges)
    full = expand_blocks(blocks)
    local = x[model.hinges].reshape(-1, 3)
    own = np.arange(len(local)).reshape(-1, 4)
    fd = np.empty_like(full)
    eps = 1e-7
    for a in range(4):
        for c in range(3):
            d = np.zeros_like(local)
            d[own[:, a], c] = eps
            g_p, g_m = (dihedral_gradient(local + s * d, own) for s in (1.0, -1.0))
            fd[:, :, 3 * a + c] = (g_p - g_m) / (2 * eps)
    assert np.abs(full - fd).max() <= 1e-6 * np.abs(full).max()
    assert np.abs(full - full.transpose(0, 2, 1)).max() <= 1e-12 * np.abs(full).max()
    assert np.abs(full.reshape(-1, 12, 4, 3).sum(axis=2)).max() <= 1e-9 * np.abs(full).max()


def _spd_and_indefinite(side=55):
    """Upper triangles of a shifted grid Laplacian: positive definite (+0.1) and indefinite
    (−0.37: a few negative eigenvalues, none near zero), 3,025 unknowns."""
    d = sparse.diags([-1.0, 2.0, -1.0], [-1, 0, 1], shape=(side, side))
    eye = sparse.identity(side)
    lap = sparse.kron(d, eye) + sparse.kron(eye, d)
    n = side * side
    return (sparse.triu(lap + s * sparse.identity(n)).tocsr() for s in (0.1, -0.37))


@pytest.mark.parametrize("choice", ["superlu", "pardiso", "qdldl", "multifrontal"])
def test_factorizations_solve_both_definite_and_indefinite_tangents(choice):
    if choice == "pardiso" and not has_pardiso():
        pytest.skip("pypardiso not installed")
    spd, indefinite = _spd_and_indefinite()
    f = TangentFactorizer(choice, threads=1, order=np.arange(spd.shape[0])[::-1])
    rhs = np.random.default_rng(2).normal(size=spd.shape[0])
    for U in (spd, indefinite, indefinite, spd, spd):
        x = f(U)(rhs)
        assert np.linalg.norm(upper_matvec(U, x) - rhs) <= 1e-10 * np.linalg.norm(rhs)
    assert f.factorizations == 5
    if choice == "pardiso":  # Cholesky; failed, LDLᵀ; LDLᵀ; LDLᵀ (the last was indefinite);
        # Cholesky (that LDLᵀ found no negative eigenvalue)
        assert f.counts == {"pardiso-cholesky": 2, "cholesky-failed": 1, "pardiso-ldlt": 3}
        assert f._cholesky.analyses == 1  # the failed attempt kept its symbolic analysis


def test_auto_keeps_the_multifrontal_ldlt_for_small_models(monkeypatch):
    import sys

    from kfea.fold.linalg import PARDISO_MIN_DOF

    assert TangentFactorizer("auto", n_free=PARDISO_MIN_DOF - 1).backend == "multifrontal"
    if has_pardiso():
        assert TangentFactorizer("auto", n_free=PARDISO_MIN_DOF).backend == "pardiso-cholesky"
    monkeypatch.setitem(sys.modules, "pypardiso", None)  # as if not installed
    from kfea.errors import InputError

    with pytest.raises(InputError, match="pypardiso"):
        TangentFactorizer("pardiso")
    assert TangentFactorizer("auto", n_free=10**6).backend == "multifrontal"  # no PARDISO
    with pytest.raises(InputError, match="unknown linear_solver"):
        TangentFactorizer("cholmod")


@pytest.mark.parametrize("degree", [0, 1, 2, 3, 4])
def test_extrapolation_is_exact_for_polynomials_of_its_degree(degree):
    coef = np.random.default_rng(degree).normal(size=(degree + 1, 2, 3))

    def p(t):
        return sum(c * t**k for k, c in enumerate(coef))

    points = [p(0.1 * k) for k in range(degree + 1)]  # spacing 0.1, last at 0.1 degree
    for s in (0.25, 0.5, 1.0):
        assert np.allclose(extrapolate(points, s), p(0.1 * (degree + s)), rtol=1e-10, atol=1e-12)
    if degree >= 1:  # one degree short: not exact (the test can fail)
        assert not np.allclose(extrapolate(points[1:], 1.0), p(0.1 * (degree + 1)))


def test_fold_elements_match_elements_of():
    model, _ = _system()
    names = model.fold_names
    many = model.fold_elements(names)
    for name in names:
        assert np.array_equal(many[name], model.elements_of(name))
    with pytest.raises(PatternError, match="no fold hinge named 'nope'"):
        model.fold_elements([names[0], "nope"])


def test_intersection_check_keeps_its_candidates_and_finds_what_the_full_check_finds():
    from kfea.fold.intersect import IntersectionCheck, intersecting_pairs

    tri = np.array([[0, 1, 2], [3, 4, 5]])
    base = np.array(
        [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0.2, 0.2, -0.5], [0.3, 0.2, 0.5], [0.2, 0.3, 0.5]],
        dtype=float,
    )
    check = IntersectionCheck(tri)
    far = base.copy()
    far[3:] += [3.0, 0, 0]  # the second triangle away: no crossing, out of the tree's reach
    assert len(check(far)) == 0 and check.rebuilds == 1
    assert len(check(far + 1e-3)) == 0 and check.rebuilds == 1  # small move: list kept
    hits = check(base)  # moved through: the list is rebuilt and the crossing found
    assert check.rebuilds == 2
    assert hits.tolist() == intersecting_pairs(base, tri).tolist() == [[0, 1]]


def test_an_inaccurate_pardiso_factor_is_replaced_by_superlu(monkeypatch):
    spd, _ = _spd_and_indefinite(20)
    f = TangentFactorizer("superlu", order=np.arange(spd.shape[0]))
    f._pardiso = True  # as the PARDISO chain, with a factor that solves wrongly
    monkeypatch.setattr(f, "_factor_pardiso", lambda U: lambda rhs: 0.5 * rhs)
    solve = f(spd)
    rhs = np.random.default_rng(5).normal(size=spd.shape[0])
    for _ in range(2):
        x = solve(rhs)
        assert np.linalg.norm(upper_matvec(spd, x) - rhs) <= 1e-12 * np.linalg.norm(rhs)
    assert f.fallbacks == 1


def test_intersection_check_ignores_a_common_translation():
    from kfea.fold.intersect import IntersectionCheck

    tri = np.array([[0, 1, 2], [3, 4, 5]])
    x = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [3, 0, 0], [4, 0, 0], [3, 1, 0]], dtype=float)
    check = IntersectionCheck(tri)
    check(x)
    check(x + np.array([10.0, -5.0, 2.0]))  # the whole sheet moved: relative positions kept
    assert check.rebuilds == 1
    x2 = x.copy()
    x2[3:] -= [2.5, 0, 0]  # one triangle moved toward the other by more than the margin
    check(x2)
    assert check.rebuilds == 2


def test_a_failed_ldlt_is_factorised_by_superlu_and_reported_so():
    """PARDISO LDLᵀ failing on a tangent: SuperLU factorises it, the backend and counts say so
    (they said ``pardiso-ldlt``), and the solve is exact."""
    from kfea.errors import LinearSolveError

    _, indefinite = _spd_and_indefinite(20)
    f = TangentFactorizer("superlu", order=np.arange(indefinite.shape[0]))
    f._pardiso, f._indefinite = True, True  # as the PARDISO chain after an indefinite tangent

    def fails(U):
        raise LinearSolveError("PARDISO failed in phase 22")

    f._ldlt = fails
    rhs = np.random.default_rng(6).normal(size=indefinite.shape[0])
    x = f(indefinite)(rhs)
    assert np.linalg.norm(upper_matvec(indefinite, x) - rhs) <= 1e-10 * np.linalg.norm(rhs)
    assert f.backend == "superlu" and f.fallbacks == 1
    assert f.counts == {"ldlt-failed": 1, "superlu": 1}


def test_a_failed_multifrontal_factor_is_factorised_by_superlu_and_reported_so(monkeypatch):
    """The multifrontal LDLᵀ failing on a tangent (a singular pivot block): SuperLU factorises
    it, the backend and counts say so, and the solve is exact; the next tangent is tried with
    the multifrontal again."""
    from kfea.errors import LinearSolveError
    from kfea.fem import multifrontal

    spd, indefinite = _spd_and_indefinite(20)
    f = TangentFactorizer("multifrontal", order=np.arange(spd.shape[0]))
    rhs = np.random.default_rng(7).normal(size=spd.shape[0])
    calls = []

    def fails(self, K):
        calls.append(K.shape)
        raise LinearSolveError("singular pivot block")

    original = multifrontal.MultifrontalFactorizer.__call__
    monkeypatch.setattr(multifrontal.MultifrontalFactorizer, "__call__", fails)
    x = f(indefinite)(rhs)
    assert np.linalg.norm(upper_matvec(indefinite, x) - rhs) <= 1e-10 * np.linalg.norm(rhs)
    assert f.backend == "superlu" and f.fallbacks == 1 and calls
    monkeypatch.setattr(multifrontal.MultifrontalFactorizer, "__call__", original)
    x = f(spd)(rhs)
    assert np.linalg.norm(upper_matvec(spd, x) - rhs) <= 1e-10 * np.linalg.norm(rhs)
    assert f.backend == "multifrontal"
    assert f.counts == {"multifrontal-failed": 1, "superlu": 1, "multifrontal": 1}
