"""Linear solvers: PARDISO (SPD, upper triangle) or pyamg smoothed aggregation inside CG,
with the support constraints eliminated through the rigid-body modes."""

from __future__ import annotations

import ctypes
import functools
import threading
import time
from contextlib import contextmanager
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp

from shaftfem.fe.assembly import full_from_upper, rigid_modes
from shaftfem.model import interrupts
from shaftfem.model.hooks import checkpoint

# --------------------------------------------------------------------------- linear solvers


def _mkl_rt_in_prefix() -> str | None:
    """mkl_rt where pip's mkl wheel puts it (sys.prefix/lib, or Library/bin on Windows)."""
    import glob
    import sys

    for pattern in ("lib/libmkl_rt.so*", "lib/libmkl_rt*.dylib", "Library/bin/mkl_rt*.dll"):
        found = sorted(glob.glob(f"{sys.prefix}/{pattern}"), key=len)
        if found:
            return found[0]
    return None


def _pardiso_solver(**kw):
    """A PyPardisoSolver. MKL's path is set before the first one is made, so pypardiso
    skips its search (find_library, then a recursive glob of sys.prefix, slow on a large environment)."""
    import os

    # before the import: pypardiso makes a solver (and searches for MKL) when it is imported
    if "PYPARDISO_MKL_RT" not in os.environ and (path := _mkl_rt_in_prefix()):
        os.environ["PYPARDISO_MKL_RT"] = path
    import pypardiso

    ps = pypardiso.PyPardisoSolver(**kw)
    os.environ.setdefault("PYPARDISO_MKL_RT", ps.libmkl._name)
    return ps


class PardisoTooLarge(MemoryError):
    """PARDISO's analysis predicts more memory than the machine has free."""


# PARDISO may take this share of the memory that is free when it starts; beyond, AMG-CG
PARDISO_MEMORY_SHARE = 0.8


