"""The kirigami pattern model: panels, hinges, cuts, bonds and outline, in SI metres.

A :class:`Pattern` is the object every later stage consumes (meshing, FEA, folding, checks,
fabrication export). It is immutable: generators and readers build one, transforms return a new
one. Coordinates are (N, 2) arrays in metres; ``units`` only records the unit the pattern was
drawn in, for display and for writing it back.

Elements
--------
Panel
    A stiff facet: a simple polygon (counter-clockwise, not repeated closing point).
Hinge
    What joins two panels. ``kind="fold"``: a fold line (crease) shared by the two panels, with a
    mountain/valley assignment. ``kind="bridge"``: a bonded bridge (ligament) of width ``W`` and
    length ``L`` occupying its own ``region`` polygon between the panels, made of the sheet or of a
    bonding material.
Cut
    A cut or slit polyline; both lips become free edges. A closed cut removes the inside.
Bond
    A region of bonding material laminated onto the sheet (e.g. a silicone strip over a crease).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, replace
from typing import Any, Literal

import numpy as np

from kfea.errors import PatternError
from kfea.pattern.points import as_points, ccw_polygon, counter_clockwise, signed_area

HingeKind = Literal["fold", "bridge"]
Assignment = Literal["M", "V", "F", "U"]
ASSIGNMENTS: dict[str, str] = {"M": "mountain", "V": "valley", "F": "flat", "U": "unassigned"}


def _ccw_polygon(value: Any, name: str) -> np.ndarray:
    """:func:`ccw_polygon`, checked in plain Python for one polygon's few corners (10,000 Miura
    panels: 0.06 s, not 0.7 s); what it rejects, or an area too near 0 to trust, takes numpy's."""
    try:
        arr = np.array(value, dtype=float)
        pts = arr.tolist() if arr.ndim == 2 and arr.shape[1] == 2 else []
    except (TypeError, ValueError, OverflowError):
        pts = []
    ok = len(pts) > 2 and all(math.isfinite(c) for p in pts for c in p)  # then np.allclose:
    if ok and all(abs(a - b) <= 1e-8 + 1e-5 * abs(b) for a, b in zip(pts[0], pts[-1], strict=True)):
        arr, pts = arr[:-1], pts[:-1]
    if len(pts) < 3 or not ok:
        return ccw_polygon(value, name)
    arr.setflags(write=False)
    terms = [(x0 * y1, y0 * x1) for (x0, y0), (x1, y1) in zip(pts, pts[1:] + pts[:1], strict=True)]
    twice_area = sum(a - b for a, b in terms)
    trusted = abs(twice_area) > 1e-9 * sum(abs(a) + abs(b) for a, b in terms)
    return arr if trusted and twice_area > 0 else counter_clockwise(arr)


@dataclass(frozen=True, eq=False)
class Panel:
    """A panel (facet) of the pattern.

    Parameters
    ----------
    id
        Unique name, e.g. ``"P3"``.
    polygon
        (N, 2) corners in metres; stored counter-clockwise without a repeated closing point.
    material
        Material id of the panel (a board), or ``None`` for the pattern's sheet material.
    thickness
        Thickness in metres, or ``None`` for the pattern's sheet thickness.
    """

    id: str
    polygon: np.ndarray
    material: str | None = None
    thickness: float | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "polygon", _ccw_polygon(self.polygon, f"panel {self.id}"))

    @property
    def area(self) -> float:
        """Area in m²."""
        return abs(signed_area(self.polygon))

    @property
    def centroid(self) -> np.ndarray:
        """Area centroid (2,) in metres."""
        p, q = self.polygon, np.roll(self.polygon, -1, axis=0)
        cross = p[:, 0] * q[:, 1] - q[:, 0] * p[:, 1]
        a = 0.5 * cross.sum()
        if abs(a) <= 1e-300:  # degenerate polygon: fall back to the corner mean
            return self.polygon.mean(axis=0)
        return np.array(
            [((p[:, 0] + q[:, 0]) * cross).sum(), ((p[:, 1] + q[:, 1]) * cross).sum()]
        ) / (6 * a)


