"""Variable-density pressure Poisson solve by multigrid-preconditioned conjugate gradients.

The exact projection (:class:`tanksim_vof.pressure.ExactProjection`) solves, on the
cell-centred grid with zero-flux walls,

    sum_faces T_f (p_c - p_nb) = b_c,   T_f = A_f / (h rho_f)   (cell-volume scaled),

a symmetric positive semi-definite system (constants in its null space) whose
coefficients jump by the density ratio (~830) across the interface and change
every step. A factorisation per step costs ~8-10 ms on 128x56; this module
instead uses conjugate gradients preconditioned by one symmetric multigrid
V-cycle (Tatebe, "The multigrid preconditioned conjugate gradient method", 1993):

- coarsening by 2 along every axis whose cell count is even and >= 4 (semi-
  coarsening otherwise), piecewise-constant prolongation P and restriction P^T,
  and the exact Galerkin coarse operator P^T A P, which for this stencil is the
  same five/seven-point form with each coarse face coefficient the *sum* of the
  fine face coefficients it covers (robust to coefficient jumps: the coarse
  operator sees the liquid/air transmissibilities as they are);
- smoothing: one forward lexicographic Gauss-Seidel sweep before and one
  backward sweep after the coarse correction (a symmetric preconditioner, as CG
  requires), the coarse correction scaled by ``omega`` = 1.8 (over-correction, which
  piecewise-constant aggregation needs: Braess, 1995; 14 instead of 34 iterations on
  128x56); the coarsest level (<= 128 cells, or where no axis can be halved) is
  solved directly by a Cholesky factorisation with one cell pinned (band Cholesky in
  lexicographic order, half-bandwidth ny nz);
- the null space is handled by keeping the right-hand side and the preconditioned
  residuals at zero mean.

Cut cells (``geometry``, :mod:`tanksim_vof.cutcells`): every fine face coefficient is multiplied
by its aperture; a solid cell has no coefficient at all (its x stays 0), each compartment is its
own null space (the right-hand side and the preconditioned residuals are kept at zero mean over
each compartment's open cells), and the coarsest matrix gets one pin per connected part and a
unit diagonal on every empty row.

The solve starts from the previous pressure and stops at a relative residual ``rtol`` of |b|:
by default 1e-11 on a 2-D grid (:data:`RTOL_2D`; the projected velocity divergence-free to about
the same relative level as with the direct solve) and 1e-9 on a 3-D grid, box or cut cells
(:data:`RTOL_3D`). On the 64x24x28 benchmark case (``benchmarks/bench_vof.py``) 1e-9 takes 17.6
instead of 21.5 iterations per step; the peak and mean force over 2 s agree with the 1e-11 run to
7e-13 and 2e-13 relative and the volume error is 1.4e-13 (4.4e-13 at 1e-11);
``plugins/vof/tests/test_vof_mg_tolerance.py`` checks the divergence, the volume and the loads
against a 1e-11 run. 2-D grids keep 1e-11 and so their results: the 128x56 x-z case's violent late
phase amplifies any round-off change of the solve (eight-lane partial sums in the dot products alone
took it from 4080 to 4886 steps and moved its mean force by 2e-4).

Implementation: the level hierarchy lives in flat buffers and each solve is three numba
calls (:mod:`tanksim_vof.mgkernels`: the coefficients of every level, the coarsest
factorisation, every PCG iteration with its V-cycles and deflations), with no Python
per iteration and no allocation per step; the pre-smoothing sweep (from zero) restricts
its residual in the same pass. On a 3-D grid the PCG iterations run on numba's threads
(:mod:`tanksim_vof.mgplanes`: Gauss-Seidel in two blocks of x-planes, plane-wise sums; results
independent of the thread count; 1.3-1.5x faster per solve than the lexicographic iteration on 2
threads, captured and synthetic 64x24x28 systems, the same iterations). ``fused=False`` keeps
the earlier level-by-level Python driver with a dense LAPACK Cholesky as a reference: the same iterations and the same
solution to round-off, ~3x slower per iteration on 128x56 and ~2.4x on 64x24x28 as measured
on a loaded machine (benchmarks/bench_multigrid.py).
"""

from __future__ import annotations

import numpy as np
import scipy.linalg

from tanksim.fluid.contract import FluidBackendError
from tanksim.validation import require_in_range

