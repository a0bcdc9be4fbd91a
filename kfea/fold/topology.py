"""Node merging for the bar-and-hinge model: coincident corners share a node, except across cuts.

Corners of different panels closer than ``tol`` are merged. At points on a cut or slit (inside
the cut, where cuts meet, or where a cut reaches the sheet's boundary) the corners are merged only
between panels that touch there along a shared, uncut edge, so the two lips of a slit get their
own (duplicate) nodes while the material on each side stays connected.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from kfea.pattern.model import Cut


def _components(n: int, pairs: np.ndarray) -> np.ndarray:
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    if len(pairs) == 0:
        return np.arange(n)
    g = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    return connected_components(g, directed=False)[1]


def merge_points(points: np.ndarray, tol: float) -> np.ndarray:
    """Label (M,) of each point: points within ``tol`` (transitively) share a label 0..K-1."""
    from scipy.spatial import cKDTree

    pairs = cKDTree(points).query_pairs(tol, output_type="ndarray")
    return np.unique(_components(len(points), pairs), return_inverse=True)[1]


def distance_to_polyline(p: np.ndarray, line: np.ndarray) -> np.ndarray:
    """Distance (M,) from points ``p`` (M, 2) to a polyline (K, 2)."""
    a, b = line[:-1], line[1:]
    ab = b - a
    t = np.einsum("mkd,kd->mk", p[:, None, :] - a[None], ab) / np.maximum(
        np.einsum("kd,kd->k", ab, ab), 1e-300
    )
    t = np.clip(t, 0.0, 1.0)
    closest = a[None] + t[..., None] * ab[None]
    return np.linalg.norm(p[:, None, :] - closest, axis=2).min(axis=1)


def cut_lines(cuts: Sequence[Cut]) -> list[np.ndarray]:
    """Each cut as an explicit polyline (a closed cut repeats its first point)."""
    return [np.vstack([c.points, c.points[:1]]) if c.closed else np.asarray(c.points) for c in cuts]


def on_cuts(points: np.ndarray, cuts: Sequence[Cut], tol: float) -> np.ndarray:
    """Mask (M,) of points lying on any cut polyline."""
    mask = np.zeros(len(points), dtype=bool)
    for line in cut_lines(cuts):
        if len(points):
            mask |= distance_to_polyline(points, line) <= tol
    return mask


def split_points(
    points: np.ndarray,
    labels: np.ndarray,
    corner_angles: np.ndarray,
    cuts: Sequence[Cut],
    tol: float,
) -> np.ndarray:
    """Mask (K,) of merged points where the panels must *not* all be merged (cut points).

    A merged point is split when it lies inside a cut, where two or more cut ends meet, or at a
    cut end on the sheet's boundary (corner angles there sum to less than 2π).
    """
    k = labels.max() + 1 if len(labels) else 0
    rep = np.zeros((k, 2))
    rep[labels] = points
    angle_sum = np.bincount(labels, weights=corner_angles, minlength=k)
    on_boundary = angle_sum < 2 * np.pi - 1e-6
    split = np.zeros(k, dtype=bool)
    ends = np.zeros(k, dtype=int)
    for cut, line in zip(cuts, cut_lines(cuts), strict=True):
        near = distance_to_polyline(rep, line) <= tol
        if cut.closed:
            split |= near
            continue
        end_pts = np.asarray(cut.points)[[0, -1]]
        d_end = np.linalg.norm(rep[:, None, :] - end_pts[None], axis=2).min(axis=1)
        is_end = near & (d_end <= tol)
        split |= near & ~is_end
        ends += is_end
    return split | (ends >= 2) | ((ends >= 1) & on_boundary)


def resolve_nodes(
    labels: np.ndarray,
    split: np.ndarray,
    corner_panel: np.ndarray,
    panel_edges: np.ndarray,
    edge_is_cut: np.ndarray,
) -> np.ndarray:
    """Final node index (M,) of each corner.

    Parameters
    ----------
    labels
        (M,) merged-point label of each corner.
    split
        (K,) mask of labels at cut points.
    corner_panel
        (M,) panel index of each corner.
    panel_edges
        (E, 2) boundary edges of the panels as corner indices.
    edge_is_cut
        (E,) mask of edges lying on a cut (they do not join panels).
    """
    m = len(labels)
    # corners at unsplit points join through the label; at split points only along uncut edges
    key = np.where(split[labels], m + np.arange(m), labels)
    pairs = []
    la, lb = labels[panel_edges[:, 0]], labels[panel_edges[:, 1]]
    lo, hi = np.minimum(la, lb), np.maximum(la, lb)
    order = np.lexsort((hi, lo))
    same = (lo[order][1:] == lo[order][:-1]) & (hi[order][1:] == hi[order][:-1])
    same &= split[lo[order][1:]] | split[hi[order][1:]]
    for e1, e2 in zip(order[:-1][same], order[1:][same], strict=True):
        if edge_is_cut[e1] or edge_is_cut[e2]:
            continue
        for c1 in panel_edges[e1]:
            for c2 in panel_edges[e2]:
                if labels[c1] == labels[c2] and corner_panel[c1] != corner_panel[c2]:
                    pairs.append((c1, c2))
    # union: corners with equal key, plus the edge-joined pairs
    base = np.unique(key, return_inverse=True)[1]
    links = np.array(pairs, dtype=np.int64).reshape(-1, 2)
    n_keys = base.max() + 1 if m else 0
    comp = _components(n_keys, base[links]) if len(links) else np.arange(n_keys)
    return np.unique(comp[base], return_inverse=True)[1]


def insert_junctions(
    polys: Sequence[np.ndarray], points: np.ndarray, tol: float
) -> list[np.ndarray]:
    """The panel polygons with every point of ``points`` that lies inside one of their edges
    (farther than ``tol`` from its ends, within ``tol`` of the edge) inserted as a corner there.

    A fold line that stops part way along a panel edge — a cut or slit running on along the rest
    of it — ends at such a T-junction: without the extra corner the fold's panels share no edge
    along its line. Points that already are corners (the usual case) are skipped first.
    """
    from scipy.spatial import cKDTree

    if len(points) == 0:
        return list(polys)
    corners = np.vstack(polys)
    far, _ = cKDTree(corners).query(points, distance_upper_bound=tol)
    points = np.unique(points[~np.isfinite(far)], axis=0)
    if len(points) == 0:
        return list(polys)
    tree = cKDTree(points)
    out = []
    for poly in polys:
        a, b = poly, np.roll(poly, -1, axis=0)
        ab = b - a
        length = np.linalg.norm(ab, axis=1)
        near = tree.query_ball_point(0.5 * (a + b), 0.5 * length + tol)
        if not any(near):
            out.append(poly)
            continue
        rows = []
        for e in range(len(poly)):
            rows.append(poly[e])
            if not near[e]:
                continue
            p = points[near[e]]
            t = (p - a[e]) @ ab[e] / length[e] ** 2
            off = np.abs((p - a[e]) @ np.array([-ab[e, 1], ab[e, 0]])) / length[e]
            inside = (off <= tol) & (t * length[e] > tol) & ((1 - t) * length[e] > tol)
            rows.extend(a[e] + np.sort(t[inside])[:, None] * ab[e])
        out.append(np.array(rows))
    return out
