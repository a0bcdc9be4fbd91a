"""FOLD (https://github.com/edemaine/fold) in and out of the bar-and-hinge model.

In: a FOLD dict's faces become panels, the edges between two faces with assignment M, V, F, U
(or J) become fold hinges, ``C`` edges are cuts (both lips free), ``B`` edges the boundary;
``edges_foldAngle`` (degrees, + valley) gives target fold angles. Unknown assignments,
non-manifold edges and assignment/face mismatches raise :class:`PatternError` naming the edge.

Out: the model's triangles and bars with one frame per solution frame (``file_frames``, each
with ``vertices_coords`` in the file's unit and ``edges_foldAngle`` in degrees).
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from kfea import __version__
from kfea.errors import PatternError
from kfea.fold.model import BEND, FOLD, BarHingeModel, from_pattern
from kfea.fold.results import FoldResult
from kfea.pattern.model import Cut, Hinge, Panel, Pattern
from kfea.units import length_factor

LETTERS = ("B", "M", "V", "F", "U", "C", "J")


def _array(data: Mapping[str, Any], key: str, dtype, where: str) -> np.ndarray:
    if key not in data:
        raise PatternError(f"FOLD data needs {key!r}", where=where)
    try:
        return np.asarray(data[key], dtype=dtype)
    except (TypeError, ValueError):
        raise PatternError(f"{key} is not a regular numeric array", where=where) from None


def pattern_from_fold(
    data: Mapping[str, Any], *, unit: str | None = None, where: str = "FOLD"
) -> Pattern:
    """A :class:`Pattern` whose panels are the FOLD faces.

    Parameters
    ----------
    data
        The FOLD dict.
    unit
        Length unit of the coordinates when ``frame_unit`` is missing or ``"unit"`` (default
        metres); otherwise ``frame_unit`` is used.
    """
    if not isinstance(data, Mapping):
        raise PatternError(f"FOLD data is a JSON object, got {type(data).__name__}", where=where)
    frame_unit = data.get("frame_unit", "unit")
    unit = (unit or "m") if frame_unit in (None, "unit") else str(frame_unit)
    f = length_factor(unit)
    v = _array(data, "vertices_coords", float, where)
    if v.ndim != 2 or v.shape[1] not in (2, 3):
        raise PatternError("vertices_coords must be a list of 2-D or 3-D points", where=where)
    if v.shape[1] == 3 and np.abs(v[:, 2]).max() > 1e-9 * max(np.ptp(v[:, :2]), 1e-300):
        raise PatternError(
            "vertices_coords are not flat (z ≠ 0): give the crease pattern", where=where
        )
    xy = v[:, :2] * f
    faces = data.get("faces_vertices")
    if not isinstance(faces, list) or not faces:
        raise PatternError("FOLD data needs faces_vertices (the panels)", where=where)
    edges = _array(data, "edges_vertices", np.int64, where).reshape(-1, 2)
    letters = list(data.get("edges_assignment") or ["U"] * len(edges))
    angles = data.get("edges_foldAngle") or [None] * len(edges)
    if len(letters) != len(edges) or len(angles) != len(edges):
        raise PatternError(
            "edges_assignment / edges_foldAngle must match edges_vertices", where=where
        )
    n = len(xy)
    edge_faces: dict[tuple[int, int], list[int]] = {}
    for fi, face in enumerate(faces):
        if (
            not isinstance(face, list)
            or len(face) < 3
            or not all(isinstance(q, int) and 0 <= q < n for q in face)
        ):
            raise PatternError(
                "a face is a list of ≥ 3 vertex indices in range", where=f"{where}: face {fi}"
            )
        for a, b in zip(face, face[1:] + face[:1], strict=True):
            edge_faces.setdefault((min(a, b), max(a, b)), []).append(fi)
    panels = [Panel(f"F{fi}", xy[face]) for fi, face in enumerate(faces)]
    hinges, cuts = [], []
    for ei, ((a, b), letter) in enumerate(zip(edges.tolist(), letters, strict=True)):
        at = f"{where}: edge {ei}"
        letter = str(letter).upper()
        if letter not in LETTERS:
            raise PatternError(
                f"unknown edges_assignment {letter!r} (use {', '.join(LETTERS)})", where=at
            )
        if not (0 <= a < n and 0 <= b < n) or a == b:
            raise PatternError("edge vertices out of range or repeated", where=at)
        fs = edge_faces.get((min(a, b), max(a, b)), [])
        if len(fs) > 2:
            raise PatternError(f"non-manifold edge: in {len(fs)} faces {fs}", where=at)
        if letter == "C":
            cuts.append(Cut(f"C{ei}", xy[[a, b]], kind="slit"))
        elif letter in ("M", "V", "F", "U", "J"):
            if len(fs) != 2:
                raise PatternError(
                    f"assigned {letter} but borders {len(fs)} face(s), not 2", where=at
                )
            angle = angles[ei]
            hinges.append(
                Hinge(
                    f"E{ei}",
                    (f"F{fs[0]}", f"F{fs[1]}"),
                    "fold",
                    xy[[a, b]],
                    "F" if letter == "J" else letter,
                    fold_angle=None if angle is None else float(np.radians(float(angle))),
                )
            )
    return Pattern(
        panels=tuple(panels), hinges=tuple(hinges), cuts=tuple(cuts), units=unit, name=where
    )


def from_fold(
    data: Mapping[str, Any] | str | os.PathLike,
    *,
    unit: str | None = None,
    triangulation: str = "N4B5",
) -> BarHingeModel:
    """The bar-and-hinge model of a FOLD dict (:func:`pattern_from_fold`) or a FOLD file.

    A file is read by kfea's FOLD reader (:func:`kfea.io.read_pattern`, as ``kfea fold`` reads
    it; ``unit`` is its ``units=`` for files whose ``frame_unit`` is missing or ``"unit"``), and
    its errors name the file.
    """
    if isinstance(data, (str, os.PathLike)):
        from kfea.io import read_pattern

        pattern = read_pattern(Path(data), units=unit, format="fold")
        try:
            return from_pattern(pattern, triangulation=triangulation)
        except PatternError as exc:
            where = f"{data}: {exc.where}" if exc.where else str(data)
            raise PatternError(exc.message, where=where) from None
    return from_pattern(pattern_from_fold(data, unit=unit), triangulation=triangulation)


def fold_frames(result: FoldResult, *, unit: str = "m", every: int = 1) -> dict[str, Any]:
    """A FOLD dict of the motion: the flat model plus one ``file_frames`` entry per frame."""
    m = result.model
    s = 1.0 / length_factor(unit)
    tri_edges = np.sort(m.triangles[:, [[0, 1], [1, 2], [2, 0]]].reshape(-1, 2), axis=1)
    _, count = np.unique(tri_edges, axis=0, return_counts=True)
    key = {tuple(b): i for i, b in enumerate(m.bars.tolist())}
    hinge_bar = np.array(
        [key[(min(j, k), max(j, k))] for j, k in m.hinges[:, :2].tolist()], dtype=np.int64
    )
    letters = np.where(count == 1, "B", "U").astype(object)
    sign = m.fold_sign
    fold = m.hinge_kind == FOLD
    letters[hinge_bar[fold]] = np.where(sign[fold] > 0, "V", np.where(sign[fold] < 0, "M", "F"))
    letters[hinge_bar[m.hinge_kind == BEND]] = "F"

    def angles(frame) -> list[float]:
        out = np.zeros(len(m.bars))
        out[hinge_bar] = np.degrees(frame.fold_angle)
        return out.tolist()

    frames = result.frames[::every]
    return {
        "file_spec": 1.1,
        "file_creator": f"kfea {__version__} (fold)",
        "file_classes": ["animation"],
        "frame_classes": ["creasePattern"],
        "frame_unit": unit,
        "vertices_coords": (m.nodes * s).tolist(),
        "edges_vertices": m.bars.tolist(),
        "edges_assignment": letters.tolist(),
        "edges_foldAngle": angles(result.frames[0]),
        "faces_vertices": m.triangles.tolist(),
        "file_frames": [
            {
                "frame_classes": ["foldedForm"],
                "frame_inherit": True,
                "frame_parent": 0,
                "vertices_coords": (fr.x * s).tolist(),
                "edges_foldAngle": angles(fr),
            }
            for fr in frames
        ],
    }
