"""Folding from flat: ramp the rest angles of the fold hinges, at once or in a fold sequence.

Each stage moves the rest angles of the hinges it names from their current values to its
targets in ``steps`` equal increments, ``θ₀(s) = s θ_target + (1 − s) θ_start`` (Zhu & Filipov's
rest-angle ramp, reference sheet §9.3), with a Newton solve per step started from a secant
predictor. After each step the panels are checked for self-intersection and the fold hinges for
the angle limit; the run stops at the last valid frame with the reason instead of failing.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from itertools import pairwise
from typing import Any

import numpy as np

from kfea.errors import ConvergenceError, InputError
from kfea.fold.assembly import FoldSystem, State
from kfea.fold.intersect import IntersectionCheck
from kfea.fold.model import FOLD, BarHingeModel
from kfea.fold.results import FoldResult, Frame
from kfea.fold.solvers import Newton, NewtonOptions, central_panel, support_dofs

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Stage:
    """One stage of a fold sequence: target signed fold angles ``ρ`` (rad) of named hinges."""

    targets: Mapping[str, float]
    steps: int = 50
    name: str = ""


def targets_from_pattern(model: BarHingeModel, angle: float | None) -> dict[str, float]:
    """Target fold angle per pattern fold hinge: the pattern's own ``fold_angle`` where given,
    else ``±angle`` by assignment (valley +, mountain −, flat 0). Unassigned hinges without a
    fold angle are left out (they stay free to follow) with a log message."""
    out: dict[str, float] = {}
    skipped = []
    for e in model.folds:
        name = model.group_names[model.hinge_group[e]]
        if name in out:
            continue
        if np.isfinite(model.fold_target[e]):
            out[name] = float(model.fold_target[e])
        elif np.isfinite(model.fold_sign[e]) and angle is not None:
            out[name] = float(model.fold_sign[e] * angle)
        else:
            skipped.append(name)
    if skipped:
        log.info("%d unassigned fold hinge(s) not driven: %s", len(skipped), ", ".join(skipped[:5]))
    if not out:
        raise InputError("no fold hinge has a target angle (give an angle or assignments)")
    return out


def parse_sequence(data: Any, model: BarHingeModel, *, where: str = "sequence") -> list[Stage]:
    """Read a fold sequence: ``{"stages": [{"hinges": {"H1": "90 deg", ...}, "steps": 20}, ...]}``
    or the list of stages itself; a stage may instead give ``"hinges": [...]`` and one
    ``"angle"``. Angles are quantity strings or radians. Missing hinges raise InputError."""
    stages = data.get("stages") if isinstance(data, Mapping) else data
    if not isinstance(stages, list) or not stages:
        raise InputError("a fold sequence is a non-empty list of stages", where=where)
    known = set(model.fold_names)
    out = []
    for n, st in enumerate(stages):
        at = f"{where}: stage {n + 1}"
        if not isinstance(st, Mapping) or "hinges" not in st:
            raise InputError("each stage needs 'hinges'", where=at)
        hinges = st["hinges"]
        if isinstance(hinges, Mapping):
            raw = dict(hinges)
        elif isinstance(hinges, list) and "angle" in st:
            raw = {h: st["angle"] for h in hinges}
        else:
            raise InputError(
                "'hinges' is a mapping hinge → angle, or a list with 'angle'", where=at
            )
        targets = {}
        for h, a in raw.items():
            if str(h) not in known:
                raise InputError(
                    f"names fold hinge {h!r}, which the pattern does not have", where=at
                )
            targets[str(h)] = _angle(a, f"{at}: hinge {h}")
        steps = st.get("steps", 50)
        if isinstance(steps, bool) or not isinstance(steps, int) or steps < 1:
            raise InputError(f"steps must be a positive integer, got {steps!r}", where=at)
        out.append(Stage(targets, steps, str(st.get("name", f"stage {n + 1}"))))
    return out


def _angle(value: Any, where: str) -> float:
    """A target angle (rad) from a quantity string or a number; InputError at ``where``."""
    from kfea.units import parse_quantity

    if isinstance(value, str):
        angle = parse_quantity(value, "angle")
    elif isinstance(value, (int, float)) and not isinstance(value, bool):
        angle = float(value)
    else:
        raise InputError(f"an angle is a quantity string or radians, got {value!r}", where=where)
    if not np.isfinite(angle):
        raise InputError(f"the angle must be finite, got {value!r}", where=where)
    return angle


def make_frame(system: FoldSystem, newton: Newton, x, theta0, state: State, **info) -> Frame:
    """A :class:`Frame` from a converged state (actuation from the passive law, rest flat)."""
    passive = system.hinge_response(state.theta, system.theta_flat)[1]
    return Frame(
        x=x,
        theta=state.theta,
        theta0=np.array(theta0),
        moment=state.moment,
        actuation=state.moment - passive,
        bar_strain=state.bar_strain,
        bar_force=state.bar_force,
        reactions=newton.reactions(state, info.pop("f_ext", np.zeros(system.n_dof))),
        energy=state.energy,
        **info,
    )


def _check(
    system: FoldSystem, x: np.ndarray, theta: np.ndarray, intersections: IntersectionCheck | None
) -> tuple[str, str] | None:
    m = system.model
    fold = m.hinge_kind == FOLD
    locked = fold & ((theta < system.theta1) | (theta > system.theta2)) & (system.lock_scale > 0)
    if np.any(locked):
        e = int(np.flatnonzero(locked)[0])
        name = m.group_names[m.hinge_group[e]]
        return (
            "locked",
            f"fold hinge {name} reached its angle limit (ρ = {np.degrees(np.pi - theta[e]):.1f}°)",
        )
    if intersections is not None:
        hits = intersections(x)
        if len(hits):
            pa, pb = (m.panel_ids[m.triangle_panel[t]] for t in hits[0])
            return (
                "penetration",
                f"panels {pa} and {pb} intersect ({len(hits)} crossing triangle pair(s))",
            )
    return None


def theta0_prev(result: FoldResult) -> np.ndarray:
    """Rest angles of the last converged frame."""
    return result.frames[-1].theta0


def extrapolate(points: Sequence[np.ndarray], s: float) -> np.ndarray:
    """Newton's backward-difference polynomial through equally spaced ``points`` (oldest
    first), evaluated ``s`` spacings past the last: ``Σ_k C(s + k − 1, k) ∇^k x``."""
    diffs = list(points)
    out = diffs[-1].copy()
    coef = 1.0
    for k in range(1, len(points)):
        diffs = [b - a for a, b in pairwise(diffs)]
        coef *= (s + k - 1) / k
        out += coef * diffs[-1]
    return out


def _advance(
    newton: Newton,
    x,
    prev: list,
    theta_from,
    theta_to,
    max_cuts: int,
    order: int,
    bar_force: np.ndarray | None = None,
):
    """Solve at rest angles ``theta_to`` from the frame at ``theta_from``; on failure, cut the
    increment in halves (up to ``max_cuts`` times) and climb back in sub-steps.

    The predictor extrapolates the previous frames of the stage (``prev``, oldest first, equal
    steps) and ``x`` by :func:`extrapolate`; after a cut, the sub-steps done so far — at most
    the last ``order + 1`` points in either case (a backward-difference polynomial of degree
    ``d`` amplifies the Newton tolerance's noise in its points up to ``2^d`` times: 63 after
    six cuts without the cap).
    """
    zero = np.zeros(newton.system.n_dof)
    points, spacing = [*prev, x], 1.0
    done, step, iterations = 0.0, 1.0, 0
    cuts = 0
    while done < 1.0 - 1e-12:
        step = min(step, 1.0 - done)
        target = theta_from + (done + step) * (theta_to - theta_from)
        guess = extrapolate(points, step / spacing)
        newton.refresh()  # a tangent kept from the last step fails on the new rest angles
        try:
            xn, state, it = newton.solve(guess, target, zero, bar_force=bar_force)
        except ConvergenceError:
            cuts += 1
            if cuts > max_cuts:
                raise
            step *= 0.5
            continue
        iterations += it
        if step == spacing:
            points = [*points, xn][-(order + 1) :]
        else:
            points, spacing = [x, xn][-(order + 1) :], step
        x, done, bar_force = xn, done + step, state.bar_force
    return x, state, iterations


def fold(
    system: FoldSystem,
    stages: Sequence[Stage] | Mapping[str, float],
    *,
    steps: int = 50,
    fixed: np.ndarray | None = None,
    check_intersections: bool = True,
    options: NewtonOptions | None = None,
    progress: Callable[[int, int, str], None] | None = None,
    max_cuts: int = 6,
    predictor_order: int = 2,
) -> FoldResult:
    """Fold from flat by ramping rest angles.

    Parameters
    ----------
    system
        The model with its stiffness.
    stages
        A fold sequence, or one mapping hinge id → target signed fold angle ``ρ`` (rad) folded
        all at once in ``steps`` steps.
    fixed
        Supported DOFs (default: :func:`~kfea.fold.solvers.support_dofs` of the panel nearest
        the middle of the sheet, :func:`~kfea.fold.solvers.central_panel`: a 40 × 40 Miura
        sheet folded to 40° by the CLI's defaults took 243 factorisations held at its first
        panel, 104 held at its central one).
    check_intersections
        Stop at the first frame where non-adjacent panels cross.
    progress
        ``progress(done, total, label)`` callback.
    max_cuts
        Halvings of a step allowed when Newton fails before the run stops there.
    predictor_order
        Degree of the polynomial through the last frames of a stage that predicts the next
        (:func:`extrapolate`; 0: start from the last frame).
    """
    m = system.model
    if isinstance(stages, Mapping):
        stages = [Stage(dict(stages), steps, "all")]
    groups = m.fold_elements({name: None for st in stages for name in st.targets})
    theta_end = system.theta_flat.copy()
    for st in stages:
        for name, rho in st.targets.items():
            theta_end[groups[name]] = np.pi - rho
    system.allow_rest(theta_end)
    fixed = support_dofs(m, central_panel(m)) if fixed is None else fixed
    newton = Newton(system, fixed, options)
    checker = IntersectionCheck(m.triangles) if check_intersections else None
    x = m.nodes.copy()
    theta0 = system.theta_flat.copy()
    t0 = time.perf_counter()
    state = system.evaluate(x, theta0, tangent=False)
    result = FoldResult(m, [make_frame(system, newton, x, theta0, state)])
    total = sum(st.steps for st in stages)
    done = 0
    for si, st in enumerate(stages, start=1):
        start = theta0.copy()
        end = theta0.copy()
        for name, rho in st.targets.items():
            end[groups[name]] = np.pi - rho
        prev: list[np.ndarray] = []
        for k in range(1, st.steps + 1):
            s = k / st.steps
            theta0 = s * end + (1 - s) * start
            try:
                xn, state, it = _advance(
                    newton,
                    x,
                    prev,
                    theta0_prev(result),
                    theta0,
                    max_cuts,
                    predictor_order,
                    bar_force=state.bar_force,
                )
            except ConvergenceError as exc:
                result.stop_kind = "convergence"
                result.stop_reason = f"stage {si} step {k}: {exc.message}"
                break
            result.iterations += it
            why = _check(system, xn, state.theta, checker)
            if why:
                result.stop_kind, result.stop_reason = why[0], f"stage {si} step {k}: {why[1]}"
                break
            prev, x = [*prev, x][max(0, len(prev) + 1 - predictor_order) :], xn
            result.frames.append(
                make_frame(
                    system, newton, x, theta0, state, load_factor=s, stage=si, step=k, iterations=it
                )
            )
            done += 1
            if progress:
                progress(done, total, st.name)
        if result.stop_reason:
            log.warning("fold stopped: %s", result.stop_reason)
            break
    result.wall_s = time.perf_counter() - t0
    return result
