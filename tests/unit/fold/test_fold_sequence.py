"""Fold sequences, targets, the penetration and lock stops, supports."""

from types import SimpleNamespace

import numpy as np
import pytest

from kfea.errors import InputError
from kfea.fold import (
    FoldSystem,
    Stage,
    Stiffness,
    fold,
    from_pattern,
    parse_sequence,
    support_dofs,
    targets_from_pattern,
)
from kfea.fold.intersect import IntersectionCheck, intersecting_pairs
from kfea.fold.sequence import _check
from kfea.pattern.model import Hinge, Panel, Pattern


def strip(n=3, assignments="VV"):
    """``n`` unit squares in a row joined by folds H1…H{n-1}."""
    panels = tuple(Panel(f"P{i}", [[i, 0], [i + 1, 0], [i + 1, 1], [i, 1]]) for i in range(n))
    hinges = tuple(
        Hinge(f"H{i}", (f"P{i - 1}", f"P{i}"), "fold", [[i, 0], [i, 1]], assignments[i - 1])
        for i in range(1, n)
    )
    return from_pattern(Pattern(panels=panels, hinges=hinges))


def system(model, **kw):
    return FoldSystem(
        model, Stiffness(modulus=1e7, thickness=1e-3, fold="linear", fold_k=1.0, **kw)
    )


def test_targets_follow_assignment():
    model = strip(3, "VM")
    assert targets_from_pattern(model, 1.0) == {"H1": 1.0, "H2": -1.0}


def test_parse_sequence_and_errors():
    model = strip(3)
    stages = parse_sequence(
        {"stages": [{"hinges": {"H1": "90 deg"}, "steps": 5}, {"hinges": ["H2"], "angle": 0.5}]},
        model,
    )
    assert stages[0].targets == {"H1": pytest.approx(np.pi / 2)} and stages[0].steps == 5
    assert stages[1].targets == {"H2": 0.5}
    with pytest.raises(InputError, match=r"stage 1.*'H9'"):
        parse_sequence([{"hinges": {"H9": 1.0}}], model, where="seq.json")
    with pytest.raises(InputError, match="non-empty"):
        parse_sequence({"stages": []}, model)
    with pytest.raises(InputError, match="steps"):
        parse_sequence([{"hinges": {"H1": 1.0}, "steps": 0}], model)
    with pytest.raises(InputError, match="steps"):
        parse_sequence([{"hinges": {"H1": 1.0}, "steps": True}], model)
    # not an angle: InputError naming the stage and hinge (None and lists were TypeErrors)
    for bad in (None, [1.0], float("nan"), True):
        with pytest.raises(InputError, match=r"seq.json: stage 1: hinge H1"):
            parse_sequence([{"hinges": {"H1": bad}}], model, where="seq.json")
    with pytest.raises(InputError, match=r"stage 2: hinge H2"):
        parse_sequence([{"hinges": ["H1"], "angle": 1.0}, {"hinges": ["H2"], "angle": {}}], model)


def test_sequence_folds_one_hinge_after_the_other():
    model = strip(3)
    result = fold(system(model), [Stage({"H1": 1.0}, 4), Stage({"H2": 0.5}, 4)])
    assert result.completed and len(result.frames) == 9
    mid, end = result.hinge_fold_angles(result.frames[4]), result.hinge_fold_angles()
    assert mid["H1"] == pytest.approx(1.0, abs=1e-8) and mid["H2"] == pytest.approx(0.0, abs=1e-8)
    assert end["H1"] == pytest.approx(1.0, abs=1e-8) and end["H2"] == pytest.approx(0.5, abs=1e-8)
    # the actuation moment holds each fold against its passive spring: k L ρ
    assert result.actuation_moments()["H2"] == pytest.approx(1.0 * 1.0 * 0.5, rel=1e-6)


def test_penetration_stops_at_last_valid_frame():
    # both end panels fold up over the middle one; their tips meet at ρ = 120°
    model = strip(3, "VV")
    result = fold(system(model), {"H1": np.radians(170), "H2": np.radians(170)}, steps=34)
    assert not result.completed and result.stop_kind == "penetration"
    assert "P0" in result.stop_reason and "P2" in result.stop_reason
    last = np.degrees(result.hinge_fold_angles()["H1"])
    assert 115 - 1e-6 < last <= 120 + 1e-6  # the frame before the 120° touch
    assert len(intersecting_pairs(result.last.x, model.triangles)) == 0


