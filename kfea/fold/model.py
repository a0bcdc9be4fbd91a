"""The bar-and-hinge model of a pattern: nodes, bars, fold and panel-bending hinges.

:func:`from_pattern` triangulates every panel (``N4B5`` or ``N5B8``, see
:mod:`kfea.fold.triangulate`), merges coincident corners (duplicating them along cuts and slits,
see :mod:`kfea.fold.topology`), turns each fold line into four-node fold hinges on the edges the
two panels share, and puts a panel-bending hinge on every added diagonal or spoke. Bridges are
ignored with a warning: in-plane bridges are the FEA's job.

Hinges are ordered ``[j, k, i, l]`` with ``(j, k, i)`` a counter-clockwise triangle of the flat
pattern, so the signed fold angle ``ρ = π − θ`` is positive for a valley fold
(:mod:`kfea.fold.geometry`).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field

import numpy as np

from kfea.errors import PatternError
from kfea.fold.connect import EdgeMap, corner_angles, fold_edges, panel_triangles
from kfea.fold.topology import (
    insert_junctions,
    merge_points,
    on_cuts,
    resolve_nodes,
    split_points,
)
from kfea.pattern.model import Pattern

log = logging.getLogger(__name__)

FOLD, BEND = 0, 1
_SIGN = {"V": 1.0, "M": -1.0, "F": 0.0, "U": np.nan}


@dataclass(frozen=True, eq=False)
class BarHingeModel:
    """Geometry and topology of a bar-and-hinge model (stiffness is chosen separately).

    Attributes
    ----------
    nodes
        (N, 3) reference coordinates (m), the flat pattern at ``z = 0``.
    bars
        (B, 2) node indices.
    bar_area_factor
        (B,) ``Σ 2 S / P`` over the triangles the bar belongs to (m); the bar area is
        ``t / (1 − ν) ·`` this factor (reference sheet §8, triangle rule).
    hinges
        (H, 4) node indices ``[j, k, i, l]``.
    hinge_kind
        (H,) ``FOLD`` (0) or ``BEND`` (1).
    hinge_group
        (H,) index into ``group_names``: the pattern hinge id of a fold element, the panel id of
        a bending element.
    hinge_diagonal
        (H,) full diagonal length of bending elements (the spoke plus the opposite spoke in
        ``N5B8``; the diagonal in ``N4B5``); the axis length for folds.
    fold_sign
        (H,) +1 valley, −1 mountain, 0 flat, NaN unassigned (fold elements; 0 for bending).
    fold_target
        (H,) target signed fold angle ``ρ`` (rad) given by the pattern, NaN where none.
    triangles, triangle_panel
        (T, 3) counter-clockwise triangles and (T,) their panel index.
    panel_ids, group_names
        Names of panels and hinge groups.
    warnings
        Messages about what was ignored or assumed.
    """

    nodes: np.ndarray
    bars: np.ndarray
    bar_area_factor: np.ndarray
    hinges: np.ndarray
    hinge_kind: np.ndarray
    hinge_group: np.ndarray
    hinge_diagonal: np.ndarray
    fold_sign: np.ndarray
    fold_target: np.ndarray
    triangles: np.ndarray
    triangle_panel: np.ndarray
    panel_ids: tuple[str, ...]
    group_names: tuple[str, ...]
    thickness: float | None = None
    warnings: tuple[str, ...] = field(default_factory=tuple)

    @property
    def n_nodes(self) -> int:
        """Number of nodes."""
        return len(self.nodes)

    @property
    def bar_length(self) -> np.ndarray:
        """(B,) reference bar lengths."""
        return np.linalg.norm(self.nodes[self.bars[:, 1]] - self.nodes[self.bars[:, 0]], axis=1)

    @property
    def hinge_length(self) -> np.ndarray:
        """(H,) reference axis lengths ``L₀``."""
        h = self.hinges
        return np.linalg.norm(self.nodes[h[:, 1]] - self.nodes[h[:, 0]], axis=1)

    @property
    def folds(self) -> np.ndarray:
        """Indices of the fold elements."""
        return np.flatnonzero(self.hinge_kind == FOLD)

    @property
    def fold_names(self) -> list[str]:
        """Pattern hinge ids that have fold elements, in first-element order."""
        groups = self.hinge_group[self.folds]
        _, first = np.unique(groups, return_index=True)
        return [self.group_names[g] for g in groups[np.sort(first)]]

    def elements_of(self, name: str) -> np.ndarray:
        """Fold-element indices of the pattern hinge ``name`` (PatternError if unknown)."""
        try:
            g = self.group_names.index(name)
        except ValueError:
            raise PatternError(f"no fold hinge named {name!r}") from None
        idx = np.flatnonzero((self.hinge_group == g) & (self.hinge_kind == FOLD))
        if len(idx) == 0:
            raise PatternError(f"no fold hinge named {name!r}")
        return idx

    def fold_elements(self, names) -> dict[str, np.ndarray]:
        """:meth:`elements_of` for many names in one pass over the elements (a 100 × 100 Miura
        sheet's 19,800 fold hinges: 0.02 s instead of 7 s one by one)."""
        index = {n: g for g, n in reversed(list(enumerate(self.group_names)))}
        fold = self.folds
        groups = self.hinge_group[fold]
        order = np.argsort(groups, kind="stable")
        cuts = np.flatnonzero(np.diff(groups[order])) + 1
        by_group = {int(groups[run[0]]): fold[run] for run in np.split(order, cuts) if len(run)}
        out = {}
        for name in names:
            idx = by_group.get(index.get(name, -1))
            if idx is None:
                raise PatternError(f"no fold hinge named {name!r}")
            out[name] = idx
        return out

    def summary(self) -> dict:
        """Counts as a JSON-ready dict."""
        return {
            "panels": len(self.panel_ids),
            "nodes": self.n_nodes,
            "dof": 3 * self.n_nodes,
            "bars": len(self.bars),
            "fold_elements": int(np.sum(self.hinge_kind == FOLD)),
            "bend_elements": int(np.sum(self.hinge_kind == BEND)),
            "triangles": len(self.triangles),
        }


def from_pattern(
    pattern: Pattern, *, triangulation: str = "N4B5", tol: float | None = None
) -> BarHingeModel:
    """Build the bar-and-hinge model of a flat pattern.

    Parameters
    ----------
    pattern
        The pattern (panels, fold hinges with assignments, cuts).
    triangulation
        ``"N4B5"`` (quads split along the shorter diagonal) or ``"N5B8"`` (centre node).
    tol
        Merge tolerance (m); default ``1e-7`` times the pattern's size.

    Raises
    ------
    PatternError
        No fold lines, a fold whose panels share no edge along its line, or a non-manifold edge.
    """
    warnings: list[str] = []
    if not pattern.panels:
        raise PatternError("the pattern has no panels", where=f"pattern {pattern.name}")
    folds = [h for h in pattern.hinges if h.kind == "fold"]
    bridges = [h for h in pattern.hinges if h.kind == "bridge"]
    if not folds:
        raise PatternError("the pattern has no fold lines to fold", where=f"pattern {pattern.name}")
    if bridges:
        msg = f"{len(bridges)} bridge hinge(s) ignored (in-plane bridges are the FEA's job)"
        log.warning(msg)
        warnings.append(msg)
    xmin, ymin, xmax, ymax = pattern.bounds()
    tol = 1e-7 * max(xmax - xmin, ymax - ymin) if tol is None else tol
    panel_index = {p.id: n for n, p in enumerate(pattern.panels)}

    # corners and their nodes
    ends = [h.line for h in folds] + [c.points for c in pattern.cuts]
    polys = insert_junctions(
        [p.polygon for p in pattern.panels], np.vstack(ends) if ends else np.zeros((0, 2)), tol
    )
    sizes = np.array([len(q) for q in polys])
    start = np.concatenate([[0], np.cumsum(sizes)])
    corners = np.vstack(polys)
    corner_panel = np.repeat(np.arange(len(polys)), sizes)
    local = np.arange(len(corners)) - start[corner_panel]
    nxt = start[corner_panel] + (local + 1) % sizes[corner_panel]
    prev = start[corner_panel] + (local - 1) % sizes[corner_panel]
    panel_edges = np.stack([np.arange(len(corners)), nxt], axis=1)
    angles = corner_angles(corners, prev, nxt)
    labels = merge_points(corners, tol)
    mid = 0.5 * (corners[panel_edges[:, 0]] + corners[panel_edges[:, 1]])
    edge_is_cut = on_cuts(mid, pattern.cuts, tol) if pattern.cuts else np.zeros(len(mid), bool)
    split = split_points(corners, labels, angles, pattern.cuts, tol)
    node_of = resolve_nodes(labels, split, corner_panel, panel_edges, edge_is_cut)
    xy = np.zeros((node_of.max() + 1, 2))
    xy[node_of] = corners

    triangles, triangle_panel, diagonals, centres = panel_triangles(
        polys, node_of, start, triangulation
    )
    xy = np.vstack([xy, centres])
    n_nodes = len(xy)

    # bars: the edges of the triangles
    te = np.sort(triangles[:, [[0, 1], [1, 2], [2, 0]]].reshape(-1, 2), axis=1)
    ends, inverse, counts = np.unique(
        te[:, 0] * n_nodes + te[:, 1], return_inverse=True, return_counts=True
    )
    bars = np.column_stack([ends // n_nodes, ends % n_nodes])  # sorted (a, b), a < b
    if np.any(counts > 2):
        b = int(np.flatnonzero(counts > 2)[0])
        tid = np.repeat(np.arange(len(triangles)), 3)
        pids = sorted({pattern.panels[triangle_panel[t]].id for t in tid[inverse == b]})
        raise PatternError(f"non-manifold edge shared by more than two triangles of panels {pids}")
    p0, p1, p2 = (xy[triangles[:, c]] for c in range(3))
    e1, e2 = p1 - p0, p2 - p0
    tri_area = 0.5 * np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])
    perim = sum(np.linalg.norm(a - b, axis=1) for a, b in ((p0, p1), (p1, p2), (p2, p0)))
    area_factor = np.bincount(
        inverse, weights=np.repeat(2 * tri_area / perim, 3), minlength=len(bars)
    )
    edges = EdgeMap(triangles, n_nodes)

    # panel-bending hinges on the added diagonals, then the fold hinges
    da, db = diagonals[:, 0].astype(np.int64), diagonals[:, 1].astype(np.int64)
    bend = edges.hinges(*edges.orient(da, db))
    lines = np.array([h.line for h in folds], dtype=float).reshape(-1, 2, 2)  # (2, 2) each
    fa = np.array([panel_index[h.panels[0]] for h in folds])
    fb = np.array([panel_index[h.panels[1]] for h in folds])
    j, k, fold_of = fold_edges(xy, node_of, start, fa, fb, lines, tol)
    found = np.bincount(fold_of, minlength=len(folds))
    if np.any(found == 0):
        h = folds[int(np.flatnonzero(found == 0)[0])]
        raise PatternError(
            f"panels {h.panels[0]} and {h.panels[1]} share no edge along the fold line "
            "(nodes not coincident, or a cut separates them)",
            where=f"hinge {h.id}",
        )
    fold_sign = np.array([_SIGN[h.assignment] for h in folds])
    fold_angle = np.array([np.nan if h.fold_angle is None else float(h.fold_angle) for h in folds])
    n_bend = len(bend)
    names = [h.id for h in folds] + [p.id for p in pattern.panels]

    def key(a, b):
        return np.minimum(a, b) * n_nodes + np.maximum(a, b)

    shared = bars[counts == 2]
    free = np.setdiff1d(key(shared[:, 0], shared[:, 1]), np.concatenate([key(j, k), key(da, db)]))
    if len(free):
        msg = f"{len(free)} edge(s) shared by two panels without a fold hinge: free joints"
        log.warning(msg)
        warnings.append(msg)
    return BarHingeModel(
        nodes=np.column_stack([xy, np.zeros(len(xy))]),
        bars=bars.astype(np.int64),
        bar_area_factor=area_factor,
        hinges=np.vstack([bend, edges.hinges(j, k)]).astype(np.int64).reshape(-1, 4),
        hinge_kind=np.repeat(np.array([BEND, FOLD], dtype=np.int8), [n_bend, len(j)]),
        hinge_group=np.concatenate([len(folds) + diagonals[:, 2].astype(np.int64), fold_of]),
        hinge_diagonal=np.concatenate([diagonals[:, 3], np.linalg.norm(xy[j] - xy[k], axis=1)]),
        fold_sign=np.concatenate([np.zeros(n_bend), fold_sign[fold_of]]),
        fold_target=np.concatenate([np.full(n_bend, np.nan), fold_angle[fold_of]]),
        triangles=triangles,
        triangle_panel=triangle_panel,
        panel_ids=tuple(p.id for p in pattern.panels),
        group_names=tuple(names),
        thickness=pattern.thickness,
        warnings=tuple(warnings),
    )
