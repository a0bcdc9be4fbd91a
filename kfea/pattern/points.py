"""Coordinate helpers of the pattern model: checked (N, 2) arrays, signed area, orientation."""

from __future__ import annotations

from typing import Any

import numpy as np

from kfea.errors import PatternError


def as_points(value: Any, *, name: str, closed_polygon: bool = False) -> np.ndarray:
    """Return ``value`` as a read-only float (N, 2) array, checking shape and finiteness.

    For ``closed_polygon`` a repeated closing point is dropped and at least 3 points are needed.
    """
    try:
        arr = np.array(value, dtype=float)
    except (TypeError, ValueError, OverflowError) as exc:
        raise PatternError(f"coordinates are not numbers ({exc})", where=name) from None
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise PatternError(f"expected (N, 2) coordinates, got shape {arr.shape}", where=name)
    if not np.all(np.isfinite(arr)):
        raise PatternError("coordinates contain NaN or infinity", where=name)
    if closed_polygon:
        if len(arr) >= 2 and np.allclose(arr[0], arr[-1]):
            arr = arr[:-1]
        if len(arr) < 3:
            raise PatternError(f"a polygon needs at least 3 corners, got {len(arr)}", where=name)
    elif len(arr) < 2:
        raise PatternError("a polyline needs at least 2 points", where=name)
    arr.setflags(write=False)
    return arr


def signed_area(polygon: np.ndarray) -> float:
    """Signed area of a polygon given as (N, 2) corners (positive when counter-clockwise)."""
    x, y = polygon[:, 0], polygon[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def counter_clockwise(polygon: np.ndarray) -> np.ndarray:
    """``polygon`` with its corners in counter-clockwise order (a read-only copy if reversed)."""
    if signed_area(polygon) < 0:
        polygon = polygon[::-1].copy()
        polygon.setflags(write=False)
    return polygon


def ccw_polygon(value: Any, name: str) -> np.ndarray:
    """``value`` checked as a closed polygon (see :func:`as_points`), counter-clockwise."""
    return counter_clockwise(as_points(value, name=name, closed_polygon=True))
