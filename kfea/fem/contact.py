r"""Frictionless penalty contact of points against straight segments in the plane (2-D models).

**Kinematics.** Slave points and the vertices of a master polyline are
:class:`~kfea.fem.contact_points.LinearPoints`: their current positions are affine in the global
displacement, ``x = X + S u`` (mesh nodes, fixed points, points rigidly attached to a rigid end).

**Gap.** For a master segment ``x₁ → x₂`` (``d = x₂ − x₁``, ``l = |d|``) and a slave ``x_s`` the
signed normal gap is ``g = (d × (x_s − x₁)) / l`` (2-D cross product): positive on the left of
the segment's direction, which is therefore the outside of the master body. A pair is active
when the distance along the segment ``τ = d·(x_s − x₁)/l`` lies in ``[0, l]`` (widened by the
blend length at the polyline's ends) and ``−depth < g < 0``; each slave takes its active pair
of largest ``g``. ``g`` and ``τ`` are rational functions of ``y = (x_s, x₁, x₂)`` (``τ`` the same
with ``c`` replaced by ``d·v``):
with ``c = d × v`` (``v = x_s − x₁``, bilinear, constant Hessian ``H_c``) and ``l``
(``∇l = ∂d/∂yᵀ d/l``, ``H_l = ∂d/∂yᵀ (I − d dᵀ/l²)/l ∂d/∂y``),

    ∇g = ∇c/l − c ∇l/l²,
    H_g = H_c/l − (∇c ∇lᵀ + ∇l ∇cᵀ)/l² − c H_l/l² + 2 c ∇l ∇lᵀ/l³.

**Penalty.** ``Φ = ½ k Σ w g²`` over the active pairs (``k`` force per unit penetration, per
slave; ``w`` = 1 except within ``blend`` of the polyline's two ends, where it ramps smoothly,
see :class:`PenaltyContact`): the load on the body ``f = −∂Φ/∂u`` and its stiffness
``∂f/∂u = −∂²Φ/∂u²`` (symmetric), with ``∂Φ/∂y = k (w g ∇g + ½ g² ∇w)`` and
``∂²Φ/∂y² = k [w (∇g ∇gᵀ + g H_g) + g (∇g ∇wᵀ + ∇w ∇gᵀ) + ½ g² H_w]``, chained through
``S``. The penetration at a contact force ``F`` is ``F/k``: the penalty tolerance.

**Rounded corners.** At an interior convex vertex (a board's corner between its inner and end
faces) the normal of the nearest face jumps by the corner angle φ, and a slave pressed into the
corner switched between the two faces from one Newton iterate to the next (measured: 18 active
sets in one failed increment). A corner listed in ``corners`` is rounded with radius ρ: its
faces end at the tangent points, ``d = ρ / tan(φ/2)`` from the vertex, and a slave between the
normals there meets the circle of centre ``c = v + ρ/sin φ · (ê_A + ê_B)`` (``ê`` the unit
directions from the vertex along its faces; an affine combination of the vertex and its two
neighbours, so exact under their rigid motions): ``g = |x_s − c| − ρ``, ``∇g = (n, −n)``,
``H_g = (I − n nᵀ)/r ⊗ [[1, −1], [−1, 1]]`` (``n = (x_s − c)/r``). The gap is then C¹ round
the corner.

**Problem hook.** :class:`kfea.fem.problem.Problem` scales its ``loads`` by the load factor λ; a
contact force must not be scaled. :class:`ContactProblem` adds contacts unscaled (force, load
stiffness, potential) without changing ``problem.py``: its load stiffness carries
``K_c / λ`` so that the ``λ ∂f/∂u`` the problem forms is ``K_c``, and the linearised predictor
pushes only the scaled loads (contact enters through the last residual and tangent).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from scipy import sparse

from kfea.errors import ConvergenceError, InputError
from kfea.fem.assembly import InvertedElementsError
from kfea.fem.contact_points import LinearPoints, PenaltyAssembly, clearance_and_pairs
from kfea.fem.problem import Problem

__all__ = ["ContactProblem", "DeepPenetrationError", "LinearPoints", "PenaltyContact"]

_M = np.array([[0.0, 1.0], [-1.0, 0.0]])  # c = dᵀ M v
_AD = np.hstack([np.zeros((2, 2)), -np.eye(2), np.eye(2)])  # d = x2 − x1 from y = (xs, x1, x2)
_AV = np.hstack([np.eye(2), -np.eye(2), np.zeros((2, 2))])  # v = xs − x1
_HC = _AD.T @ _M @ _AV + _AV.T @ _M.T @ _AD


def _quotient(num: float, grad_num, H_num, length: float, grad_l, H_l):
    """Value, gradient and Hessian of ``num / l``."""
    l2 = length * length
    grad = grad_num / length - num * grad_l / l2
    H = (
        H_num / length
        - (np.outer(grad_num, grad_l) + np.outer(grad_l, grad_num)) / l2
        - num * H_l / l2
        + 2.0 * num * np.outer(grad_l, grad_l) / (l2 * length)
    )
    return num / length, grad, H


def _pair_terms(y: np.ndarray):
    """Gap ``g`` and tangential coordinate ``τ = d·v/l`` of one pair ``y = (x_s, x₁, x₂)``,
    with gradients and Hessians, and the segment length ``l`` with its own."""
    d, v = _AD @ y, _AV @ y
    length = float(np.sqrt(d @ d))
    grad_l = _AD.T @ d / length
    H_l = _AD.T @ (np.eye(2) - np.outer(d, d) / (length * length)) @ _AD / length
    gap = _quotient(float(d @ _M @ v), _HC @ y, _HC, length, grad_l, H_l)
    H_n = _AD.T @ _AV + _AV.T @ _AD
    along = _quotient(float(d @ v), H_n @ y, H_n, length, grad_l, H_l)
    return gap, along, (length, grad_l, H_l)


def _smoothstep(s: float) -> tuple[float, float, float]:
    """``6s⁵ − 15s⁴ + 10s³`` on [0, 1] (C², 0 below, 1 above) and its first two derivatives."""
    if s <= 0.0:
        return 0.0, 0.0, 0.0
    if s >= 1.0:
        return 1.0, 0.0, 0.0
    return (
        s**3 * (10 - 15 * s + 6 * s * s),
        30 * s * s * (1 - s) ** 2,
        60 * s * (1 - s) * (1 - 2 * s),
    )


def _ramp(coordinate, blend: float):
    """Weight fading in over ``coordinate ∈ [−b, b]`` (value, gradient, Hessian in y)."""
    value, grad, H = coordinate
    w, w1, w2 = _smoothstep((value + blend) / (2 * blend))
    w1, w2 = w1 / (2 * blend), w2 / (4 * blend * blend)
    return w, w1 * grad, w2 * np.outer(grad, grad) + w1 * H


class PenaltyContact(PenaltyAssembly):
    """Penalty contact of ``slaves`` against the master polyline ``master`` (module docstring).

    Parameters
    ----------
    slaves, master
        :class:`LinearPoints`; the master's vertices in order, its outside on the left.
    penalty
        ``k``, force per unit penetration per slave (N/m; a 2-D model's forces include its
        ``scale``).
    depth
        Largest penetration still taken as contact (a slave further behind the face is on the
        far side of the master body, e.g. the panel thickness): one value, or one per segment
        (an end face of a board is as deep as the board is long, its inner face deeper).
    blend
        Length ``b`` over which the penalty fades in at the polyline's two ends (default
        ``depth/4``): the weight is a C² ramp of the distance along the face from ``−b`` to
        ``b`` about each end, a rounded corner. Without it a slave sliding round a face's end
        while below its plane switched a full penalty force on and off and Newton chattered.
    ends
        Which ends (start, end) are free corners and get the ramp; an end where the face runs
        on into the body's surface (a panel face at its hinge root) must not: the surface
        beyond it would be taken for a slave behind a rounded corner.
    corners, radius
        Interior convex vertices of the master to round, and the radius ρ (default ``blend``;
        at most 0.45 of the shorter adjacent face, module docstring).
    """

    def __init__(
        self,
        slaves: LinearPoints,
        master: LinearPoints,
        penalty: float,
        depth: float | np.ndarray,
        blend: float | None = None,
        ends: tuple[bool, bool] = (True, True),
        corners: tuple[int, ...] = (),
        radius: float | None = None,
    ) -> None:
        if master.X.shape[0] < 2:
            raise InputError("a contact master needs at least two vertices")
        depth = np.broadcast_to(np.asarray(depth, dtype=float), master.X.shape[0] - 1)
        blend = float(depth.min()) / 4 if blend is None else blend
        if not (penalty > 0 and depth.min() > 0 and blend > 0):
            raise InputError(
                f"contact needs penalty, depth and blend > 0, got {penalty}, {depth}, {blend}"
            )
        self.slaves, self.master = slaves, master
        self.penalty, self.blend = float(penalty), float(blend)
        self.depth = np.append(depth, [depth.max()] * len(corners))  # per segment, corner
        self.ends = (bool(ends[0]), bool(ends[1]))
        self.ndofs = slaves.S.shape[1]
        self._round(tuple(int(k) for k in corners), radius)

    def _round(self, corners: tuple[int, ...], radius: float | None) -> None:
        """Centres, radii and tangent distances of the rounded corners (module docstring)."""
        X, n = self.master.X, self.master.X.shape[0]
        self.corners = corners
        self.trim = np.zeros((n - 1, 2))  # face length cut at (start, end) of each segment
        weights, self.radii = np.zeros((len(corners), n)), np.zeros(len(corners))
        for j, k in enumerate(corners):
            if not 0 < k < n - 1:
                raise InputError(f"corner {k} is not an interior vertex of the master")
            ea, eb = X[k - 1] - X[k], X[k + 1] - X[k]
            la, lb = np.linalg.norm(ea), np.linalg.norm(eb)
            cos = float(ea @ eb) / (la * lb)
            phi = float(np.arccos(np.clip(cos, -1.0, 1.0)))
            if (ea[0] * eb[1] - ea[1] * eb[0]) < 0 or not 1e-3 < phi < np.pi - 1e-3:
                raise InputError(f"master vertex {k} is not a convex corner (angle {phi:.3g})")
            rho = self.blend if radius is None else float(radius)
            rho = min(rho, 0.45 * min(la, lb) * np.tan(phi / 2))  # tangent points on the faces
            d = rho / np.tan(phi / 2)
            self.trim[k - 1, 1], self.trim[k, 0] = d, d
            weights[j, [k - 1, k, k + 1]] = [
                rho / (np.sin(phi) * la),
                0.0,
                rho / (np.sin(phi) * lb),
            ]
            weights[j, k] = 1.0 - weights[j].sum()
            self.radii[j] = rho
        self.centres = self.master.combination(weights)

    def _pairs(self, u: np.ndarray):
        """Per slave: signed clearance (normal gap where it projects on the face within
        ``depth`` or carries force in an end blend, else the distance to the nearest vertex),
        and the active pairs ``(slave, segment)``."""
        xs, xm = self.slaves.positions(u), self.master.positions(u)
        self._centre_now = self.centres.positions(u)
        x1, x2 = xm[:-1], xm[1:]
        d = x2 - x1  # (nseg, 2)
        length = np.sqrt(np.einsum("ij,ij->i", d, d))
        v = xs[:, None, :] - x1[None]  # (ns, nseg, 2)
        tau = np.einsum("sij,ij->si", v, d) / length  # distance along the segment
        g = (d[None, :, 0] * v[..., 1] - d[None, :, 1] * v[..., 0]) / length
        lo, hi = self.trim[:, 0].copy(), length - self.trim[:, 1]
        if self.ends[0]:
            lo[0] = -self.blend
        if self.ends[1]:
            hi[-1] = length[-1] + self.blend
        inside = (tau >= lo) & (tau <= hi)
        on_face = (tau >= self.trim[:, 0]) & (tau <= length - self.trim[:, 1])
        corner = np.linalg.norm(xs[:, None, :] - xm[None], axis=2).min(axis=1)
        if self.corners:  # the rounded corners, as extra columns (pair index nseg + j)
            rc = self._corner_gaps(xs, tau, length)
            g = np.hstack([g, rc])
            inside = np.hstack([inside, np.isfinite(rc)])
            on_face = np.hstack([on_face, np.isfinite(rc)])
            g = np.where(np.isfinite(g), g, np.inf)
        active = inside & (g < 0.0) & (g > -self.depth)
        # a slave in an end blend that carries force is in contact with the rounded corner
        # (behind several faces of a polyline: the nearest, the pair that carries the force)
        measured = (on_face & (g > -self.depth)) | active
        return clearance_and_pairs(g, measured, active, corner)

    def _corner_gaps(self, xs, tau, length) -> np.ndarray:
        """(n_slaves, n_corners): ``|x_s − c| − ρ`` where the slave lies between the normals
        at the corner's tangent points, NaN elsewhere."""
        out = np.full((tau.shape[0], len(self.corners)), np.nan)
        for j, k in enumerate(self.corners):
            beyond_a = tau[:, k - 1] >= length[k - 1] - self.trim[k - 1, 1]
            before_b = tau[:, k] <= self.trim[k, 0]
            sector = beyond_a & before_b
            r = np.linalg.norm(xs - self._centre_now[j], axis=1)
            out[sector, j] = r[sector] - self.radii[j]
        return out

    def clearance(self, u: np.ndarray) -> np.ndarray:
        """Signed clearance of every slave (negative: penetration), (n_slaves,)."""
        return self._pairs(u)[0]

    def _pair_rows(self, s: int, k: int) -> sparse.csr_matrix:
        S_s, S_m = self.slaves.S, self.master.S
        return sparse.vstack([S_s[2 * s : 2 * s + 2], S_m[2 * k : 2 * k + 4]]).tocsr()

    def _weight(self, k: int, along, length):
        """End ramp(s) of segment ``k`` (value, gradient, Hessian): the first segment fades in
        about its start, the last about its end (``l − τ``)."""
        w, grad, H = 1.0, np.zeros(6), np.zeros((6, 6))
        ramps = []
        if k == 0 and self.ends[0]:
            ramps.append(_ramp(along, self.blend))
        if k == self.master.X.shape[0] - 2 and self.ends[1]:
            l, grad_l, H_l = length
            ramps.append(_ramp((l - along[0], grad_l - along[1], H_l - along[2]), self.blend))
        for rw, rgrad, rH in ramps:
            H = rw * H + w * rH + np.outer(grad, rgrad) + np.outer(rgrad, grad)
            grad = rw * grad + w * rgrad
            w = w * rw
        return w, grad, H

    def _terms(self, u: np.ndarray):
        """Per active pair: rows of ``S``, energy, gradient and Hessian of ``½ k w g²`` in y."""
        xs, xm = self.slaves.positions(u), self.master.positions(u)
        k = self.penalty
        nseg = xm.shape[0] - 1
        for s, seg in self._pairs(u)[1]:
            if seg >= nseg:
                yield self._corner_term(s, seg - nseg, xs[s])
                continue
            y = np.concatenate([xs[s], xm[seg], xm[seg + 1]])
            (g, dg, Hg), along, length = _pair_terms(y)
            w, dw, Hw = self._weight(seg, along, length)
            energy = 0.5 * k * w * g * g
            grad = k * (w * g * dg + 0.5 * g * g * dw)
            H = k * (
                w * (np.outer(dg, dg) + g * Hg)
                + g * (np.outer(dg, dw) + np.outer(dw, dg))
                + 0.5 * g * g * Hw
            )
            yield self._pair_rows(s, seg), energy, grad, H

    def _corner_term(self, s: int, j: int, xs: np.ndarray):
        """Rows, energy, gradient and Hessian of ``½ k g²`` for slave ``s`` on corner ``j``."""
        diff = xs - self._centre_now[j]
        r = float(np.linalg.norm(diff))
        n, g, k = diff / r, r - self.radii[j], self.penalty
        B = np.array([[1.0, -1.0], [-1.0, 1.0]])
        grad_g = np.concatenate([n, -n])
        H_g = np.kron(B, (np.eye(2) - np.outer(n, n)) / r)
        rows = sparse.vstack([self.slaves.rows(s), self.centres.rows(j)]).tocsr()
        H = k * (np.outer(grad_g, grad_g) + g * H_g)
        return rows, 0.5 * k * g * g, k * g * grad_g, H


