"""Factorisation of the fold Newton tangents, given as the upper triangle of the free-DOF part.

The Newton solver assembles only ``triu(K_ff)`` (:class:`~kfea.fold.sparsity.BlockScatter`),
which is what PARDISO reads. :class:`TangentFactorizer` factorises it with MKL PARDISO (the
optional ``pypardiso``) as a Cholesky factorisation first — a stable fold path's tangents are
positive definite, and Cholesky is about a third cheaper than the Bunch–Kaufman LDLᵀ
(30,597-DOF tangent of a 100 × 100 Miura sheet, 2 threads: 0.11 vs 0.17 s CPU, same
2.5 GFlop, 6.6 M factor entries) — then, once a tangent is not positive definite, as LDLᵀ. A
factor whose first solve leaves a residual above :data:`FOLD_RESIDUAL_TOL` is replaced by
SuperLU in symmetric mode on the nested-dissection order (:mod:`kfea.fold.ordering`). Without
``pypardiso`` (and for small models) kfea's own multifrontal LDLᵀ
(:mod:`kfea.fem.multifrontal`) factorises them, with the same check and SuperLU where it fails:
1.3–2× faster than SuperLU at every size measured (bench_fold, 50-step folds, factorisation CPU
s SuperLU / multifrontal: 10 × 10 sheet 0.079 / 0.052, 20 × 20 0.32 / 0.19, 40 × 40 2.39 / 1.11,
70 × 70 11.2 / 4.5).
"""

from __future__ import annotations

import os
from collections.abc import Callable

import numpy as np
from scipy import sparse

from kfea.errors import LinearSolveError

#: relative residual of a PARDISO solve of a fold tangent above which SuperLU takes over: the
#: nearly flat states of large sheets are ill-conditioned (both solvers: 3.3e-8 on a perturbed
#: flat 100 x 100 Miura sheet)
FOLD_RESIDUAL_TOL = 1e-6

#: free DOFs below which ``"auto"`` keeps the multifrontal LDLᵀ although PARDISO is installed
#: (bench_fold, 50-step folds, fold CPU s multifrontal / PARDISO: 363 DOF 0.17 / 0.19, 1,323
#: DOF 0.41 / 0.32, 2,883 DOF 0.94 / 0.58)
PARDISO_MIN_DOF = 1000


def symmetric_from_upper(U: sparse.csr_matrix) -> sparse.csr_matrix:
    """The whole symmetric matrix ``U + Uᵀ − diag(U)`` from its upper triangle."""
    return (U + U.T - sparse.diags(U.diagonal())).tocsr()


def upper_matvec(U: sparse.csr_matrix, v: np.ndarray) -> np.ndarray:
    """``K v`` for the symmetric ``K`` whose upper triangle is ``U``."""
    return U @ v + U.T @ v - U.diagonal() * v


def superlu_symmetric(K: sparse.spmatrix, ordered: bool = True) -> Callable:
    """SuperLU in symmetric mode (diagonal pivots: the fill of a Cholesky factor) on ``K`` in
    its given order (``ordered``) or on the minimum degree ordering of ``Kᵀ + K``; COLAMD with
    partial pivoting if that fails. Returns ``solve(rhs)``; raises LinearSolveError."""
    import warnings

    from scipy.sparse.linalg import MatrixRankWarning, splu

    K = sparse.csc_matrix(K)
    spec = "NATURAL" if ordered else "MMD_AT_PLUS_A"
    with warnings.catch_warnings():
        warnings.simplefilter("error", MatrixRankWarning)
        try:
            lu = splu(K, permc_spec=spec, diag_pivot_thresh=0.0, options={"SymmetricMode": True})
        except (MatrixRankWarning, RuntimeError):
            try:
                lu = splu(K, permc_spec="COLAMD")
            except (MatrixRankWarning, RuntimeError) as exc:
                raise LinearSolveError(f"{exc}") from None
    return lu.solve


