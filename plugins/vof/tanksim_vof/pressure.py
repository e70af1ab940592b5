"""Projection: exact variable-density solve (:class:`ExactProjection`, default in 2-D) or the
Dodd-Ferrante pressure split with a fast constant-coefficient DCT solve (:class:`SplitProjection`,
default in 3-D where a sparse LU per step is too slow). The variable-density system is solved
by multigrid-preconditioned CG (:mod:`tanksim_vof.multigrid`, 2-D default) or a sparse LU.

Continuity (eq. 26) is enforced by projecting the predicted velocity u*:

    u^{n+1} = u* - dt (1/rho) grad p^{n+1},   div u^{n+1} = 0.

With rho jumping by ~830 between liquid and air, the exact projection needs a
variable-coefficient Poisson solve whose matrix changes every step (refactoring
it costs ~15 ms on 128x56). Dodd & Ferrante (J. Comput. Phys. 273, 2014,
"A fast pressure-correction method for incompressible two-fluid flows") split

    (1/rho) grad p^{n+1}  ->  (1/rho0) grad p^{n+1} + (1/rho - 1/rho0) grad p_hat,
    p_hat = p^n + (dt_n / dt_{n-1}) (p^n - p^{n-1}),   rho0 = min(rho_L, rho_air),

so that p^{n+1} solves the constant-coefficient problem

    lap p^{n+1} = (rho0 / dt) div( u* - dt (1/rho_f - 1/rho0) grad p_hat )

with homogeneous Neumann walls. On the uniform MAC grid the five/seven-point
Neumann Laplacian is diagonalised by the type-2 DCT (scipy.fft.dctn), one
forward and one inverse transform per step (eigenvalues
-(4/h^2) sin^2(pi k / 2n) per axis). The projected field is discretely
divergence-free to round-off whatever p_hat is, which the Weymouth-Yue VOF
needs for exact volume conservation. In a hydrostatic state p^{n+1} = p_hat and
the split is exact, so the balanced-force property is kept.

The pressure felt by the liquid is ``P = p_hat + (rho_f / rho0) (p^{n+1} - p_hat)``
(its face gradient over rho_f is what the update applies); in the air P = p.
:func:`effective_pressure` returns the cell-centred P used for the wall loads,
with the gauge of ``p^{n+1} - p_hat`` fixed by its mean over the air.

Cut cells (:mod:`tanksim_vof.cutcells`, exact projection only): every face coefficient is
multiplied by the face's aperture a and the divergence is that of the open fluxes,
``sum_f a_f u_f A_f / V``; solid cells are decoupled (unit diagonal, p = 0) and each
compartment (cut off from the others by its bulkheads) gets its own null-space pin and a
right-hand side of zero mean over its open cells. Closed faces (a = 0) keep u = 0.
"""

from __future__ import annotations

import numpy as np
import scipy.fft
from numba import njit

from .faces import unit_offsets


class NeumannPoissonDCT:
    """Direct solver of lap p = rhs on the cell-centred grid with zero-flux walls (zero-mean p)."""

    def __init__(self, shape, spacing):
        lam = np.zeros(shape)
        for ax, (n, hh) in enumerate(zip(shape, spacing)):
            k = np.arange(n)
            lam_ax = -(4.0 / hh ** 2) * np.sin(np.pi * k / (2.0 * n)) ** 2
            sh = [1, 1, 1]
            sh[ax] = n
            lam = lam + lam_ax.reshape(sh)
        lam[0, 0, 0] = 1.0
        self.inv_lam = 1.0 / lam
        self.inv_lam[0, 0, 0] = 0.0
        self.axes = tuple(ax for ax, n in enumerate(shape) if n > 1)

    def solve(self, rhs: np.ndarray, out: np.ndarray) -> np.ndarray:
        """Write the solution into ``out`` and return it; ``rhs`` (float64, C-contiguous) is
        overwritten (the transforms run in its memory)."""
        hat = scipy.fft.dctn(rhs, type=2, norm="ortho", axes=self.axes, workers=1, overwrite_x=True)
        hat *= self.inv_lam
        res = scipy.fft.idctn(hat, type=2, norm="ortho", axes=self.axes, workers=1, overwrite_x=True)
        np.copyto(out, res)
        return out


