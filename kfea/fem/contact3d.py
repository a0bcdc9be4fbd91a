r"""Frictionless penalty contact of points against triangulated surfaces (3-D models).

**Gap.** For a master triangle ``x₁ x₂ x₃`` (``e₁ = x₂ − x₁``, ``e₂ = x₃ − x₁``, normal
``m = e₁ × e₂``, its outside) and a slave ``x_s`` (``v = x_s − x₁``) the signed normal gap is
``g = c / A`` with ``c = m · v`` (the triple product) and ``A = |m|``: positive outside. The
slave's closest-point projection on the triangle's plane has barycentric coordinates
``ξ = (v × e₂)·m / A²``, ``η = (e₁ × v)·m / A²``; a pair is active when the projection lies in
the triangle (``ξ, η ≥ 0``, ``ξ + η ≤ 1``, to a relative tolerance) and ``−depth < g < 0``; each
slave takes its active pair of largest ``g`` (the nearest face it is behind), as in 2-D
(:mod:`kfea.fem.contact`).

**Derivatives** in ``y = (x_s, x₁, x₂, x₃)`` (12 components; ``E₁, E₂, V`` the constant maps
``y ↦ e₁, e₂, v``): ``∂m/∂y = D = [e₁]× E₂ − [e₂]× E₁``, the Hessian of ``m_k`` is
``E₁ᵀ ε_k E₂ + E₂ᵀ ε_kᵀ E₁`` (``ε`` the permutation symbol), so

    ∇c = Dᵀ v + Vᵀ m,                H_c = Σ_k v_k H_{m_k} + Dᵀ V + Vᵀ D,
    ∇A = Dᵀ m / A,                   H_A = Dᵀ (I − m̂ m̂ᵀ) D / A + Σ_k m̂_k H_{m_k},

and ``g = c / A`` by the quotient rule (:func:`kfea.fem.contact._quotient`). The penalty
``Φ = ½ k Σ g²`` gives the load ``−∂Φ/∂u`` and its symmetric stiffness, chained through the
points' ``S`` (:class:`~kfea.fem.contact_points.LinearPoints`).

The surface's edges are sharp (no end blends or rounded corners as in 2-D): a slave crossing
an edge of the master surface while behind its plane switches its force on or off.
"""

from __future__ import annotations

import numpy as np
from scipy import sparse

from kfea.errors import InputError
from kfea.fem.contact import _quotient
from kfea.fem.contact_points import LinearPoints, PenaltyAssembly, clearance_and_pairs

_I3, _Z3 = np.eye(3), np.zeros((3, 3))
_E1 = np.hstack([_Z3, -_I3, _I3, _Z3])
_E2 = np.hstack([_Z3, -_I3, _Z3, _I3])
_V = np.hstack([_I3, -_I3, _Z3, _Z3])
_EPS = np.zeros((3, 3, 3))
_EPS[0, 1, 2] = _EPS[1, 2, 0] = _EPS[2, 0, 1] = 1.0
_EPS[0, 2, 1] = _EPS[2, 1, 0] = _EPS[1, 0, 2] = -1.0
_HM = np.einsum("ia,kab,bj->kij", _E1.T, _EPS, _E2)
_HM = _HM + _HM.transpose(0, 2, 1)  # Hessians of m_k, (3, 12, 12), constant
_TOL = 1e-9


def _cross_matrix(a: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])


def triangle_gap(y: np.ndarray):
    """Gap ``g`` of a slave against a triangle, ``y = (x_s, x₁, x₂, x₃)``: value, gradient
    (12,) and Hessian (12, 12) (module docstring)."""
    e1, e2, v = _E1 @ y, _E2 @ y, _V @ y
    m = np.cross(e1, e2)
    D = _cross_matrix(e1) @ _E2 - _cross_matrix(e2) @ _E1
    area = float(np.sqrt(m @ m))
    grad_c = D.T @ v + _V.T @ m
    H_c = np.einsum("k,kij->ij", v, _HM) + D.T @ _V + _V.T @ D
    mh = m / area
    grad_a = D.T @ mh
    H_a = D.T @ (_I3 - np.outer(mh, mh)) @ D / area + np.einsum("k,kij->ij", mh, _HM)
    return _quotient(float(m @ v), grad_c, H_c, area, grad_a, H_a)