def _point_pypardiso_at_mkl() -> None:
    """Name MKL's runtime library in ``PYPARDISO_MKL_RT`` from the ``mkl`` wheel's file list:
    without it ``pypardiso`` globs the whole environment for it (1.2 s CPU per process,
    twice: at import and per solver)."""
    if "PYPARDISO_MKL_RT" in os.environ:
        return
    from importlib import metadata

    try:
        files = metadata.distribution("mkl").files or []
    except metadata.PackageNotFoundError:
        return
    for f in sorted((f for f in files if "libmkl_rt" in f.name), key=lambda f: len(str(f))):
        path = f.locate()
        if os.path.exists(path):
            os.environ["PYPARDISO_MKL_RT"] = str(path)
            return


def _pardiso(threads: int | None, cholesky: bool):
    from kfea.fem.pardiso import PardisoFactorizer

    class PardisoCholesky(PardisoFactorizer):
        """PARDISO for real symmetric positive definite matrices (``mtype = 2``); a matrix that
        is not (error −4 in the numerical phase) keeps the symbolic analysis for the next."""

        MTYPE = 2

        def __call__(self, K):
            analysed = self._analysed
            try:
                return super().__call__(K)
            except LinearSolveError:
                self._analysed = analysed  # PARDISO keeps it after a failed phase 22
                raise

    _point_pypardiso_at_mkl()
    return (PardisoCholesky if cholesky else PardisoFactorizer)(threads)