class _Pardiso:
    """MKL PARDISO, real SPD (matrix type 2), on the upper triangle of 3x3 node blocks (BSR).

    pypardiso finds and loads MKL; the calls go to MKL's ``pardiso`` directly because
    pypardiso takes CSR only. Block storage lets PARDISO order and analyse the node graph
    (nine times smaller than the DOF graph) and factor in dense 3x3 blocks. Measured on the
    CVT axle's 532k DOFs, nothing else running: analysis + factor 4.1 + 3.0 s and 2.55 GB
    in CSR, 1.2 + 3.9 s and 2.17 GB in BSR; the same solution (relative residual 5.8e-11
    against 5.4e-11; tests/test_fe_assembly.py compares it with SciPy's SuperLU).

    iparm (1-based, as MKL documents them): own settings (1), parallel nested dissection
    (2 = 3), no iterative refinement (8 = 0; the SPD factor alone leaves a 6e-11 relative
    residual), pivot perturbation 1e-8 (10), report fill (18 = -1), two-level parallel
    factorisation (24 = 1), zero-based indices (35 = 1), block size 3 (37 = 3).

    ``blocks``: :func:`blocks_of` the stiffness (read in place, not copied). ``memory_limit``
    (bytes): after the analysis, which predicts the factor's memory, raise
    :class:`PardisoTooLarge` instead of factoring when the prediction exceeds it.
    """

    name = "pardiso (MKL, SPD, upper triangle, 3x3 blocks)"
    IPARM = {1: 1, 2: 3, 8: 0, 10: 8, 18: -1, 24: 1, 35: 1, 37: 3}
    ERRORS = {
        -1: "input inconsistent",
        -2: "not enough memory",
        -3: "reordering problem",
        -4: "zero pivot",
        -7: "diagonal matrix is singular",
        -8: "32-bit integer overflow",
        -9: "not enough memory for out-of-core",
        -11: "read/write problem with the OOC data file",
    }

    def __init__(self, blocks: tuple, memory_limit: float | None = None, factor: bool = True, single: bool = False):
        import ctypes

        self._c = ctypes
        lib = _pardiso_solver(mtype=2).libmkl
        self._fn = lib.pardiso
        P = ctypes.POINTER
        i32 = P(ctypes.c_int32)
        self._fn.argtypes = [
            P(ctypes.c_int64),
            i32,
            i32,
            i32,
            i32,
            i32,
            ctypes.c_void_p,
            i32,
            i32,
            i32,
            i32,
            i32,
            i32,
            ctypes.c_void_p,
            ctypes.c_void_p,
            i32,
        ]
        self._fn.restype = None
        self.data, self.indptr, self.indices = blocks
        self.n = 3 * (len(self.indptr) - 1)
        self.pt = np.zeros(64, dtype=np.int64)
        self.iparm = np.zeros(64, dtype=np.int32)
        for k, v in self.IPARM.items():
            self.iparm[k - 1] = v
        self.single = single
        if single:  # iparm(28) = 1: the factor and every array PARDISO reads in float32
            self.iparm[27] = 1
            self.name = "pardiso (MKL, SPD, upper triangle, 3x3 blocks, single precision + refinement)"
        self._a = None  # the values PARDISO factors (float32 copy of data when single)
        self.refinement: list[int] = []  # refinement steps per solve (single)
        self.perm = np.zeros(len(self.indptr) - 1, dtype=np.int32)
        self._released = None  # memory_bytes once freed (the release clears iparm)
        t0 = time.perf_counter()
        # ordering and symbolic analysis: the pattern only (SPD, no scaling or matching: the
        # values are not read, so they may still be being computed)
        self._call(11, np.zeros(1, self._dtype), np.zeros(1, self._dtype), 1)
        self.analysis_s = time.perf_counter() - t0
        if memory_limit is not None and self.memory_bytes > memory_limit:
            need = self.memory_bytes
            self.free()
            raise PardisoTooLarge(f"PARDISO's factor needs {need / 1e9:.1f} GB, {memory_limit / 1e9:.1f} GB available")
        if factor:
            self.factor()

    def factor(self) -> None:
        """Numerical factorisation of the blocks' current values."""
        self._a = self.data.astype(np.float32) if self.single else self.data
        self._call(22, np.zeros(1, self._dtype), np.zeros(1, self._dtype), 1)

    @property
    def _dtype(self):
        return np.float32 if self.single else np.float64

    @property
    def memory_bytes(self) -> int:
        """PARDISO's own peak memory as its analysis predicts it: max(analysis peak, permanent +
        factor storage), iparm(15..17) in KB (kept when the solver is freed)."""
        if self._released is not None:
            return self._released
        ip = self.iparm
        return 1024 * int(max(ip[14], ip[15] + ip[16]))

    def _call(self, phase: int, b: np.ndarray, x: np.ndarray, nrhs: int) -> None:
        c = self._c
        i32 = c.POINTER(c.c_int32)
        err = c.c_int32(0)
        ints = [c.c_int32(v) for v in (1, 1, 2, phase, len(self.perm), nrhs, 0)]

        def call():  # a closure: whatever MKL reads (this solver's arrays, b, x) lives as long as it
            self._fn(
                self.pt.ctypes.data_as(c.POINTER(c.c_int64)),
                c.byref(ints[0]),
                c.byref(ints[1]),
                c.byref(ints[2]),
                c.byref(ints[3]),
                c.byref(ints[4]),
                (self.data if self._a is None else self._a).ctypes.data,
                self.indptr.ctypes.data_as(i32),
                self.indices.ctypes.data_as(i32),
                self.perm.ctypes.data_as(i32),
                c.byref(ints[5]),
                self.iparm.ctypes.data_as(i32),
                c.byref(ints[6]),
                b.ctypes.data,
                x.ctypes.data,
                c.byref(err),
            )

        # the factorisation and the solves take seconds inside MKL: run where a signal still
        # stops the command (model.interrupts.blocking, which keeps ``call`` and so the arrays
        # alive if it leaves it running; a plain call outside the command line)
        interrupts.blocking(call)
        if err.value != 0:
            raise RuntimeError(
                f"PARDISO phase {phase} failed: error {err.value} ({self.ERRORS.get(err.value, 'see the MKL manual')})"
            )

    def solve(self, B):
        if self.single:
            return self._refined(B.reshape(self.n, -1)).reshape(B.shape)
        return self._substitute(B.reshape(self.n, -1), np.float64).reshape(B.shape)

    def _substitute(self, B, dtype):
        B2 = np.asfortranarray(B, dtype=dtype)
        X = np.zeros_like(B2, order="F")
        self._call(33, B2, X, B2.shape[1])
        return X

    # single precision: refine in double until every column's residual is below this share of its
    # load (the double factor leaves 6e-11; tests/test_fe_assembly.py). Each step contracts the
    # residual by about κ·ε₃₂: 0.47 on the CVT axle's 532k DOFs, so 25-40 steps, which is why
    # solver "auto" keeps the double factor (benchmarks/README.md, "A lighter factor")
    REFINE_RTOL = 1e-10
    REFINE_MAX = 60

    def _refined(self, B):
        """Iterative refinement (Wilkinson; Higham, *Accuracy and Stability*, 2nd ed., §12.1):
        x ← x + K⁻¹₃₂(b − K x), the residual in float64 on the blocks' double values, until
        ``REFINE_RTOL``. Raises if it does not get there (the single factor is too poor: κ·ε₃₂ ≥ 1)."""
        K = sp.bsr_matrix((self.data, self.indices, self.indptr), shape=(self.n, self.n))
        nn = len(self.indptr) - 1
        diag = np.repeat(np.arange(nn), np.diff(self.indptr)) == self.indices
        D = sp.bsr_matrix((self.data[diag], np.arange(nn), np.arange(nn + 1)), shape=K.shape)
        Kt = K.T  # K = U + Uᵀ − D (the diagonal blocks are stored whole, once)
        X = self._substitute(B, np.float32).astype(np.float64, order="F")
        bn = np.maximum(np.linalg.norm(B, axis=0), 1e-300)
        for step in range(self.REFINE_MAX + 1):
            Rm = B - (K @ X + Kt @ X - D @ X)
            rel = np.linalg.norm(Rm, axis=0) / bn
            if rel.max() <= self.REFINE_RTOL:
                self.refinement.append(step)
                return X
            if step == self.REFINE_MAX:
                break
            X += self._substitute(Rm, np.float32)
        raise RuntimeError(
            f"single-precision PARDISO: refinement left a relative residual of "
            f"{rel.max():.1e} after {self.REFINE_MAX} steps (use the double factor)"
        )

    def free(self):
        """Release PARDISO's memory (once: later calls do nothing; never under a factorisation
        that an interrupt left running, model.interrupts.abandoned)."""
        if self.pt.any() and not interrupts.abandoned():
            self._released = self.memory_bytes
            self._call(-1, np.zeros(1, self._dtype), np.zeros(1, self._dtype), 1)
            self.pt[:] = 0
            self._a = None


