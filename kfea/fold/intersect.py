"""Panel self-intersection check: do non-adjacent triangles of the folded model cross?

Candidate pairs come from a k-d tree on triangle centroids (radius: twice the largest
centroid-to-corner distance) filtered by axis-aligned bounding boxes; pairs sharing a node are
adjacent and skipped. The exact test is vectorised: two triangles intersect when an edge of one
crosses the interior of the other (signed volumes; touching within ``tol`` does not count, nor
do coplanar overlaps, which a flat-folded state produces by contact, not penetration). Crossing
pairs are returned sorted.

Along a fold path :class:`IntersectionCheck` keeps the candidate pairs (a Verlet list: the k-d
tree pairs within the reach plus a margin, adjacent pairs dropped) while the nodes have moved
little relative to the best-fitting affine motion of the whole sheet (:class:`AffineDrift`), so
most steps skip the tree and the adjacency filter (100 × 100 Miura sheet folded to 0.7 rad in
50 steps: 2 builds, 4.5 ms a check on average, was 50 builds and 29 ms).
"""

from __future__ import annotations

import math

import numpy as np

from kfea.errors import InputError
from kfea.fold.geometry import cross3


def _orient(a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray) -> np.ndarray:
    return np.einsum("ij,ij->i", cross3(b - a, c - a), d - a)


def _edges_cross(tri: np.ndarray, seg_p: np.ndarray, seg_q: np.ndarray, tol: float) -> np.ndarray:
    a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
    scale = np.linalg.norm(cross3(b - a, c - a), axis=1)
    dp = _orient(a, b, c, seg_p) / scale
    dq = _orient(a, b, c, seg_q) / scale
    straddles = (dp * dq < 0) & (np.abs(dp) > tol) & (np.abs(dq) > tol)
    s1 = _orient(seg_p, seg_q, a, b)
    s2 = _orient(seg_p, seg_q, b, c)
    s3 = _orient(seg_p, seg_q, c, a)
    lim = tol * scale * np.linalg.norm(seg_q - seg_p, axis=1)
    inside = ((s1 > lim) & (s2 > lim) & (s3 > lim)) | ((s1 < -lim) & (s2 < -lim) & (s3 < -lim))
    return straddles & inside


def intersecting_pairs(x: np.ndarray, triangles: np.ndarray, *, tol: float = 1e-9) -> np.ndarray:
    """(P, 2) indices of non-adjacent triangle pairs that cross each other at coordinates ``x``,
    sorted.

    Parameters
    ----------
    x
        (N, 3) coordinates.
    triangles
        (T, 3) node indices.
    tol
        Relative tolerance (fraction of the triangle size) below which a touch is not a crossing.

    Raises
    ------
    InputError
        A triangle corner's coordinates are NaN or infinite.
    """
    corners = Corners(x, triangles)
    radius = 2.0 * corners.reach * (1 + 1e-9)
    return corners.crossing(_candidates(corners.centre.T, triangles, radius), tol)


def _candidates(centre: np.ndarray, triangles: np.ndarray, radius: float) -> np.ndarray:
    """Non-adjacent triangle pairs whose centroids (T, 3) are within ``radius``."""
    from scipy.spatial import cKDTree

    pairs = cKDTree(centre).query_pairs(radius, output_type="ndarray").reshape(-1, 2)
    a, b = pairs[:, 0], pairs[:, 1]
    shares = (triangles[a][:, :, None] == triangles[b][:, None, :]).any(axis=(1, 2))
    return pairs[~shares]


class Corners:
    """The triangles' corners at coordinates ``x`` (N, 3), coordinate-major for speed.

    Attributes
    ----------
    points
        (3, 3, T) coordinate ``c`` of corner ``k`` of triangle ``t`` at ``[c, k, t]``.
    centre, lo, hi
        (3, T) centroids and bounding boxes.
    reach
        The largest centroid-to-corner distance ``R``.

    Raises
    ------
    InputError
        A corner's coordinates are NaN or infinite.
    """

    def __init__(self, x: np.ndarray, triangles: np.ndarray) -> None:
        self.points = np.ascontiguousarray(x.T)[:, triangles.T]
        p0, p1, p2 = self.points[:, 0], self.points[:, 1], self.points[:, 2]
        self.centre = (p0 + p1 + p2) / 3
        self.lo = np.minimum(np.minimum(p0, p1), p2)
        self.hi = np.maximum(np.maximum(p0, p1), p2)
        far = []  # per corner: the largest squared distance to the centroid
        with np.errstate(invalid="ignore", over="ignore"):  # inf − inf: NaN, reported below
            for p in (p0, p1, p2):
                d = p - self.centre
                far.append(float(np.max(d[0] * d[0] + d[1] * d[1] + d[2] * d[2], initial=0.0)))
        if not math.isfinite(sum(far)):  # NaN or infinity at a corner (np.max propagates NaN)
            bad = np.flatnonzero(~np.isfinite(self.points).all(axis=(0, 1)))
            what = f"triangle {bad[0]} has NaN or infinite corner coordinates" if len(bad) else ""
            raise InputError(what or "corner coordinates too large", where="intersection check")
        self.reach = float(np.sqrt(max(far)))

    def crossing(self, pairs: np.ndarray, tol: float) -> np.ndarray:
        """The candidate ``pairs`` (P, 2) whose triangles cross, sorted."""
        a, b = pairs[:, 0], pairs[:, 1]
        overlap = np.all(
            (self.lo[:, a] <= self.hi[:, b]) & (self.lo[:, b] <= self.hi[:, a]), axis=0
        )
        pairs = pairs[overlap]
        ta = self.points[:, :, pairs[:, 0]].transpose(2, 1, 0)  # (P, corner, coordinate)
        tb = self.points[:, :, pairs[:, 1]].transpose(2, 1, 0)
        hit = np.zeros(len(pairs), dtype=bool)
        for e0, e1 in ((0, 1), (1, 2), (2, 0)):
            hit |= _edges_cross(tb, ta[:, e0], ta[:, e1], tol)
            hit |= _edges_cross(ta, tb[:, e0], tb[:, e1], tol)
        hits = pairs[hit].reshape(-1, 2)
        return hits[np.lexsort((hits[:, 1], hits[:, 0]))]


