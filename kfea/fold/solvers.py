"""Newton solver of the bar-and-hinge model and the supports that hold it.

Positions ``x`` (N, 3) are the unknowns; supports and prescribed displacements fix entries of
``x``. Each iteration solves ``K_ff Δx_f = f_ext,f − T_f(x)``; only the upper triangle of
``K_ff`` is assembled, in the same pass as the residual, and factorised by
:class:`~kfea.fold.linalg.TangentFactorizer` (MKL PARDISO Cholesky or LDLᵀ when the optional
``pypardiso`` is installed, else kfea's multifrontal LDLᵀ, with SuperLU in symmetric mode on a
nested-dissection ordering, :mod:`kfea.fold.ordering`, where either fails), keeping the
factorised tangent while it still converges and is cheaper than a new one (modified Newton).
Load and displacement control paths are in :mod:`kfea.fold.control`, the MGDCM arc-length
method in :mod:`kfea.fold.arclength`.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from kfea.errors import ConvergenceError, InputError
from kfea.fem.linear import LinearSolveError
from kfea.fold.assembly import FoldSystem, State
from kfea.fold.linalg import (  # noqa: F401  (re-exported)
    FOLD_RESIDUAL_TOL,
    PARDISO_MIN_DOF,
    TangentFactorizer,
    superlu_symmetric,
)
from kfea.fold.model import BarHingeModel


@dataclass(frozen=True)
class NewtonOptions:
    """Newton settings.

    Converged when the out-of-balance force is below ``rtol`` times the fold hinges' force scale
    (their moments at 1 rad over their axis lengths) plus the external load's norm — or below
    ``√rtol`` times it (round-off floor) with an update below ``tol`` times the model size, or
    below ``10 rtol`` times it when fresh Newton steps twice fail to improve it (the attainable
    floor near the nearly singular, nearly flat states of large sheets).
    ``reuse`` keeps the factorised tangent between iterations while each step with it still
    cuts the residual by ``slow`` or better (modified Newton); a fresh tangent is factorised
    otherwise. Along a path the first tangent of a step is taken at the predicted point with the
    bars' geometric stiffness from the last converged state (``bar_force`` of
    :meth:`Newton.solve`): the extrapolated coordinates stretch the stiff bars, and the
    geometric stiffness ``N/ℓ`` of those spurious forces spoiled the tangent in the soft folding
    modes — the kept factor then contracted at 0.7–0.96 and a second factorisation followed in
    most steps. With it, 50-step rigid Miura folds (bench_fold, rtol 1e-6) need about one
    factorisation and two solves per step at every size: 5 × 5 to 100 × 100 sheets 52–57
    factorisations and 110–125 solves (were 53 / 135 at 5 × 5, 71 / 223 at 40 × 40 and
    129 / 362 at 100 × 100). ``slow = 0.8``: a kept factor's steps that converge more
    slowly are not worth another solve and residual. ``max_iter = 60``: the first load step of
    studies/fold_vs_fem.py from the flat, singular state takes 38–45 solves.
    ``refactor_cost``: the cost of assembling and factorising a tangent in kept-factor
    iterations (a solve and a residual); a kept factor whose last contraction ratio predicts
    more than ``refactor_cost + 1`` further iterations to ``rtol`` is refactorised at once. Off
    by default: measured before the predicted-force tangent, it did not pay (bench_fold, 50-step
    folds, factorisations / solves: 50 × 50 sheet 75 / 250 with 6, 75 / 260 without).
    ``linear_solver`` and ``threads`` choose the factorisation (:func:`fold_factorizer`:
    PARDISO when installed, else the multifrontal LDLᵀ).
    """

    tol: float = 1e-10
    rtol: float = 1e-10
    max_iter: int = 60
    regularise: float = 1e-12
    reuse: bool = True
    slow: float = 0.8
    refactor_cost: float = float("inf")
    linear_solver: str = "auto"
    threads: int | None = None


def support_dofs(model: BarHingeModel, panel: str | None = None) -> np.ndarray:
    """The 6 DOFs that fix 3 nodes of one triangle of ``panel`` (default: the first panel)
    against rigid-body motion: all of node a, two of node b, one of node c."""
    p = 0 if panel is None else _panel_index(model, panel)
    tri = model.triangles[np.flatnonzero(model.triangle_panel == p)[0]]
    a, b, c = tri
    X = model.nodes
    d = X[b] - X[a]
    keep_b = [q for q in range(3) if q != int(np.argmax(np.abs(d)))]
    spin = np.cross(d, X[c] - X[a])  # how c moves when the body turns about the axis ab
    comp_c = int(np.argmax(np.abs(spin)))
    return np.array(
        [3 * a, 3 * a + 1, 3 * a + 2, 3 * b + keep_b[0], 3 * b + keep_b[1], 3 * c + comp_c]
    )


def central_panel(model: BarHingeModel) -> str:
    """Id of the panel nearest the middle of the flat pattern (its triangles' mean centroid).

    Supporting a large sheet there instead of at a corner shortens the lever arms of its soft
    global bending modes: the lowest tangent eigenvalue of a folded 40 × 40 Miura sheet rises
    65-fold and the Newton solves of the fold path need fewer refactorisations.
    """
    centroid = model.nodes[model.triangles].mean(axis=1)
    per_panel = np.zeros((len(model.panel_ids), 3))
    np.add.at(per_panel, model.triangle_panel, centroid)
    per_panel /= np.bincount(model.triangle_panel, minlength=len(model.panel_ids))[:, None]
    middle = 0.5 * (model.nodes.min(axis=0) + model.nodes.max(axis=0))
    return model.panel_ids[int(np.argmin(np.linalg.norm(per_panel - middle, axis=1)))]


def _panel_index(model: BarHingeModel, panel: str) -> int:
    try:
        return model.panel_ids.index(panel)
    except ValueError:
        raise InputError(f"no panel named {panel!r} to support") from None


def factorize(K, free: np.ndarray, regularise: float, *, ordered: bool = False, factorizer=None):
    """Factorise ``K_ff``; returns ``solve(rhs) -> full update`` (zeros on fixed DOFs).

    ``factorizer``: a factorisation of :mod:`kfea.fem.linear`, or
    ``None`` for SuperLU in symmetric mode (diagonal pivots: the fill of a Cholesky factor);
    ``ordered``: ``free`` is already in a fill-reducing order (nested dissection) for SuperLU,
    else its minimum degree on ``Kᵀ + K`` is used.
    """
    from scipy.sparse import identity

    Kff = K[free][:, free]
    if regularise:
        Kff = Kff + (regularise * abs(Kff.diagonal()).max()) * identity(len(free), format="csr")
    try:
        inner = superlu_symmetric(Kff, ordered) if factorizer is None else factorizer(Kff)
    except LinearSolveError as exc:
        raise _singular(exc) from None
    return _on_free(inner, free, K.shape[0])


def _iterations_left(ratio: float, residual: float, target: float) -> float:
    """Iterations a linear contraction by ``ratio`` needs from ``residual`` to ``target``."""
    if residual <= target:
        return 0.0
    if not 0 < ratio < 1:
        return np.inf
    return float(np.log(target / residual) / np.log(ratio))


def _singular(exc: Exception) -> ConvergenceError:
    return ConvergenceError(f"singular tangent stiffness ({exc}); is the model supported?")


def _on_free(inner, free: np.ndarray, n: int):
    """``solve(rhs) -> full update`` (zeros on fixed DOFs) from a solve on the free DOFs."""

    def solve(rhs: np.ndarray) -> np.ndarray:
        out = np.zeros(n)
        out[free] = inner(rhs[free])
        if not np.all(np.isfinite(out)):
            raise ConvergenceError("singular tangent stiffness (non-finite solution)")
        return out

    return solve


def fold_factorizer(
    choice="auto", threads: int | None = None, n_free: int | None = None, order=None
) -> TangentFactorizer:
    """The factorisation of the fold Newton tangents for ``NewtonOptions.linear_solver``
    (:class:`kfea.fold.linalg.TangentFactorizer`: PARDISO Cholesky/LDLᵀ when ``pypardiso`` is
    installed and the model has at least :data:`PARDISO_MIN_DOF` free DOFs, else the
    multifrontal LDLᵀ; SuperLU in symmetric mode on the nested-dissection ``order`` where
    either fails)."""
    return TangentFactorizer(choice, threads, n_free=n_free, order=order)


def linear_solve(K, rhs: np.ndarray, free: np.ndarray, regularise: float) -> np.ndarray:
    """Solve ``K_ff y = rhs_f``; returns the full-length update (zeros on fixed DOFs)."""
    return factorize(K, free, regularise)(rhs)


class Newton:
    """(Modified) Newton–Raphson on the free DOFs of a :class:`FoldSystem`.

    Each iteration solves ``K Δx = f − T(x)`` with the current factorised tangent. A freshly
    factorised step is always taken (a step along the tangent of a curved mechanism path
    stretches stiff bars; the next steps remove that); a step with a kept (older) factor is taken
    only if it cuts the residual by ``slow``, otherwise the tangent is refactorised there.

    Parameters
    ----------
    system
        The evaluated model.
    fixed
        Indices of fixed DOFs (supports and prescribed displacements).
    options
        Tolerances.
    """

    def __init__(self, system: FoldSystem, fixed: np.ndarray, options: NewtonOptions | None = None):
        from kfea.fold.ordering import nested_dissection

        self.system = system
        self.options = options or NewtonOptions()
        mask = np.zeros(system.n_dof, dtype=bool)
        mask[np.asarray(fixed, dtype=np.int64)] = True
        self.fixed = np.flatnonzero(mask)
        self.free = np.flatnonzero(~mask)
        model = system.model
        pairs = [model.bars] + [model.hinges[:, [p, q]] for p in range(4) for q in range(p + 1, 4)]
        order = nested_dissection(model.nodes[:, :2], np.vstack(pairs))
        dofs = (3 * order[:, None] + np.arange(3)).ravel()
        position = np.cumsum(~mask) - 1  # a free DOF's position among the free DOFs
        self.size = float(np.ptp(model.nodes, axis=0).max()) or 1.0
        self._solve = None
        self.pattern = system.tangent_pattern(self.free)
        self.factorizer = fold_factorizer(
            self.options.linear_solver,
            self.options.threads,
            n_free=len(self.free),
            order=position[dofs[~mask[dofs]]],
        )
        self.history: list[dict] = []
        self.factorizations = 0
        self.solves = 0

    def refresh(self) -> None:
        """Drop the kept factorised tangent: the next solve starts with a fresh one."""
        self._solve = None

    def residual_norm(self, state: State, f_ext: np.ndarray) -> float:
        """Euclidean norm of the out-of-balance force on the free DOFs."""
        return float(np.linalg.norm((f_ext - state.force)[self.free]))

    def evaluate(
        self,
        x: np.ndarray,
        theta0: np.ndarray,
        *,
        tangent: bool = True,
        bar_force: np.ndarray | None = None,
    ) -> State:
        """The system's state at ``x``; its tangent (if asked) is the upper triangle of the
        free-DOF part, regularised, ready for :meth:`factorize` (``bar_force``: the bars'
        geometric stiffness from these axial forces, :meth:`FoldSystem.evaluate`)."""
        state = self.system.evaluate(
            x, theta0, tangent=tangent, pattern=self.pattern, bar_force=bar_force
        )
        if tangent and self.options.regularise:
            d = state.stiffness.data
            diag = self.pattern.diagonal
            d[diag] += self.options.regularise * np.abs(d[diag]).max()
        return state

    def factorize(self, state: State) -> None:
        """Factorise the tangent of ``state`` (from :meth:`evaluate`) and keep it."""
        self._solve = _on_free(self.factorizer(state.stiffness), self.free, self.system.n_dof)
        self.factorizations += 1

    def _factorize_at(self, state: State, x: np.ndarray, theta0: np.ndarray) -> State:
        """Factorise the tangent at ``x`` (``state``'s, if it was assembled)."""
        if state.stiffness is None:
            state = self.evaluate(x, theta0)
        try:
            self.factorize(state)
        except LinearSolveError as exc:
            raise _singular(exc) from None
        return state

    def solve(
        self,
        x: np.ndarray,
        theta0: np.ndarray,
        f_ext: np.ndarray,
        *,
        bar_force: np.ndarray | None = None,
    ) -> tuple[np.ndarray, State, int]:
        """Equilibrate from ``x`` (fixed entries already at their prescribed values).

        ``bar_force``: axial bar forces (``State.bar_force`` of the last converged state of a
        path) for the bars' geometric stiffness in the first tangent, when no factor is kept —
        ``x`` is then a predicted point whose bar stretch is an artefact of the extrapolation
        (:class:`NewtonOptions`). Convergence is judged on the true residual, so the solution
        does not depend on it.

        Returns the converged coordinates, the state there (without tangent) and the number of
        linear solves.

        Raises
        ------
        ConvergenceError
            No convergence in ``max_iter`` solves (``last_state``: the starting coordinates,
            ``history``: residual per solve).
        """
        opt = self.options
        x = np.array(x, dtype=float)
        start = x.copy()
        if not opt.reuse:
            self._solve = None
        # no kept factor: residual and tangent from one evaluation, factorised when needed
        state = self.evaluate(x, theta0, tangent=self._solve is None, bar_force=bar_force)
        fresh = False
        r_norm = self.residual_norm(state, f_ext)
        ref = self.system.force_unit + float(np.linalg.norm(f_ext))
        history = []
        update = np.inf
        overshoots = 0
        for it in range(1, opt.max_iter + 1):
            if r_norm <= opt.rtol * ref or (
                update <= opt.tol * self.size and r_norm <= np.sqrt(opt.rtol) * ref
            ):
                self.history = history
                # converged at the start: its tangent (if any) was built with ``bar_force``
                return x, replace(state, stiffness=None), it - 1
            if self._solve is None:
                state = self._factorize_at(state, x, theta0)
                fresh = True
            dx = self._solve(f_ext - state.force).reshape(-1, 3)
            self.solves += 1
            step = 1.0
            for _ in range(12):  # back off only from non-finite states
                trial = x + step * dx
                t_state = self._residual(trial, theta0)
                t_norm = self.residual_norm(t_state, f_ext)
                if np.isfinite(t_norm):
                    break
                step *= 0.5
            if fresh and t_norm > r_norm and r_norm <= 10 * opt.rtol * ref:
                # attainable floor: near a nearly flat sheet's soft, nearly singular modes fresh
                # Newton steps overshoot instead of improving; the second time, stop there
                overshoots += 1
                if overshoots >= 2:
                    self.history = history
                    return x, state, it
            progress = t_norm / max(r_norm, 1e-300)
            history.append({"solve": it, "residual_N": t_norm, "fresh_tangent": fresh})
            if not fresh and not progress < opt.slow:
                self._solve = None  # stale tangent: refactorise here and retry
                continue
            if not fresh and _iterations_left(progress, t_norm, opt.rtol * ref) > (
                opt.refactor_cost + 1
            ):
                self._solve = None  # converging, but a fresh tangent is cheaper from here
            x, state, r_norm = trial, t_state, t_norm
            update = float(np.abs(step * dx).max())
            fresh = False
            if not opt.reuse:
                self._solve = None
        raise ConvergenceError(
            f"Newton did not converge in {opt.max_iter} solves (residual {r_norm:.3e} N)",
            last_state=start,
            history=history,
        )

    def _residual(self, x: np.ndarray, theta0: np.ndarray) -> State:
        return self.system.evaluate(x, theta0, tangent=False)

    def reactions(self, state: State, f_ext: np.ndarray) -> np.ndarray:
        """(N, 3) reaction forces: internal minus external force on the fixed DOFs."""
        r = np.zeros(self.system.n_dof)
        r[self.fixed] = (state.force - f_ext)[self.fixed]
        return r.reshape(-1, 3)