class Analysis:
    """PARDISO's ordering and symbolic analysis of a block pattern, in a thread: started by
    :func:`assembly.stiffness`'s ``on_pattern`` while the values are still being computed
    (MKL releases the GIL), used by :func:`solve_constrained`. :meth:`result` gives the analysed
    :class:`_Pardiso` (not yet factored) or raises the analysis's error (PardisoTooLarge: AMG then)."""

    def __init__(self, data, indptr, indices, memory_limit: float | None = None):
        self.blocks = (data, indptr, indices)
        self._out = None
        self._thread = threading.Thread(target=self._run, args=(memory_limit,), name="pardiso-analysis", daemon=True)
        self._thread.start()

    def _run(self, memory_limit) -> None:
        try:
            self._out = _Pardiso(self.blocks, memory_limit, factor=False)
        except BaseException as e:  # noqa: BLE001 - re-raised by result(), in the caller's thread
            self._out = e

    def result(self) -> "_Pardiso":
        """The analysed solver (waits for the analysis); raises what the analysis raised."""
        self._thread.join()
        if isinstance(self._out, BaseException):
            raise self._out
        return self._out

    def matches(self, Ku: sp.bsr_matrix) -> bool:
        """Whether ``Ku``'s arrays are the ones analysed."""
        return all(np.shares_memory(a, b) for a, b in zip(self.blocks, (Ku.data, Ku.indptr, Ku.indices)))


def start_analysis(data, indptr, indices) -> Analysis | None:
    """:class:`Analysis` of a block pattern when PARDISO loads (``on_pattern`` of the stiffness), with
    the memory limit of solver "auto"; None without MKL."""
    return Analysis(data, indptr, indices, _memory_limit()) if pardiso_available() else None


def _memory_limit() -> float:
    """Bytes PARDISO's factor may take: PARDISO_MEMORY_SHARE of the memory this process may
    still take (fe.memory.ceiling: free memory, a container's limit, SHAFTFEM_MAX_MEMORY_GB)."""
    import psutil

    from shaftfem.fe.memory import ceiling

    return PARDISO_MEMORY_SHARE * max(ceiling().bytes - psutil.Process().memory_info().rss, 0.0)


