"""Dihedral fold angle of four-node hinges from nodal coordinates, with gradient and Hessian.

Vectorised over hinges. A hinge is the node quadruple ``[j, k, i, l]``: ``j → k`` is the hinge
axis, ``i`` and ``l`` are the wing tips (Liu & Paulino 2017, *Proc. R. Soc. A* 473:20170348,
eqs. for the torsion angle and its derivatives; the reference sheet ``bar_and_hinge.md`` §2–4).

Sign convention
---------------
``theta`` is in ``[0, 2π)`` and ``theta = π`` is flat. Order the hinge so that ``(j, k, i)`` is a
counter-clockwise face of the flat pattern (the face that runs the axis as ``j → k``). Then a
valley fold (wings rise toward the viewer, FOLD fold angle ``ρ > 0``) gives ``theta = π − ρ`` and
a mountain fold gives ``theta > π``: the signed fold angle is ``ρ = π − theta``.

Layout
------
The public functions take and return (H, ·) arrays. Inside, every vector is stored (3, H) — one
contiguous row per component — so each arithmetic operation runs over one long axis
(:class:`Dihedral`, :func:`dihedral_frame`); the assembly gathers the nodal coordinates straight
into that layout.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np


def cross3(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise cross product of (N, 3) arrays (3.5x faster than ``np.cross`` at N = 30,000)."""
    out = np.empty_like(a)
    np.subtract(a[:, 1] * b[:, 2], a[:, 2] * b[:, 1], out=out[:, 0])
    np.subtract(a[:, 2] * b[:, 0], a[:, 0] * b[:, 2], out=out[:, 1])
    np.subtract(a[:, 0] * b[:, 1], a[:, 1] * b[:, 0], out=out[:, 2])
    return out


