"""Acceptance of issue 8 from the public API on real files: :func:`kfea.fold.from_fold` on a FOLD
file written by kfea (N4B5 and N5B8, mountain/valley, a cut as free edges, errors naming the
file and edge), and a fold driven by actuator forces into its angle limit (the lock stop).
"""

import json
import math

import numpy as np
import pytest

from kfea.errors import PatternError
from kfea.fold import FoldSystem, Stiffness, fold_by_forces, from_fold, from_pattern
from kfea.fold.model import FOLD
from kfea.io import read_pattern, write_pattern
from kfea.pattern.generators.miura import miura_ori
from kfea.pattern.model import Hinge, Panel, Pattern


@pytest.fixture(scope="module")
def miura_fold(tmp_path_factory):
    path = tmp_path_factory.mktemp("api") / "miura.fold"
    p = miura_ori(2, 2, a=10e-3, b=10e-3, gamma=math.radians(60), thickness=0.2e-3)
    write_pattern(p, path)
    return path


@pytest.mark.parametrize("scheme", ["N4B5", "N5B8"])
def test_from_fold_file_is_the_model_of_the_read_pattern(miura_fold, scheme):
    """A FOLD path goes through kfea's FOLD reader: the same model as
    ``from_pattern(read_pattern(path))``, field for field; 4 quads → 4 (N4B5) or 16 (N5B8)
    panel-bending elements, the 4 folds signed by assignment (2 mountain, 2 valley)."""
    model = from_fold(miura_fold, triangulation=scheme)
    same = from_pattern(read_pattern(miura_fold), triangulation=scheme)
    assert np.array_equal(model.nodes, same.nodes) and np.array_equal(model.hinges, same.hinges)
    assert np.array_equal(model.bars, same.bars)
    assert model.n_nodes == (9 if scheme == "N4B5" else 13)
    assert np.sum(model.hinge_kind != FOLD) == (4 if scheme == "N4B5" else 16)
    signs = {n: model.fold_sign[model.elements_of(n)][0] for n in model.fold_names}
    assigned = {h.id: h.assignment for h in read_pattern(miura_fold).hinges}
    assert signs == {n: (1.0 if assigned[n] == "V" else -1.0) for n in signs}
    assert set(signs.values()) == {-1.0, 1.0}


def test_from_fold_file_errors_name_the_file_and_edge(tmp_path):
    data = {
        "frame_unit": "mm",
        "vertices_coords": [[0, 0], [10, 0], [20, 0], [20, 10], [10, 10], [0, 10]],
        "edges_vertices": [[0, 1], [1, 2], [2, 3], [3, 4], [4, 5], [5, 0], [1, 4]],
        "edges_assignment": ["B"] * 6 + ["Q"],
    }
    bad = tmp_path / "bad.fold"
    bad.write_text(json.dumps(data))
    with pytest.raises(PatternError, match=r"bad\.fold.*edge 6 has unknown assignment 'Q'"):
        from_fold(bad)
    data["edges_assignment"][-1] = "C"  # the only inner line is a cut: nothing to fold
    bad.write_text(json.dumps(data))
    with pytest.raises(PatternError, match=r"bad\.fold.*no fold lines"):
        from_fold(bad)
    with pytest.raises(PatternError, match="JSON object"):
        from_fold([data])


def test_cut_in_a_fold_file_leaves_free_edges(tmp_path):
    """Four 10 mm squares around (10, 10) mm: a cut (C) from the boundary (10, 0) to the centre
    separates the two lower squares, the other three inner lines are folds. The cut's lips are
    two node copies at (10, 0) with no bar between them; the tip (10, 10) stays one node."""
    g = [[x, y] for y in (0, 10, 20) for x in (0, 10, 20)]  # vertex 3 r + c
    outline = [[0, 1], [1, 2], [2, 5], [5, 8], [8, 7], [7, 6], [6, 3], [3, 0]]
    data = {
        "frame_unit": "mm",
        "vertices_coords": g,
        "edges_vertices": [*outline, [1, 4], [4, 7], [3, 4], [4, 5]],
        "edges_assignment": ["B"] * 8 + ["C", "M", "V", "V"],
    }
    path = tmp_path / "slit.fold"
    path.write_text(json.dumps(data))
    model = from_fold(path)

    def at(p):
        return np.flatnonzero(np.all(np.isclose(model.nodes[:, :2], p), axis=1))

    lips, tip = at([10e-3, 0]), at([10e-3, 10e-3])
    assert len(lips) == 2 and len(tip) == 1 and model.n_nodes == 10
    assert not any(set(b) == set(lips.tolist()) for b in model.bars.tolist())
    assert len(model.fold_names) == 3 and not model.warnings


def test_a_fold_pushed_past_its_angle_limit_stops_locked_at_the_last_valid_frame():
    """A triangle hangs on a fold of length 1 with its tip 1 from the axis; the tip force
    (−F, 0, F) gives the moment ``F (cos ρ + sin ρ)`` against ``k ρ`` (k = 1 N·m/rad), whose
    balance at F = 10 is ρ ≈ 2.36 rad: past the limit θ₁ = 60° (ρ = 120°). The load ramp stops
    at the last frame inside the limits, named and marked ``locked``."""
    a = Panel("P0", [[0, 0], [1, 0], [1, 1], [0, 1]])
    b = Panel("P1", [[1, 0], [2, 0.5], [1, 1]])
    pattern = Pattern(
        panels=(a, b), hinges=(Hinge("H1", ("P0", "P1"), "fold", [[1, 0], [1, 1]], "V"),)
    )
    model = from_pattern(pattern)
    limits = (math.radians(60), math.radians(300))
    s = Stiffness(modulus=1e12, thickness=1e-3, fold="linear", fold_k=1.0, limits=limits)
    system = FoldSystem(model, s)
    tip = np.flatnonzero(model.nodes[:, 0] > 1.5)
    forces = np.zeros((model.n_nodes, 3))
    forces[tip] = [-10.0, 0.0, 10.0]
    held = np.flatnonzero(model.nodes[:, 0] < 1.5)
    fixed = (3 * held[:, None] + np.arange(3)).ravel()
    result = fold_by_forces(system, forces, steps=40, fixed=fixed)
    assert not result.completed and result.stop_kind == "locked"
    assert "H1" in result.stop_reason and "angle limit" in result.stop_reason
    rho = result.hinge_fold_angles()["H1"]
    lam = result.last.load_factor
    assert rho <= math.radians(120) + 1e-9 and 0 < lam < 1
    # the last valid frame is an equilibrium of the unlocked law: k ρ = λ F (cos ρ + sin ρ)
    assert rho == pytest.approx(lam * 10 * (math.cos(rho) + math.sin(rho)), rel=1e-5)
    assert result.to_json(frames=False)["stop_kind"] == "locked"
