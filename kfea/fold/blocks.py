"""Element tangents of the bar-and-hinge model as 3 × 3 node-pair blocks, element axis last.

A hinge's 12 × 12 matrix (node order ``j, k, i, l``) is symmetric, so its 10 blocks of the node
pairs :data:`PAIRS` hold it; a bar's 6 × 6 tangent ``[[D, −D], [−D, D]]`` is one block ``D``.
The blocks are stored ``(pair, 3, 3, element)``: every arithmetic operation then runs over one
long contiguous element axis instead of numpy's slow inner loops over axes of length 3 (the
Hessian of 29,800 hinges: 0.10 s in (H, 3, 3) layout, 0.02 s in this one).
:class:`~kfea.fold.sparsity.BlockScatter` assembles them.

The blocks ``K_ii, K_ll, K_ki, K_kl, K_jk`` of a hinge tangent are short sums of outer
products ``u ⊗ v`` of (3, H) vectors, each formed in one ``einsum`` over the sum
(:func:`outer_sum`), with the moment and the tangent ``k_t`` folded into the vectors' (H,)
coefficients rather than multiplied into the (10, 3, 3, H) blocks; ``K_il`` is one outer
product and the other four follow from the zero block-row sums. The hinges go
:data:`CHUNK` at a time.
"""

from __future__ import annotations

import numpy as np

from kfea.fold.geometry import Dihedral, cross_t

#: node pairs ``(a, b)``, ``a ≤ b``, of the blocks of a hinge's symmetric 12 × 12 matrix in the
#: node order ``j, k, i, l`` (0–3): the 4 diagonal blocks, then the 6 off-diagonal ones
PAIRS = ((0, 0), (1, 1), (2, 2), (3, 3), (0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3))
#: the blocks ``pp, qq, pq`` of a bar ``(p, q)``
BAR_PAIRS = ((0, 0), (1, 1), (0, 1))
#: hinges per pass of :func:`hinge_tangent_blocks`: its (3, chunk) temporaries stay in cache
#: and come from the allocator's free lists (29,800 hinges: 15.5 ms in one pass with 1,900
#: fresh pages, 8.0 ms in passes of 8,192 with none; 2,048: 12.7 ms)
CHUNK = 8192


def outer_sum(us, vs, out: np.ndarray | None = None) -> np.ndarray:
    """``Σ_t u_t ⊗ v_t`` (3, 3, H) of (3, H) vectors ``u_t, v_t``."""
    return np.einsum("tah,tbh->abh", np.stack(us), np.stack(vs), out=out, optimize=False)


def _mirror_upper(block: np.ndarray) -> None:
    """Copy the upper triangle of a (3, 3, H) block onto its lower one (exact symmetry)."""
    for a, b in ((0, 1), (0, 2), (1, 2)):
        block[b, a] = block[a, b]


#: the blocks that :func:`hinge_tangent_blocks` leaves negated when ``negated=True``:
#: ``K_jj, K_kk, K_ji, K_jl`` (each a negated sum of others: the sums then skip a pass)
NEGATED = (0, 1, 5, 6)


def hinge_tangent_blocks(
    d: Dihedral,
    moment: np.ndarray,
    kt: np.ndarray,
    out: np.ndarray | None = None,
    *,
    negated: bool = False,
) -> np.ndarray:
    """Blocks (10, 3, 3, H) of the hinge tangents ``K = M ∇²θ + k_t ∇θ ∇θᵀ`` for :data:`PAIRS`.

    ``∇²θ``'s blocks ``H_ii, H_ik, H_ll, H_lk`` and ``H_jk`` follow the reference sheet §4
    (Liu & Paulino 2017); with ``g_i = (ℓ/m²) m``, ``g_l = −(ℓ/n²) n`` (``ℓ = |r_kj|``)
    each block of ``K`` is a sum of outer products with ``m`` or ``n``:
    ``K_ii = m ⊗ u + u ⊗ m``, ``u = −M ℓ/m⁴ (r_kj × m) + ½ k_t ℓ²/m⁴ m``;
    ``K_ik = m ⊗ a_ik + Q ⊗ m``, ``Q = M ℓ/m⁴ (r_ij × m)``,
    ``a_ik = M/(m² ℓ) r_kj + Q + k_t (ℓ/m²) g_k``; likewise ``K_ll``, ``K_lk`` with ``n``;
    ``K_il = k_t g_i ⊗ g_l``; ``K_jk = (A − 1) K_ik − B K_lk + M (g_i ⊗ T₁ − g_l ⊗ T₂)``.
    The rest follow from translation invariance (every block row sums to zero,
    ``Σ_b K_ab = 0``, as ``Σ_b g_b = 0``); the diagonal blocks ``K_jj``, ``K_kk`` so found are
    made exactly symmetric.

    Parameters
    ----------
    d
        The hinges' angle, gradient and vectors (:func:`kfea.fold.geometry.dihedral_frame`).
    moment, kt
        (H,) moments ``M = dΨ/dθ`` and tangents ``k_t = dM/dθ``; ``M = 1, k_t = 0`` give the
        blocks of ``∇²θ``.
    out
        Optional (10, 3, 3, H) array to write into.
    negated
        Leave the blocks :data:`NEGATED` with the opposite sign (for a scatter that negates
        them).

    The hinges are taken :data:`CHUNK` at a time.
    """
    h = len(d.lkj)
    if out is None:
        out = np.empty((10, 3, 3, h))
    for start in range(0, h, CHUNK):
        part = slice(start, start + CHUNK)
        chunk = Dihedral(*(v[..., part] for v in d))
        _tangent_blocks(chunk, moment[part], kt[part], out[..., part])
    if not negated:
        for p in NEGATED:
            np.negative(out[p], out=out[p])
    return out


