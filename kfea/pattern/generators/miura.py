"""The flat Miura-ori sheet: parallelogram panels, all fold hinges, with M/V assignment."""

from __future__ import annotations

import math

import numpy as np

from kfea.errors import PatternError
from kfea.pattern.generators._common import counts, generated_pattern, positive
from kfea.pattern.model import Hinge, Panel, Pattern

_FLIP = {"M": "V", "V": "M"}


def miura_vertices(n: int, m: int, a: float, b: float, gamma: float) -> np.ndarray:
    """Vertex ``(i, j)`` of the flat Miura sheet at index ``[i, j]``, shape (n+1, m+1, 2)."""
    i, j = np.meshgrid(np.arange(n + 1), np.arange(m + 1), indexing="ij")
    x = i * b * math.sin(gamma)
    y = j * a + (i % 2) * b * math.cos(gamma)
    return np.stack([x, y], axis=-1).astype(float)


def miura_ori(
    n: int = 4,
    m: int = 4,
    *,
    a: float = 10e-3,
    b: float = 10e-3,
    gamma: float = math.radians(60.0),
    thickness: float | None = None,
    material: str | None = None,
) -> Pattern:
    """A flat ``n × m`` Miura-ori sheet.

    Geometry (metres), in the convention of Schenk & Guest (2013) used by
    :mod:`kfea.fold.kinematics`: vertex ``(i, j)`` is at ``(i·b·sin γ, j·a + (i mod 2)·b·cos γ)``;
    panel ``P{i}_{j}`` is the parallelogram on vertices ``(i,j), (i+1,j), (i+1,j+1), (i,j+1)``
    with sides ``a`` (vertical, along the straight creases) and ``b`` (a zig-zag segment) and
    corner angles ``γ`` and ``π − γ``.

    Creases: the *zig-zag* lines run along x (fold ``Z{i}_{j}`` from vertex ``(i,j)`` to
    ``(i+1,j)``, ``1 ≤ j < m``) and each has one assignment, alternating between lines: ``V`` for
    even ``j``, ``M`` for odd ``j``. The *straight* lines are vertical (fold ``S{i}_{j}`` from
    ``(i,j)`` to ``(i,j+1)``, ``1 ≤ i < n``); their segments alternate along each line and
    between lines: ``S{i}_{j}`` is the opposite of zig-zag line ``j`` for even ``i`` and equal to
    it for odd ``i``. At every interior vertex the odd crease (Maekawa ``|M − V| = 2``) is the
    straight crease between the two acute sectors ``γ``; this is the rigid-folding branch of the
    Miura vertex (checked against the loop-closure condition in the tests).

    Parameters
    ----------
    n, m
        Panels along x and y.
    a, b
        Straight (vertical) and zig-zag side lengths of the parallelograms (m).
    gamma
        Acute sector angle ``γ`` of the parallelograms (radians), ``0 < γ < π/2``.
    thickness, material
        Sheet thickness (m) and material id.

    Examples
    --------
    >>> p = miura_ori(2, 2)
    >>> sorted(h.id + h.assignment for h in p.hinges)
    ['S1_0V', 'S1_1M', 'Z0_1M', 'Z1_1M']
    """
    name = "miura_ori"
    counts(name, n=n, m=m)
    positive(name, a=a, b=b, gamma=gamma)
    if not gamma < math.pi / 2:
        raise PatternError(
            f"gamma must be an acute angle (< 90 deg), got {gamma!r} rad", where=name
        )
    v = miura_vertices(n, m, a, b, gamma)
    # corners and crease ends as array rows (copied faster than lists of vertices)
    corners = np.stack([v[:-1, :-1], v[1:, :-1], v[1:, 1:], v[:-1, 1:]], axis=2)
    zig = np.stack([v[:-1], v[1:]], axis=2)  # [i, j]: vertices (i, j), (i + 1, j)
    straight = np.stack([v[:, :-1], v[:, 1:]], axis=2)  # [i, j]: vertices (i, j), (i, j + 1)
    panels = [Panel(f"P{i}_{j}", corners[i, j]) for j in range(m) for i in range(n)]

    def zigzag(j: int) -> str:
        return "V" if j % 2 == 0 else "M"

    hinges = [
        Hinge(f"Z{i}_{j}", (f"P{i}_{j - 1}", f"P{i}_{j}"), "fold", zig[i, j], zigzag(j))
        for j in range(1, m)
        for i in range(n)
    ]
    hinges += [
        Hinge(
            f"S{i}_{j}",
            (f"P{i - 1}_{j}", f"P{i}_{j}"),
            "fold",
            straight[i, j],
            _FLIP[zigzag(j)] if i % 2 == 0 else zigzag(j),
        )
        for i in range(1, n)
        for j in range(m)
    ]
    return generated_pattern(
        name,
        f"miura_ori_{n}x{m}",
        panels,
        hinges,
        dict(n=n, m=m, a=a, b=b, gamma=gamma, thickness=thickness, material=material),
    )
