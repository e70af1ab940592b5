"""The 3-D multigrid PCG on numba's threads: Gauss-Seidel in two blocks of x-planes, plane-wise sums.

The lexicographic Gauss-Seidel sweep of :mod:`tanksim_vof.mgkernels` is one dependency chain through
the grid. Here the planes i of a level are split into two blocks, [0, m - 1) and [m, nx) with m even,
and the separator plane m - 1 between them: the forward sweep runs both blocks side by side (each
ascending i, j, k; neither touches the other in the seven-point stencil), then the separator; the
backward sweep is the exact reverse order (the separator, then both blocks descending), so the V-cycle
stays a symmetric preconditioner, as CG requires. It is lexicographic Gauss-Seidel in another cell
order, and as good a smoother: on the 64x24x28 benchmark case it takes as many iterations (17.6 per
step). The pre-smoothing sweep from zero restricts its residual in the same pass
(:func:`block_zero_restrict`, as :func:`tanksim_vof.mgkernels.gs_zero_restrict`).

CG's vector operations run by x-planes, each reduction summed per plane (ascending j, k) and the
plane sums added in ascending i. Which thread takes which block or plane never changes a number: the
results are bit-identical run to run and on any number of threads (``numba.set_num_threads``; a
sweep's workers run one each). They differ from the lexicographic solve by round-off within the
solve's tolerance (another order of the same sweeps); 2-D grids keep the lexicographic solve, and so
their results bit for bit. The plane sweeps repeat the lexicographic kernels' loops rather than share
per-cell or per-line helpers with them (:mod:`tanksim_vof.mgflat` says why: numba's reference counts).
"""

from __future__ import annotations

import numpy as np
from numba import njit, prange

from .mgkernels import _cells, _faces, band_solve, deflate, gs_backward, gs_zero_restrict, operator_fast, prolong_fast

BLOCK_MIN_CELLS = 4096
"""Levels of at least this many cells (and four planes) are swept in blocks; coarser ones
lexicographically (too small to share out)."""


def block_levels(shapes) -> int:
    """How many leading levels of the hierarchy ``shapes`` are swept in blocks."""
    n = 0
    for s in shapes:
        if s[0] < 4 or s[0] * s[1] * s[2] < BLOCK_MIN_CELLS:
            break
        n += 1
    return n