def _tangent_blocks(d: Dihedral, moment: np.ndarray, kt: np.ndarray, out: np.ndarray) -> None:
    """:func:`hinge_tangent_blocks` of one chunk of hinges."""
    M = moment
    lkj, lkj2, m2, n2, A, B = d.lkj, d.lkj2, d.m2, d.n2, d.A, d.B
    r_kj, r_ij, r_kl, m, n = d.r_kj, d.r_ij, d.r_kl, d.m, d.n
    g_k = d.grad[1]
    gi = lkj / m2
    gl = -lkj / n2
    cm = M * gi / m2
    cn = -M * gl / n2
    u_ii = (0.5 * kt * gi * gi) * m - cm * cross_t(r_kj, m)
    u_ll = (0.5 * kt * gl * gl) * n + cn * cross_t(r_kj, n)
    Q = cm * cross_t(r_ij, m)
    W = cn * cross_t(r_kl - r_kj, n)
    a_ik = (M / (m2 * lkj)) * r_kj + Q + (kt * gi) * g_k
    a_lk = W - (M / (n2 * lkj)) * r_kj + (kt * gl) * g_k
    T1 = (r_ij - (2 * A) * r_kj) * ((M * gi) / lkj2)  # M g_i ⊗ T₁ = m ⊗ this
    T2 = ((1 - 2 * B) * r_kj + r_kl) * ((M * gl) / lkj2)  # −M g_l ⊗ T₂ = n ⊗ (−this)
    outer_sum((m, u_ii), (u_ii, m), out=out[2])  # K_ii
    outer_sum((n, u_ll), (u_ll, n), out=out[3])  # K_ll
    outer_sum((a_ik, m), (m, Q), out=out[7])  # K_ki = K_ikᵀ
    outer_sum((a_lk, n), (n, W), out=out[8])  # K_kl = K_lkᵀ
    np.multiply(m[:, None], ((kt * gi * gl) * n)[None], out=out[9])  # K_il = k_t g_i ⊗ g_l
    outer_sum(  # K_jk
        (m, (A - 1) * Q, n, -B * W),
        (T1 + (A - 1) * a_ik, m, -(T2 + B * a_lk), n),
        out=out[4],
    )
    # the rest, negated (NEGATED), from the zero block-row sums
    K_ii, K_ll, K_jk, K_ki, K_kl, K_il = (out[p] for p in (2, 3, 4, 7, 8, 9))
    mK_jj, mK_kk, mK_ji, mK_jl = (out[p] for p in NEGATED)
    np.add(K_ii, K_ki, out=mK_ji)  # K_ji = K_ijᵀ, K_ij = −(K_ii + K_ik + K_il)
    mK_ji += K_il.transpose(1, 0, 2)
    np.add(K_ll, K_kl, out=mK_jl)  # K_jl = K_ljᵀ, K_lj = −(K_ll + K_lk + K_li)
    mK_jl += K_il
    np.subtract(K_jk, mK_ji, out=mK_jj)  # row j: K_jj = −(K_jk + K_ji + K_jl)
    mK_jj -= mK_jl
    np.add(K_jk.transpose(1, 0, 2), K_ki, out=mK_kk)  # row k: K_kk = −(K_kj + K_ki + K_kl)
    mK_kk += K_kl
    _mirror_upper(mK_jj)
    _mirror_upper(mK_kk)


def dihedral_hessian_blocks(d: Dihedral) -> np.ndarray:
    """Blocks (10, 3, 3, H) of the dihedral angle's Hessian ``∇²θ`` for :data:`PAIRS`
    (:func:`hinge_tangent_blocks` with ``M = 1``, ``k_t = 0``)."""
    h = len(d.lkj)
    return hinge_tangent_blocks(d, np.ones(h), np.zeros(h))


def bar_tangent_blocks(d: np.ndarray) -> np.ndarray:
    """Blocks (3, 3, 3, B) ``pp, qq, pq`` of the bar tangents from their (3, 3, B) blocks ``D``."""
    return np.stack([d, d, -d])


def expand_blocks(blocks: np.ndarray) -> np.ndarray:
    """(10, 3, 3, E) blocks of :data:`PAIRS` → the symmetric (E, 12, 12) matrices."""
    full = np.empty((blocks.shape[-1], 4, 3, 4, 3))
    for p, (a, b) in enumerate(PAIRS):
        full[:, a, :, b] = blocks[p].transpose(2, 0, 1)
        if a != b:
            full[:, b, :, a] = blocks[p].transpose(2, 1, 0)
    return full.reshape(-1, 12, 12)
