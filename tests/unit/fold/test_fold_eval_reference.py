"""The vectorised evaluation of a folded Miura sheet against a plain reference assembly and
finite differences.

The reference builds every element matrix densely, one route independent of
:mod:`kfea.fold.blocks`: hinges from the explicit Hessian blocks of the reference sheet §4
(Liu & Paulino 2017, *Proc. R. Soc. A* 473:20170348 — ``H_ij``, ``H_lj``, ``H_jj``, ``H_kk`` as
printed there, not from translation invariance) with ``K_h = k_t ∇θ∇θᵀ + M ∇²θ``; bars from
the §5 form ``K_b = (E_t A/L)[BᵀB + (D_u B + (D_u B)ᵀ)/L + D_u D_uᵀ/L²] + (N/L)[[I, −I], [−I, I]]``
in the displacements ``u = x − X``. Both are summed with ``np.add.at``. Tolerances: 1e-11
relative for the force and tangent (round-off of sums of large, cancelling terms), 1e-8 for
central differences (step 1e-7 of a 1 cm sheet; measured 1.1e-10 to 1.8e-10 for the tangent,
7.9e-11 to 1.3e-9 for the force).
"""

import numpy as np
import pytest
from scipy import sparse

from kfea.fold import BarLaw, FoldSystem, Stiffness, from_pattern
from kfea.fold.kinematics import miura_nodes, miura_pattern
from kfea.fold.solvers import support_dofs

A, B, GAMMA = 0.01, 0.012, 1.0


def _sym(a, b):
    return a[:, :, None] * b[:, None, :] + b[:, :, None] * a[:, None, :]


def _outer(a, b):
    return a[:, :, None] * b[:, None, :]


def _dot(a, b):
    return np.sum(a * b, axis=1)


def reference_hinges(x, hinges):
    """θ (H,), ∇θ (H, 12) and ∇²θ (H, 12, 12) from the reference sheet §2–4, term by term."""
    j, k, i, l_ = (x[hinges[:, c]] for c in range(4))
    r_kj, r_ij, r_kl = k - j, i - j, k - l_
    m, n = np.cross(r_ij, r_kj), np.cross(r_kj, r_kl)
    lkj2 = _dot(r_kj, r_kj)
    lkj = np.sqrt(lkj2)
    m2, n2 = _dot(m, m), _dot(n, n)
    cos = np.clip(_dot(m, n) / np.sqrt(m2 * n2), -1, 1)
    eta = np.where(np.abs(_dot(n, r_ij)) <= 1e-8 * lkj**3, 1.0, np.sign(_dot(n, r_ij)))
    theta = np.mod(eta * np.arccos(cos), 2 * np.pi)
    a_, b_ = _dot(r_ij, r_kj) / lkj2, _dot(r_kl, r_kj) / lkj2
    g_i = (lkj / m2)[:, None] * m
    g_l = -(lkj / n2)[:, None] * n
    g_j = (a_ - 1)[:, None] * g_i - b_[:, None] * g_l
    g_k = -a_[:, None] * g_i + (b_ - 1)[:, None] * g_l
    s = lambda c: c[:, None, None]  # noqa: E731 — (H,) → (H, 1, 1)
    cm, cn = s(lkj / m2**2), s(lkj / n2**2)
    H_ii = -cm * _sym(m, np.cross(r_kj, m))
    H_ij = -_outer(m, r_kj) / s(m2 * lkj) - cm * _sym(m, np.cross(r_ij - r_kj, m))
    H_ik = _outer(m, r_kj) / s(m2 * lkj) + cm * _sym(m, np.cross(r_ij, m))
    H_ll = cn * _sym(n, np.cross(r_kj, n))
    H_lk = -_outer(n, r_kj) / s(n2 * lkj) + cn * _sym(n, np.cross(r_kl - r_kj, n))
    H_lj = _outer(n, r_kj) / s(n2 * lkj) + cn * _sym(n, np.cross(n, r_kl))
    L2 = lkj2[:, None]
    T1jj, T2jj = ((2 * a_ - 1)[:, None] * r_kj - r_ij) / L2, (2 * b_[:, None] * r_kj - r_kl) / L2
    T1jk, T2jk = (-2 * a_[:, None] * r_kj + r_ij) / L2, ((1 - 2 * b_)[:, None] * r_kj + r_kl) / L2
    H_jj = _outer(g_i, T1jj) + s(a_ - 1) * H_ij - (_outer(g_l, T2jj) + s(b_) * H_lj)
    H_jk = _outer(g_i, T1jk) + s(a_ - 1) * H_ik - (_outer(g_l, T2jk) + s(b_) * H_lk)
    H_kk = _outer(g_l, T2jk) + s(b_ - 1) * H_lk - (_outer(g_i, T1jk) + s(a_) * H_ik)
    t = lambda blk: blk.transpose(0, 2, 1)  # noqa: E731
    zero = np.zeros_like(H_ii)
    rows = [
        [H_jj, H_jk, t(H_ij), t(H_lj)],
        [t(H_jk), H_kk, t(H_ik), t(H_lk)],
        [H_ij, H_ik, H_ii, zero],
        [H_lj, H_lk, zero, H_ll],
    ]
    hess = np.concatenate([np.concatenate(r, axis=2) for r in rows], axis=1)
    return theta, np.concatenate([g_j, g_k, g_i, g_l], axis=1), hess