from . import mgkernels as K
from .mgplanes import block_levels, pcg_solve_blocks
from .mgkernels import (apply_operator, coarsen_coefficients, cg_update, dot, fine_coefficients, gauss_seidel,
                        inverse_diagonal, prolong_add, restrict_residual)

COARSEST_CELLS = 128
RTOL_2D = 1e-11
"""Default relative residual of a 2-D grid's solve (one axis of one cell)."""
RTOL_3D = 1e-9
"""Default relative residual of a 3-D grid's solve: each decade of rtol costs ~2 of ~20 iterations there."""


class _Level:
    """One level's arrays: views into the flat buffers of :mod:`tanksim_vof.mgkernels` (face coefficients,
    inverse diagonal, right-hand side and solution)."""

    def __init__(self, shape, faces, cells):
        self.shape = shape
        self.tx, self.ty, self.tz = faces
        self.b, self.x, self.dinv = cells
        self.ratio = None  # (r0, r1, r2) to the next coarser level


def _hierarchy(shape):
    """The level shapes and the ratios between them (coarsest: <= COARSEST_CELLS or no axis halvable)."""
    shapes, ratios = [tuple(shape)], []
    while int(np.prod(shapes[-1])) > COARSEST_CELLS:
        r = tuple(2 if (n % 2 == 0 and n >= 4) else 1 for n in shapes[-1])
        if r == (1, 1, 1):
            break
        ratios.append(r)
        shapes.append(tuple(n // q for n, q in zip(shapes[-1], r)))
    return shapes, ratios + [(1, 1, 1)]


class MultigridPCG:
    """MG-preconditioned CG for one grid shape; ``solve(rho, b, x0)`` per step.

    ``rtol``: the relative residual |b - A x| / |b| at which a solve stops (None: :data:`RTOL_2D` or
    :data:`RTOL_3D` by the grid's dimension).

    ``fused=True`` (default) runs each solve in three numba calls (:mod:`tanksim_vof.mgkernels`:
    coefficients, coarsest band Cholesky, every PCG iteration); ``fused=False`` drives the same
    V-cycle level by level from Python with a dense coarsest Cholesky (the reference, for comparison).
    """

    def __init__(self, shape, spacing, rtol=None, max_iter=200, sweeps=1, omega=1.8, geometry=None, fused=True):
        self.sweeps = int(sweeps)
        self.omega = float(omega)
        self.h = np.asarray(spacing, dtype=float)
        if rtol is None:
            rtol = RTOL_2D if min(shape) == 1 else RTOL_3D
        require_in_range("rtol", rtol, 1e-16, 1e-3)
        self.rtol = float(rtol)
        #: 3-D grids: the fused solve in blocks of planes on numba's threads (:mod:`tanksim_vof.mgplanes`; its
        #: results do not depend on the thread count); 2-D grids keep the lexicographic solve, bit for bit
        self.blocks = min(shape) > 1 and self.sweeps == 1
        self.max_iter = int(max_iter)
        self.fused = bool(fused)
        shapes, ratios = _hierarchy(shape)
        n = len(shapes)
        self._shp = np.array(shapes, dtype=np.int64)
        self._rat = np.array(ratios, dtype=np.int64)
        self._oc = np.zeros(n + 1, dtype=np.int64)
        self._of = np.zeros((3, n + 1), dtype=np.int64)
        for lv, s in enumerate(shapes):
            self._oc[lv + 1] = self._oc[lv] + int(np.prod(s))
            for ax in range(3):
                self._of[ax, lv + 1] = self._of[ax, lv] + int(np.prod(s)) // s[ax] * (s[ax] + 1)
        self._T = [np.zeros(int(self._of[ax, -1])) for ax in range(3)]
        self._B, self._X, self._DINV = (np.zeros(int(self._oc[-1])) for _ in range(3))
        self.levels = []
        for lv, s in enumerate(shapes):
            faces = [self._T[ax][self._of[ax, lv]:self._of[ax, lv + 1]].reshape(
                tuple(m + (a == ax) for a, m in enumerate(s))) for ax in range(3)]
            cells = [c[self._oc[lv]:self._oc[lv + 1]].reshape(s) for c in (self._B, self._X, self._DINV)]
            self.levels.append(_Level(s, faces, cells))
            self.levels[-1].ratio = ratios[lv] if lv < n - 1 else None
        self.iterations = 0
        self.geometry = geometry
        self._apert = (np.zeros((1, 1, 1)),) * 3
        self._label = np.zeros(0, dtype=np.int64)   # no cut cells: one part, every cell
        self._count = np.ones(1)
        if geometry is not None:
            label = np.where(geometry.theta > 0.0, np.broadcast_to(geometry.compartment[:, None, None], shape), -1)
            self._parts = [label == c for c in np.unique(label[label >= 0])]
            self._solid = label < 0
            self._label = np.ascontiguousarray(label.ravel(), dtype=np.int64)
            self._count = np.array([float(p.sum()) for p in self._parts])
            self._apert = tuple(np.ascontiguousarray(a, dtype=float) for a in geometry.apertures)
        self._sums = np.zeros(len(self._count))
        self._coarse_pins = None
        self._pins = np.zeros(0, dtype=np.int64)
        self._empty = np.zeros(0, dtype=np.int64)
        self._r = np.zeros(shape)
        self._z = np.zeros(shape)
        self._q = np.zeros(shape)
        self._d = np.zeros(shape)
        self._tmp = np.zeros(shape[2])  # one line of the backward sweep
        self._tmp2 = np.zeros((2, shape[2]))   # one line per block (mgplanes)
        self._psum = np.zeros(shape[0])   # one sum per x-plane (mgplanes)
        cs = self.levels[-1].shape
        self._coarse_n = int(np.prod(cs))
        self._lb = np.zeros((self._coarse_n, cs[1] * cs[2] + 1))
        self._nblock = block_levels(shapes[:-1]) if self.blocks else 0
        idx = np.arange(self._coarse_n).reshape(cs)
        self._coarse_pairs = []
        for ax, t in enumerate(("tx", "ty", "tz")):
            lo = [slice(None)] * 3
            hi = [slice(None)] * 3
            lo[ax] = slice(0, -1)
            hi[ax] = slice(1, None)
            face = [slice(None)] * 3
            face[ax] = slice(1, cs[ax])
            self._coarse_pairs.append((t, idx[tuple(lo)].ravel(), idx[tuple(hi)].ravel(), tuple(face)))

    def _coarse_matrix(self):
        """The coarsest level's dense matrix, without pins."""
        cl = self.levels[-1]
        n = self._coarse_n
        A = np.zeros((n, n))
        for t, lo, hi, face in self._coarse_pairs:
            v = getattr(cl, t)[face].ravel()
            A[lo, hi] -= v
            A[hi, lo] -= v
            A[lo, lo] += v
            A[hi, hi] += v
        if self.geometry is not None and self._coarse_pins is None:  # the coupling pattern does not change with rho
            import scipy.sparse.csgraph as csgraph
            n_parts, lab = csgraph.connected_components(A != 0.0, directed=False)
            self._coarse_pins = [int(np.argmax(lab == c)) for c in range(n_parts)]
            self._coarse_empty = np.flatnonzero(np.diag(A) == 0.0)
            self._pins = np.array(self._coarse_pins, dtype=np.int64)
            self._empty = np.asarray(self._coarse_empty, dtype=np.int64)
        return A

    def _setup(self, rho):
        L = self.levels
        fine_coefficients(rho, self.h, L[0].tx, L[0].ty, L[0].tz)
        if self.geometry is not None:
            for t, a in zip((L[0].tx, L[0].ty, L[0].tz), self.geometry.apertures):
                t *= a
        for a, c in zip(L[:-1], L[1:]):
            coarsen_coefficients(a.tx, a.ty, a.tz, *a.ratio, c.tx, c.ty, c.tz)
        for a in L[:-1]:
            inverse_diagonal(a.tx, a.ty, a.tz, a.dinv)
        A = self._coarse_matrix()
        big = max(float(np.abs(np.diag(A)).max()), 1e-300)
        if self.geometry is None:
            A[0, 0] += big
        else:
            A[self._coarse_empty, self._coarse_empty] = big
            for q in self._coarse_pins:
                A[q, q] += big
        self._chol = scipy.linalg.cho_factor(A, lower=True, check_finite=False)
    def _vcycle(self, r, z):
        """z = M^{-1} r (one symmetric V-cycle)."""
        L = self.levels
        L[0].b[...] = r
        for lv in range(len(L) - 1):
            a, c = L[lv], L[lv + 1]
            a.x[...] = 0.0
            for _ in range(self.sweeps):
                gauss_seidel(a.tx, a.ty, a.tz, a.dinv, a.b, a.x, False)
            restrict_residual(a.tx, a.ty, a.tz, a.b, a.x, *a.ratio, c.b)
        cl = L[-1]
        cl.x[...] = scipy.linalg.cho_solve(self._chol, cl.b.ravel(), check_finite=False).reshape(cl.shape)
        for lv in range(len(L) - 2, -1, -1):
            a, c = L[lv], L[lv + 1]
            if self.omega != 1.0:
                c.x *= self.omega
            prolong_add(c.x, *a.ratio, a.x)
            for _ in range(self.sweeps):
                gauss_seidel(a.tx, a.ty, a.tz, a.dinv, a.b, a.x, True)
        z[...] = L[0].x
        self._deflate(z)

    def _deflate(self, r):
        """Remove the null space from r in place: its mean (per compartment's open cells with cut cells)."""
        if self.geometry is None:
            r -= r.mean()
            return
        for part in self._parts:
            r[part] -= r[part].mean()
        r[self._solid] = 0.0

    def solve(self, rho, b, x):
        """Solve A(rho) x = b in place on x (the initial guess); b must sum to zero (per compartment with
        cut cells); rho, b, x C-contiguous float64 of the grid's shape. Returns the iterations."""
        if not self.fused:
            return self._solve_levels(rho, b, x)
        T = self._T
        K.setup_coefficients(rho, self.h, *self._apert, self.geometry is not None, self._shp, self._rat, self._of,
                             self._oc, T[0], T[1], T[2], self._DINV)
        if self.geometry is not None and self._coarse_pins is None:
            self._coarse_matrix()
        K.factor_coarse(self._shp, self._of, T[0], T[1], T[2], self._pins, self._empty, self._lb)
        if self.blocks:
            it = pcg_solve_blocks(self._shp, self._rat, self._of, self._oc, T[0], T[1], T[2], self._DINV, self._B,
                                  self._X, self._lb, self._label, self._count, self._sums, self.omega, self._tmp,
                                  self._tmp2, b, x, self._r, self._z, self._q, self._d, self._psum, self.rtol,
                                  self.max_iter, self._nblock)
        else:
            it = K.pcg_solve(self._shp, self._rat, self._of, self._oc, T[0], T[1], T[2], self._DINV, self._B,
                             self._X, self._lb, self._label, self._count, self._sums, self.omega, self.sweeps,
                             self._tmp, b, x, self._r, self._z, self._q, self._d, self.rtol, self.max_iter)
        if it < 0:
            self._fail(b)
        self.iterations = it
        return it

    def _solve_levels(self, rho, b, x):
        """The reference path: the same PCG driven level by level from Python."""
        self._setup(rho)
        lv = self.levels[0]
        r, z, q, d = self._r, self._z, self._q, self._d
        apply_operator(lv.tx, lv.ty, lv.tz, x, q)
        np.subtract(b, q, out=r)
        self._deflate(r)
        bnorm = float(np.sqrt(dot(b, b)))
        tol = self.rtol * bnorm if bnorm > 0.0 else 1e-300
        if float(np.sqrt(dot(r, r))) <= tol:
            self.iterations = 0
            return 0
        self._vcycle(r, z)
        d[...] = z
        rz = dot(r, z)
        for it in range(1, self.max_iter + 1):
            apply_operator(lv.tx, lv.ty, lv.tz, d, q)
            alpha = rz / dot(d, q)
            if cg_update(x, r, d, q, alpha) <= tol * tol:
                self.iterations = it
                return it
            self._vcycle(r, z)
            rz_new = dot(r, z)
            d *= rz_new / rz
            d += z
            rz = rz_new
        self._fail(b)

    def _fail(self, b):
        r = self._r
        bnorm = float(np.sqrt(dot(b, b)))
        worst = tuple(int(i) for i in np.unravel_index(int(np.argmax(np.abs(r))), r.shape))
        raise FluidBackendError(f"multigrid PCG did not converge: residual {np.linalg.norm(r) / bnorm:.2e} of "
                                f"|b| after {self.max_iter} iterations (rtol {self.rtol:.1e}), largest in "
                                f"cell {worst}")