@dataclass(frozen=True, eq=False)
class Hinge:
    """A hinge joining two panels.

    Parameters
    ----------
    id
        Unique name, e.g. ``"H7"``.
    panels
        Ids of the two panels it joins.
    kind
        ``"fold"`` for a crease line, ``"bridge"`` for a bonded bridge / ligament region.
    line
        (2, 2) end points of the hinge axis in metres: the fold line for a fold; for a bridge, the
        segment across its width ``W`` at mid-length (the axis it bends about).
    assignment
        ``"M"`` mountain, ``"V"`` valley, ``"F"`` flat, ``"U"`` unassigned (folds only).
    region
        (N, 2) polygon of a bridge (required for ``kind="bridge"``).
    width, length
        Bridge width ``W`` (along the hinge axis) and length ``L`` (across the gap), metres.
    material, thickness
        Material id and thickness of the hinge (``None``: the sheet's).
    fold_angle
        Target fold angle in radians (signed: + valley, - mountain), or ``None``.
    """

    id: str
    panels: tuple[str, str]
    kind: HingeKind
    line: np.ndarray
    assignment: Assignment = "U"
    region: np.ndarray | None = None
    width: float | None = None
    length: float | None = None
    material: str | None = None
    thickness: float | None = None
    fold_angle: float | None = None

    def __post_init__(self) -> None:
        where = f"hinge {self.id}"
        if self.kind not in ("fold", "bridge"):
            msg = f"unknown hinge kind {self.kind!r} (use 'fold' or 'bridge')"
            raise PatternError(msg, where=where)
        if self.assignment not in ASSIGNMENTS:
            msg = f"unknown assignment {self.assignment!r} (use one of {', '.join(ASSIGNMENTS)})"
            raise PatternError(msg, where=where)
        panels = tuple(self.panels)
        if len(panels) != 2 or panels[0] == panels[1]:
            raise PatternError(f"a hinge joins two different panels, got {panels!r}", where=where)
        object.__setattr__(self, "panels", panels)
        line = as_points(self.line, name=where)
        if line.shape != (2, 2):
            raise PatternError("a hinge axis is one segment of 2 points", where=where)
        # absolute, metres (math.dist is within ulps of the norm, which decides near 1e-15)
        if math.dist(*line.tolist()) <= 2e-15 and float(np.linalg.norm(line[1] - line[0])) <= 1e-15:
            raise PatternError("hinge axis has zero length", where=where)
        object.__setattr__(self, "line", line)
        if self.kind == "bridge":
            if self.region is None:
                raise PatternError("a bridge hinge needs its region polygon", where=where)
            object.__setattr__(self, "region", _ccw_polygon(self.region, where))
            for attr, v in (("width", self.width), ("length", self.length)):
                if v is None or not (v > 0):
                    msg = f"a bridge hinge needs a positive {attr}, got {v!r}"
                    raise PatternError(msg, where=where)
        elif self.region is not None:
            raise PatternError("a fold hinge has no region (use kind='bridge')", where=where)
        if self.thickness is not None and not (self.thickness > 0):
            raise PatternError(f"thickness must be positive, got {self.thickness!r}", where=where)

    @property
    def axis_length(self) -> float:
        """Length of the hinge axis in metres (the fold length for folds, W for bridges)."""
        return float(np.linalg.norm(self.line[1] - self.line[0]))

    @property
    def wl_ratio(self) -> float | None:
        """W/L of a bridge hinge (``None`` for folds)."""
        if self.kind != "bridge":
            return None
        return float(self.width / self.length)


