"""Load and displacement control paths, and folding by actuator forces (``K d = F x``).

:func:`load_control` ramps ``f = λ F`` (``λ = 1/steps … 1``) and :func:`displacement_control`
moves chosen DOFs by ``s · values``, each with a (modified) Newton solve per step from the last
converged state (reference sheet §9.2). :func:`fold_by_forces` folds a pattern by nodal actuator
forces with load control or the MGDCM arc-length method (snap-through) and returns a
:class:`~kfea.fold.results.FoldResult` with the same checks as the rest-angle ramp.
"""

from __future__ import annotations

import time
from collections.abc import Callable

import numpy as np

from kfea.errors import ConvergenceError, InputError
from kfea.fold.assembly import FoldSystem, State
from kfea.fold.intersect import IntersectionCheck
from kfea.fold.results import FoldResult
from kfea.fold.sequence import _check, make_frame
from kfea.fold.solvers import Newton, NewtonOptions, support_dofs

Path = list[tuple[float, np.ndarray, State, int]]


def _ramp(newton: Newton, steps: int, set_point: Callable, theta0, callback) -> Path:
    """Solve at ``s = 1/steps … 1``; ``set_point(s, x)`` gives the start ``x`` and ``f_ext``."""
    x = newton.system.model.nodes.copy()
    out = []
    bar_force = None  # of the last converged state: the first tangent's bar geometric stiffness
    for n in range(1, steps + 1):
        s = n / steps
        start, f_ext = set_point(s, x)
        x, state, it = newton.solve(start, theta0, f_ext, bar_force=bar_force)
        bar_force = state.bar_force
        out.append((s, x, state, it))
        if callback and callback(s, x, state):
            break
    return out


def load_control(
    system: FoldSystem,
    forces: np.ndarray,
    *,
    steps: int = 10,
    fixed: np.ndarray | None = None,
    theta0: np.ndarray | None = None,
    options: NewtonOptions | None = None,
    callback=None,
) -> Path:
    """Newton under load control: ``f = λ F`` for ``λ = 1/steps … 1``.

    Returns ``(λ, x, state, solves)`` per step; ``callback(λ, x, state)`` may return a reason
    to stop early.
    """
    fixed = support_dofs(system.model) if fixed is None else fixed
    F = np.asarray(forces, dtype=float).reshape(-1)
    theta0 = system.theta_flat if theta0 is None else theta0
    return _ramp(Newton(system, fixed, options), steps, lambda s, x: (x, s * F), theta0, callback)


def displacement_control(
    system: FoldSystem,
    dofs: np.ndarray,
    values: np.ndarray,
    *,
    steps: int = 10,
    fixed: np.ndarray | None = None,
    theta0: np.ndarray | None = None,
    options: NewtonOptions | None = None,
    callback=None,
) -> Path:
    """Newton under displacement control: the DOFs ``dofs`` move by ``s · values``,
    ``s = 1/steps … 1`` (on top of the supports). Returns ``(s, x, state, solves)`` per step;
    the forces needed are the reactions on ``dofs``."""
    fixed = support_dofs(system.model) if fixed is None else np.asarray(fixed)
    dofs = np.asarray(dofs, dtype=np.int64)
    values = np.asarray(values, dtype=float)
    theta0 = system.theta_flat if theta0 is None else theta0
    x0 = system.model.nodes.reshape(-1)
    zero = np.zeros(system.n_dof)

    def set_point(s, x):
        x = x.reshape(-1).copy()
        x[dofs] = x0[dofs] + s * values
        return x.reshape(-1, 3), zero

    newton = Newton(system, np.concatenate([fixed, dofs]), options)
    return _ramp(newton, steps, set_point, theta0, callback)


def fold_by_forces(
    system: FoldSystem,
    forces: np.ndarray,
    *,
    steps: int = 20,
    method: str = "newton",
    fixed: np.ndarray | None = None,
    check_intersections: bool = True,
    options: NewtonOptions | None = None,
) -> FoldResult:
    """Fold by actuator forces (N, 3) applied to the nodes, hinges at rest flat.

    ``method="newton"``: load control to the full load in ``steps`` steps. ``"mgdcm"``: the
    arc-length method for ``steps`` increments (or until ``λ`` reaches 1), which follows
    snap-through. Stops at the last valid frame on penetration, lock or non-convergence.
    """
    from kfea.fold.arclength import mgdcm

    if method not in ("newton", "mgdcm"):
        raise InputError(f"unknown path method {method!r} (use 'newton' or 'mgdcm')")
    fixed = support_dofs(system.model) if fixed is None else np.asarray(fixed)
    F = np.asarray(forces, dtype=float).reshape(-1)
    newton = Newton(system, fixed, options)
    theta0 = system.theta_flat
    t0 = time.perf_counter()
    x = system.model.nodes.copy()
    result = FoldResult(
        system.model,
        [make_frame(system, newton, x, theta0, system.evaluate(x, theta0, tangent=False))],
    )
    stop: dict[str, str] = {}
    checker = IntersectionCheck(system.model.triangles) if check_intersections else None

    def check(lam, x, state):
        why = _check(system, x, state.theta, checker)
        if why:
            stop["kind"], stop["reason"] = why[0], f"λ = {lam:.4g}: {why[1]}"
            return True
        result.frames.append(
            make_frame(
                system,
                newton,
                x,
                theta0,
                state,
                f_ext=lam * F,
                load_factor=lam,
                step=len(result.frames),
            )
        )
        return False

    try:
        if method == "newton":
            _ramp(newton, steps, lambda s, x: (x, s * F), theta0, check)
        else:
            mgdcm(system, forces, increments=steps, fixed=fixed, stop_at=1.0, callback=check)
    except ConvergenceError as exc:
        stop["kind"], stop["reason"] = "convergence", exc.message
    result.stop_kind, result.stop_reason = stop.get("kind"), stop.get("reason")
    result.wall_s = time.perf_counter() - t0
    result.iterations = newton.solves  # Newton's linear solves (MGDCM's own are not counted)
    return result