@njit(cache=True)
def face_gradient_update(ax, q, p, rho, inv_rho0, dt, h):
    """q <- q - dt (1/rho_f - inv_rho0) dp/dx_ax on the interior faces of axis ax.

    inv_rho0 = 1/rho0 gives the Dodd-Ferrante split predictor (p = p_hat), inv_rho0 = 0 the
    variable-density projection correction."""
    fs = q.shape
    e0, e1, e2 = unit_offsets(ax)
    # the interior faces only: index 1 .. n_ax - 1 along ax (the walls' normal velocity stays 0)
    for i in range(e0, fs[0] - e0):
        for j in range(e1, fs[1] - e1):
            for k in range(e2, fs[2] - e2):
                rho_f = 0.5 * (rho[i - e0, j - e1, k - e2] + rho[i, j, k])
                q[i, j, k] -= dt * (1.0 / rho_f - inv_rho0) * (p[i, j, k] - p[i - e0, j - e1, k - e2]) / h[ax]


@njit(cache=True)
def correct(ax, q, p, rho0, dt, h):
    """q <- q - (dt / rho0) dp/dx_ax on the interior faces of axis ax."""
    fs = q.shape
    c = dt / (rho0 * h[ax])
    e0, e1, e2 = unit_offsets(ax)
    for i in range(e0, fs[0] - e0):
        for j in range(e1, fs[1] - e1):
            for k in range(e2, fs[2] - e2):
                q[i, j, k] -= c * (p[i, j, k] - p[i - e0, j - e1, k - e2])


@njit(cache=True)
def divergence(u, v, w, h, out):
    """Cell divergence of the face velocities [1/s]."""
    nx, ny, nz = out.shape
    for i in range(nx):
        for j in range(ny):
            for k in range(nz):
                out[i, j, k] = ((u[i + 1, j, k] - u[i, j, k]) / h[0] + (v[i, j + 1, k] - v[i, j, k]) / h[1]
                                + (w[i, j, k + 1] - w[i, j, k]) / h[2])


@njit(cache=True)
def divergence_cut(u, v, w, ax, ay, az, h, out):
    """Cell divergence of the open face fluxes, sum_f a_f u_f A_f / V [1/s] (apertures ax, ay, az)."""
    nx, ny, nz = out.shape
    for i in range(nx):
        for j in range(ny):
            for k in range(nz):
                out[i, j, k] = ((ax[i + 1, j, k] * u[i + 1, j, k] - ax[i, j, k] * u[i, j, k]) / h[0]
                                + (ay[i, j + 1, k] * v[i, j + 1, k] - ay[i, j, k] * v[i, j, k]) / h[1]
                                + (az[i, j, k + 1] * w[i, j, k + 1] - az[i, j, k] * w[i, j, k]) / h[2])


def close_faces(velocities, geometry):
    """Zero the velocity on the closed faces (aperture 0) of a cut-cell geometry, in place (a collapsed
    axis has only closed outer faces: nothing changes there)."""
    for ax, q in enumerate(velocities):
        q *= geometry.open_mask[ax]


@njit(cache=True)
def effective_pressure(p, phat, rho, f, rho0, out):
    """Cell pressure felt by each phase [Pa]: p + (rho/rho0 - 1) (delta - delta_air), delta = p - p_hat."""
    nx, ny, nz = p.shape
    sa = 0.0
    sd = 0.0
    for i in range(nx):
        for j in range(ny):
            for k in range(nz):
                wa = 1.0 - f[i, j, k]
                sa += wa
                sd += wa * (p[i, j, k] - phat[i, j, k])
    dref = sd / sa if sa > 0.0 else 0.0
    for i in range(nx):
        for j in range(ny):
            for k in range(nz):
                d = p[i, j, k] - phat[i, j, k]
                out[i, j, k] = p[i, j, k] + (rho[i, j, k] / rho0 - 1.0) * (d - dref)


class _Projection:
    """State shared by the projections of one grid: p^n, p^{n-1}, p_hat [Pa], the previous dt [s]."""

    def __init__(self, grid, rho0):
        self.h = grid.spacing
        self.rho0 = float(rho0)
        self.div = np.zeros(grid.shape)
        self.p = np.zeros(grid.shape)
        self.p_old = np.zeros(grid.shape)
        self.phat = np.zeros(grid.shape)
        self.dt_old = None
        self.flat_axis = grid.flat_axis  # the 2-D grid's one-cell axis (no velocity component), -1 in 3-D

    def set_pressure(self, p):
        """Start from the pressure field p [Pa] (p^n = p^{n-1} = p_hat = p, zero mean)."""
        p = p - p.mean()
        self.p = p.copy()
        self.p_old = p.copy()
        self.phat = p.copy()


