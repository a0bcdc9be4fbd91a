"""MKL PARDISO through the optional ``pypardiso`` package: :class:`PardisoFactorizer`, the
``"pardiso"`` linear solver of :mod:`kfea.fem.linear` (and its ``"auto"`` choice for dense-row
tangents when installed)."""

from __future__ import annotations

import ctypes
import importlib.util
import os
from collections.abc import Callable

import numpy as np
from scipy import sparse

from kfea.errors import InputError, LinearSolveError
from kfea.fem.csr import Triangle, sorted_csr


def _import_pypardiso():
    # MKL's OpenMP threads spin 200 ms after each parallel region by default, burning the
    # other core while Python assembles the next tangent: a 400-panel fold with 2 PARDISO
    # threads took 2.0 s CPU with it, 1.3 s with KMP_BLOCKTIME=0 (read when MKL loads)
    os.environ.setdefault("KMP_BLOCKTIME", "0")
    try:
        import pypardiso
    except ImportError as exc:
        raise InputError(
            "linear_solver='pardiso' needs the optional pypardiso package (pip install pypardiso, "
            "or kfea[fast]); use linear_solver='superlu'"
        ) from exc
    return pypardiso


def has_pardiso() -> bool:
    """Whether the optional ``pypardiso`` package (MKL PARDISO) can be imported."""
    return importlib.util.find_spec("pypardiso") is not None


#: the attributes of ``pypardiso.PyPardisoSolver`` (0.4.x) that :meth:`PardisoFactorizer._call`
#: passes to MKL itself
_PYPARDISO_INTERNALS = ("_mkl_pardiso", "_pt_type", "pt", "perm", "iparm", "msglvl", "mtype")


