"""Vectorised assembly of the bar-and-hinge energy, internal force and tangent stiffness.

Total potential (reference sheet §5): ``Π = Σ_b A_b L_b W_b + Σ_h Ψ_h(θ_h) − f·u``. The internal
force is ``T = ∂Π/∂x`` (bars: ``N (Bᵀ + D_u/L)``; hinges: ``M ∇θ``) and the tangent
``K = K_bars + Σ_h (k_t ∇θ∇θᵀ + M ∇²θ)``. The element nodes' coordinates are gathered straight
into the (3, E) layout of :mod:`kfea.fold.blocks`; the force is one sparse product summing the
bar and hinge forces. The sparse pattern is fixed when the system is built, so each tangent is
a sparse sum per element group into the CSR data (element matrices as node-pair blocks,
:class:`~kfea.fold.sparsity.BlockScatter`; a bar's three blocks ``D, D, −D`` as one signed
``D``) — no Python loop over bars or hinges. The Newton solver assembles only the upper
triangle of the free-DOF tangent.
"""

from __future__ import annotations

import logging
import threading
import weakref
from dataclasses import dataclass

import numpy as np

from kfea.fold.bars import bar_terms
from kfea.fold.blocks import (
    BAR_PAIRS,
    NEGATED,
    PAIRS,
    bar_tangent_blocks,
    hinge_tangent_blocks,
)
from kfea.fold.geometry import dihedral_angle, dihedral_frame, dot_t
from kfea.fold.hinges import lock_response
from kfea.fold.model import BEND, FOLD, BarHingeModel
from kfea.fold.sparsity import BlockScatter
from kfea.fold.stiffness import Stiffness, bar_rigidity, hinge_laws

log = logging.getLogger(__name__)


@dataclass
class State:
    """Energies, forces and tangent at one configuration.

    Attributes
    ----------
    energy
        ``stretching_J``, ``folding_J``, ``bending_J``.
    force, stiffness
        Internal force (3N,) and the tangent (CSR on the pattern asked for, or ``None``).
    theta, moment
        (H,) dihedral angles and moments ``dΨ/dθ`` in the model's hinge order.
    bar_strain, bar_force
        (B,) Green strains and axial forces ``N = S A ℓ/L`` (signed as the strain).
    force_scale
        Norm of all element forces (a scale for the residual).
    """

    energy: dict[str, float]
    force: np.ndarray
    stiffness: object | None
    theta: np.ndarray
    moment: np.ndarray
    bar_strain: np.ndarray
    bar_force: np.ndarray
    force_scale: float = 0.0


def _dofs(nodes: np.ndarray) -> np.ndarray:
    return (3 * nodes[:, :, None] + np.arange(3)).reshape(len(nodes), 3 * nodes.shape[1])