class SplitProjection(_Projection):
    """The Dodd-Ferrante projection for one grid: keeps p^n, p^{n-1} and the previous dt."""

    def __init__(self, grid, rho0):
        super().__init__(grid, rho0)
        self.poisson = NeumannPoissonDCT(grid.shape, self.h)

    def set_pressure(self, p):
        """Start from the pressure field p [Pa] (p^n = p^{n-1} = p); forget the previous dt."""
        super().set_pressure(p)
        self.dt_old = None

    def project(self, u, v, w, rho, dt):
        """Project u, v, w (in place, holding u*) with densities rho at t^{n+1}; returns p^{n+1}."""
        ratio = 1.0 if self.dt_old is None else dt / self.dt_old
        # phat = p + ratio (p - p_old), in place (same operations, same rounding)
        np.subtract(self.p, self.p_old, out=self.phat)
        self.phat *= ratio
        self.phat += self.p
        for ax, q in enumerate((u, v, w)):
            if ax == self.flat_axis:
                continue
            face_gradient_update(ax, q, self.phat, rho, 1.0 / self.rho0, dt, self.h)
        divergence(u, v, w, self.h, self.div)
        self.div *= self.rho0 / dt
        # p^{n-1} is no longer needed: its buffer receives p^{n+1}
        p_new = self.poisson.solve(self.div, self.p_old)
        for ax, q in enumerate((u, v, w)):
            if ax == self.flat_axis:
                continue
            correct(ax, q, p_new, self.rho0, dt, self.h)
        self.p_old = self.p
        self.p = p_new
        self.dt_old = dt
        return p_new


