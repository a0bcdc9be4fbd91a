"""Axial bars in total-Lagrangian form: Green–Lagrange strain, linear and Ogden laws.

A bar ``(p, q)`` of reference length ``L`` and current length ``ℓ`` has the Green strain
``E = (ℓ² − L²) / (2 L²)`` and stored energy ``A L W(E)``; its internal force and tangent follow
by differentiation (Liu & Paulino 2017, reference sheet §5). Everything is vectorised over bars.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from kfea.errors import InputError
from kfea.fold.geometry import dot_t


@dataclass(frozen=True)
class BarLaw:
    """A one-dimensional hyperelastic bar law ``W(E)`` in the Green strain ``E``.

    Parameters
    ----------
    kind
        ``"linear"``: ``S = C E`` (St Venant–Kirchhoff bar); ``"ogden"``: the two-term Ogden law of
        Liu & Paulino 2017 with exponents ``alpha`` (default 5, 1). ``C`` is the small-strain
        modulus in both cases.
    alpha
        Ogden exponents ``(α₁, α₂)``, α₁ ≠ α₂.
    """

    kind: str = "linear"
    alpha: tuple[float, float] = (5.0, 1.0)

    def __post_init__(self) -> None:
        if self.kind not in ("linear", "ogden"):
            raise InputError(f"unknown bar law {self.kind!r} (use 'linear' or 'ogden')")
        if self.kind == "ogden" and self.alpha[0] == self.alpha[1]:
            raise InputError("Ogden bar law needs two different exponents")

    def response(self, strain: np.ndarray, modulus: np.ndarray) -> tuple[np.ndarray, ...]:
        """Energy density ``W``, stress ``S = dW/dE`` and tangent ``dS/dE`` (each (B,))."""
        e = np.asarray(strain, dtype=float)
        if self.kind == "linear":
            return 0.5 * modulus * e**2, modulus * e, modulus * np.ones_like(e)
        a1, a2 = self.alpha
        lam = np.sqrt(np.maximum(2.0 * e + 1.0, 1e-12))
        c = modulus / (a1 - a2)
        w = c * ((lam**a1 - 1) / a1 - (lam**a2 - 1) / a2)
        s = c * (lam ** (a1 - 2) - lam ** (a2 - 2))
        et = c * ((a1 - 2) * lam ** (a1 - 4) - (a2 - 2) * lam ** (a2 - 4))
        return w, s, et


def bar_lengths(x: np.ndarray, bars: np.ndarray) -> np.ndarray:
    """Lengths (B,) of bars ``(B, 2)`` at coordinates ``x`` (N, 3)."""
    return np.linalg.norm(x[bars[:, 1]] - x[bars[:, 0]], axis=1)


def green_strain(x: np.ndarray, bars: np.ndarray, rest_length: np.ndarray) -> np.ndarray:
    """Green–Lagrange strain ``(ℓ² − L²)/(2L²)`` (B,) of each bar."""
    d = x[bars[:, 1]] - x[bars[:, 0]]
    return 0.5 * (np.einsum("ij,ij->i", d, d) / rest_length**2 - 1.0)


def bar_terms(
    d: np.ndarray,
    rest_length: np.ndarray,
    area_modulus: np.ndarray,
    law: BarLaw,
    *,
    tangent: bool = True,
    out: np.ndarray | None = None,
    axial_force: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray | None]:
    """Energy, strain, force and tangent block of bars from their vectors ``d`` (3, B).

    Returns the energy ``A L W`` (B,), the Green strain ``E`` (B,), the internal force
    ``f = S A/L d`` (3, B) on each bar's second node (its first node takes ``−f``) and, if
    ``tangent``, the block ``D = E_t A/L³ d dᵀ + (S A/L) I`` (3, 3, B) of the bar's 6 × 6
    tangent ``[[D, −D], [−D, D]]`` (reference sheet §5; ``None`` otherwise), written into
    ``out`` if given. (3, B) layout: see :mod:`kfea.fold.blocks`. The geometric term is
    ``S A/L = N/ℓ`` with the axial force ``N = S A ℓ/L`` (``State.bar_force``) and the current
    length ``ℓ = |d|``; ``axial_force``: forces ``N`` (B,) whose ``N/ℓ`` replace the bars' own
    (:meth:`kfea.fold.solvers.Newton.solve` passes those of the last converged state at a
    predicted point).
    """
    L = rest_length
    e = 0.5 * (dot_t(d, d) / L**2 - 1.0)
    w, s, et = law.response(e, area_modulus)  # per unit area: here W·A, S·A, Et·A
    energy = L * w
    s_l = s / L
    f = s_l * d
    if not tangent:
        return energy, e, f, None
    dd = np.multiply(((et / L**3) * d)[:, None], d[None], out=out)  # (3, 3, B): element last
    geometric = s_l if axial_force is None else axial_force / np.sqrt(dot_t(d, d))
    for a in range(3):
        dd[a, a] += geometric
    return energy, e, f, dd


def bar_response(
    x: np.ndarray,
    bars: np.ndarray,
    rest_length: np.ndarray,
    area_modulus: np.ndarray,
    law: BarLaw,
    *,
    tangent: bool = True,
) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
    """Energy (B,), internal force (B, 6) and tangent block (B, 3, 3) of each bar.

    The bar's 6 × 6 tangent is ``[[D, −D], [−D, D]]`` with the returned block
    ``D = E_t A/L³ d dᵀ + (S A/L) I`` (``d`` the current bar vector; reference sheet §5); the
    (B, 3, 3) array is a view of a (3, 3, B) one (:mod:`kfea.fold.blocks` layout).

    Parameters
    ----------
    x
        (N, 3) current coordinates.
    bars
        (B, 2) node indices.
    rest_length
        (B,) reference lengths ``L``.
    area_modulus
        (B,) axial rigidity ``E A`` (N); the law's modulus is ``E`` and the area ``A``, only their
        product enters.
    law
        The bar law.
    tangent
        Skip the tangent when ``False`` (returns ``None`` in its place).
    """
    d = np.ascontiguousarray((x[bars[:, 1]] - x[bars[:, 0]]).T)
    energy, _, f, dd = bar_terms(d, rest_length, area_modulus, law, tangent=tangent)
    force = np.concatenate([-f.T, f.T], axis=1)
    return energy, force, None if dd is None else dd.transpose(2, 0, 1)