class AffineDrift:
    """How far coordinates have drifted from a reference ``x0`` beyond an affine motion.

    For the least-squares affine map ``x ≈ A x0 + t`` (ridge-regularised towards ``A = I``, so
    a flat ``x0`` gives a well-posed fit), :meth:`__call__` returns the smallest singular value
    ``σ`` of ``A`` and the largest node residual ``ρ = max |x − A x0 − t|``. Any two points
    built from the nodes as means (triangle centroids) that were ``d₀`` apart are then at least
    ``σ d₀ − 2ρ`` apart: the bound holds for whatever ``A`` the fit gives.
    """

    def __init__(self, x0: np.ndarray) -> None:
        self.x0 = x0 - x0.mean(axis=0)
        gram = self.x0.T @ self.x0
        self.ridge = 1e-9 * max(float(np.trace(gram)), 1e-300)
        self._inverse = np.linalg.inv(gram + self.ridge * np.eye(3))

    def __call__(self, x: np.ndarray) -> tuple[float, float]:
        """``(σ, ρ)`` of ``x`` (N, 3)."""
        with np.errstate(invalid="ignore"):  # non-finite x: inf − inf is NaN, no bound below
            y = x - x.mean(axis=0)
            at = self._inverse @ (self.x0.T @ y + self.ridge * np.eye(3))  # Aᵀ
        if not np.all(np.isfinite(at)):
            return 0.0, np.inf  # no bound (NaN coordinates): rebuild, where Corners says why
        r = y - self.x0 @ at
        sigma = float(np.linalg.svd(at, compute_uv=False).min())
        return sigma, float(np.sqrt(np.max(np.einsum("ij,ij->i", r, r))))


class IntersectionCheck:
    """:func:`intersecting_pairs` along a path, with the candidate pairs kept between calls.

    The candidates are the non-adjacent pairs with centroids within ``d₀ = 2 R₀ + margin`` at
    the coordinates ``x₀`` of the last build (``R``: the largest centroid-to-corner distance).
    Two triangles can only cross when their centroids are within ``2 R``, so the list stays
    complete while every pair left out is still farther apart than that: by
    :class:`AffineDrift` while ``σ d₀ − 2ρ > 2 R`` (the sheet moved, turned, stretched or
    shrank as a whole, plus residual node moves ``ρ`` relative to that). A folding sheet's far
    parts move much more than its near parts do relative to each other (100 × 100 Miura sheet
    folded to 0.7 rad in 50 steps: 2 builds instead of 50 with a common-translation test).

    Parameters
    ----------
    triangles
        (T, 3) node indices.
    margin
        Extra radius, as a fraction of ``R`` (default 0.5).
    tol
        Relative tolerance of a touch, as in :func:`intersecting_pairs`.

    Attributes
    ----------
    rebuilds
        How many times the candidate list was built.
    """

    def __init__(self, triangles: np.ndarray, *, margin: float = 0.5, tol: float = 1e-9):
        self.triangles = triangles
        self.margin = margin
        self.tol = tol
        self.rebuilds = 0
        self._built: tuple[AffineDrift, float, np.ndarray] | None = None

    def drift(self, x: np.ndarray) -> tuple[float, float] | None:
        """``(σ, ρ)`` of ``x`` (N, 3) against the coordinates of the last build
        (:class:`AffineDrift`); ``None`` before the first."""
        return None if self._built is None else self._built[0](x)

    def __call__(self, x: np.ndarray) -> np.ndarray:
        """(P, 2) crossing triangle pairs at coordinates ``x``, sorted."""
        corners = Corners(x, self.triangles)
        reach = corners.reach
        if self._built is not None:
            drift, radius, _ = self._built
            sigma, rho = drift(x)
            if not sigma * radius - 2 * rho > 2 * reach * (1 + 1e-9):
                self._built = None
        if self._built is None:
            radius = (2.0 + self.margin) * reach * (1 + 1e-9)
            candidates = _candidates(corners.centre.T, self.triangles, radius)
            self._built = (AffineDrift(x), radius, candidates)
            self.rebuilds += 1
        return corners.crossing(self._built[2], self.tol)
