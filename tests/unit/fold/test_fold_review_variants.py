"""The vectorised evaluation (kfea.fold.assembly.FoldSystem) on model variants the Miura
benchmark does not exercise, against the dense reference assembly of the reference sheet's
explicit formulas (§4 hinge Hessian blocks as printed in Liu & Paulino 2017, §5 bar tangent;
:func:`test_fold_eval_reference.reference_assembly`): N5B8 centre nodes, tabulated fold laws
with linear panel bending and lock zones hit, a slit (duplicated nodes along a cut), hinge
elements in random order, and models without bars or without hinges. Tolerance 1e-12 of the
largest entry (round-off of sums of large, cancelling terms; measured ≤ 3.1e-14), 1e-12 rad for
the angles (the reference's arccos; measured 1.8e-14)."""

from dataclasses import replace

import numpy as np
import pytest
from scipy import sparse
from test_fold_eval_reference import reference_assembly

from kfea.fold import BarLaw, FoldSystem, Stiffness, from_pattern
from kfea.fold.hinges import TableHinge
from kfea.fold.model import BarHingeModel
from kfea.fold.solvers import support_dofs
from kfea.pattern import Cut, Pattern
from kfea.pattern.generators import generate
from kfea.pattern.generators.miura import miura_ori

LINEAR = dict(modulus=3e9, thickness=2e-4, fold="linear", fold_k=0.1)


def _miura():
    return miura_ori(3, 3, a=0.01, b=0.012, gamma=1.0)


def _slit():
    p = _miura()
    cut = p.hinges[2]
    kept = [h for h in p.hinges if h is not cut]
    return Pattern(
        name="slit", panels=p.panels, hinges=kept, cuts=[Cut("c", cut.line, kind="slit")]
    )


def _shuffled(model):
    perm = np.random.default_rng(7).permutation(len(model.hinges))
    fields = ("hinges", "hinge_kind", "hinge_group", "hinge_diagonal", "fold_sign", "fold_target")
    return replace(model, **{f: getattr(model, f)[perm] for f in fields})


def _one_triangle():
    return BarHingeModel(
        nodes=np.array([[0.0, 0.0, 0.0], [1e-2, 0.0, 0.0], [0.0, 1e-2, 0.0]]),
        bars=np.array([[0, 1], [1, 2], [0, 2]]),
        bar_area_factor=np.full(3, 1e-3),
        hinges=np.zeros((0, 4), dtype=np.int64),
        hinge_kind=np.zeros(0, dtype=np.int8),
        hinge_group=np.zeros(0, dtype=np.int64),
        hinge_diagonal=np.zeros(0),
        fold_sign=np.zeros(0),
        fold_target=np.zeros(0),
        triangles=np.array([[0, 1, 2]]),
        triangle_panel=np.array([0]),
        panel_ids=("P",),
        group_names=("P",),
    )


def _variant(name):
    if name == "N5B8-table-lock":
        table = TableHinge(
            np.linspace(0.0, 3.0, 7), stiffness=1e-3 * np.array([1, 2, 3, 2, 1, 1.5, 2.0])
        )
        stiffness = Stiffness(
            modulus=1.0,  # hinges dominate: their terms are checked sharply
            thickness=2e-4,
            fold="table",
            default_table=table,
            bend_law="linear",
            bend_k=0.05,
            limits=(1.0, 5.0),
        )
        return from_pattern(_miura(), triangulation="N5B8"), stiffness
    if name == "slit":
        return from_pattern(_slit()), Stiffness(**LINEAR)
    if name == "shuffled-N5B8-ogden":
        model = _shuffled(from_pattern(_miura(), triangulation="N5B8"))
        return model, Stiffness(**LINEAR, bar_law=BarLaw("ogden"))
    if name == "no-bars":
        model = from_pattern(generate("single_fold"))
        return replace(model, bars=np.zeros((0, 2), dtype=np.int64), bar_area_factor=np.zeros(0)), (
            Stiffness(**LINEAR)
        )
    return _one_triangle(), Stiffness(**LINEAR)


def _error(got, expected):
    """Largest difference relative to the largest reference entry (0 for empty arrays)."""
    scale = np.abs(expected).max(initial=0.0)
    return np.abs(got - expected).max(initial=0.0) / (scale if scale > 0 else 1.0)


@pytest.mark.parametrize(
    "name", ["N5B8-table-lock", "slit", "shuffled-N5B8-ogden", "no-bars", "no-hinges"]
)
def test_variant_equals_the_reference_assembly(name):
    model, stiffness = _variant(name)
    system = FoldSystem(model, stiffness)
    rng = np.random.default_rng(3)
    x = model.nodes + 1e-3 * rng.standard_normal(model.nodes.shape)
    theta0 = system.theta_flat + 0.4 * rng.standard_normal(len(model.hinges))
    if name == "N5B8-table-lock":
        system.theta1[:] = np.pi - 0.05  # the perturbed creases sit in the lock zones
        system.theta2[:] = np.pi + 0.05
    force, K, theta, mom, strain = reference_assembly(system, x, theta0)
    st = system.evaluate(x, theta0)
    if name == "N5B8-table-lock":
        fold = system.lock_scale > 0
        assert np.any(fold & (st.theta < system.theta1)) and np.any(st.theta > system.theta2)
    assert np.abs(st.theta - theta).max(initial=0.0) <= 1e-12  # the reference's arccos
    for got, expected in ((st.force, force), (st.moment, mom), (st.bar_strain, strain)):
        assert _error(got, expected) <= 1e-12
    assert _error(st.stiffness.toarray(), K) <= 1e-12
    free = np.setdiff1d(np.arange(system.n_dof), support_dofs(model))
    U = system.evaluate(x, theta0, pattern=system.tangent_pattern(free)).stiffness
    ref = sparse.triu(sparse.csr_matrix(K[np.ix_(free, free)])).toarray()
    assert _error(U.toarray(), ref) <= 1e-12