def grid_triangles(columns: int, levels: int) -> np.ndarray:
    """Triangles (n, 3) of a structured (columns × levels) grid of points numbered
    ``column · levels + level``, two per cell, oriented so that ``(ẑ × ŝ)`` is their normal
    (``ŝ`` the column direction, ``ẑ`` the level direction): the outside of an outline
    extruded along z whose outside is on the left of ``ŝ``."""
    if columns < 2 or levels < 2:
        raise InputError(f"a contact surface grid needs 2 × 2 points, got {columns} × {levels}")
    i, j = np.meshgrid(np.arange(columns - 1), np.arange(levels - 1), indexing="ij")
    p00, p01 = i * levels + j, i * levels + j + 1
    p10, p11 = p00 + levels, p01 + levels
    first = np.stack([p00, p01, p10], axis=-1).reshape(-1, 3)
    second = np.stack([p10, p01, p11], axis=-1).reshape(-1, 3)
    return np.vstack([first, second])


class PenaltyContact3D(PenaltyAssembly):
    """Penalty contact of ``slaves`` against the triangles ``triangles`` of ``master`` points.

    Parameters
    ----------
    slaves, master
        :class:`~kfea.fem.contact_points.LinearPoints` in 3-D.
    triangles
        (n, 3) indices into ``master``, each oriented with its outside along ``e₁ × e₂``.
    penalty
        ``k``, force per unit penetration (N/m): one value, or one per slave (its share of a
        line or area).
    depth
        Largest penetration still taken as contact: one value or one per triangle.
    """

    def __init__(self, slaves: LinearPoints, master: LinearPoints, triangles, penalty, depth):
        self.triangles = np.asarray(triangles, dtype=np.int64).reshape(-1, 3)
        depth = np.broadcast_to(np.asarray(depth, dtype=float), self.triangles.shape[0]).copy()
        penalty = np.broadcast_to(np.asarray(penalty, dtype=float), slaves.X.shape[0]).copy()
        if not (penalty.min() > 0 and depth.min() > 0):
            raise InputError(f"contact needs penalty and depth > 0, got {penalty}, {depth.min()}")
        if slaves.dim != 3 or master.dim != 3:
            raise InputError("3-D contact needs 3-D points")
        self.slaves, self.master = slaves, master
        self.penalty, self.depth = penalty, depth
        self.ndofs = slaves.S.shape[1]

    def _pairs(self, u: np.ndarray):
        """Per slave: signed clearance (the nearest face it is behind, else the smallest gap
        where it projects on a triangle within ``depth``, else the distance to the nearest
        master point), and the active pairs ``(slave, triangle)``."""
        xs, xm = self.slaves.positions(u), self.master.positions(u)
        x1, x2, x3 = (xm[self.triangles[:, k]] for k in range(3))
        e1, e2 = x2 - x1, x3 - x1
        m = np.cross(e1, e2)
        a2 = np.einsum("ij,ij->i", m, m)
        v = xs[:, None, :] - x1[None]  # (ns, nt, 3)
        g = np.einsum("sti,ti->st", v, m) / np.sqrt(a2)
        xi = np.einsum("sti,ti->st", np.cross(v, e2[None]), m) / a2
        eta = np.einsum("sti,ti->st", np.cross(e1[None], v), m) / a2
        inside = (xi >= -_TOL) & (eta >= -_TOL) & (xi + eta <= 1 + _TOL)
        measured = inside & (g > -self.depth)
        nearest = np.linalg.norm(xs[:, None, :] - xm[None], axis=2).min(axis=1)
        return clearance_and_pairs(g, measured, measured & (g < 0.0), nearest)

    def clearance(self, u: np.ndarray) -> np.ndarray:
        """Signed clearance of every slave (negative: penetration), (n_slaves,)."""
        return self._pairs(u)[0]

    def _terms(self, u: np.ndarray):
        xs, xm = self.slaves.positions(u), self.master.positions(u)
        for s, t in self._pairs(u)[1]:
            k = self.penalty[s]
            tri = self.triangles[t]
            y = np.concatenate([xs[s], *xm[tri]])
            g, dg, Hg = triangle_gap(y)
            rows = sparse.vstack([self.slaves.rows(s), *(self.master.rows(i) for i in tri)])
            yield rows.tocsr(), 0.5 * k * g * g, k * g * dg, k * (np.outer(dg, dg) + g * Hg)
