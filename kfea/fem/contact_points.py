"""Points whose current positions are affine in the displacement, ``x = X + S u``
(:class:`LinearPoints`): the slaves and masters of :mod:`kfea.fem.contact` and
:mod:`kfea.fem.contact3d`.

Mesh nodes (``S`` selects their dofs), fixed points (``S = 0``), points rigidly attached to two
nodes of a rigid end, and affine combinations of other points (exact under any affine motion of
them, rigid ones included).

In the plane a rigid motion of ``A``, ``B`` carries ``X = X_A + α D + β J D`` (``D = X_B − X_A``,
``J`` the +90° rotation) to ``x = x_A + α d + β J d``, linear in ``u``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import sparse

from kfea.errors import InputError

_J = np.array([[0.0, -1.0], [1.0, 0.0]])


@dataclass(frozen=True)
class LinearPoints:
    """Points at ``x = X + S u``: ``X`` (n, dim) reference positions (dim 2 or 3), ``S``
    (dim·n, ndofs) sparse, rows ``dim·i … dim·i + dim − 1`` the components of point ``i``."""

    X: np.ndarray
    S: sparse.csr_matrix

    @property
    def dim(self) -> int:
        """Space dimension of the points."""
        return self.X.shape[1]

    @classmethod
    def nodes(cls, dofs: np.ndarray, X: np.ndarray, ndofs: int) -> LinearPoints:
        """Mesh points with dofs ``(n, dim)`` at reference positions ``X`` (n, dim)."""
        dofs = np.asarray(dofs, dtype=np.int64)
        n, dim = dofs.shape
        rows = np.arange(dim * n)
        S = sparse.csr_matrix((np.ones(dim * n), (rows, dofs.ravel())), (dim * n, ndofs))
        return cls(np.asarray(X, dtype=float).reshape(n, dim), S)

    @classmethod
    def fixed(cls, X: np.ndarray, ndofs: int, dim: int = 2) -> LinearPoints:
        """Points that do not move."""
        X = np.asarray(X, dtype=float).reshape(-1, dim)
        return cls(X, sparse.csr_matrix((dim * X.shape[0], ndofs)))

    @classmethod
    def rigidly_attached(cls, dofs_a, X_a, dofs_b, X_b, X: np.ndarray, ndofs: int) -> LinearPoints:
        """Points ``X`` (n, dim) moving rigidly with the two nodes ``A``, ``B`` (module docstring;
        exact for rigid motions of ``A``, ``B``). In 3-D the motion must be a rotation about the
        z axis and a translation (a :class:`~kfea.fem.constraints.RigidEnd` about z): the
        in-plane components follow the 2-D rule on the (x, y) parts, ``u_z`` is that of ``A``."""
        X_a, X_b = np.asarray(X_a, float), np.asarray(X_b, float)
        dim = X_a.size
        X = np.asarray(X, dtype=float).reshape(-1, dim)
        D = X_b[:2] - X_a[:2]
        if not np.linalg.norm(D) > 0:
            raise InputError("rigidly attached points need two distinct nodes (distinct in x, y)")
        alpha, beta = np.linalg.solve(np.column_stack([D, _J @ D]), (X[:, :2] - X_a[:2]).T)
        rows, cols, vals = [], [], []
        for i in range(X.shape[0]):
            on_a = (1.0 - alpha[i]) * np.eye(2) - beta[i] * _J
            on_b = alpha[i] * np.eye(2) + beta[i] * _J
            for block, dofs in ((on_a, dofs_a), (on_b, dofs_b)):
                for r in range(2):
                    for c in range(2):
                        rows.append(dim * i + r)
                        cols.append(int(dofs[c]))
                        vals.append(block[r, c])
            if dim == 3:
                rows.append(dim * i + 2)
                cols.append(int(dofs_a[2]))
                vals.append(1.0)
        S = sparse.csr_matrix((vals, (rows, cols)), shape=(dim * X.shape[0], ndofs))
        return cls(X, S)

    def positions(self, u: np.ndarray) -> np.ndarray:
        """Current positions (n, dim)."""
        return self.X + (self.S @ u).reshape(-1, self.dim)

    def rows(self, i: int) -> sparse.csr_matrix:
        """Rows of ``S`` of point ``i`` (dim, ndofs)."""
        return self.S[self.dim * i : self.dim * (i + 1)]

    def combination(self, weights: np.ndarray) -> LinearPoints:
        """Points ``Σ_j w_ij p_j`` (``weights`` (m, n), each row summing to 1 for an affine
        combination, which follows any affine motion of the points exactly)."""
        W = sparse.csr_matrix(np.asarray(weights, dtype=float))
        E = sparse.kron(W, sparse.eye(self.dim)).tocsr()
        return LinearPoints(W @ self.X, (E @ self.S).tocsr())

    def subset(self, idx: np.ndarray) -> LinearPoints:
        """The points ``idx``."""
        idx = np.asarray(idx, dtype=np.int64)
        rows = (idx[:, None] * self.dim + np.arange(self.dim)).ravel()
        return LinearPoints(self.X[idx], self.S[rows])

    def join(self, other: LinearPoints) -> LinearPoints:
        """These points followed by ``other``'s."""
        return LinearPoints(np.vstack([self.X, other.X]), sparse.vstack([self.S, other.S]).tocsr())