@dataclass(frozen=True, eq=False)
class Cut:
    """A cut or slit: a polyline whose lips become free edges.

    Parameters
    ----------
    id
        Unique name.
    points
        (N, 2) polyline in metres.
    closed
        A closed cut (hole or outline of a removed piece).
    kind
        ``"cut"`` or ``"slit"`` (a zero-width cut between two lips).
    """

    id: str
    points: np.ndarray
    closed: bool = False
    kind: Literal["cut", "slit"] = "cut"

    def __post_init__(self) -> None:
        where = f"cut {self.id}"
        pts = as_points(self.points, name=where, closed_polygon=self.closed)
        object.__setattr__(self, "points", pts)
        if self.kind not in ("cut", "slit"):
            raise PatternError(f"unknown cut kind {self.kind!r}", where=where)

    @property
    def length(self) -> float:
        """Total cut length in metres (including the closing segment of a closed cut)."""
        pts = np.vstack([self.points, self.points[:1]]) if self.closed else self.points
        return float(np.linalg.norm(np.diff(pts, axis=0), axis=1).sum())


@dataclass(frozen=True, eq=False)
class Bond:
    """A region of bonding material laminated onto the sheet.

    Parameters
    ----------
    id
        Unique name.
    polygon
        (N, 2) region in metres.
    material
        Bonding material id (e.g. ``"silicone_rubber_paper"``).
    thickness
        Layer thickness in metres, or ``None`` if unknown.
    """

    id: str
    polygon: np.ndarray
    material: str | None = None
    thickness: float | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "polygon", _ccw_polygon(self.polygon, f"bond {self.id}"))