class PardisoFactorizer:
    """MKL PARDISO through ``pypardiso``, real symmetric indefinite (``mtype = -2``: LDLᵀ with
    Bunch–Kaufman pivoting, METIS ordering, small pivots perturbed and iterative refinement).

    The analysis (ordering and symbolic factorisation, PARDISO phase 11) runs once per sparsity
    pattern; each call then only refactorises numerically (phase 22) — ``pypardiso``'s own
    ``factorize`` reruns the analysis every time. Only the upper triangle is passed, so ``K``
    must be symmetric and store its diagonal.

    Parameters
    ----------
    threads
        PARDISO threads (MKL's PARDISO domain, a process-wide setting); ``None`` keeps MKL's
        setting, which follows ``MKL_NUM_THREADS`` (default: the physical cores).

    Attributes
    ----------
    analyses, factorizations
        How many symbolic analyses and numerical factorisations ran.
    perturbed_pivots, inertia
        Of the last factorisation: pivots PARDISO perturbed (``iparm(14)``; the tangent was
        singular to working precision) and ``(positive, negative)`` eigenvalue counts.
    """

    MTYPE = -2  # real symmetric indefinite

    def __init__(self, threads: int | None = None) -> None:
        pypardiso = _import_pypardiso()
        self._error = pypardiso.pardiso_wrapper.PyPardisoError
        self._solver = pypardiso.PyPardisoSolver(mtype=self.MTYPE)
        # pypardiso looks for mkl_rt with ctypes.util.find_library (subprocesses, 0.3 s CPU and
        # about 1 s wall per solver) unless PYPARDISO_MKL_RT names it: name the one it found
        os.environ.setdefault("PYPARDISO_MKL_RT", self._solver.libmkl._name)
        iparm = self._solver.iparm  # 0-based copies of PARDISO's 1-based iparm(k)
        iparm[0] = 1  # use the settings below, defaults (0) for the rest
        iparm[1] = 2  # iparm(2): METIS nested-dissection ordering
        iparm[9] = 8  # iparm(10): perturb pivots below 1e-8 ||A||
        iparm[20] = 1  # iparm(21): Bunch-Kaufman 1x1 and 2x2 pivoting
        # iparm(8) = 0: refine only after perturbed pivots (iparm(1) = 0 refined every solve
        # twice: 2x the solve time, same residual)
        mkl = self._solver.libmkl
        mkl.MKL_Domain_Get_Max_Threads.restype = ctypes.c_int
        if threads is not None:
            if threads < 1:
                raise InputError(f"PARDISO threads must be at least 1, got {threads}")
            mkl.MKL_Domain_Set_Num_Threads(ctypes.c_int(int(threads)), ctypes.c_int(4))
        self.threads = int(mkl.MKL_Domain_Get_Max_Threads(ctypes.c_int(4)))  # 4: PARDISO domain
        self._upper = Triangle(upper=True)
        self._current = None  # the matrix of the factorisation PARDISO holds
        self._indices = None  # 1-based (ia, ja) of the last pattern
        #: pypardiso's internals that :meth:`_call` uses (0.4.x); else its own ``_call_pardiso``
        self._direct = all(hasattr(self._solver, a) for a in _PYPARDISO_INTERNALS)
        self._analysed: tuple[np.ndarray, np.ndarray] | None = None  # its (indptr, indices)
        self.analyses = 0
        self.factorizations = 0

    def _phase(self, phase: int, A: sparse.csr_matrix, b: np.ndarray | None = None):
        rhs = np.zeros((A.shape[0], 1)) if b is None else np.asfortranarray(b, dtype=float)
        try:
            return self._call(phase, A, rhs)
        except self._error as exc:
            self._analysed = self._current = None
            raise LinearSolveError(f"PARDISO failed in phase {phase}: {exc}") from None

    def _call(self, phase: int, A: sparse.csr_matrix, b: np.ndarray) -> np.ndarray:
        """One PARDISO call: ``pypardiso``'s ``_call_pardiso`` with the kept 1-based pattern, or
        ``_call_pardiso`` itself where this ``pypardiso`` lacks the attributes it uses."""
        solver = self._solver
        if not self._direct:
            solver.set_phase(phase)
            return solver._call_pardiso(A, b)
        ia, ja = A.one_based  # kept by __call__ for its pattern
        x = np.zeros_like(b)
        error = ctypes.c_int32(0)
        int_p, double_p = ctypes.POINTER(ctypes.c_int32), ctypes.POINTER(ctypes.c_double)
        data = np.ascontiguousarray(A.data, dtype=float)
        solver._mkl_pardiso(
            solver.pt.ctypes.data_as(ctypes.POINTER(solver._pt_type[0])),
            ctypes.byref(ctypes.c_int32(1)),  # maxfct
            ctypes.byref(ctypes.c_int32(1)),  # mnum
            ctypes.byref(ctypes.c_int32(solver.mtype)),
            ctypes.byref(ctypes.c_int32(phase)),
            ctypes.byref(ctypes.c_int32(A.shape[0])),
            data.ctypes.data_as(double_p),
            ia.ctypes.data_as(int_p),
            ja.ctypes.data_as(int_p),
            solver.perm.ctypes.data_as(int_p),
            ctypes.byref(ctypes.c_int32(1 if b.ndim == 1 else b.shape[1])),  # nrhs
            solver.iparm.ctypes.data_as(int_p),
            ctypes.byref(ctypes.c_int32(solver.msglvl)),
            b.ctypes.data_as(double_p),
            x.ctypes.data_as(double_p),
            ctypes.byref(error),
        )
        if error.value != 0:
            raise self._error(error.value)
        return np.ascontiguousarray(x)

    def _factor(self, A: sparse.csr_matrix) -> None:
        done = self._analysed
        if done is None or not (
            (A.indices is done[1] and A.indptr is done[0])
            or (np.array_equal(A.indptr, done[0]) and np.array_equal(A.indices, done[1]))
        ):
            rows = np.repeat(np.arange(A.shape[0]), np.diff(A.indptr))
            if np.count_nonzero(A.indices == rows) < A.shape[0]:
                raise LinearSolveError("PARDISO (symmetric) needs every diagonal entry stored")
            self._phase(11, A)
            self._analysed = (A.indptr, A.indices)
            self.analyses += 1
        self._phase(22, A)
        self.factorizations += 1
        self._current = A

    def __del__(self) -> None:  # PARDISO keeps its factor in MKL memory until phase -1
        if getattr(self, "analyses", 0):
            try:
                self._solver.free_memory(everything=True)
            except Exception:  # interpreter shutdown, MKL already unloaded
                pass

    perturbed_pivots = property(lambda self: int(self._solver.iparm[13]))
    inertia = property(lambda self: (int(self._solver.iparm[21]), int(self._solver.iparm[22])))

    def __call__(self, K: sparse.spmatrix) -> Callable[[np.ndarray], np.ndarray]:
        data, indices, indptr, same = self._upper(sorted_csr(K))
        A = sparse.csr_matrix((data, indices, indptr), shape=K.shape)
        if not same or self._indices is None:
            self._indices = (indptr.astype(np.int32) + 1, indices.astype(np.int32) + 1)
        # PARDISO's 1-based ia, ja of the pattern, kept while it is unchanged (pypardiso copies
        # both on every call: 2 × 1.1 M entries per factorisation and solve of a 100 × 100
        # Miura sheet's tangent)
        A.one_based = self._indices
        self._factor(A)

        def solve(rhs: np.ndarray) -> np.ndarray:
            if self._current is not A:  # a later call replaced the factorisation
                self._factor(A)
            return self._phase(33, A, np.asarray(rhs, dtype=float))

        return solve