def blocks_of(Ku: sp.bsr_matrix) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(data (nb, 3, 3) float64, indptr, indices int32) of an upper block triangle
    (:func:`assembly.stiffness`): the arrays PARDISO reads, shared with ``Ku`` (no copy)."""
    if Ku.blocksize != (3, 3):
        raise ValueError(f"stiffness in {Ku.blocksize} blocks, not 3x3")
    Ku.sort_indices()
    for name in ("indptr", "indices"):
        if getattr(Ku, name).dtype != np.int32:
            setattr(Ku, name, getattr(Ku, name).astype(np.int32))
    return Ku.data, Ku.indptr, Ku.indices


class _AMG:
    """pyamg smoothed aggregation (rigid-body modes as near-nullspace, energy-minimising
    prolongation, symmetric Gauss-Seidel, splu on a <= 300-DOF coarse level) as the
    preconditioner of CG, one right-hand side at a time, to a 1e-8 relative residual
    (40-50 iterations whatever the size; 1e-10 stagnates on the pinned DOFs)."""

    name = "pyamg smoothed aggregation + CG"

    def __init__(self, A, R, tol=1e-8):
        import pyamg

        self.A = A
        self.tol = tol
        gs = ("gauss_seidel", {"sweep": "symmetric"})
        self.ml = pyamg.smoothed_aggregation_solver(
            self.A,
            B=R,
            symmetry="symmetric",
            smooth="energy",
            max_coarse=300,
            coarse_solver="splu",
            presmoother=gs,
            postsmoother=gs,
        )
        self.iterations = []

    def solve(self, B):
        import pyamg.krylov

        B = B.reshape(B.shape[0], -1)
        X = np.zeros_like(B)
        M_ = self.ml.aspreconditioner()
        for k in range(B.shape[1]):
            res = []
            X[:, k], info = pyamg.krylov.cg(self.A, B[:, k], tol=self.tol, maxiter=1000, M=M_, residuals=res)
            if info != 0:
                raise RuntimeError(f"AMG-CG did not converge (info {info})")
            self.iterations.append(len(res))
        return X

    def free(self):
        self.ml = None


@functools.lru_cache(maxsize=1)
def pardiso_available() -> bool:
    try:
        _pardiso_solver()
        return True
    except Exception:  # noqa: BLE001 - any failure to load MKL means: not available
        return False


@contextmanager
def pinned(Ku: sp.bsr_matrix, pins: np.ndarray):
    """``Ku`` (upper block triangle) with the rows and columns of the DOFs ``pins`` zeroed but
    their diagonal kept, in place for the ``with`` block and restored after it: the same
    pattern, and no copy of a matrix the size of the factor's input."""
    data, indptr, indices = blocks_of(Ku)
    ent, keep = [], set()
    for n, c in zip(*np.divmod(np.asarray(pins), 3)):
        diag = indptr[n] + int(np.searchsorted(indices[indptr[n] : indptr[n + 1]], n))
        keep.add((diag, c, c))
        for b in range(indptr[n], indptr[n + 1]):  # block row n (blocks right of it): row c
            ent += [(b, c, j) for j in range(3)]
        for b in np.nonzero(indices == n)[0]:  # block column n (blocks above it): column c
            ent += [(int(b), i, c) for i in range(3)]
    E = np.array(sorted(set(ent) - keep), dtype=np.int64).reshape(-1, 3)
    at = (E[:, 0], E[:, 1], E[:, 2])
    saved = data[at].copy()
    data[at] = 0.0
    try:
        yield Ku
    finally:
        data[at] = saved


def default_pins(nodes: np.ndarray) -> np.ndarray:
    """Six DOFs (3-2-1) that remove the rigid-body modes, far apart for conditioning."""
    a = int(np.argmin(nodes[:, 0]))
    b = int(np.argmax(nodes[:, 0]))
    ab = nodes[b] - nodes[a]
    d = np.cross(nodes - nodes[a], ab / np.linalg.norm(ab))
    c = int(np.argmax(np.linalg.norm(d, axis=1)))
    tang = np.cross(ab, nodes[c] - nodes[a])
    comp = int(np.argmax(np.abs(tang)))
    axis = int(np.argmax(np.abs(ab)))
    return np.array([3 * a, 3 * a + 1, 3 * a + 2] + [3 * b + k for k in range(3) if k != axis] + [3 * c + comp])


