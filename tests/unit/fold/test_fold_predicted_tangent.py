"""The predicted-force tangent of the fold path (kfea.fold.solvers.Newton, ``bar_force``).

At a predicted point the extrapolated coordinates stretch the stiff bars (an artefact of the
extrapolation, not a state of the sheet); their spurious axial forces enter the geometric
stiffness ``N/ℓ I`` and spoil the tangent in the soft (folding) modes. The Newton solver of a
path therefore takes the bar forces of the last converged state for the first tangent of a
step. These tests check the keyword against the tangent's own formula (reference sheet §5:
bar block ``D = E_t A/L³ d dᵀ + N/ℓ I``) and that a Miura fold (Schenk & Guest 2013 rigid
folding) then needs about one factorisation per step at the same accuracy.
"""

import math

import numpy as np

from kfea.fold import FoldSystem, NewtonOptions, Stiffness, fold, from_pattern
from kfea.fold import solvers as fold_solvers
from kfea.fold.kinematics import miura_nodes, miura_targets
from kfea.pattern.generators.miura import miura_ori

GAMMA = math.radians(60)
A = 10e-3


def miura_system(n: int):
    pattern = miura_ori(n, n, a=A, b=A, gamma=GAMMA)
    model = from_pattern(pattern)
    stiffness = Stiffness(
        modulus=3e9, thickness=0.2e-3, fold="linear", fold_k=0.1, bend_law="linear"
    )
    return pattern, model, FoldSystem(model, stiffness)


def stretched_fold(model, theta=0.4, seed=0):
    """A folded Miura sheet (closed form) with random stretch of every node."""
    from scipy.spatial import cKDTree

    n = round(math.sqrt(len(model.panel_ids)))
    flat = miura_nodes(n, n, A, A, GAMMA, 0.0)
    x = miura_nodes(n, n, A, A, GAMMA, theta)[cKDTree(flat).query(model.nodes)[1]]
    return x + 1e-5 * np.random.default_rng(seed).standard_normal(x.shape)


def test_own_bar_forces_give_the_tangent_itself():
    _, model, system = miura_system(3)
    x = stretched_fold(model)
    theta0 = system.theta_flat
    state = system.evaluate(x, theta0)
    same = system.evaluate(x, theta0, bar_force=state.bar_force)
    K, K2 = state.stiffness.toarray(), same.stiffness.toarray()
    assert np.abs(K2 - K).max() <= 1e-15 * np.abs(K).max()  # measured 4e-17: N/ℓ = S A/L
    np.testing.assert_array_equal(same.force, state.force)  # the residual is untouched


def test_bar_force_replaces_only_the_geometric_stiffness():
    """K(N) − K(0) = Σ_b N_b/ℓ_b (e_p − e_q)(e_p − e_q)ᵀ ⊗ I₃ for the given forces N."""
    _, model, system = miura_system(3)
    x = stretched_fold(model, seed=1)
    theta0 = system.theta_flat
    forces = np.random.default_rng(2).uniform(-3.0, 3.0, len(model.bars))
    K_n = system.evaluate(x, theta0, bar_force=forces).stiffness.toarray()
    K_0 = system.evaluate(x, theta0, bar_force=np.zeros(len(model.bars))).stiffness.toarray()
    p, q = model.bars.T
    length = np.linalg.norm(x[q] - x[p], axis=1)
    laplacian = np.zeros((model.n_nodes, model.n_nodes))
    w = forces / length
    np.add.at(laplacian, (p, p), w)
    np.add.at(laplacian, (q, q), w)
    np.add.at(laplacian, (p, q), -w)
    np.add.at(laplacian, (q, p), -w)
    expected = np.kron(laplacian, np.eye(3))
    # round-off of K (measured 2e-16 of its largest entry, 4e-13 of the bars' N/ℓ terms)
    assert np.abs(K_n - K_0 - expected).max() <= 1e-14 * np.abs(K_0).max()


def test_miura_fold_needs_about_one_factorisation_per_step():
    """20 × 20 Miura sheet folded to θ = 0.7 rad in 50 steps at rtol 1e-6 (studies/bench_fold.py
    at a smaller size): 52 factorisations and 110 solves measured (with the tangent of the
    predicted point's own bar forces: 56 and 170); the final sheet equals the closed-form rigid
    fold (Schenk & Guest 2013) to 1e-6 of the panel size."""
    from scipy.spatial import cKDTree

    n = 20
    pattern, model, system = miura_system(n)
    fixed = fold_solvers.support_dofs(model, fold_solvers.central_panel(model))
    counted = {}
    original = fold_solvers.Newton.__init__

    def keep(self, *args, **kw):
        original(self, *args, **kw)
        counted["newton"] = self

    fold_solvers.Newton.__init__ = keep
    try:
        result = fold(
            system,
            miura_targets(pattern, GAMMA, 0.7),
            steps=50,
            fixed=fixed,
            options=NewtonOptions(rtol=1e-6, linear_solver="superlu"),
        )
    finally:
        fold_solvers.Newton.__init__ = original
    newton = counted["newton"]
    assert result.completed
    assert newton.factorizations <= 55 and newton.solves <= 125
    exact = miura_nodes(n, n, A, A, GAMMA, 0.7)
    exact = exact[cKDTree(miura_nodes(n, n, A, A, GAMMA, 0.0)).query(model.nodes)[1]]
    x = result.last.x
    xc, ec = x - x.mean(axis=0), exact - exact.mean(axis=0)
    u, _, vt = np.linalg.svd(xc.T @ ec)
    d = np.sign(np.linalg.det(u @ vt))
    aligned = xc @ (u @ np.diag([1, 1, d]) @ vt)
    assert np.abs(aligned - ec).max() < 1e-6 * A


def test_a_start_already_converged_returns_its_state_without_the_predicted_tangent():
    """Newton.solve at an equilibrium returns after 0 solves; the state it returns carries no
    tangent (it would be the one built with the given bar forces, not the state's own)."""
    _, model, system = miura_system(2)
    newton = fold_solvers.Newton(system, fold_solvers.support_dofs(model))
    x, state, solves = newton.solve(
        model.nodes,
        system.theta_flat,
        np.zeros(system.n_dof),
        bar_force=np.full(len(model.bars), 5.0),
    )
    assert solves == 0 and state.stiffness is None
    np.testing.assert_array_equal(x, model.nodes)