class DeepPenetrationError(InvertedElementsError):
    """A state with a slave deeper than the problem's ``max_penetration``: the solver treats
    it as an inadmissible (inverted) state and backtracks or cuts the increment back."""

    def __init__(self, depth: float, limit: float) -> None:
        self.elements, self.centroids = np.zeros(0, dtype=np.int64), np.zeros((0, 2))
        ConvergenceError.__init__(
            self,
            f"contact penetration {depth:.3g} m beyond {limit:.3g} m: reduce the increment",
            where="contact",
        )


class ContactProblem(Problem):
    """:class:`~kfea.fem.problem.Problem` with contacts that the load factor does not scale.

    ``contacts`` are objects with ``force(u)``, ``stiffness(u)`` and ``energy(u)`` (e.g.
    :class:`PenaltyContact`); other arguments as for :class:`Problem`. At ``λ = 0`` the contact
    stiffness is dropped (the reference state is contact-free). With ``max_penetration`` a
    state where a :class:`PenaltyContact` slave is deeper raises :class:`DeepPenetrationError`
    (an :class:`~kfea.fem.assembly.InvertedElementsError`), so the solver's predictor, line
    search and cutbacks refuse it: an increment that carried a panel tip a millimetre into the
    other panel otherwise let Newton push it round that panel's far end.
    """

    def __init__(self, model, constraints, *, contacts=(), max_penetration=None, **kw) -> None:
        super().__init__(model, constraints, **kw)
        self.contacts = tuple(contacts)
        self.max_penetration = max_penetration
        self._contact_on = True

    def external_force(self, u: np.ndarray, lam: float, *, stiffness: bool = False):
        f, K = super().external_force(u, lam, stiffness=stiffness)
        if not self._contact_on:
            return f, K
        for contact in self.contacts:
            f = f + contact.force(u)
            if stiffness and lam > 0:
                Kc = contact.stiffness(u) / lam
                K = Kc if K is None else (K + Kc).tocsr()
        return f, K

    def evaluate(self, x: np.ndarray, lam: float, *, tangent: bool = True):
        if self.max_penetration is not None:
            u = self.displacement(x, lam)
            for contact in self.contacts:
                deepest = -float(contact.clearance(u).min(initial=np.inf))
                if deepest > self.max_penetration:
                    raise DeepPenetrationError(deepest, self.max_penetration)
        ev = super().evaluate(x, lam, tangent=tangent)
        extra = sum(contact.energy(ev.u) for contact in self.contacts)
        return replace(ev, potential=ev.potential + extra)

    def predictor_rhs(self, x, lam0, lam1, last):
        """The scaled loads only are pushed (contact is in ``last``'s residual and tangent)."""
        self._contact_on = False
        try:
            return super().predictor_rhs(x, lam0, lam1, last)
        finally:
            self._contact_on = True