def clearance_and_pairs(
    g: np.ndarray, measured: np.ndarray, active: np.ndarray, fallback: np.ndarray
) -> tuple[np.ndarray, list[tuple[int, int]]]:
    """Signed clearance of each slave and its contact pair from its gaps to the master facets.

    ``g`` (n_slaves, n_facets) are the signed gaps, ``measured`` where a gap counts, ``active``
    the pairs in contact. The clearance is the deepest penetration among the measured gaps
    (behind several facets of a polyline or surface, the least deep: the one nearest), else the
    smallest measured gap, else ``fallback`` (n_slaves,); each slave with an active pair is
    paired with its active facet of the largest gap.
    """
    behind = np.where(measured & (g < 0.0), g, -np.inf).max(axis=1)
    clearance = np.where(measured & (g >= 0.0), g, np.inf).min(axis=1)
    clearance = np.where(np.isfinite(behind), behind, clearance)
    clearance = np.where(np.isfinite(clearance), clearance, fallback)
    pairs = []
    for s in np.nonzero(active.any(axis=1))[0]:
        candidates = np.nonzero(active[s])[0]
        pairs.append((int(s), int(candidates[np.argmax(g[s, candidates])])))
    return clearance, pairs


class PenaltyAssembly:
    """Energy, force and stiffness of a penalty contact from its ``_terms(u)``: per active pair
    the rows of ``S`` it touches, its energy, and the gradient and Hessian of that energy in
    the pair's coordinates ``y``."""

    ndofs: int

    def _terms(self, u: np.ndarray):  # pragma: no cover - provided by the contact
        raise NotImplementedError

    def energy(self, u: np.ndarray) -> float:
        """``Φ``, the penalty energy."""
        return float(sum(e for _, e, _, _ in self._terms(u)))

    def force(self, u: np.ndarray) -> np.ndarray:
        """Contact load on the body, ``−∂Φ/∂u`` (global vector)."""
        f = np.zeros(self.ndofs)
        for rows, _, grad, _ in self._terms(u):
            f -= rows.T @ grad
        return f

    def stiffness(self, u: np.ndarray) -> sparse.csr_matrix:
        """``∂force/∂u`` (CSR, symmetric)."""
        K = sparse.csr_matrix((self.ndofs, self.ndofs))
        for rows, _, _, H in self._terms(u):
            K = K - rows.T @ sparse.csr_matrix(H) @ rows
        return K.tocsr()


def finite_difference_errors(contact, u: np.ndarray, h: float) -> tuple[float, float, float]:
    """Check a contact's ``force`` and ``stiffness`` by central differences of step ``h``:
    ``(force error, stiffness error, asymmetry)``, each the largest entry relative to the
    largest entry of the force or stiffness (``force`` against ``−∂energy/∂u``, ``stiffness``
    against ``∂force/∂u``)."""
    eye = np.eye(u.size)
    f_fd = np.array(
        [-(contact.energy(u + h * e) - contact.energy(u - h * e)) / (2 * h) for e in eye]
    )
    f = contact.force(u)
    K = contact.stiffness(u).toarray()
    K_fd = np.column_stack(
        [(contact.force(u + h * e) - contact.force(u - h * e)) / (2 * h) for e in eye]
    )
    k_max = np.abs(K).max()
    return (
        float(np.abs(f - f_fd).max() / np.abs(f).max()),
        float(np.abs(K - K_fd).max() / k_max),
        float(np.abs(K - K.T).max() / k_max),
    )