class FoldSystem:
    """A bar-and-hinge model with its stiffness, ready to evaluate.

    Parameters
    ----------
    model
        The geometry and topology.
    stiffness
        Bar and hinge stiffness choices.

    Notes
    -----
    Inside, the hinge elements go in the order of their nodes (:meth:`tangent_pattern` builds
    its patterns so); every array :meth:`evaluate` returns is in the model's order. The work
    array of the hinge tangent blocks is kept between evaluations, under a lock, so threads
    may evaluate one system at once; pickling leaves it and the caches out.
    """

    def __init__(self, model: BarHingeModel, stiffness: Stiffness) -> None:
        self.model = model
        self.stiffness = stiffness
        self.n_dof = 3 * model.n_nodes
        self.rest_length = model.bar_length
        self.bar_ea = bar_rigidity(model, stiffness)
        self.hinge_groups, self.hinge_scale, self.lock_scale = hinge_laws(model, stiffness)
        h = len(model.hinges)
        lim = stiffness.limits
        self.theta1 = np.full(h, lim[0] if lim else 0.0)
        self.theta2 = np.full(h, lim[1] if lim else 2 * np.pi)
        if lim is None:
            self.lock_scale = np.zeros(h)
        self.bar_dofs = _dofs(model.bars)
        self.hinge_dofs = _dofs(model.hinges)
        # inside, the hinge elements go in the order of their nodes (sum of node indices): the
        # tangent's rows go node by node, so its scatter then reads the blocks nearly in order
        # (a model's bars already are)
        self._hinge_order = _node_order(model.hinges)
        hinge_dofs = self.hinge_dofs[self._hinge_order]
        #: flat indices (2, 3, B) and (4, 3, H) of the element nodes' coordinates in ``x.ravel()``
        self._bar_index = self.bar_dofs.T.reshape(2, 3, -1).copy()
        self._hinge_index = hinge_dofs.T.reshape(4, 3, -1).copy()
        self._gather = _force_gather(self.bar_dofs, hinge_dofs, self.n_dof)
        self._fold = np.flatnonzero(model.hinge_kind == FOLD)
        self._bend = np.flatnonzero(model.hinge_kind == BEND)
        self._keep_work()
        self.theta_flat = dihedral_angle(model.nodes, model.hinges)
        #: force scale of the fold hinges (N): their moments at 1 rad over their axis lengths
        fold = model.hinge_kind == FOLD
        scale = np.maximum(self.lock_scale, self.hinge_scale)[fold] / model.hinge_length[fold]
        self.force_unit = float(np.sqrt(np.sum(scale**2)))

    def _keep_work(self) -> None:
        """The caches and work arrays of :meth:`_tangent`, empty (filled on first use)."""
        self._pattern: BlockScatter | None = None  # the default (whole-matrix) pattern
        #: per pattern: its signed summation matrices for :meth:`_tangent` (False: its data())
        self._scatters: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()
        self._blocks: np.ndarray | None = None  # work array of the hinge tangent blocks
        self._lock = threading.Lock()  # guards _blocks: systems may be evaluated by threads

    def __getstate__(self) -> dict:
        """Pickled (and deep-copied) without the caches, work arrays and lock."""
        state = self.__dict__.copy()
        for name in ("_pattern", "_scatters", "_blocks", "_lock"):
            del state[name]
        return state

    def __setstate__(self, state: dict) -> None:
        self.__dict__.update(state)
        self._keep_work()

    def allow_rest(self, theta0: np.ndarray) -> None:
        """Widen the angle limits of elements whose rest angle lies in the lock zone
        (``θ₁ ← min(θ₁, θ₀/2)``, ``θ₂ ← max(θ₂, π + θ₀/2)``), as tucked flaps need."""
        t1 = np.minimum(self.theta1, 0.5 * theta0)
        t2 = np.maximum(self.theta2, np.pi + 0.5 * theta0)
        widened = int(np.sum((t1 < self.theta1) | (t2 > self.theta2)))
        if widened:
            log.info(
                "angle limits widened for %d hinge element(s) folded into the lock zone", widened
            )
        self.theta1, self.theta2 = t1, t2

    def tangent_pattern(self, free: np.ndarray | None = None) -> BlockScatter:
        """The tangent's assembly pattern: the whole matrix, or the upper triangle of the
        free-DOF part for the sorted DOFs ``free`` (pass it to :meth:`evaluate`; its hinge
        group is in this system's internal element order)."""
        groups = [(self.model.bars, BAR_PAIRS), (self.model.hinges[self._hinge_order], PAIRS)]
        return BlockScatter(self.model.n_nodes, groups, free)

    def hinge_response(self, theta: np.ndarray, theta0: np.ndarray) -> tuple[np.ndarray, ...]:
        """Energy, moment ``dΨ/dθ`` and tangent (each (H,)) of every hinge element (+ lock)."""
        psi, mom, kt = lock_response(theta, self.lock_scale, self.theta1, self.theta2)
        delta = theta - theta0
        for idx, law in self.hinge_groups:
            p, mm, kk = law.response(delta[idx], self.hinge_scale[idx])
            psi[idx] += p
            mom[idx] += mm
            kt[idx] += kk
        return psi, mom, kt

    def _tangent(self, pattern: BlockScatter | None, k_bar, d, mom, kt):
        """The tangent (CSR on ``pattern``) from the bar blocks ``D`` and the hinge frame."""
        if pattern is None:
            if self._pattern is None:
                self._pattern = self.tangent_pattern()
            pattern = self._pattern
        try:
            scatter = self._scatters.get(pattern)
            if scatter is None:
                scatter = self._scatters[pattern] = _fused_scatter(pattern, len(self.rest_length))
        except TypeError:  # a pattern that cannot be weakly referenced: its own product
            scatter = False
        if scatter is False:  # a pattern without summation matrices: its own product
            blocks = [bar_tangent_blocks(k_bar), hinge_tangent_blocks(d, mom, kt)]
            return pattern.matrix(pattern.data(blocks))
        bars, hinges = scatter
        with self._lock:
            if self._blocks is None:
                self._blocks = np.empty((10, 3, 3, len(mom)))
            blocks = hinge_tangent_blocks(d, mom, kt, out=self._blocks, negated=True)
            data = hinges @ blocks.reshape(-1)
        data += bars @ k_bar.reshape(-1)
        return pattern.matrix(data)

    def evaluate(
        self,
        x: np.ndarray,
        theta0: np.ndarray,
        *,
        tangent: bool = True,
        pattern: BlockScatter | None = None,
        bar_force: np.ndarray | None = None,
    ) -> State:
        """Energy parts, internal force (3N,), tangent (CSR, optional) at coordinates ``x``.

        Parameters
        ----------
        x
            (N, 3) current coordinates.
        theta0
            (H,) rest dihedral angles of the hinge elements.
        tangent
            Also assemble the tangent stiffness.
        pattern
            Its pattern, from :meth:`tangent_pattern`; default the whole (3N, 3N) matrix.
        bar_force
            Axial bar forces (B,) for the bars' geometric stiffness ``N/ℓ`` in the tangent
            instead of those at ``x`` (:meth:`kfea.fold.solvers.Newton.solve`: the last
            converged state's at a predicted point); the force and energy are unaffected.
        """
        xf = np.asarray(x, dtype=float).ravel()
        nb = len(self.rest_length)
        xb = np.take(xf, self._bar_index)  # (2, 3, B)
        e_bar, strain, f, k_bar = bar_terms(
            xb[1] - xb[0],
            self.rest_length,
            self.bar_ea,
            self.stiffness.bar_law,
            tangent=tangent,
            axial_force=bar_force,
        )
        d = dihedral_frame(np.take(xf, self._hinge_index))
        order = self._hinge_order
        theta = np.empty_like(d.theta)
        theta[order] = d.theta
        psi, mom, kt = self.hinge_response(theta, theta0)
        mom_h = mom[order]
        values = np.empty(self._gather.shape[1])  # bar forces f (3, B), hinge M ∇θ (4, 3, H)
        values[: 3 * nb] = f.ravel()
        f_hinge = values[3 * nb :].reshape(d.grad.shape)
        np.multiply(mom_h, d.grad, out=f_hinge)
        force = self._gather @ values
        ff = dot_t(f, f)
        scale = float(np.sqrt(2.0 * ff.sum() + _dot(f_hinge, f_hinge)))
        energy = {
            "stretching_J": float(e_bar.sum()),
            "folding_J": float(psi[self._fold].sum()),
            "bending_J": float(psi[self._bend].sum()),
        }
        K = None
        if tangent:
            K = self._tangent(pattern, k_bar, d, mom_h, kt[order])
        axial = np.sqrt(ff) * np.sign(strain)
        return State(energy, force, K, theta, mom, strain, axial, scale)