def reference_bars(x, X, bars, ea, law):
    """Force (B, 6) and tangent (B, 6, 6) of the bars from the reference sheet §5."""
    u = x - X
    d0 = X[bars[:, 1]] - X[bars[:, 0]]
    L = np.sqrt(_dot(d0, d0))
    Bm = np.concatenate([-d0, d0], axis=1) / L[:, None]
    du = u[bars[:, 0]] - u[bars[:, 1]]
    Du = np.concatenate([du, -du], axis=1)
    strain = (
        _dot(Bm, np.concatenate([u[bars[:, 0]], u[bars[:, 1]]], axis=1)) / L
        + 0.5 * _dot(du, du) / L**2
    )
    _, S, Et = law.response(strain, ea)  # per unit area times A: N = S A, E_t A
    force = S[:, None] * (Bm + Du / L[:, None])
    DuB = _outer(Du, Bm)
    eye = np.kron(np.array([[1.0, -1.0], [-1.0, 1.0]]), np.eye(3))
    K = (Et / L)[:, None, None] * (
        _outer(Bm, Bm)
        + (DuB + DuB.transpose(0, 2, 1)) / L[:, None, None]
        + _outer(Du, Du) / (L**2)[:, None, None]
    ) + (S / L)[:, None, None] * eye
    return force, K, strain


def reference_assembly(system, x, theta0):
    """Force (3N,) and dense tangent (3N, 3N) of the whole model, element by element."""
    model = system.model
    n_dof = system.n_dof
    theta, g, hess = reference_hinges(x, model.hinges)
    _, mom, kt = system.hinge_response(theta, theta0)
    f_b, K_b, strain = reference_bars(
        x, model.nodes, model.bars, system.bar_ea, system.stiffness.bar_law
    )
    force = np.zeros(n_dof)
    K = np.zeros((n_dof, n_dof))
    for dofs, fe, Ke in (
        (system.bar_dofs, f_b, K_b),
        (
            system.hinge_dofs,
            mom[:, None] * g,
            kt[:, None, None] * _outer(g, g) + mom[:, None, None] * hess,
        ),
    ):
        np.add.at(force, dofs, fe)
        np.add.at(K, (dofs[:, :, None], dofs[:, None, :]), Ke)
    return force, K, theta, mom, strain


@pytest.fixture(scope="module", params=[3e9, 1.0], ids=["bars-dominate", "hinges-dominate"])
def folded(request):
    """A 3 × 3 Miura sheet folded to θ = 0.5 rad and perturbed, rest angles off the folded
    ones, stiff lock zones hit, Ogden bars and super-linear panel bending; with the sheet's
    modulus (bars ~10⁴ times stiffer than the hinges) or a modulus of 1 Pa (hinges ~10⁵ times
    stiffer than the bars), so that each element kind's tangent is checked sharply."""
    n = 3
    model = from_pattern(miura_pattern(n, n, a=A, b=B, gamma=GAMMA))
    stiffness = Stiffness(
        modulus=request.param,
        thickness=2e-4,
        fold="linear",
        fold_k=0.1,
        bend_k=0.05,
        bar_law=BarLaw("ogden"),
    )
    system = FoldSystem(model, stiffness)
    flat = miura_nodes(n, n, A, B, GAMMA, 0.0)
    order = [int(np.argmin(np.linalg.norm(flat[:, :2] - p[:2], axis=1))) for p in model.nodes]
    rng = np.random.default_rng(11)
    x = miura_nodes(n, n, A, B, GAMMA, 0.5)[order] + 2e-4 * rng.normal(size=model.nodes.shape)
    theta0 = system.theta_flat + 0.3 * rng.normal(size=len(model.hinges))
    system.theta1[:] = np.pi - 0.45  # the folded creases sit in the lock zones
    system.theta2[:] = np.pi + 0.45
    return system, x, theta0