class TangentFactorizer:
    """Factorise upper-triangle free-DOF tangents: ``factorizer(U)(rhs) -> solution``.

    Parameters
    ----------
    choice
        ``"auto"``: PARDISO (Cholesky, then LDLᵀ once a tangent is indefinite) when
        ``pypardiso`` is installed and the model has at least :data:`PARDISO_MIN_DOF` free
        DOFs (``n_free``), with SuperLU for the solves PARDISO gets wrong; otherwise the
        multifrontal LDLᵀ, with SuperLU for its failures and wrong solves (``"multifrontal"``:
        that chain regardless). ``"pardiso"``: the PARDISO chain regardless of size.
        ``"superlu"``: SuperLU alone.
        Other names and callables: :func:`kfea.fem.linear.get_linear_solver`, on the whole
        symmetric matrix.
    threads
        PARDISO threads (default: MKL's, i.e. ``MKL_NUM_THREADS``).
    order
        Fill-reducing order of the free DOFs (positions 0…n_free−1) for SuperLU; ``None``: its
        minimum degree ordering.

    Attributes
    ----------
    backend
        ``"pardiso-cholesky"``, ``"pardiso-ldlt"``, ``"multifrontal"``, ``"superlu"`` or the
        solver's name: what factorised the last tangent.
    factorizations, fallbacks
        Tangents factorised; solves redone by SuperLU.
    counts
        Factorisations per backend (failed attempts count as ``"cholesky-failed"``,
        ``"ldlt-failed"`` and ``"multifrontal-failed"``; SuperLU then factorises an LDLᵀ or
        multifrontal failure).
    """

    def __init__(
        self,
        choice="auto",
        threads: int | None = None,
        n_free: int | None = None,
        order: np.ndarray | None = None,
    ) -> None:
        from kfea.fem import linear

        self.threads = threads
        self.order = order
        self.factorizations = 0
        self.fallbacks = 0
        self.counts: dict[str, int] = {}
        self._other = None
        self._cholesky = self._ldlt = None
        self._indefinite = False  # the last tangent was not positive definite: LDLᵀ first
        self._taken_over = False
        self._pardiso = choice == "pardiso" or (
            choice == "auto"
            and linear.has_pardiso()
            and (n_free is None or n_free >= PARDISO_MIN_DOF)
        )
        self._frontal = None  # kfea's multifrontal LDLᵀ, made on first use
        self._use_frontal = choice == "multifrontal" or (choice == "auto" and not self._pardiso)
        if choice == "pardiso":
            self._cholesky = _pardiso(threads, cholesky=True)  # fails now if not installed
        elif choice not in ("auto", "superlu", "multifrontal"):
            self._other = linear.get_linear_solver(choice)
        self.backend = "pardiso-cholesky" if self._pardiso else "superlu"
        if self._use_frontal:
            self.backend = "multifrontal"
        if self._other is not None:
            self.backend = getattr(choice, "__name__", str(choice))

    @property
    def pardiso_threads(self) -> int | None:
        """The threads of the PARDISO factoriser in use (None before its first use)."""
        f = self._ldlt or self._cholesky
        return None if f is None else f.threads

    def __call__(self, U: sparse.csr_matrix) -> Callable[[np.ndarray], np.ndarray]:
        self.factorizations += 1
        if self._other is not None:
            return self._other(symmetric_from_upper(U))
        self._taken_over = False  # SuperLU factorised a tangent the first choice failed on
        if self._pardiso:
            inner = self._factor_pardiso(U)
        elif self._use_frontal:
            inner = self._factor_frontal(U)
        else:
            self.backend = "superlu"
            self._count(self.backend)
            return self._superlu(U)
        if self._taken_over:
            self._count("superlu")
            return inner
        fallback: list[Callable] = []
        checked = []

        def solve(rhs: np.ndarray) -> np.ndarray:
            if fallback:
                return fallback[0](rhs)
            x = inner(rhs)
            if checked and np.all(np.isfinite(x)):  # the factor passed on its first solve
                return x
            if np.all(np.isfinite(x)) and np.linalg.norm(
                upper_matvec(U, x) - rhs
            ) <= FOLD_RESIDUAL_TOL * np.linalg.norm(rhs):
                checked.append(True)
                return x
            self.fallbacks += 1
            fallback.append(self._superlu(U))
            return fallback[0](rhs)

        return solve

    def _count(self, name: str) -> None:
        self.counts[name] = self.counts.get(name, 0) + 1

    def _factor_frontal(self, U):
        """kfea's multifrontal LDLᵀ of the whole symmetric matrix; SuperLU where it fails (a
        singular pivot block: pivots are not delayed across fronts)."""
        from kfea.fem.multifrontal import MultifrontalFactorizer

        if self._frontal is None:
            self._frontal = MultifrontalFactorizer()
        try:
            solve = self._frontal(symmetric_from_upper(U))
        except LinearSolveError:
            return self._take_over(U, "multifrontal-failed")
        self.backend = "multifrontal"
        self._count(self.backend)
        return solve

    def _factor_pardiso(self, U):
        if not self._indefinite:
            if self._cholesky is None:
                self._cholesky = _pardiso(self.threads, cholesky=True)
            try:
                solve = self._cholesky(U)
                self.backend = "pardiso-cholesky"
                self._count(self.backend)
                return solve
            except LinearSolveError:  # not positive definite: LDLᵀ until one is again
                self._count("cholesky-failed")
                self._indefinite = True
        if self._ldlt is None:
            self._ldlt = _pardiso(self.threads, cholesky=False)
        try:
            solve = self._ldlt(U)
        except LinearSolveError:  # SuperLU factorises this one
            return self._take_over(U, "ldlt-failed")
        self.backend = "pardiso-ldlt"
        self._count(self.backend)
        negative = self._ldlt.inertia[1]
        self._indefinite = negative > 0 or self._ldlt.perturbed_pivots > 0
        return solve

    def _take_over(self, U, failed: str):
        """SuperLU's factorisation of a tangent the first choice failed on (counted as
        ``failed``)."""
        self.fallbacks += 1
        self._count(failed)
        self.backend, self._taken_over = "superlu", True
        return self._superlu(U)

    def _superlu(self, U):
        K = symmetric_from_upper(U)
        if self.order is None:
            return superlu_symmetric(K, ordered=False)
        p = self.order
        inner = superlu_symmetric(K[p][:, p], ordered=True)
        back = np.empty_like(p)
        back[p] = np.arange(len(p))

        def solve(rhs: np.ndarray) -> np.ndarray:
            return inner(rhs[p])[back]

        return solve
