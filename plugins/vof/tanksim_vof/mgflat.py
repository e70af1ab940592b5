"""The fused multigrid solve's sweeps and operator on a 2-D grid (one flat axis of one cell).

:func:`tanksim_vof.mgkernels.gs_zero_restrict`, :func:`~tanksim_vof.mgkernels.gs_backward` and
:func:`~tanksim_vof.mgkernels.operator_fast` (with CG's dot) written for the x-z plane (ny = 1) and the y-z plane
(nx = 1): the flat axis's loop and its never-taken index tests dropped, every remaining term added in
the same order, so the results are bit-identical to the 3-D kernels' on the same arrays (a 2-D grid's
numbers stay as they were). Measured on 64x1x28 (the paper study's grid), each kernel alone (best of 7
batches of 3000 calls): 1.1x, 1.4x and 1.7x faster; whole captured solves 1.13-1.5x
(``benchmarks/bench_vof.py``'s docstring). The recurrence of the
backward sweep is written out in each kernel, not shared through an inline helper: arrays passed to a
helper per line or cell cost numba a reference count each time (an operator written with a per-cell
inline stencil measured 29x slower on 64x24x28; a per-line recurrence helper made the backward sweep
1.2x slower).

:func:`operator_dot_xz` / :func:`operator_dot_yz` also return CG's d . A d, summed in the pass that
computes A d, in the index order of :func:`tanksim_vof.mgkernels.dot` (the same number): the sum's
chain of dependent additions runs beside the stencil instead of in a second pass. Captured solves
(the 64x28 grid's first 1.5 s and 128x56's first 0.5 s of the bench case, medians of 7 to 9 rounds, every
solution bit-identical): 64x28 0.350 -> 0.318 ms per solve, 128x56 1.316 -> 1.256 ms. Tried and
dropped (the same numbers, no gain worth the code): two x-lines of the forward sweep side by side
(0.318 -> 0.324 ms on 64x28, 1.25 -> 1.23 ms on 128x56), the CG update fused into the V-cycle's first
sweep (1 %, 3 %), the prolongation fused into the backward sweep (4.8 -> 4.4 us of a 64x28 V-cycle).
What is left of a 64x28 PCG iteration (about 24 us) is mostly chains of dependent operations whose
order fixes the numbers: the sweeps' recurrences, the index-order sums, and the coarsest level's band
substitution (4.6 us of the V-cycle's 14.6).
"""

from __future__ import annotations

from numba import njit


@njit(cache=True)
def gs_zero_restrict_xz(tx, tz, dinv, b, x, r0, r2, rc):
    """gs_zero_restrict on an x-z grid (ny = 1; r_ax in 1, 2)."""
    nx, _, nz = x.shape
    s0, s2 = r0 - 1, r2 - 1
    rc[:] = 0.0
    for i in range(nx):
        I = i >> s0
        Iw = (i - 1) >> s0 if i > 0 else 0
        xprev = 0.0
        for k in range(nz):
            s = b[i, 0, k]
            if i > 0:
                s += tx[i, 0, k] * x[i - 1, 0, k]
            s += tz[i, 0, k] * xprev
            xn = s * dinv[i, 0, k]
            x[i, 0, k] = xn
            xprev = xn
            if i > 0:
                rc[Iw, 0, k >> s2] += tx[i, 0, k] * xn
            if k > 0:
                rc[I, 0, (k - 1) >> s2] += tz[i, 0, k] * xn


@njit(cache=True)
def gs_zero_restrict_yz(ty, tz, dinv, b, x, r1, r2, rc):
    """gs_zero_restrict on a y-z grid (nx = 1; r_ax in 1, 2)."""
    _, ny, nz = x.shape
    s1, s2 = r1 - 1, r2 - 1
    rc[:] = 0.0
    for j in range(ny):
        J = j >> s1
        Js = (j - 1) >> s1 if j > 0 else 0
        xprev = 0.0
        for k in range(nz):
            s = b[0, j, k]
            if j > 0:
                s += ty[0, j, k] * x[0, j - 1, k]
            s += tz[0, j, k] * xprev
            xn = s * dinv[0, j, k]
            x[0, j, k] = xn
            xprev = xn
            if j > 0:
                rc[0, Js, k >> s2] += ty[0, j, k] * xn
            if k > 0:
                rc[0, J, (k - 1) >> s2] += tz[0, j, k] * xn