def test_force_and_tangent_equal_the_reference_assembly(folded):
    system, x, theta0 = folded
    force, K, theta, mom, strain = reference_assembly(system, x, theta0)
    st = system.evaluate(x, theta0)
    lo, hi = system.theta1, system.theta2
    assert np.any(st.theta < lo) and np.any(st.theta > hi)  # the lock term is exercised
    assert np.abs(st.theta - theta).max() <= 1e-10  # the reference's arccos near flat
    assert np.abs(st.moment - mom).max() <= 1e-11 * np.abs(mom).max()
    assert np.abs(st.bar_strain - strain).max() <= 1e-11 * np.abs(strain).max()
    scale = np.abs(force).max()
    assert np.abs(st.force - force).max() <= 1e-11 * scale
    assert np.abs(st.stiffness.toarray() - K).max() <= 1e-11 * np.abs(K).max()
    free = np.setdiff1d(np.arange(system.n_dof), support_dofs(system.model))
    U = system.evaluate(x, theta0, pattern=system.tangent_pattern(free)).stiffness
    ref = sparse.triu(sparse.csr_matrix(K[np.ix_(free, free)])).toarray()
    assert np.abs(U.toarray() - ref).max() <= 1e-11 * np.abs(K).max()
    residual = system.evaluate(x, theta0, tangent=False)
    assert residual.stiffness is None
    assert np.array_equal(residual.force, st.force)
    assert residual.force_scale == st.force_scale
    # the force scale is the norm of all element forces, the axial force the bar force's size
    f_b, _, _ = reference_bars(
        x, system.model.nodes, system.model.bars, system.bar_ea, system.stiffness.bar_law
    )
    _, g, _ = reference_hinges(x, system.model.hinges)
    expected = np.sqrt(np.sum(f_b**2) + np.sum((mom[:, None] * g) ** 2))
    assert st.force_scale == pytest.approx(expected, rel=1e-12)
    axial = np.linalg.norm(f_b[:, 3:], axis=1) * np.sign(strain)
    assert np.abs(st.bar_force - axial).max() <= 1e-11 * np.abs(axial).max()


def test_tangent_is_the_derivative_of_the_force(folded):
    system, x, theta0 = folded
    K = system.evaluate(x, theta0).stiffness.toarray()
    flat = x.ravel()
    eps = 1e-7
    fd = np.empty_like(K)
    for a in range(len(flat)):
        xp, xm = flat.copy(), flat.copy()
        xp[a] += eps
        xm[a] -= eps
        fp, fm = (system.evaluate(y.reshape(-1, 3), theta0, tangent=False).force for y in (xp, xm))
        fd[:, a] = (fp - fm) / (2 * eps)
    assert np.abs(fd - K).max() <= 1e-8 * np.abs(K).max()
    assert np.abs(K - K.T).max() <= 1e-13 * np.abs(K).max()


def test_force_is_the_derivative_of_the_energy(folded):
    system, x, theta0 = folded
    force = system.evaluate(x, theta0, tangent=False).force
    flat = x.ravel()
    eps = 1e-7
    fd = np.empty_like(force)
    for a in range(len(flat)):
        e = []
        for s in (1.0, -1.0):
            y = flat.copy()
            y[a] += s * eps
            e.append(sum(system.evaluate(y.reshape(-1, 3), theta0, tangent=False).energy.values()))
        fd[a] = (e[0] - e[1]) / (2 * eps)
    assert np.abs(fd - force).max() <= 1e-8 * np.abs(force).max()


class _PublicOnly:
    """A tangent pattern seen through its public methods only (no scatter matrices)."""

    def __init__(self, pattern):
        self.data, self.matrix = pattern.data, pattern.matrix


def test_tangent_through_the_patterns_own_product_is_the_same(folded):
    """The evaluation folds the bar blocks ``D, D, −D`` into one set of signed scatter entries;
    a pattern without per-group scatter matrices goes through its ``data``: same matrix."""
    system, x, theta0 = folded
    free = np.setdiff1d(np.arange(system.n_dof), support_dofs(system.model))
    pattern = system.tangent_pattern(free)
    fused = system.evaluate(x, theta0, pattern=pattern).stiffness
    own = system.evaluate(x, theta0, pattern=_PublicOnly(pattern)).stiffness
    assert np.abs(fused.toarray() - own.toarray()).max() <= 1e-14 * np.abs(own.data).max()
    again = system.evaluate(1.001 * x, theta0, pattern=pattern).stiffness  # work arrays reused
    fresh = system.evaluate(1.001 * x, theta0, pattern=_PublicOnly(pattern)).stiffness
    assert np.abs(again.toarray() - fresh.toarray()).max() <= 1e-14 * np.abs(fresh.data).max()
    assert np.abs(fused.toarray() - again.toarray()).max() > 1e-4 * np.abs(fresh.data).max()


def test_hinge_blocks_in_chunks_equal_one_pass(folded, monkeypatch):
    """The hinge tangent blocks are formed a chunk of hinges at a time: chunks of 5 (the last
    one short) give the same tangent, bit for bit, as one pass."""
    import kfea.fold.blocks

    system, x, theta0 = folded
    one = system.evaluate(x, theta0).stiffness
    monkeypatch.setattr(kfea.fold.blocks, "CHUNK", 5)
    assert len(system.model.hinges) % 5 != 0
    chunked = system.evaluate(x, theta0).stiffness
    assert np.array_equal(one.data, chunked.data)