def cross_t(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Cross product of (3, H) arrays of column vectors."""
    out = np.empty_like(a)
    np.subtract(a[1] * b[2], a[2] * b[1], out=out[0])
    np.subtract(a[2] * b[0], a[0] * b[2], out=out[1])
    np.subtract(a[0] * b[1], a[1] * b[0], out=out[2])
    return out


def dot_t(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Dot products (H,) of (3, H) arrays of column vectors (one ``einsum``: 3x faster than
    three products and two sums at H = 29,800)."""
    return np.einsum("ih,ih->h", a, b)


class Dihedral(NamedTuple):
    """Angle, gradient and the intermediate vectors of a set of hinges ((3, H) layout).

    ``r_kj = x_k − x_j``, ``r_ij = x_i − x_j``, ``r_kl = x_k − x_l``, the face normals
    ``m = r_ij × r_kj`` and ``n = r_kj × r_kl``; ``lkj = |r_kj|``, ``m2 = |m|²``, ``n2 = |n|²``,
    ``A = r_ij·r_kj / lkj²``, ``B = r_kl·r_kj / lkj²``; ``grad`` is ``∂θ/∂x`` (4, 3, H) in node
    order ``j, k, i, l``.
    """

    theta: np.ndarray
    grad: np.ndarray
    r_kj: np.ndarray
    r_ij: np.ndarray
    r_kl: np.ndarray
    m: np.ndarray
    n: np.ndarray
    lkj: np.ndarray
    lkj2: np.ndarray
    m2: np.ndarray
    n2: np.ndarray
    A: np.ndarray
    B: np.ndarray


def dihedral_frame(X: np.ndarray) -> Dihedral:
    """Angle and gradient of hinges from their node coordinates ``X`` (4, 3, H) (nodes
    ``j, k, i, l``, then components), with the vectors the Hessian needs."""
    xj, xk, xi, xl = X
    r_kj = xk - xj
    r_ij = xi - xj
    r_kl = xk - xl
    m = cross_t(r_ij, r_kj)
    n = cross_t(r_kj, r_kl)
    lkj2 = dot_t(r_kj, r_kj)
    lkj = np.sqrt(lkj2)
    m2 = dot_t(m, m)
    n2 = dot_t(n, n)
    # η arccos(m·n/|m||n|) written as atan2 (accurate near flat): (m × n)·r_kj = |r_kj|² n·r_ij
    theta = np.arctan2(lkj * dot_t(n, r_ij), dot_t(m, n))
    np.add(theta, 2 * np.pi, out=theta, where=theta < 0)  # mod 2π (np.mod: 7x slower)
    A = dot_t(r_ij, r_kj) / lkj2
    B = dot_t(r_kl, r_kj) / lkj2
    grad = np.empty((4, *m.shape))
    g_i, g_l = grad[2], grad[3]
    np.multiply(lkj / m2, m, out=g_i)
    np.multiply(-lkj / n2, n, out=g_l)
    np.multiply(A - 1, g_i, out=grad[0])  # g_j = (A − 1) g_i − B g_l
    grad[0] -= B * g_l
    np.multiply(B - 1, g_l, out=grad[1])  # g_k = −A g_i + (B − 1) g_l
    grad[1] -= A * g_i
    return Dihedral(theta, grad, r_kj, r_ij, r_kl, m, n, lkj, lkj2, m2, n2, A, B)


def hinge_coordinates(x: np.ndarray, hinges: np.ndarray) -> np.ndarray:
    """Node coordinates (4, 3, H) of hinges (H, 4) at coordinates ``x`` (N, 3)."""
    x = np.asarray(x, dtype=float)
    hinges = np.asarray(hinges, dtype=np.int64).reshape(-1, 4)
    return np.ascontiguousarray(x[hinges.T].transpose(0, 2, 1))


def dihedral_angle(x: np.ndarray, hinges: np.ndarray) -> np.ndarray:
    """Dihedral angle ``theta`` (H,) in ``[0, 2π)`` of each hinge (π = flat).

    Parameters
    ----------
    x
        (N, 3) nodal coordinates.
    hinges
        (H, 4) node indices ``[j, k, i, l]``.

    Examples
    --------
    >>> x = np.array([[0, 0, 0], [1, 0, 0], [0.5, 1, 0.3], [0.5, -1, 0.3]])
    >>> round(float(dihedral_angle(x, np.array([[0, 1, 2, 3]]))[0]), 4)
    2.5587
    """
    return dihedral_frame(hinge_coordinates(x, hinges)).theta


def dihedral_gradient(x: np.ndarray, hinges: np.ndarray) -> np.ndarray:
    """Gradient ``∂theta/∂x`` (H, 12) in node order ``j, k, i, l`` (3 components each)."""
    return _rows(dihedral_frame(hinge_coordinates(x, hinges)).grad)


def _rows(grad: np.ndarray) -> np.ndarray:
    """(4, 3, H) gradient → (H, 12)."""
    return np.ascontiguousarray(grad.reshape(12, -1).T)


def dihedral_hessian(x: np.ndarray, hinges: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Gradient (H, 12) and Hessian ``∂²theta/∂x²`` (H, 12, 12) in node order ``j, k, i, l``.

    The Hessian blocks follow the reference sheet §4 (Liu & Paulino 2017); the result is
    symmetric.
    """
    from kfea.fold.blocks import expand_blocks

    _, g, blocks = dihedral_all(x, hinges)
    return g, expand_blocks(blocks)


def dihedral_all(x: np.ndarray, hinges: np.ndarray, *, hessian: bool = True):
    """Angle (H,), gradient (H, 12) and — if ``hessian`` — the Hessian as its blocks
    (10, 3, 3, H) ``∂²θ/∂x_a∂x_b`` of the node pairs :data:`~kfea.fold.blocks.PAIRS`, in one
    pass."""
    from kfea.fold.blocks import dihedral_hessian_blocks

    d = dihedral_frame(hinge_coordinates(x, hinges))
    return d.theta, _rows(d.grad), dihedral_hessian_blocks(d) if hessian else None


def fold_angle(x: np.ndarray, hinges: np.ndarray) -> np.ndarray:
    """Signed fold angle ``ρ = π − theta`` (H,) in ``(−π, π]``: + valley, − mountain, 0 flat."""
    return np.pi - dihedral_angle(x, hinges)