@njit(cache=True, inline="always")
def _separator(nx):
    """The separator plane m - 1 of the two blocks [0, m - 1) and [m, nx): m the even number nearest nx / 2
    (even: a coarse plane of a ratio-2 coarsening never straddles the blocks), nx >= 4."""
    return 2 * ((nx + 2) // 4) - 1


@njit(cache=True, inline="always")
def _plane_zero_restrict(tx, ty, tz, dinv, b, x, r0, r1, r2, rc, i, lo):
    """The forward update of plane i of the block starting at plane ``lo`` from x = 0 (its later
    neighbours still 0), each update adding T_f x_c to the coarse residual of its earlier neighbours
    in the block (those that used 0 for it; see :func:`tanksim_vof.mgkernels.gs_zero_restrict`)."""
    nx, ny, nz = x.shape
    s0, s1, s2 = r0 - 1, r1 - 1, r2 - 1
    I = i >> s0
    Iw = (i - 1) >> s0 if i > 0 else 0
    for j in range(ny):
        J = j >> s1
        Js = (j - 1) >> s1 if j > 0 else 0
        xprev = 0.0
        for k in range(nz):
            s = b[i, j, k]
            if i > lo:
                s += tx[i, j, k] * x[i - 1, j, k]
            if j > 0:
                s += ty[i, j, k] * x[i, j - 1, k]
            s += tz[i, j, k] * xprev
            xn = s * dinv[i, j, k]
            x[i, j, k] = xn
            xprev = xn
            if i > lo:
                rc[Iw, J, k >> s2] += tx[i, j, k] * xn
            if j > 0:
                rc[I, Js, k >> s2] += ty[i, j, k] * xn
            if k > 0:
                rc[I, J, (k - 1) >> s2] += tz[i, j, k] * xn


@njit(cache=True, inline="always")
def _separator_zero_restrict(tx, ty, tz, dinv, b, x, r0, r1, r2, rc, i):
    """The separator plane's forward update (both neighbour planes final, its later (j, k) neighbours
    0), adding T_f x_c to the coarse residuals of both neighbour planes and of its earlier (j, k) ones."""
    nx, ny, nz = x.shape
    s0, s1, s2 = r0 - 1, r1 - 1, r2 - 1
    I = i >> s0
    Iw = (i - 1) >> s0
    Ie = (i + 1) >> s0
    for j in range(ny):
        J = j >> s1
        Js = (j - 1) >> s1 if j > 0 else 0
        xprev = 0.0
        for k in range(nz):
            s = b[i, j, k] + tx[i, j, k] * x[i - 1, j, k] + tx[i + 1, j, k] * x[i + 1, j, k]
            if j > 0:
                s += ty[i, j, k] * x[i, j - 1, k]
            s += tz[i, j, k] * xprev
            xn = s * dinv[i, j, k]
            x[i, j, k] = xn
            xprev = xn
            K = k >> s2
            rc[Iw, J, K] += tx[i, j, k] * xn
            rc[Ie, J, K] += tx[i + 1, j, k] * xn
            if j > 0:
                rc[I, Js, K] += ty[i, j, k] * xn
            if k > 0:
                rc[I, J, (k - 1) >> s2] += tz[i, j, k] * xn


@njit(cache=True, parallel=True)
def block_zero_restrict(tx, ty, tz, dinv, b, x, r0, r1, r2, rc):
    """One forward Gauss-Seidel sweep from x = 0 in block order and rc = P^T (b - A x) in the same pass:
    the planes [0, m - 1) and [m, nx) side by side (one task each, ascending i, j, k), then the
    separator plane m - 1. Every cell of x is written, so x need not be zeroed first."""
    nx = x.shape[0]
    sep = _separator(nx)
    rc[:] = 0.0
    for blk in prange(2):
        lo = 0 if blk == 0 else sep + 1
        hi = sep if blk == 0 else nx
        for i in range(lo, hi):
            _plane_zero_restrict(tx, ty, tz, dinv, b, x, r0, r1, r2, rc, i, lo)
    _separator_zero_restrict(tx, ty, tz, dinv, b, x, r0, r1, r2, rc, sep)


@njit(cache=True, inline="always")
def _plane_backward2(tx, ty, tz, dinv, b, x, i, tmp):
    """:func:`_plane_backward` with each line in two passes (:func:`tanksim_vof.mgkernels.gs_backward`'s
    halved dependency chain); ``tmp``: one line (nz)."""
    nx, ny, nz = x.shape
    for j in range(ny - 1, -1, -1):
        for k in range(nz):
            s = b[i, j, k]
            if i < nx - 1:
                s += tx[i + 1, j, k] * x[i + 1, j, k]
            if i > 0:
                s += tx[i, j, k] * x[i - 1, j, k]
            if j < ny - 1:
                s += ty[i, j + 1, k] * x[i, j + 1, k]
            if j > 0:
                s += ty[i, j, k] * x[i, j - 1, k]
            if k > 0:
                s += tz[i, j, k] * x[i, j, k - 1]
            tmp[k] = s
        xprev = 0.0
        k = nz - 1
        while k >= 1:
            d1 = dinv[i, j, k]
            d0 = dinv[i, j, k - 1]
            a1 = tmp[k] * d1
            c1 = tz[i, j, k + 1] * d1
            a0 = tmp[k - 1] * d0
            c0 = tz[i, j, k] * d0
            x1 = a1 + c1 * xprev
            xprev = (a0 + c0 * a1) + (c0 * c1) * xprev
            x[i, j, k] = x1
            x[i, j, k - 1] = xprev
            k -= 2
        if k == 0:
            d0 = dinv[i, j, 0]
            x[i, j, 0] = tmp[0] * d0 + (tz[i, j, 1] * d0) * xprev


@njit(cache=True, parallel=True)
def block_backward(tx, ty, tz, dinv, b, x, tmp):
    """The reverse of :func:`block_zero_restrict`'s order: the separator, then both blocks side by
    side, descending i, j, k. ``tmp``: (2, nz) lines."""
    nx = x.shape[0]
    sep = _separator(nx)
    _plane_backward2(tx, ty, tz, dinv, b, x, sep, tmp[0])
    for blk in prange(2):
        lo = 0 if blk == 0 else sep + 1
        hi = sep if blk == 0 else nx
        for i in range(hi - 1, lo - 1, -1):
            _plane_backward2(tx, ty, tz, dinv, b, x, i, tmp[blk])


@njit(cache=True, parallel=True)
def prolong_planes(xc, omega, r0, r1, r2, x):
    """x += omega P xc (piecewise constant; r_ax in 1, 2), by planes."""
    nx, ny, nz = x.shape
    s0, s1, s2 = r0 - 1, r1 - 1, r2 - 1
    for i in prange(nx):
        I = i >> s0
        for j in range(ny):
            J = j >> s1
            for k in range(nz):
                x[i, j, k] += omega * xc[I, J, k >> s2]


@njit(cache=True, parallel=True)
def operator_dot_planes(tx, ty, tz, x, out, psum):
    """out = A x and returns x . out (plane sums ``psum``, nx, added in ascending i)."""
    nx, ny, nz = x.shape
    for i in prange(nx):
        acc = 0.0
        for j in range(ny):
            for k in range(nz):
                xc = x[i, j, k]
                s = 0.0
                if i < nx - 1:
                    s += tx[i + 1, j, k] * (xc - x[i + 1, j, k])
                if i > 0:
                    s += tx[i, j, k] * (xc - x[i - 1, j, k])
                if j < ny - 1:
                    s += ty[i, j + 1, k] * (xc - x[i, j + 1, k])
                if j > 0:
                    s += ty[i, j, k] * (xc - x[i, j - 1, k])
                if k < nz - 1:
                    s += tz[i, j, k + 1] * (xc - x[i, j, k + 1])
                if k > 0:
                    s += tz[i, j, k] * (xc - x[i, j, k - 1])
                out[i, j, k] = s
                acc += xc * s
        psum[i] = acc
    return _ordered_sum(psum)


@njit(cache=True, inline="always")
def _ordered_sum(psum):
    t = 0.0
    for i in range(psum.shape[0]):
        t += psum[i]
    return t


@njit(cache=True, parallel=True)
def cg_update_planes(x, r, d, q, alpha, psum):
    """x += alpha d, r -= alpha q; returns |r|^2 (plane sums)."""
    nx, ny, nz = x.shape
    for i in prange(nx):
        acc = 0.0
        for j in range(ny):
            for k in range(nz):
                x[i, j, k] += alpha * d[i, j, k]
                rv = r[i, j, k] - alpha * q[i, j, k]
                r[i, j, k] = rv
                acc += rv * rv
        psum[i] = acc
    return _ordered_sum(psum)


@njit(cache=True, parallel=True)
def plane_sums(a, psum):
    """sum(a) (plane sums)."""
    nx, ny, nz = a.shape
    for i in prange(nx):
        acc = 0.0
        for j in range(ny):
            for k in range(nz):
                acc += a[i, j, k]
        psum[i] = acc
    return _ordered_sum(psum)


@njit(cache=True, parallel=True)
def shift_dot_planes(z, r, m, psum):
    """z -= m; returns r . z (plane sums)."""
    nx, ny, nz = z.shape
    for i in prange(nx):
        acc = 0.0
        for j in range(ny):
            for k in range(nz):
                zv = z[i, j, k] - m
                z[i, j, k] = zv
                acc += r[i, j, k] * zv
        psum[i] = acc
    return _ordered_sum(psum)


@njit(cache=True, parallel=True)
def dot_planes(a, b, psum):
    """a . b (plane sums)."""
    nx, ny, nz = a.shape
    for i in prange(nx):
        acc = 0.0
        for j in range(ny):
            for k in range(nz):
                acc += a[i, j, k] * b[i, j, k]
        psum[i] = acc
    return _ordered_sum(psum)


@njit(cache=True, parallel=True)
def direction_update(d, z, beta):
    """d = d beta + z, by planes."""
    for i in prange(d.shape[0]):
        d[i] = d[i] * beta + z[i]


@njit(cache=True)
def deflate_dot_planes(z, r, label, count, sums, psum):
    """z minus its null-space part; returns r . z (plane sums)."""
    if label.shape[0] != 0:
        deflate(z.ravel(), label, count, sums)
        return dot_planes(r, z, psum)
    m = plane_sums(z, psum) / z.size
    return shift_dot_planes(z, r, m, psum)


@njit(cache=True)
def vcycle_blocks(shp, rat, of, oc, TX, TY, TZ, DINV, B, X, lb, omega, tmp, tmp2, r, z, nblock):
    """z = M^{-1} r: one symmetric V-cycle (:func:`tanksim_vof.mgkernels.vcycle`, one sweep each side),
    the levels lv < ``nblock`` swept in blocks and on threads (``tmp2``: two lines), the coarser ones
    lexicographically (``tmp``: one line)."""
    nlev = shp.shape[0]
    for lv in range(nlev - 1):
        b = r if lv == 0 else _cells(B, oc, shp, lv)
        x = z if lv == 0 else _cells(X, oc, shp, lv)
        tx = _faces(TX, of, shp, lv, 0)
        ty = _faces(TY, of, shp, lv, 1)
        tz = _faces(TZ, of, shp, lv, 2)
        dinv = _cells(DINV, oc, shp, lv)
        rc = _cells(B, oc, shp, lv + 1)
        if lv < nblock:
            block_zero_restrict(tx, ty, tz, dinv, b, x, rat[lv, 0], rat[lv, 1], rat[lv, 2], rc)
        else:
            x[:] = 0.0
            gs_zero_restrict(tx, ty, tz, dinv, b, x, rat[lv, 0], rat[lv, 1], rat[lv, 2], rc)
    cl = nlev - 1
    if cl == 0:
        band_solve(lb, r.ravel(), z.ravel())
    else:
        band_solve(lb, _cells(B, oc, shp, cl).ravel(), _cells(X, oc, shp, cl).ravel())
    for lv in range(nlev - 2, -1, -1):
        b = r if lv == 0 else _cells(B, oc, shp, lv)
        x = z if lv == 0 else _cells(X, oc, shp, lv)
        tx = _faces(TX, of, shp, lv, 0)
        ty = _faces(TY, of, shp, lv, 1)
        tz = _faces(TZ, of, shp, lv, 2)
        dinv = _cells(DINV, oc, shp, lv)
        xc = _cells(X, oc, shp, lv + 1)
        if lv < nblock:
            prolong_planes(xc, omega, rat[lv, 0], rat[lv, 1], rat[lv, 2], x)
            block_backward(tx, ty, tz, dinv, b, x, tmp2)
        else:
            prolong_fast(xc, omega, rat[lv, 0], rat[lv, 1], rat[lv, 2], x)
            gs_backward(tx, ty, tz, dinv, b, x, tmp)


@njit(cache=True)
def pcg_solve_blocks(shp, rat, of, oc, TX, TY, TZ, DINV, B, X, lb, label, count, sums, omega, tmp, tmp2,
                     b, x, r, z, q, d, psum, rtol, max_iter, nblock):
    """:func:`tanksim_vof.mgkernels.pcg_solve` with :func:`vcycle_blocks` and CG's vector operations by
    planes (``psum``: one sum per fine plane). Returns the iterations, or -1 without convergence."""
    tx = _faces(TX, of, shp, 0, 0)
    ty = _faces(TY, of, shp, 0, 1)
    tz = _faces(TZ, of, shp, 0, 2)
    operator_fast(tx, ty, tz, x, q)
    rf, bf, qf = r.ravel(), b.ravel(), q.ravel()
    for n in range(rf.shape[0]):
        rf[n] = bf[n] - qf[n]
    deflate(rf, label, count, sums)
    bnorm = np.sqrt(dot_planes(b, b, psum))
    tol = rtol * bnorm if bnorm > 0.0 else 1e-300
    if np.sqrt(dot_planes(r, r, psum)) <= tol:
        return 0
    vcycle_blocks(shp, rat, of, oc, TX, TY, TZ, DINV, B, X, lb, omega, tmp, tmp2, r, z, nblock)
    rz = deflate_dot_planes(z, r, label, count, sums, psum)
    d[:] = z
    for it in range(1, max_iter + 1):
        alpha = rz / operator_dot_planes(tx, ty, tz, d, q, psum)
        rr = cg_update_planes(x, r, d, q, alpha, psum)
        if rr <= tol * tol:
            return it
        vcycle_blocks(shp, rat, of, oc, TX, TY, TZ, DINV, B, X, lb, omega, tmp, tmp2, r, z, nblock)
        rz_new = deflate_dot_planes(z, r, label, count, sums, psum)
        direction_update(d, z, rz_new / rz)
        rz = rz_new
    return -1