def _node_order(elements: np.ndarray) -> np.ndarray:
    """Permutation sorting elements (E, n) by the sum of their node indices."""
    return np.argsort(elements.sum(axis=1), kind="stable")


def _dot(a: np.ndarray, b: np.ndarray) -> float:
    """``Σ a b`` over all entries."""
    return float(np.dot(a.ravel(), b.ravel()))


def _fused_scatter(pattern: BlockScatter, n_bars: int):
    """The pattern's bar and hinge :attr:`~kfea.fold.sparsity.BlockScatter.summation`
    matrices, the bar one taking the blocks ``D`` (3, 3, B) once — its blocks
    ``pp, qq, pq = D, D, −D`` folded into the signs of one (nnz, 9B) matrix of the same rows —
    and the hinge one negating the blocks :data:`~kfea.fold.blocks.NEGATED`; ``False`` for a
    pattern without the two summation matrices (its :meth:`~BlockScatter.data` is then used)."""
    from scipy import sparse

    groups = getattr(pattern, "summation", None)
    if groups is None or len(groups) != 2 or groups[0].shape[1] != 27 * n_bars:
        return False
    bars, hinges = (sparse.csr_matrix(g) for g in groups)
    sign = np.where(bars.indices >= 18 * n_bars, -1.0, 1.0)  # block pq: −D
    folded = sparse.csr_matrix(
        (sign * bars.data, bars.indices % (9 * n_bars), bars.indptr),
        shape=(bars.shape[0], 9 * n_bars),
    )  # a bar reaches a matrix entry (a row) through one of its blocks (p ≠ q; a repeated
    # column of a degenerate bar (p, p) is summed by the product all the same)
    negated = np.isin(hinges.indices // (hinges.shape[1] // 10), NEGATED)
    signed = sparse.csr_matrix(
        (np.where(negated, -hinges.data, hinges.data), hinges.indices, hinges.indptr),
        shape=hinges.shape,
    )
    return folded, signed


def _force_gather(bar_dofs: np.ndarray, hinge_dofs: np.ndarray, n_dof: int):
    """The sparse (n_dof, 3B + 12H) matrix summing the element forces into the global vector:
    the bar forces ``f`` (3, B) (``−f`` on the first node, ``+f`` on the second) and the hinge
    forces (4, 3, H) (a CSR product: about twice as fast as ``np.bincount``)."""
    from scipy.sparse import csc_matrix

    nb = len(bar_dofs)
    bar_rows = bar_dofs.reshape(nb, 2, 3).transpose(2, 0, 1).reshape(-1, 2)  # column (c, b)
    rows = np.concatenate([bar_rows.ravel(), hinge_dofs.T.ravel()])
    data = np.concatenate([np.tile([-1.0, 1.0], 3 * nb), np.ones(hinge_dofs.size)])
    indptr = np.concatenate([np.arange(0, 6 * nb, 2), 6 * nb + np.arange(hinge_dofs.size + 1)])
    shape = (n_dof, 3 * nb + hinge_dofs.size)
    return csc_matrix((data, rows, indptr), shape=shape).tocsr()