class ExactProjection(_Projection):
    """Exact variable-density projection: div((1/rho_f) grad p) = div(u*) / dt, Neumann walls.

    ``method="lu"`` (option ``solver="exact"``) factorises; ``method="mgcg"`` (option
    ``solver="mgcg"``, the 2-D default) uses the multigrid-preconditioned CG of
    :mod:`tanksim_vof.multigrid` on the same system (relative residual 1e-11 in 2-D, 1e-9 in 3-D,
    started from the previous pressure; ~4x faster on 128x56). The
    five/seven-point matrix has face coefficients 1/rho_f, rho_f = (rho_L + rho_R)/2,
    and changes with the interface every step. Because every interface face changes
    its coefficient by up to the density ratio each step, a factorisation of an
    earlier step's matrix has one outlying eigenvalue per changed face and is a
    poor preconditioner; measured on 128x56, refactoring with a symmetric
    minimum-degree ordering (SuperLU ``MMD_AT_PLUS_A``, ``SymmetricMode``) costs
    ~8 ms and the solve ~0.3 ms, with a relative residual ~1e-12, so the matrix is
    factorised every step and solved directly. The Neumann null space is removed by
    ``A + c e0 e0^T`` (for a compatible right-hand side the solution satisfies every
    original equation), the solution shifted to zero mean. The projected velocity
    is then divergence-free to ~1e-12 relative, and a level liquid at rest is
    hydrostatic to round-off (balanced force).
    """

    def __init__(self, grid, rho0, method="lu", geometry=None):
        import scipy.sparse as sp
        self._sp = sp
        self.method = method
        self.geometry = geometry
        if method == "mgcg":
            from .multigrid import MultigridPCG
            self.mg = MultigridPCG(grid.shape, grid.spacing, geometry=geometry)
        super().__init__(grid, rho0)
        self.grid = grid
        self._b = np.zeros(grid.shape)
        self.factorizations = 0
        #: PCG iterations summed over the solves (method "mgcg")
        self.iterations = 0
        self._pattern()

    def _pattern(self):
        shape = self.grid.shape
        N = int(np.prod(shape))
        idx = np.arange(N).reshape(shape)
        rows, cols = [], []
        self._pairs = []
        for ax in range(3):
            if shape[ax] < 2:
                continue
            sl_lo = [slice(None)] * 3
            sl_hi = [slice(None)] * 3
            sl_lo[ax] = slice(0, -1)
            sl_hi[ax] = slice(1, None)
            a = idx[tuple(sl_lo)].ravel()
            b = idx[tuple(sl_hi)].ravel()
            self._pairs.append((ax, tuple(sl_lo), tuple(sl_hi)))
            rows += [a, b, a, b]
            cols += [b, a, a, b]
        self._pins = np.array([0])
        if self.geometry is not None:
            # one pin per compartment (its first open cell) and a unit diagonal on every solid cell
            geo = self.geometry
            label = np.where(geo.theta > 0.0, np.broadcast_to(geo.compartment[:, None, None], shape), -1).ravel()
            self._label = label
            self._pins = np.array([int(np.argmax(label == c)) for c in np.unique(label[label >= 0])])
            self._solid = np.flatnonzero(label < 0)
            rows.append(self._solid)
            cols.append(self._solid)
            self._apert = [geo.apertures[ax][tuple(slice(1, -1) if a == ax else slice(None) for a in range(3))].ravel()
                           for ax, _, _ in self._pairs]
        rows.append(self._pins)
        cols.append(self._pins)
        self._rows = np.concatenate(rows)
        self._cols = np.concatenate(cols)
        self.N = N

    def _matrix(self, rho):
        """The SPD matrix -div((1/rho_f) grad) + c e0 e0^T (CSC)."""
        vals = []
        dmax = 0.0
        for n, (ax, lo, hi) in enumerate(self._pairs):
            coef = ((2.0 / (rho[lo] + rho[hi])) / self.h[ax] ** 2).ravel()
            if self.geometry is not None:
                coef = coef * self._apert[n]
            vals += [-coef, -coef, coef, coef]
            dmax = max(dmax, float(coef.max()))
        if self.geometry is not None:
            vals.append(np.full(len(self._solid), dmax))
        vals.append(np.full(len(self._pins), 2.0 * len(self._pairs) * dmax))
        return self._sp.csc_matrix((np.concatenate(vals), (self._rows, self._cols)), shape=(self.N, self.N))

    def project(self, u, v, w, rho, dt):
        import scipy.sparse.linalg as spla
        if self.geometry is not None:
            return self._project_cut(u, v, w, rho, dt, spla)
        divergence(u, v, w, self.h, self.div)
        if self.method == "mgcg":
            b = self._b
            np.multiply(self.div, -float(np.prod(self.h)) / dt, out=b)
            b -= b.mean()
            # start from p^n in the buffer of p^{n-1} (no longer needed), which becomes p^{n+1}
            p = self.p_old
            np.copyto(p, self.p)
            self.iterations += self.mg.solve(rho, b, p)
            self.factorizations += 1
        else:
            A = self._matrix(rho)
            b = -(self.div / dt).ravel()
            b -= b.mean()
            lu = spla.splu(A, permc_spec="MMD_AT_PLUS_A", options=dict(SymmetricMode=True))
            self.factorizations += 1
            p = lu.solve(b).reshape(rho.shape)
        p -= p.mean()
        for ax, q in enumerate((u, v, w)):
            if ax == self.flat_axis:
                continue
            face_gradient_update(ax, q, p, rho, 0.0, dt, self.h)
        self.p_old = self.p
        self.p = p
        self.phat = p
        self.dt_old = dt
        return p

    def _project_cut(self, u, v, w, rho, dt, spla):
        """The projection with apertures (sparse LU or MG-CG): zero-mean right-hand side per compartment."""
        geo = self.geometry
        ax, ay, az = geo.apertures
        divergence_cut(u, v, w, ax, ay, az, self.h, self.div)
        b = -(self.div / dt).ravel()
        label = self._label
        b[label < 0] = 0.0
        for c in range(len(self._pins)):
            sel = label == c
            b[sel] -= b[sel].mean()
        if self.method == "mgcg":
            # scaled by the cell volume as the multigrid's operator; started from p^n in p^{n-1}'s buffer
            b *= float(np.prod(self.h))
            p = self.p_old
            np.copyto(p, self.p)
            self.mg.solve(rho, b.reshape(rho.shape), p)
        else:
            lu = spla.splu(self._matrix(rho), permc_spec="MMD_AT_PLUS_A", options=dict(SymmetricMode=True))
            p = lu.solve(b).reshape(rho.shape)
        self.factorizations += 1
        p[geo.theta <= 0.0] = 0.0
        for n, q in enumerate((u, v, w)):  # a collapsed axis has no interior face: no update
            face_gradient_update(n, q, p, rho, 0.0, dt, self.h)
        close_faces((u, v, w), geo)
        self.p_old = self.p
        self.p = p
        self.phat = p
        self.dt_old = dt
        return p