@dataclass(frozen=True, eq=False)
class Pattern:
    """A kirigami pattern: panels joined by hinges, with cuts, bonds and an outline.

    Parameters
    ----------
    panels, hinges, cuts, bonds
        The elements (ids unique within each kind; hinge panel ids must exist).
    outline
        (N, 2) sheet outline in metres, or ``None`` (the union of panels and bridges).
    units
        The length unit the pattern was drawn in ("mm", "in", ...), for display and export.
    name
        A short name.
    material, thickness
        The sheet's material id and thickness (metres), used where elements give none.
    metadata
        Free-form provenance (generator and parameters, source file, ...), JSON-serialisable.

    Examples
    --------
    >>> sq = [[0, 0], [1e-3, 0], [1e-3, 1e-3], [0, 1e-3]]
    >>> p = Pattern(panels=(Panel("A", sq),))
    >>> len(p.panels)
    1
    """

    panels: tuple[Panel, ...] = ()
    hinges: tuple[Hinge, ...] = ()
    cuts: tuple[Cut, ...] = ()
    bonds: tuple[Bond, ...] = ()
    outline: np.ndarray | None = None
    units: str = "mm"
    name: str = "pattern"
    material: str | None = None
    thickness: float | None = None
    metadata: Mapping[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        for attr in ("panels", "hinges", "cuts", "bonds"):
            object.__setattr__(self, attr, tuple(getattr(self, attr)))
        if self.outline is not None:
            object.__setattr__(self, "outline", ccw_polygon(self.outline, "outline"))
        if self.thickness is not None and not (self.thickness > 0):
            raise PatternError(f"sheet thickness must be positive, got {self.thickness!r}")
        for kind in ("panel", "hinge", "cut", "bond"):
            seen: set[str] = set()
            for item in getattr(self, kind + "s"):
                if item.id in seen:
                    msg = f"duplicate {kind} id {item.id!r}"
                    raise PatternError(msg, where=f"{kind} {item.id}")
                seen.add(item.id)
        ids = {p.id for p in self.panels}
        for h in self.hinges:
            missing = [pid for pid in h.panels if pid not in ids]
            if missing:
                msg = f"joins unknown panel(s) {', '.join(missing)}"
                raise PatternError(msg, where=f"hinge {h.id}")

    # -- lookup -------------------------------------------------------------------------------
    def panel(self, panel_id: str) -> Panel:
        """The panel named ``panel_id`` (KeyError-free: raises PatternError)."""
        return _by_id(self.panels, panel_id, "panel")

    def hinge(self, hinge_id: str) -> Hinge:
        """The hinge named ``hinge_id``."""
        return _by_id(self.hinges, hinge_id, "hinge")

    def hinges_of(self, panel_id: str) -> list[Hinge]:
        """Hinges that touch panel ``panel_id``."""
        return [h for h in self.hinges if panel_id in h.panels]

    # -- geometry -----------------------------------------------------------------------------
    def all_points(self) -> np.ndarray:
        """Every coordinate of the pattern stacked as (N, 2)."""
        parts = [p.polygon for p in self.panels] + [c.points for c in self.cuts]
        parts += [h.region for h in self.hinges if h.region is not None]
        parts += [h.line for h in self.hinges] + [b.polygon for b in self.bonds]
        if self.outline is not None:
            parts.append(self.outline)
        return np.vstack(parts) if parts else np.zeros((0, 2))

    def bounds(self) -> tuple[float, float, float, float]:
        """(xmin, ymin, xmax, ymax) in metres."""
        pts = self.all_points()
        if len(pts) == 0:
            raise PatternError("the pattern is empty")
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        return float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1])

    def transformed(self, matrix: Any = None, offset: Any = (0.0, 0.0)) -> Pattern:
        """Return a copy mapped by x -> A x + b (A a 2×2 matrix, default identity)."""
        A = np.eye(2) if matrix is None else np.asarray(matrix, dtype=float)
        b = np.asarray(offset, dtype=float)

        def f(pts: np.ndarray | None) -> np.ndarray | None:
            return None if pts is None else pts @ A.T + b

        return replace(
            self,
            panels=tuple(replace(p, polygon=f(p.polygon)) for p in self.panels),
            hinges=tuple(replace(h, line=f(h.line), region=f(h.region)) for h in self.hinges),
            cuts=tuple(replace(c, points=f(c.points)) for c in self.cuts),
            bonds=tuple(replace(bd, polygon=f(bd.polygon)) for bd in self.bonds),
            outline=f(self.outline),
        )

    def summary(self) -> dict[str, Any]:
        """Counts, size and hinge statistics as a JSON-ready dict (lengths in metres)."""
        xmin, ymin, xmax, ymax = self.bounds()
        bridges = [h for h in self.hinges if h.kind == "bridge"]
        folds = [h for h in self.hinges if h.kind == "fold"]
        out: dict[str, Any] = {
            "name": self.name,
            "units": self.units,
            "panels": len(self.panels),
            "hinges": len(self.hinges),
            "folds": len(folds),
            "bridges": len(bridges),
            "cuts": len(self.cuts),
            "bonds": len(self.bonds),
            "width_m": xmax - xmin,
            "height_m": ymax - ymin,
            "panel_area_m2": sum(p.area for p in self.panels),
            "cut_length_m": sum(c.length for c in self.cuts),
            "assignments": {a: sum(1 for h in folds if h.assignment == a) for a in ASSIGNMENTS},
            "material": self.material,
            "thickness_m": self.thickness,
        }
        if bridges:
            wl = [h.wl_ratio for h in bridges]
            out["wl_ratio_min"] = float(min(wl))
            out["wl_ratio_max"] = float(max(wl))
        return out

    # -- serialisation ------------------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        """A JSON-ready dict (the native ``.kfea.json`` format; lengths in metres)."""
        from kfea.pattern.serialize import pattern_to_dict

        return pattern_to_dict(self)

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Pattern:
        """Inverse of :meth:`to_dict`; raises :class:`PatternError` on malformed data."""
        from kfea.pattern.serialize import pattern_from_dict

        return pattern_from_dict(data)


def _by_id(items: Iterable[Any], item_id: str, kind: str) -> Any:
    for item in items:
        if item.id == item_id:
            return item
    raise PatternError(f"no {kind} named {item_id!r}")