@dataclass
class Solution:
    """Displacements U (ndofs, nrhs), support multipliers rho (m, nrhs), facts."""

    U: np.ndarray
    rho: np.ndarray
    info: dict = field(default_factory=dict)


def solve_constrained(
    Ku: sp.bsr_matrix,
    F: np.ndarray,
    C: np.ndarray | None,
    nodes: np.ndarray,
    solver: str = "auto",
    pins: np.ndarray | None = None,
    analysis: Analysis | None = None,
    overwrite_F: bool = False,
) -> Solution:
    """Solve K u = f + Cᵀρ, C u = 0 for every column of F.

    K, given as its upper block triangle (:func:`assembly.stiffness`; the pins are applied in
    place while it is factored and restored after), is singular with the rigid-body modes R of
    the nodes (N, 3) as its null space; the rows of C (m, n) are the supports' work-conjugate
    functionals (m >= 6, C R of rank 6), ρ the support forces. With C None (m = 0) every f must be
    self-equilibrated and the rigid-body part of u is removed. ``pins``: the six DOFs
    held while factoring (default 3-2-1 at far-apart nodes); the answer does not depend
    on them, which is what makes the supports free of rigid-body modes and of over-
    constraint. ``analysis``: PARDISO's analysis of ``Ku``'s pattern, started while it was
    assembled (:func:`start_analysis`); used by solver "auto". ``overwrite_F``: F (column-major
    float64) may become the solver's right-hand side, its values lost: one copy of the loads
    less at the peak of memory (the factor's), 77 MB on the CVT axle.
    """
    n = Ku.shape[0]
    F = F.reshape(n, -1)
    t0 = time.perf_counter()
    R = rigid_modes(nodes)
    pins = default_pins(nodes) if pins is None else np.asarray(pins)
    Rp = R[pins]
    if np.linalg.cond(Rp) > 1e8:
        raise RuntimeError("pin selection does not remove the rigid-body modes")
    if analysis is not None and (solver != "auto" or not analysis.matches(Ku)):
        _discard(analysis)
        analysis = None
    release_freed_heap()  # the factor is the peak of memory: the assembly's freed temporaries out first
    with pinned(Ku, pins) as Kp:  # restored after the solves (PARDISO may refine against it)
        S = _factor(Kp, R, solver, analysis)
        t_factor = time.perf_counter() - t0
        t0 = time.perf_counter()
        try:
            U, rho, m = _solve(S, F, C, R, pins, overwrite_F)  # frees S once it has solved
        finally:
            info = _solver_info(S)
            S.free()
    info.update(
        {"pins": pins.tolist(), "constraints": m, "timings": {"factor": t_factor, "solve": time.perf_counter() - t0}}
    )
    return Solution(U=U, rho=rho, info=info)


def release_freed_heap() -> bool:
    """Give the C heap's free pages back to the operating system (glibc's ``malloc_trim``);
    whether it could. glibc keeps freed blocks below its mmap threshold (which rises to 32 MB
    as large arrays are freed) in the heap: on the CVT axle the assembly's temporaries kept
    130-190 MB resident through PARDISO's factorisation, the peak of memory (2.44-2.56 -> 2.39 GB,
    benchmarks/HISTORY.md). False (nothing done) off glibc.

    >>> import platform
    >>> release_freed_heap() == (platform.libc_ver()[0] == "glibc")
    True
    """
    try:
        trim = ctypes.CDLL(None).malloc_trim
    except (OSError, AttributeError, TypeError):
        return False
    trim.argtypes = [ctypes.c_size_t]
    trim(0)
    return True


def _discard(analysis: Analysis) -> None:
    try:
        analysis.result().free()
    except PardisoTooLarge:
        pass


def _factor(Kp: sp.bsr_matrix, R: np.ndarray, solver: str, analysis: Analysis | None = None):
    """PARDISO on the (pinned) blocks if it loads and its factor fits ("auto"), else AMG-CG."""
    if analysis is not None:
        try:
            S = analysis.result()
        except PardisoTooLarge as e:
            return _amg_instead(Kp, R, e)
        checkpoint("fe:factor")
        S.factor()
        return S
    if solver == "auto" and pardiso_available():
        try:
            return _Pardiso(blocks_of(Kp), memory_limit=_memory_limit())
        except PardisoTooLarge as e:
            return _amg_instead(Kp, R, e)  # the factor would not fit: AMG-CG instead
    elif solver == "pardiso":
        return _Pardiso(blocks_of(Kp))
    elif solver == "pardiso-single":
        return _Pardiso(blocks_of(Kp), single=True)
    return _AMG(full_from_upper(Kp), R)


