"""Supports of the fold solvers (the central panel of a sheet and its six rigid-body DOFs) and
their factorisation choice (PARDISO when installed, SuperLU otherwise)."""

import numpy as np
import pytest

from kfea.fem.linear import has_pardiso
from kfea.fold.kinematics import miura_pattern
from kfea.fold.model import from_pattern
from kfea.fold.solvers import (
    FOLD_RESIDUAL_TOL,
    PARDISO_MIN_DOF,
    central_panel,
    fold_factorizer,
    support_dofs,
)


def test_central_panel_of_odd_and_shifted_sheets():
    model = from_pattern(miura_pattern(5, 3, a=0.01, b=0.02, gamma=1.0))
    assert central_panel(model) == "P2_1"
    fixed = support_dofs(model, central_panel(model))
    nodes = np.unique(fixed // 3)
    panel = model.panel_ids.index("P2_1")
    assert len(fixed) == 6 and len(nodes) == 3
    assert set(nodes) <= set(model.triangles[model.triangle_panel == panel].ravel())


def _small_miura_fold(linear_solver: str):
    """A 4 × 4 Miura sheet ramped to θ = 0.7 in 5 steps (kfea.fold.sequence.fold)."""
    import math

    from kfea.fold import FoldSystem, NewtonOptions, Stiffness, fold
    from kfea.fold.kinematics import miura_targets
    from kfea.pattern.generators.miura import miura_ori

    pattern = miura_ori(4, 4, a=10e-3, b=10e-3, gamma=math.radians(60))
    system = FoldSystem(
        from_pattern(pattern),
        Stiffness(modulus=3e9, thickness=0.2e-3, fold="linear", fold_k=0.1, bend_law="linear"),
    )
    targets = miura_targets(pattern, math.radians(60), 0.7)
    options = NewtonOptions(linear_solver=linear_solver, threads=1)
    return fold(system, targets, steps=5, options=options)


@pytest.mark.skipif(not has_pardiso(), reason="pypardiso not installed")
def test_pardiso_fold_equals_superlu_fold():
    """Same frames (positions to 1e-10 of the sheet size) and Newton iterations with PARDISO as
    with SuperLU in symmetric mode on the nested-dissection order."""
    a, b = _small_miura_fold("pardiso"), _small_miura_fold("superlu")
    assert a.completed and b.completed and len(a.frames) == len(b.frames) == 6
    assert a.iterations == b.iterations
    size = float(np.ptp(b.last.x, axis=0).max())
    for fa, fb in zip(a.frames, b.frames, strict=True):
        assert np.abs(fa.x - fb.x).max() <= 1e-10 * size


def test_fold_factorizer_choices():
    from kfea.fold.linalg import TangentFactorizer

    assert fold_factorizer("superlu").backend == "superlu"  # symmetric mode, nested dissection
    auto = fold_factorizer("auto", threads=1, n_free=PARDISO_MIN_DOF)
    assert isinstance(auto, TangentFactorizer)
    assert auto.backend == ("pardiso-cholesky" if has_pardiso() else "multifrontal")
    assert fold_factorizer("auto", n_free=PARDISO_MIN_DOF - 1).backend == "multifrontal"
    assert FOLD_RESIDUAL_TOL == 1e-6


def test_iterations_left_of_a_linear_contraction():
    from kfea.fold.solvers import _iterations_left

    assert _iterations_left(0.5, 1e-3, 1e-6) == pytest.approx(np.log(1e-3) / np.log(0.5))
    assert _iterations_left(0.5, 1e-7, 1e-6) == 0.0
    assert _iterations_left(1.2, 1e-3, 1e-6) == np.inf


def test_refactor_cost_trades_kept_solves_for_factorisations():
    """A zero refactor cost refactorises whenever a kept factor still has work to do: more
    factorisations, fewer solves per factorisation, the same folded sheet."""
    import math

    from kfea.fold import FoldSystem, NewtonOptions, Stiffness, fold
    from kfea.fold.kinematics import miura_targets
    from kfea.pattern.generators.miura import miura_ori

    pattern = miura_ori(6, 6, a=10e-3, b=10e-3, gamma=math.radians(60))
    model = from_pattern(pattern)
    stiffness = Stiffness(modulus=3e9, thickness=2e-4, fold="linear", fold_k=0.1, bend_law="linear")
    runs = {}
    for cost in (0.0, float("inf")):
        system = FoldSystem(model, stiffness)
        opts = NewtonOptions(rtol=1e-8, refactor_cost=cost)
        result = fold(system, miura_targets(pattern, math.radians(60), 0.7), steps=8, options=opts)
        assert result.completed
        runs[cost] = result
    eager, lazy = runs[0.0], runs[float("inf")]
    assert np.abs(eager.last.x - lazy.last.x).max() < 1e-9
    assert eager.iterations < 0.8 * lazy.iterations  # measured 85 vs 131 solves