@njit(cache=True)
def gs_backward_xz(tx, tz, dinv, b, x, tmp):
    """gs_backward on an x-z grid (ny = 1); ``tmp``: one line (nz)."""
    nx, _, nz = x.shape
    for i in range(nx - 1, -1, -1):
        for k in range(nz):
            s = b[i, 0, k]
            if i < nx - 1:
                s += tx[i + 1, 0, k] * x[i + 1, 0, k]
            if i > 0:
                s += tx[i, 0, k] * x[i - 1, 0, k]
            if k > 0:
                s += tz[i, 0, k] * x[i, 0, k - 1]
            tmp[k] = s
        xprev = 0.0
        k = nz - 1
        while k >= 1:
            d1 = dinv[i, 0, k]
            d0 = dinv[i, 0, k - 1]
            a1 = tmp[k] * d1
            c1 = tz[i, 0, k + 1] * d1
            a0 = tmp[k - 1] * d0
            c0 = tz[i, 0, k] * d0
            x1 = a1 + c1 * xprev
            xprev = (a0 + c0 * a1) + (c0 * c1) * xprev
            x[i, 0, k] = x1
            x[i, 0, k - 1] = xprev
            k -= 2
        if k == 0:
            d0 = dinv[i, 0, 0]
            x[i, 0, 0] = tmp[0] * d0 + (tz[i, 0, 1] * d0) * xprev


@njit(cache=True)
def gs_backward_yz(ty, tz, dinv, b, x, tmp):
    """gs_backward on a y-z grid (nx = 1); ``tmp``: one line (nz)."""
    _, ny, nz = x.shape
    for j in range(ny - 1, -1, -1):
        for k in range(nz):
            s = b[0, j, k]
            if j < ny - 1:
                s += ty[0, j + 1, k] * x[0, j + 1, k]
            if j > 0:
                s += ty[0, j, k] * x[0, j - 1, k]
            if k > 0:
                s += tz[0, j, k] * x[0, j, k - 1]
            tmp[k] = s
        xprev = 0.0
        k = nz - 1
        while k >= 1:
            d1 = dinv[0, j, k]
            d0 = dinv[0, j, k - 1]
            a1 = tmp[k] * d1
            c1 = tz[0, j, k + 1] * d1
            a0 = tmp[k - 1] * d0
            c0 = tz[0, j, k] * d0
            x1 = a1 + c1 * xprev
            xprev = (a0 + c0 * a1) + (c0 * c1) * xprev
            x[0, j, k] = x1
            x[0, j, k - 1] = xprev
            k -= 2
        if k == 0:
            d0 = dinv[0, j, 0]
            x[0, j, 0] = tmp[0] * d0 + (tz[0, j, 1] * d0) * xprev


@njit(cache=True)
def operator_dot_xz(tx, tz, x, out):
    """out = A x on an x-z grid (ny = 1), returning x . out summed in index order (the dot of
    :func:`tanksim_vof.mgkernels.dot` in the same pass: its chain of additions overlaps the stencil)."""
    nx, _, nz = x.shape
    d = 0.0
    for i in range(nx):
        for k in range(nz):
            xc = x[i, 0, k]
            s = 0.0
            if i < nx - 1:
                s += tx[i + 1, 0, k] * (xc - x[i + 1, 0, k])
            if i > 0:
                s += tx[i, 0, k] * (xc - x[i - 1, 0, k])
            if k < nz - 1:
                s += tz[i, 0, k + 1] * (xc - x[i, 0, k + 1])
            if k > 0:
                s += tz[i, 0, k] * (xc - x[i, 0, k - 1])
            out[i, 0, k] = s
            d += xc * s
    return d


@njit(cache=True)
def operator_dot_yz(ty, tz, x, out):
    """out = A x on a y-z grid (nx = 1), returning x . out summed in index order (see :func:`operator_dot_xz`)."""
    _, ny, nz = x.shape
    d = 0.0
    for j in range(ny):
        for k in range(nz):
            xc = x[0, j, k]
            s = 0.0
            if j < ny - 1:
                s += ty[0, j + 1, k] * (xc - x[0, j + 1, k])
            if j > 0:
                s += ty[0, j, k] * (xc - x[0, j - 1, k])
            if k < nz - 1:
                s += tz[0, j, k + 1] * (xc - x[0, j, k + 1])
            if k > 0:
                s += tz[0, j, k] * (xc - x[0, j, k - 1])
            out[0, j, k] = s
            d += xc * s
    return d