def _amg_instead(Kp, R, why: PardisoTooLarge) -> "_AMG":
    """AMG-CG where PARDISO's factor would not fit, with the reason kept for the results (say so)."""
    S = _AMG(full_from_upper(Kp), R)
    S.fallback = (
        f"{why}: solved by pyamg smoothed aggregation + CG instead of the direct solver "
        f"(much slower; a coarser --mesh needs less memory)"
    )
    return S


def _solver_info(S) -> dict:
    info = {"solver": S.name}
    if isinstance(S, _AMG):
        info["cg_iterations"] = S.iterations
        if getattr(S, "fallback", None):
            info["fallback"] = S.fallback
    else:
        info["factor_memory_GB"] = round(S.memory_bytes / 1e9, 3)
        info["analysis_s"] = round(S.analysis_s, 3)
        if S.single:
            info["refinement_steps"] = S.refinement
    return info


def _rhs(F: np.ndarray, cols: int, overwrite: bool) -> np.ndarray:
    """The column-major right-hand sides: F itself when it may be overwritten and fits."""
    if overwrite and cols == F.shape[1] and F.dtype == np.float64 and F.flags.f_contiguous:
        return F
    B = np.empty((F.shape[0], cols), order="F")
    B[:, : F.shape[1]] = F
    return B


def _solve(S, F: np.ndarray, C: np.ndarray | None, R: np.ndarray, pins: np.ndarray, overwrite: bool = False):
    """(U, rho, m): the displacements and support multipliers of every column of F, one
    pinned solve of all right-hand sides (see :func:`solve_constrained`). Frees S once it has
    solved: the factor is the largest thing in memory, and U is built after it."""
    if C is None or len(C) == 0:
        res = R.T @ F
        scale = np.abs(F).sum(axis=0).max() * np.abs(R).max() + 1e-300
        if np.abs(res).max() > 1e-8 * scale:
            raise RuntimeError("unsupported model with unbalanced loads (a rigid-body mode is loaded)")
        B = _rhs(F, F.shape[1], overwrite)
        B[pins] = 0.0
        U = S.solve(B)
        del B
        S.free()
        U -= R @ np.linalg.lstsq(R.T @ R, R.T @ U, rcond=None)[0]
        return U, np.zeros((0, F.shape[1])), 0
    Gm = C @ R  # (m, 6)
    sv = np.linalg.svd(Gm, compute_uv=False)
    if len(sv) < 6 or sv[-1] < 1e-9 * sv[0]:
        raise RuntimeError("the supports leave a rigid-body mode free")
    m, k = len(C), F.shape[1]
    Nul = _null(Gm.T)  # (m, m-6): self-equilibrated reaction sets
    rho0 = -np.linalg.pinv(Gm.T) @ (R.T @ F)
    Ct = C.T
    # the equilibrated loads and the redundant reaction sets, built column-major (PARDISO's order)
    B = _rhs(F, k + Nul.shape[1], overwrite)
    B[:, :k] += Ct @ rho0
    if Nul.shape[1]:
        B[:, k:] = Ct @ Nul
    B[pins] = 0.0
    sol = S.solve(B)
    del B
    S.free()
    U0, W = sol[:, :k], sol[:, k:]
    Amat = np.hstack([C @ W, Gm]) if Nul.shape[1] else Gm
    coef = (
        np.linalg.solve(Amat, -(C @ U0))
        if Amat.shape[0] == Amat.shape[1]
        else np.linalg.lstsq(Amat, -(C @ U0), rcond=None)[0]
    )
    beta, alpha = coef[: Nul.shape[1]], coef[Nul.shape[1] :]
    U = U0 + R @ alpha
    rho = rho0
    if Nul.shape[1]:
        U += W @ beta
        rho = rho0 + Nul @ beta
    return U, rho, m


def _null(A: np.ndarray, rtol: float = 1e-10) -> np.ndarray:
    u, s, vt = np.linalg.svd(A)
    rank = int((s > rtol * s[0]).sum())
    return vt[rank:].T.copy()
