"""The self-intersection check along a path (kfea.fold.intersect.IntersectionCheck): its kept
candidate list (a Verlet list, kept while the nodes drift little from an affine motion of the
whole sheet) must find exactly the crossings that testing every non-adjacent pair finds."""

import math

import numpy as np

from kfea.fold import from_pattern
from kfea.fold.intersect import AffineDrift, Corners, IntersectionCheck, intersecting_pairs
from kfea.pattern.generators.miura import miura_ori


def _sheet():
    model = from_pattern(miura_ori(5, 4, a=1.0, b=1.0, gamma=math.radians(60)))
    return model.nodes.copy(), model.triangles


def every_crossing(x, triangles):
    """The exact test on all non-adjacent pairs (no broad phase)."""
    i, j = np.triu_indices(len(triangles), 1)
    shares = (triangles[i][:, :, None] == triangles[j][:, None, :]).any(axis=(1, 2))
    return Corners(x, triangles).crossing(np.column_stack([i, j])[~shares], 1e-9)


def _random_affine(rng, scale):
    q, _ = np.linalg.qr(rng.standard_normal((3, 3)))
    stretch = np.diag(np.exp(scale * rng.standard_normal(3)))
    return q @ stretch


def _turn(angle):
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def test_a_list_built_long_ago_catches_a_crossing_made_by_one_large_move():
    """20 steps of rigid motion keep the list; then the sheet's right half is folded over onto
    the left half, tilted so that it pierces it (pairs far out of the list's reach when it was
    built): the list is rebuilt and the crossings found, as with every pair tested."""
    x0, tri = _sheet()
    check = IntersectionCheck(tri)
    assert len(check(x0)) == 0 and check.rebuilds == 1
    for k in range(1, 21):
        assert len(check(x0 @ _turn(0.05 * k).T + [0.3 * k, -0.1 * k, 0.02 * k])) == 0
    assert check.rebuilds == 1  # rigid motion: the list is kept
    mid = np.median(x0[:, 0])
    folded = x0.copy()
    right = x0[:, 0] > mid
    folded[right, 0] = 2 * mid - x0[right, 0]
    folded[right, 2] = 0.5 * (folded[right, 0] - 0.55 * mid)  # crosses z = 0 amid the left half
    hits = check(folded)
    assert check.rebuilds == 2
    assert len(hits) > 5 and hits.tolist() == every_crossing(folded, tri).tolist()
    assert hits.tolist() == intersecting_pairs(folded, tri).tolist()


def _fins(n, spacing=2.0):
    """``n`` separate unit triangles standing in the planes ``x = k · spacing`` (R = 2/3), every
    other one 0.2 higher in y, so that two pushed together cross properly."""
    base = np.array([[0.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.5, 1.0]])
    x = np.vstack([base + np.array([k * spacing, 0.2 * (k % 2), 0.0]) for k in range(n)])
    return x, np.arange(3 * n).reshape(n, 3)


def test_a_large_move_of_one_part_rebuilds_the_list():
    """The sheet as a whole stays put (the affine fit: σ ≈ 1) but one fin jumps 2 units onto
    its neighbour and pierces it: the residual ρ forces the rebuild that finds the crossing."""
    x0, tri = _fins(20)
    check = IntersectionCheck(tri)
    assert len(check(x0)) == 0
    x = x0.copy()
    x[15:18, 0] = x0[18, 0] - 0.05  # fin 5 next to fin 6 ...
    x[17, 0] = x0[18, 0] + 0.15  # ... with its tip through it
    sigma, rho = check.drift(x)
    assert sigma > 0.9 and rho > 0.5
    hits = check(x)
    assert check.rebuilds == 2 and hits.tolist() == every_crossing(x, tri).tolist() == [[5, 6]]


def test_a_sheet_squashed_as_a_whole_rebuilds_the_list():
    """The fins squashed together 40-fold (an affine map, σ = 0.025) and one tip nudged by
    less than R/4 through its neighbour: the small ρ alone would keep the list; σ rebuilds
    it and the crossing is found."""
    x0, tri = _fins(10)
    check = IntersectionCheck(tri)
    assert len(check(x0)) == 0
    x = x0 * [0.025, 1.0, 1.0]  # spacing 0.05
    x[17, 0] += 0.15  # the tip of fin 5 through fin 6
    sigma, rho = check.drift(x)
    assert sigma < 0.05 and rho < 0.25 * 2 / 3
    hits = check(x)
    assert check.rebuilds == 2 and hits.tolist() == every_crossing(x, tri).tolist() == [[5, 6]]


def test_random_paths_find_every_crossing():
    """Random affine motions (turning, stretching, shrinking) plus random node moves of up to
    a panel size: after every step the kept list finds what testing every pair finds."""
    rng = np.random.default_rng(11)
    x0, tri = _sheet()
    found = rebuilds = 0
    for _ in range(6):
        check = IntersectionCheck(tri)
        x = x0.copy()
        for _ in range(12):
            x = x @ _random_affine(rng, 0.15).T
            x += rng.standard_normal(x.shape) * rng.choice(
                [0.0, 0.02, 0.2, 1.0], p=[0.3, 0.4, 0.2, 0.1]
            )
            hits = check(x)
            assert hits.tolist() == every_crossing(x, tri).tolist()
            found += len(hits) > 0
        rebuilds += check.rebuilds
    assert found > 10 and rebuilds < 6 * 12  # crossings were there, and lists were kept


def test_affine_drift_bounds_the_centroid_distances():
    """σ d₀ − 2ρ is a lower bound of every centroid distance after the move."""
    rng = np.random.default_rng(3)
    x0, tri = _sheet()
    drift = AffineDrift(x0)
    assert np.allclose(drift(x0), (1.0, 0.0), atol=1e-6)  # flat x0: the fit is well posed
    c0 = x0[tri].mean(axis=1)
    i, j = np.triu_indices(len(tri), 1)
    d0 = np.linalg.norm(c0[i] - c0[j], axis=1)
    for _ in range(20):
        x = x0 @ _random_affine(rng, 0.3).T + rng.standard_normal(x0.shape) * 0.05
        sigma, rho = drift(x)
        c = x[tri].mean(axis=1)
        d = np.linalg.norm(c[i] - c[j], axis=1)
        assert np.all(d >= sigma * d0 - 2 * rho - 1e-12)
        assert 0 < sigma and 0 <= rho < 0.5  # rho: the random moves, not the affine part
