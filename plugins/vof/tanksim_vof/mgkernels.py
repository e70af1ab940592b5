"""Numba kernels of the multigrid-preconditioned CG (:mod:`tanksim_vof.multigrid`).

Per-level kernels (face coefficients, Gauss-Seidel, restriction, prolongation, operator; the
reference path uses the plain ones, the fused path the ``*_fast`` ones, :func:`gs_zero_restrict`
and :func:`gs_backward`, which give the same sums or differ at round-off) and the fused solver:
the whole hierarchy lives in flat buffers (``TX``, ``TY``, ``TZ`` face coefficients, ``B``, ``X``,
``DINV`` cell values), level ``l`` at offsets ``oc[l]`` (cells) and ``of[ax, l]`` (faces of axis ax)
with shape ``shp[l]`` and coarsening ratio ``rat[l]`` to level l + 1, so that one call sets up the
coefficients (:func:`setup_coefficients`), one factorises the coarsest level (:func:`factor_coarse`,
a band Cholesky in lexicographic order, half-bandwidth ny nz) and one runs every PCG iteration
(:func:`pcg_solve`) with no Python in between and no allocation. Every sum runs in one thread in
index order: the results do not depend on the thread count or the CPU and are bit-identical run to
run. 3-D grids run the same hierarchy with :mod:`tanksim_vof.mgplanes`'s threaded iteration.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .mgflat import (gs_backward_xz, gs_backward_yz, gs_zero_restrict_xz, gs_zero_restrict_yz, operator_dot_xz,
                     operator_dot_yz)


@njit(cache=True, error_model="numpy")  # rho > 0: no zero-division check, so the loops vectorise
def fine_coefficients(rho, h, tx, ty, tz):
    """Face coefficients T = V / (h_ax^2 rho_f) of the finest level (walls: 0); rho_f arithmetic."""
    nx, ny, nz = rho.shape
    vol = h[0] * h[1] * h[2]
    cx = vol / (h[0] * h[0])
    cy = vol / (h[1] * h[1])
    cz = vol / (h[2] * h[2])
    tx[:] = 0.0
    ty[:] = 0.0
    tz[:] = 0.0
    for i in range(1, nx):
        for j in range(ny):
            for k in range(nz):
                tx[i, j, k] = cx * 2.0 / (rho[i - 1, j, k] + rho[i, j, k])
    for i in range(nx):
        for j in range(1, ny):
            for k in range(nz):
                ty[i, j, k] = cy * 2.0 / (rho[i, j - 1, k] + rho[i, j, k])
    for i in range(nx):
        for j in range(ny):
            for k in range(1, nz):
                tz[i, j, k] = cz * 2.0 / (rho[i, j, k - 1] + rho[i, j, k])


@njit(cache=True)
def coarsen_coefficients(tx, ty, tz, r0, r1, r2, cx, cy, cz):
    """Galerkin coarse face coefficients: sums of the fine ones (r_ax = 2 if axis ax is halved, else 1)."""
    nx, ny, nz = cx.shape[0] - 1, cy.shape[1] - 1, cz.shape[2] - 1
    cx[:] = 0.0
    cy[:] = 0.0
    cz[:] = 0.0
    for I in range(1, nx):
        for J in range(ny):
            for K in range(nz):
                s = 0.0
                for b in range(r1):
                    for c in range(r2):
                        s += tx[I * r0, J * r1 + b, K * r2 + c]
                cx[I, J, K] = s
    for I in range(nx):
        for J in range(1, ny):
            for K in range(nz):
                s = 0.0
                for a in range(r0):
                    for c in range(r2):
                        s += ty[I * r0 + a, J * r1, K * r2 + c]
                cy[I, J, K] = s
    for I in range(nx):
        for J in range(ny):
            for K in range(1, nz):
                s = 0.0
                for a in range(r0):
                    for b in range(r1):
                        s += tz[I * r0 + a, J * r1 + b, K * r2]
                cz[I, J, K] = s


@njit(cache=True, inline="always")
def _operator_cell(tx, ty, tz, x, i, j, k):
    """(A x) at cell (i, j, k): sum_f T_f (x_c - x_nb) (a wall face's T is 0; its neighbour index is clamped)."""
    nx, ny, nz = x.shape
    xc = x[i, j, k]
    s = tx[i + 1, j, k] * (xc - x[min(i + 1, nx - 1), j, k]) + tx[i, j, k] * (xc - x[max(i - 1, 0), j, k])
    s += ty[i, j + 1, k] * (xc - x[i, min(j + 1, ny - 1), k]) + ty[i, j, k] * (xc - x[i, max(j - 1, 0), k])
    s += tz[i, j, k + 1] * (xc - x[i, j, min(k + 1, nz - 1)]) + tz[i, j, k] * (xc - x[i, j, max(k - 1, 0)])
    return s


@njit(cache=True)
def apply_operator(tx, ty, tz, x, out):
    """out = A x, (A x)_c = sum_f T_f (x_c - x_nb)."""
    nx, ny, nz = x.shape
    for i in range(nx):
        for j in range(ny):
            for k in range(nz):
                out[i, j, k] = _operator_cell(tx, ty, tz, x, i, j, k)


@njit(cache=True, error_model="numpy")
def inverse_diagonal(tx, ty, tz, dinv):
    """dinv = 1 / sum_f T_f per cell (every cell has at least one interior face)."""
    nx, ny, nz = dinv.shape
    for i in range(nx):
        for j in range(ny):
            for k in range(nz):
                d = tx[i + 1, j, k] + tx[i, j, k] + ty[i, j + 1, k] + ty[i, j, k] + tz[i, j, k + 1] + tz[i, j, k]
                dinv[i, j, k] = 1.0 / d if d > 0.0 else 0.0


@njit(cache=True, inline="always")
def _gs_cell(tx, ty, tz, dinv, b, x, i, j, k):
    s = b[i, j, k]
    t = tx[i + 1, j, k]
    if t != 0.0:
        s += t * x[i + 1, j, k]
    t = tx[i, j, k]
    if t != 0.0:
        s += t * x[i - 1, j, k]
    t = ty[i, j + 1, k]
    if t != 0.0:
        s += t * x[i, j + 1, k]
    t = ty[i, j, k]
    if t != 0.0:
        s += t * x[i, j - 1, k]
    t = tz[i, j, k + 1]
    if t != 0.0:
        s += t * x[i, j, k + 1]
    t = tz[i, j, k]
    if t != 0.0:
        s += t * x[i, j, k - 1]
    x[i, j, k] = s * dinv[i, j, k]


@njit(cache=True)
def gauss_seidel(tx, ty, tz, dinv, b, x, backward):
    """One lexicographic Gauss-Seidel sweep on A x = b (forward, or backward for the post-smoother)."""
    nx, ny, nz = x.shape
    if backward:
        for i in range(nx - 1, -1, -1):
            for j in range(ny - 1, -1, -1):
                for k in range(nz - 1, -1, -1):
                    _gs_cell(tx, ty, tz, dinv, b, x, i, j, k)
    else:
        for i in range(nx):
            for j in range(ny):
                for k in range(nz):
                    _gs_cell(tx, ty, tz, dinv, b, x, i, j, k)


@njit(cache=True)
def dot(a, b):
    """sum(a * b) over two C-contiguous arrays of one shape, in one thread in index order. Not BLAS:
    its dot products run threaded above ~1e4 elements (every 3-D grid), which on a busy machine
    spins (a 64x24x28 step measured 10x slower) and makes the sum depend on the thread count."""
    af = a.ravel()
    bf = b.ravel()
    s = 0.0
    for n in range(af.shape[0]):
        s += af[n] * bf[n]
    return s


@njit(cache=True)
def cg_update(x, r, d, q, alpha):
    """x += alpha d, r -= alpha q; returns |r|^2."""
    xf = x.ravel()
    rf = r.ravel()
    df = d.ravel()
    qf = q.ravel()
    s = 0.0
    for n in range(xf.shape[0]):
        xf[n] += alpha * df[n]
        rf[n] -= alpha * qf[n]
        s += rf[n] * rf[n]
    return s


@njit(cache=True)
def restrict_residual(tx, ty, tz, b, x, r0, r1, r2, rc):
    """rc = P^T (b - A x): fine residuals summed over each coarse cell's children."""
    nx, ny, nz = x.shape
    rc[:] = 0.0
    for i in range(nx):
        for j in range(ny):
            for k in range(nz):
                rc[i // r0, j // r1, k // r2] += b[i, j, k] - _operator_cell(tx, ty, tz, x, i, j, k)


@njit(cache=True)
def prolong_add(xc, r0, r1, r2, x):
    """x += P xc (piecewise constant)."""
    nx, ny, nz = x.shape
    for i in range(nx):
        for j in range(ny):
            for k in range(nz):
                x[i, j, k] += xc[i // r0, j // r1, k // r2]




@njit(cache=True)
def gs_sweep(tx, ty, tz, dinv, b, x, backward):
    """:func:`gauss_seidel` with the neighbour just updated kept in a register and added last (the
    sweep's dependency chain; a wall face has T = 0, so it adds 0 at the first cell) and index tests
    in place of the coefficient tests: ~1.5x faster, the same sum in the forward sweep."""
    nx, ny, nz = x.shape
    if backward:
        for i in range(nx - 1, -1, -1):
            for j in range(ny - 1, -1, -1):
                xprev = 0.0
                for k in range(nz - 1, -1, -1):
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
                    s += tz[i, j, k + 1] * xprev
                    xprev = s * dinv[i, j, k]
                    x[i, j, k] = xprev
    else:
        for i in range(nx):
            for j in range(ny):
                xprev = 0.0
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
                    if k < nz - 1:
                        s += tz[i, j, k + 1] * x[i, j, k + 1]
                    s += tz[i, j, k] * xprev
                    xprev = s * dinv[i, j, k]
                    x[i, j, k] = xprev

@njit(cache=True)
def restrict_fast(tx, ty, tz, b, x, r0, r1, r2, rc):
    """:func:`restrict_residual` with shifts for the coarse index (r_ax in 1, 2) and index tests."""
    nx, ny, nz = x.shape
    s0, s1, s2 = r0 - 1, r1 - 1, r2 - 1
    rc[:] = 0.0
    for i in range(nx):
        I = i >> s0
        for j in range(ny):
            J = j >> s1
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
                rc[I, J, k >> s2] += b[i, j, k] - s

@njit(cache=True)
def prolong_fast(xc, omega, r0, r1, r2, x):
    """x += omega P xc (piecewise constant; r_ax in 1, 2)."""
    nx, ny, nz = x.shape
    s0, s1, s2 = r0 - 1, r1 - 1, r2 - 1
    for i in range(nx):
        I = i >> s0
        for j in range(ny):
            J = j >> s1
            for k in range(nz):
                x[i, j, k] += omega * xc[I, J, k >> s2]

@njit(cache=True)
def operator_fast(tx, ty, tz, x, out):
    """out = A x: :func:`apply_operator` with index tests in place of clamped indices (the same sums)."""
    nx, ny, nz = x.shape
    for i in range(nx):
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

@njit(cache=True)
def gs_backward(tx, ty, tz, dinv, b, x, tmp):
    """The backward sweep of :func:`gs_sweep`, each line in two passes: the terms of the other lines and
    of x[k - 1] gathered in ascending k into tmp (nz), then the recurrence x_k = a_k + c_k x_{k+1} in
    descending k two cells per step (x_{k-1} = (a_{k-1} + c_{k-1} a_k) + c_{k-1} c_k x_{k+1}), which
    halves the dependency chain that bounds the sweep; equal to one descending pass to round-off,
    measured ~1.3x (64x24x28) to ~1.9x (128x56) faster."""
    nx, ny, nz = x.shape
    for i in range(nx - 1, -1, -1):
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
            while k >= 1:  # cells k and k - 1 from x_{k+1} (xprev)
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


@njit(cache=True)
def gs_zero_restrict(tx, ty, tz, dinv, b, x, r0, r1, r2, rc):
    """One forward Gauss-Seidel sweep from x = 0 and rc = P^T (b - A x) in the same pass (r_ax in 1, 2).

    After the sweep a cell's residual is sum_f T_f x_nb over its later neighbours only (the earlier ones
    entered its update with their final values, the later ones were 0): each update adds T_f x_c to
    the coarse residual of its three earlier neighbours, which saves the residual pass."""
    nx, ny, nz = x.shape
    s0, s1, s2 = r0 - 1, r1 - 1, r2 - 1
    rc[:] = 0.0
    for i in range(nx):
        I = i >> s0
        Iw = (i - 1) >> s0 if i > 0 else 0
        for j in range(ny):
            J = j >> s1
            Js = (j - 1) >> s1 if j > 0 else 0
            xprev = 0.0
            for k in range(nz):
                s = b[i, j, k]
                if i > 0:
                    s += tx[i, j, k] * x[i - 1, j, k]
                if j > 0:
                    s += ty[i, j, k] * x[i, j - 1, k]
                s += tz[i, j, k] * xprev
                xn = s * dinv[i, j, k]
                x[i, j, k] = xn
                xprev = xn
                if i > 0:
                    rc[Iw, J, k >> s2] += tx[i, j, k] * xn
                if j > 0:
                    rc[I, Js, k >> s2] += ty[i, j, k] * xn
                if k > 0:
                    rc[I, J, (k - 1) >> s2] += tz[i, j, k] * xn


@njit(cache=True, inline="always")
def _cells(buf, oc, shp, lv):
    """Level lv's cell array (a view into the flat buffer)."""
    return buf[oc[lv]:oc[lv + 1]].reshape((shp[lv, 0], shp[lv, 1], shp[lv, 2]))


@njit(cache=True, inline="always")
def _faces(buf, of, shp, lv, ax):
    """Level lv's face coefficients of axis ax (a view, shape n + 1 along ax)."""
    return buf[of[ax, lv]:of[ax, lv + 1]].reshape((shp[lv, 0] + (ax == 0), shp[lv, 1] + (ax == 1),
                                                   shp[lv, 2] + (ax == 2)))


@njit(cache=True, inline="always")
def _scale(t, a):
    tf = t.ravel()
    af = a.ravel()
    for n in range(tf.shape[0]):
        tf[n] *= af[n]


@njit(cache=True)
def setup_coefficients(rho, h, apx, apy, apz, cut, shp, rat, of, oc, TX, TY, TZ, DINV):
    """Every level's face coefficients (the fine ones times the apertures if ``cut``) and the inverse
    diagonals of all but the coarsest level."""
    nlev = shp.shape[0]
    tx = _faces(TX, of, shp, 0, 0)
    ty = _faces(TY, of, shp, 0, 1)
    tz = _faces(TZ, of, shp, 0, 2)
    fine_coefficients(rho, h, tx, ty, tz)
    if cut:
        _scale(tx, apx)
        _scale(ty, apy)
        _scale(tz, apz)
    for lv in range(nlev - 1):
        coarsen_coefficients(_faces(TX, of, shp, lv, 0), _faces(TY, of, shp, lv, 1), _faces(TZ, of, shp, lv, 2),
                             rat[lv, 0], rat[lv, 1], rat[lv, 2], _faces(TX, of, shp, lv + 1, 0),
                             _faces(TY, of, shp, lv + 1, 1), _faces(TZ, of, shp, lv + 1, 2))
        inverse_diagonal(_faces(TX, of, shp, lv, 0), _faces(TY, of, shp, lv, 1), _faces(TZ, of, shp, lv, 2),
                         _cells(DINV, oc, shp, lv))


@njit(cache=True)
def factor_coarse(shp, of, TX, TY, TZ, pins, empty, lb):
    """Band Cholesky factor lb[c, d] = L[c, c - d] of the coarsest matrix (half-bandwidth ny nz).

    No cut cells (``pins`` empty): cell 0 pinned by adding the largest diagonal; otherwise that
    diagonal is added on every pin (one per connected part) and set on every empty row."""
    lv = shp.shape[0] - 1
    nx, ny, nz = shp[lv, 0], shp[lv, 1], shp[lv, 2]
    tx = _faces(TX, of, shp, lv, 0)
    ty = _faces(TY, of, shp, lv, 1)
    tz = _faces(TZ, of, shp, lv, 2)
    w = lb.shape[1] - 1
    lb[:] = 0.0
    for i in range(nx):  # the lower band of A: lb[c, d] = A[c, c - d]
        for j in range(ny):
            for k in range(nz):
                c = (i * ny + j) * nz + k
                lb[c, 0] = tx[i, j, k] + tx[i + 1, j, k] + ty[i, j, k] + ty[i, j + 1, k] + tz[i, j, k] + tz[i, j, k + 1]
                if i > 0:
                    lb[c, ny * nz] -= tx[i, j, k]
                if j > 0:
                    lb[c, nz] -= ty[i, j, k]
                if k > 0:
                    lb[c, 1] -= tz[i, j, k]
    n = lb.shape[0]
    big = 1e-300
    for c in range(n):
        big = max(big, abs(lb[c, 0]))
    if pins.shape[0] == 0:
        lb[0, 0] += big
    else:
        for c in empty:
            lb[c, 0] = big
        for c in pins:
            lb[c, 0] += big
    for i in range(n):
        for j in range(max(0, i - w), i + 1):
            s = lb[i, i - j]
            for k in range(max(0, i - w), j):  # L[j, k] = 0 for k < j - w
                s -= lb[i, i - k] * lb[j, j - k]
            if j == i:
                lb[i, 0] = np.sqrt(s)
            else:
                lb[i, i - j] = s / lb[j, 0]


@njit(cache=True)
def band_solve(lb, b, x):
    """x = (L L^T)^{-1} b with the band factor of :func:`factor_coarse` (b, x flat)."""
    n, w = lb.shape[0], lb.shape[1] - 1
    for i in range(n):
        s = b[i]
        for k in range(max(0, i - w), i):
            s -= lb[i, i - k] * x[k]
        x[i] = s / lb[i, 0]
    for i in range(n - 1, -1, -1):
        s = x[i]
        for k in range(i + 1, min(n, i + w + 1)):
            s -= lb[k, k - i] * x[k]
        x[i] = s / lb[i, 0]


@njit(cache=True)
def deflate(rf, label, count, sums):
    """Remove the null space from rf (flat) in place: the mean over each part's cells (label >= 0);
    label -1: rf = 0; label empty (no cut cells): the mean over every cell."""
    if label.shape[0] == 0:  # no cut cells: one part, every cell
        s = 0.0
        for n in range(rf.shape[0]):
            s += rf[n]
        m = s / rf.shape[0]
        for n in range(rf.shape[0]):
            rf[n] -= m
        return
    sums[:] = 0.0
    for n in range(rf.shape[0]):
        c = label[n]
        if c >= 0:
            sums[c] += rf[n]
    for c in range(sums.shape[0]):
        sums[c] /= count[c]
    for n in range(rf.shape[0]):
        c = label[n]
        rf[n] = rf[n] - sums[c] if c >= 0 else 0.0


@njit(cache=True)
def deflate_dot(zf, rf, label, count, sums):
    """:func:`deflate` on zf, then returns rf . zf (flat; in index order), the dot fused into the
    subtraction's pass when there are no cut cells."""
    if label.shape[0] != 0:
        deflate(zf, label, count, sums)
        s = 0.0
        for n in range(zf.shape[0]):
            s += rf[n] * zf[n]
        return s
    m = 0.0
    for n in range(zf.shape[0]):
        m += zf[n]
    m /= zf.shape[0]
    s = 0.0
    for n in range(zf.shape[0]):
        zf[n] -= m
        s += rf[n] * zf[n]
    return s


@njit(cache=True, inline="always")
def _zero_restrict(tx, ty, tz, dinv, b, x, r0, r1, r2, rc):
    """:func:`gs_zero_restrict`, by :mod:`tanksim_vof.mgflat`'s kernel on a 2-D grid (the same numbers)."""
    if x.shape[1] == 1:
        gs_zero_restrict_xz(tx, tz, dinv, b, x, r0, r2, rc)
    elif x.shape[0] == 1:
        gs_zero_restrict_yz(ty, tz, dinv, b, x, r1, r2, rc)
    else:
        gs_zero_restrict(tx, ty, tz, dinv, b, x, r0, r1, r2, rc)


@njit(cache=True, inline="always")
def _backward(tx, ty, tz, dinv, b, x, tmp):
    """:func:`gs_backward`, by :mod:`tanksim_vof.mgflat`'s kernel on a 2-D grid (the same numbers)."""
    if x.shape[1] == 1:
        gs_backward_xz(tx, tz, dinv, b, x, tmp)
    elif x.shape[0] == 1:
        gs_backward_yz(ty, tz, dinv, b, x, tmp)
    else:
        gs_backward(tx, ty, tz, dinv, b, x, tmp)


@njit(cache=True, inline="always")
def _operator_dot(tx, ty, tz, x, out):
    """out = A x and x . out (:func:`dot`'s order): fused on a 2-D grid (:mod:`tanksim_vof.mgflat`)."""
    if x.shape[1] == 1:
        return operator_dot_xz(tx, tz, x, out)
    if x.shape[0] == 1:
        return operator_dot_yz(ty, tz, x, out)
    operator_fast(tx, ty, tz, x, out)
    return dot(x, out)


@njit(cache=True)
def vcycle(shp, rat, of, oc, TX, TY, TZ, DINV, B, X, lb, omega, sweeps, tmp, r, z):
    """z = M^{-1} r: one symmetric V-cycle (level 0 works on r and z themselves)."""
    nlev = shp.shape[0]
    for lv in range(nlev - 1):
        b = r if lv == 0 else _cells(B, oc, shp, lv)
        x = z if lv == 0 else _cells(X, oc, shp, lv)
        tx = _faces(TX, of, shp, lv, 0)
        ty = _faces(TY, of, shp, lv, 1)
        tz = _faces(TZ, of, shp, lv, 2)
        x[:] = 0.0
        dinv = _cells(DINV, oc, shp, lv)
        if sweeps == 1:
            _zero_restrict(tx, ty, tz, dinv, b, x, rat[lv, 0], rat[lv, 1], rat[lv, 2], _cells(B, oc, shp, lv + 1))
        else:
            for _ in range(sweeps):
                gs_sweep(tx, ty, tz, dinv, b, x, False)
            restrict_fast(tx, ty, tz, b, x, rat[lv, 0], rat[lv, 1], rat[lv, 2], _cells(B, oc, shp, lv + 1))
    cl = nlev - 1
    if cl == 0:
        band_solve(lb, r.ravel(), z.ravel())
    else:
        band_solve(lb, _cells(B, oc, shp, cl).ravel(), _cells(X, oc, shp, cl).ravel())
    for lv in range(nlev - 2, -1, -1):
        b = r if lv == 0 else _cells(B, oc, shp, lv)
        x = z if lv == 0 else _cells(X, oc, shp, lv)
        prolong_fast(_cells(X, oc, shp, lv + 1), omega, rat[lv, 0], rat[lv, 1], rat[lv, 2], x)
        dinv = _cells(DINV, oc, shp, lv)
        for _ in range(sweeps):
            _backward(_faces(TX, of, shp, lv, 0), _faces(TY, of, shp, lv, 1), _faces(TZ, of, shp, lv, 2),
                        dinv, b, x, tmp)


@njit(cache=True)
def pcg_solve(shp, rat, of, oc, TX, TY, TZ, DINV, B, X, lb, label, count, sums, omega, sweeps, tmp,
              b, x, r, z, q, d, rtol, max_iter):
    """Solve A x = b in place on x (the initial guess) by V-cycle-preconditioned CG, stopping at
    |r| <= rtol |b|. Returns the iterations, or -1 without convergence after max_iter (r holds the
    last residual). The reductions in index order (:func:`dot`)."""
    tx = _faces(TX, of, shp, 0, 0)
    ty = _faces(TY, of, shp, 0, 1)
    tz = _faces(TZ, of, shp, 0, 2)
    _operator_dot(tx, ty, tz, x, q)
    rf, bf, qf = r.ravel(), b.ravel(), q.ravel()
    for n in range(rf.shape[0]):
        rf[n] = bf[n] - qf[n]
    deflate(r.ravel(), label, count, sums)
    bnorm = np.sqrt(dot(b, b))
    tol = rtol * bnorm if bnorm > 0.0 else 1e-300
    if np.sqrt(dot(r, r)) <= tol:
        return 0
    vcycle(shp, rat, of, oc, TX, TY, TZ, DINV, B, X, lb, omega, sweeps, tmp, r, z)
    rz = deflate_dot(z.ravel(), r.ravel(), label, count, sums)
    d[:] = z
    df, zf = d.ravel(), z.ravel()
    for it in range(1, max_iter + 1):
        alpha = rz / _operator_dot(tx, ty, tz, d, q)
        rr = cg_update(x, r, d, q, alpha)
        if rr <= tol * tol:
            return it
        vcycle(shp, rat, of, oc, TX, TY, TZ, DINV, B, X, lb, omega, sweeps, tmp, r, z)
        rz_new = deflate_dot(z.ravel(), r.ravel(), label, count, sums)
        beta = rz_new / rz
        for n in range(df.shape[0]):
            df[n] = df[n] * beta + zf[n]
        rz = rz_new
    return -1
