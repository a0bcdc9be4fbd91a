"""A fold line that stops part way along a panel edge, a slit running on along the rest of it (a
T-junction the panels' corners do not have): the model inserts the junction as a corner of both
panels and the sheet folds about the fold's own segment."""

import numpy as np

from kfea.fold import FoldSystem, Stiffness, fold, from_pattern
from kfea.fold.geometry import fold_angle
from kfea.pattern.model import Cut, Hinge, Panel, Pattern


def half_slit_pattern():
    a = Panel("A", [[0, 0], [1, 0], [1, 1], [0, 1]])
    b = Panel("B", [[1, 0], [2, 0], [2, 1], [1, 1]])
    hinge = Hinge("H", ("A", "B"), "fold", [[1, 0], [1, 0.5]], "V")
    slit = Cut("C", [[1, 0.5], [1, 1]], kind="slit")
    return Pattern(panels=(a, b), hinges=(hinge,), cuts=(slit,))


def test_the_junction_becomes_a_shared_node_and_the_slit_lips_separate_nodes():
    model = from_pattern(half_slit_pattern())
    xy = model.nodes[:, :2]
    at = lambda p: np.flatnonzero(np.all(np.isclose(xy, p), axis=1))  # noqa: E731
    assert len(at([1, 0.5])) == 1  # the junction: one node, corner of both panels
    assert len(at([1, 1])) == 2  # the slit's end on the boundary: one node per lip
    assert len(at([1, 0])) == 1
    fold_elements = model.elements_of("H")
    assert len(fold_elements) == 1  # the fold is the segment (1, 0)-(1, 0.5) only
    j, k = model.hinges[fold_elements[0], :2]
    assert {tuple(xy[j]), tuple(xy[k])} == {(1.0, 0.0), (1.0, 0.5)}


def test_the_half_slit_sheet_folds_about_the_fold_segment():
    model = from_pattern(half_slit_pattern())
    system = FoldSystem(
        model, Stiffness(modulus=1e6, thickness=1e-2, fold="linear", fold_k=1.0, bend_law="linear")
    )
    result = fold(system, {"H": np.radians(90)}, steps=6)
    assert result.completed
    rho = np.degrees(fold_angle(result.last.x, model.hinges[model.elements_of("H")]))
    assert np.allclose(rho, 90, atol=1e-3)
    xy, x = model.nodes[:, :2], result.last.x
    at = [int(np.flatnonzero(np.all(np.isclose(xy, p), axis=1))[0]) for p in ([0, 0], [2, 0])]
    # a 90° fold about x = 1 brings the far corners 1 from the axis on each side to √2 apart
    assert np.isclose(np.linalg.norm(x[at[0]] - x[at[1]]), np.sqrt(2), rtol=1e-5)