def test_lock_check_names_the_fold_in_its_limit_zone():
    model = strip(2, "V")
    sys_ = system(model, limits=(np.radians(60), np.radians(300)))
    rho = np.radians(150)  # θ = 30° < θ₁ = 60°
    x = model.nodes.copy()
    far = model.nodes[:, 0] > 1.5
    x[far, 0] = 1 + np.cos(rho)
    x[far, 2] = np.sin(rho)
    theta = sys_.evaluate(x, sys_.theta_flat).theta
    kind, why = _check(sys_, x, theta, IntersectionCheck(sys_.model.triangles))
    assert kind == "locked" and "H1" in why and "150.0" in why
    sys_.allow_rest(np.full(len(theta), np.pi - rho))  # a target there widens the zone
    assert _check(sys_, x, theta, IntersectionCheck(sys_.model.triangles)) is None


def test_supports_fix_six_dofs_on_one_panel():
    model = strip(3)
    dofs = support_dofs(model, "P1")
    nodes = np.unique(dofs // 3)
    assert len(dofs) == 6 and len(nodes) == 3
    tri = model.triangles[model.triangle_panel == 1]
    assert set(nodes) <= set(tri.ravel())
    with pytest.raises(InputError, match="P7"):
        support_dofs(model, "P7")


def test_fold_by_forces_and_displacement_control():
    from kfea.fold import displacement_control, fold_by_forces

    a = Panel("P0", [[0, 0], [1, 0], [1, 1], [0, 1]])
    b = Panel("P1", [[1, 0], [2, 0.5], [1, 1]])  # a triangle: no panel bending
    model = from_pattern(
        Pattern(panels=(a, b), hinges=(Hinge("H1", ("P0", "P1"), "fold", [[1, 0], [1, 1]], "V"),))
    )
    sys_ = FoldSystem(model, Stiffness(modulus=1e12, thickness=1e-3, fold="linear", fold_k=1.0))
    tip = np.flatnonzero(model.nodes[:, 0] > 1.5)
    forces = np.zeros((model.n_nodes, 3))
    forces[tip, 2] = 0.5  # lifts P1: a valley fold, moment 0.5 cos ρ against k L ρ (L = 1)
    held = np.flatnonzero(model.nodes[:, 0] < 1.5)
    fixed = (3 * held[:, None] + np.arange(3)).ravel()
    for method, steps in (("newton", 8), ("mgdcm", 300)):
        result = fold_by_forces(sys_, forces, steps=steps, method=method, fixed=fixed)
        assert result.completed, result.stop_reason
        rho = result.hinge_fold_angles()["H1"]
        lam = result.last.load_factor
        assert lam >= 1.0 - 1e-12 if method == "newton" else lam > 0.05
        assert 1.0 * rho == pytest.approx(lam * 0.5 * np.cos(rho), rel=1e-5)
        assert result.last.reactions[:, 2].sum() == pytest.approx(-0.5 * lam, rel=1e-6)  # balance
    # displacement control: lift the tip by 0.5
    path = displacement_control(sys_, 3 * tip + 2, [0.5], steps=4, fixed=fixed)
    x, state = path[-1][1], path[-1][2]
    assert x[tip[0], 2] == pytest.approx(0.5)
    assert np.pi - state.theta[model.folds][0] == pytest.approx(np.arcsin(0.5), rel=1e-6)


def test_cut_steps_keep_the_predictor_at_its_degree(monkeypatch):
    """After step cuts the predictor still fits at most ``predictor_order + 1`` points: with
    four cuts (16 sub-steps) an uncapped backward-difference polynomial reached degree 15 and
    amplified 1e-7 noise in the converged points to 2.5e-3 in its guess."""
    from kfea.errors import ConvergenceError
    from kfea.fold import sequence

    rng = np.random.default_rng(0)
    sizes, errors = [], []

    def path(theta):
        return np.sin(theta)[:, None] * np.ones(3)

    class FakeNewton:
        class system:
            n_dof = 6

        def __init__(self):
            self.at = np.zeros(2)

        def refresh(self):
            pass

        def solve(self, guess, target, f_ext, bar_force=None):  # converges for sub-steps ≤ 1/16
            if np.abs(target - self.at).max() > 0.07:
                raise ConvergenceError("step too long")
            errors.append(np.abs(guess - path(target)).max())
            self.at = target
            state = SimpleNamespace(bar_force=None)
            return path(target) + 1e-7 * rng.standard_normal((2, 3)), state, 1

    original = sequence.extrapolate

    def recording(points, s):
        sizes.append(len(points))
        return original(points, s)

    monkeypatch.setattr(sequence, "extrapolate", recording)
    prev = [path(np.full(2, -2.0)), path(np.full(2, -1.0))]
    x, _, _ = sequence._advance(
        FakeNewton(), path(np.zeros(2)), prev, np.zeros(2), np.ones(2), 6, order=2
    )
    assert np.abs(x - path(np.ones(2))).max() < 1e-6
    assert max(sizes) == 3
    # the sub-steps' quadratic predictor errs by about h^3 = 2.4e-4 (h = 1/16, |sin'''| <= 1);
    # uncapped, the noise took over: 2.5e-3 (measured)
    assert max(errors[1:]) < 2 * (1 / 16) ** 3
