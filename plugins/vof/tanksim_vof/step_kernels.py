"""Fused numba kernels of one vof step outside the projection: one call per phase.

Each kernel here computes the same arithmetic, in the same order, as the per-component or
per-field reference kernels it replaces (:func:`tanksim_vof.momentum.predict_component`,
:func:`tanksim_vof.momentum.face_momentum`, :func:`tanksim_vof.momentum.transport_sweep`, the
numpy checks of the backend), so the results are bit-identical; what changes is the cost:

- :func:`predict_all`: the momentum predictor of all solved components in one call. The component
  axis ``ax`` and the stencil direction ``b`` are compile-time constants of inlined helpers (the
  reference kernel branched on them, indexed tuples with them and picked arrays by them in the
  innermost loop), wall faces are zeroed outside the loop, and the 2-D flat axis is skipped;
- :func:`advect_transport`: the VOF sweeps and, after each, the consistent transport of every solved
  component's momentum (box or cut cells) in one call per step; :func:`properties` rho, mu;
- :func:`scan_fields`: the checks after a step (finite fields, fractions in [0, 1], the liquid
  volume) in one pass, without numpy temporaries.

Kernels are ``@njit(cache=True)`` without fastmath (bit-for-bit deterministic), serial: on the
2-core machine a 7168-cell x-z grid is too small for threads to pay. The predictor's face loop, and
the box's VOF sweep kernels it calls (advection, plic, momentum.face_momentum), are written with
``prange`` (a ``range`` here), so that :mod:`tanksim_vof.threads` can compile threaded copies for 3-D
grids, which give the same numbers.
"""

from __future__ import annotations

import math

from numba import njit, prange

from .advection import indicator, sweep, sweep_cut
from .merging import anchor_indicator, redistribute
from .momentum import face_momentum, face_momentum_cut, face_velocity_cut, transport_sweep


@njit(cache=True, inline="always")
def _pick(b, u, v, w):
    if b == 0:
        return u
    if b == 1:
        return v
    return w


@njit(cache=True, inline="always")
def _sel(b, i, j, k):
    if b == 0:
        return i
    if b == 1:
        return j
    return k


@njit(cache=True, inline="always")
def _edges(b, i, j, k, li, lj, lk, nx, ny, nz):
    """Indices of the cells (clamped at the walls) beside the two edges along ``b`` of a face between the
    cells (li, lj, lk) and (i, j, k): the upper edge's two, then the lower edge's two."""
    e0 = 1 if b == 0 else 0
    e1 = 1 if b == 1 else 0
    e2 = 1 if b == 2 else 0
    return (min(i + e0, nx - 1), min(j + e1, ny - 1), min(k + e2, nz - 1),
            min(li + e0, nx - 1), min(lj + e1, ny - 1), min(lk + e2, nz - 1),
            max(i - e0, 0), max(j - e1, 0), max(k - e2, 0),
            max(li - e0, 0), max(lj - e1, 0), max(lk - e2, 0))


@njit(cache=True, inline="always")
def _accumulate(adv, visc, vb, qc, qp, qm, mu_p, mu_m, hb, advect):
    """adv + the upwind advection and visc + the viscous term of one direction (spacing hb [m])."""
    if advect:
        if vb > 0.0:
            adv += vb * (qc - qm) / hb
        else:
            adv += vb * (qp - qc) / hb
    visc += (mu_p * (qp - qc) - mu_m * (qc - qm)) / (hb * hb)
    return adv, visc


@njit(cache=True, inline="always")
def _predict_axis(ax, u, v, w, out, rho, mu, h, ext, sgn, G, alph, om, dt, base, advect):
    """:func:`tanksim_vof.momentum.predict_component` for a constant ``ax`` (same arithmetic)."""
    q = _pick(ax, u, v, w)
    n = rho.shape
    nx, ny, nz = n
    fs = q.shape
    ea0 = 1 if ax == 0 else 0
    ea1 = 1 if ax == 1 else 0
    ea2 = 1 if ax == 2 else 0
    # wall faces (first and last along ax) stay at zero
    na = _sel(ax, n[0], n[1], n[2])
    for s in range(fs[_sel(ax, 1, 0, 0)]):
        for t in range(fs[_sel(ax, 2, 2, 1)]):
            if ax == 0:
                out[0, s, t] = 0.0
                out[na, s, t] = 0.0
            elif ax == 1:
                out[s, 0, t] = 0.0
                out[s, na, t] = 0.0
            else:
                out[s, t, 0] = 0.0
                out[s, t, na] = 0.0
    h0 = h[0]
    h1 = h[1]
    h2 = h[2]
    x0 = 0.5 * ext[0]
    y0 = 0.5 * ext[1]
    z0 = 0.5 * ext[2]
    g_ax = G[ax]
    for i in prange(ea0, fs[0] - ea0):   # a range in the serial kernels; every face on its own
        li = i - ea0
        r0 = (i + (0.0 if ax == 0 else 0.5)) * h0 - x0
        if n[0] == 1:
            r0 = 0.0  # 2-D y-z: the column's centre line (x = 0)
        for j in range(ea1, fs[1] - ea1):
            lj = j - ea1
            r1 = (j + (0.0 if ax == 1 else 0.5)) * h1 - y0
            if n[1] == 1:
                r1 = 0.0
            for k in range(ea2, fs[2] - ea2):
                lk = k - ea2
                qc = q[i, j, k]
                rho_f = 0.5 * (rho[li, lj, lk] + rho[i, j, k])
                adv = 0.0
                visc = 0.0
                # per direction the same block, written out: the direction is then a constant, and the
                # arrays are read where they are named, never bound to a variable in the loop (a numba
                # array variable per face costs an atomic reference count per face)
                # along x
                if ax == 0:
                    vel0 = qc
                else:
                    vel0 = 0.25 * (u[li, lj, lk] + u[li + 1, lj, lk] + u[i, j, k] + u[i + 1, j, k])
                if nx > 1:
                    if ax == 0:
                        qp = q[i + 1, j, k]
                        qm = q[i - 1, j, k]
                        mu_p = mu[i, j, k]
                        mu_m = mu[li, lj, lk]
                    else:
                        qp = sgn[0] * qc if _sel(0, i, j, k) + 1 >= fs[0] else q[i + 1, j, k]
                        qm = sgn[0] * qc if _sel(0, i, j, k) - 1 < 0 else q[i - 1, j, k]
                        c0, c1, c2, d0, d1, d2, c3, c4, c5, d3, d4, d5 = _edges(0, i, j, k, li, lj, lk, nx, ny, nz)
                        mu_p = 0.25 * (mu[i, j, k] + mu[li, lj, lk] + mu[c0, c1, c2] + mu[d0, d1, d2])
                        mu_m = 0.25 * (mu[i, j, k] + mu[li, lj, lk] + mu[c3, c4, c5] + mu[d3, d4, d5])
                    adv, visc = _accumulate(adv, visc, vel0, qc, qp, qm, mu_p, mu_m, h0, advect)
                # along y
                if ax == 1:
                    vel1 = qc
                else:
                    vel1 = 0.25 * (v[li, lj, lk] + v[li, lj + 1, lk] + v[i, j, k] + v[i, j + 1, k])
                if ny > 1:
                    if ax == 1:
                        qp = q[i, j + 1, k]
                        qm = q[i, j - 1, k]
                        mu_p = mu[i, j, k]
                        mu_m = mu[li, lj, lk]
                    else:
                        qp = sgn[1] * qc if _sel(1, i, j, k) + 1 >= fs[1] else q[i, j + 1, k]
                        qm = sgn[1] * qc if _sel(1, i, j, k) - 1 < 0 else q[i, j - 1, k]
                        c0, c1, c2, d0, d1, d2, c3, c4, c5, d3, d4, d5 = _edges(1, i, j, k, li, lj, lk, nx, ny, nz)
                        mu_p = 0.25 * (mu[i, j, k] + mu[li, lj, lk] + mu[c0, c1, c2] + mu[d0, d1, d2])
                        mu_m = 0.25 * (mu[i, j, k] + mu[li, lj, lk] + mu[c3, c4, c5] + mu[d3, d4, d5])
                    adv, visc = _accumulate(adv, visc, vel1, qc, qp, qm, mu_p, mu_m, h1, advect)
                # along z
                if ax == 2:
                    vel2 = qc
                else:
                    vel2 = 0.25 * (w[li, lj, lk] + w[li, lj, lk + 1] + w[i, j, k] + w[i, j, k + 1])
                if nz > 1:
                    if ax == 2:
                        qp = q[i, j, k + 1]
                        qm = q[i, j, k - 1]
                        mu_p = mu[i, j, k]
                        mu_m = mu[li, lj, lk]
                    else:
                        qp = sgn[2] * qc if _sel(2, i, j, k) + 1 >= fs[2] else q[i, j, k + 1]
                        qm = sgn[2] * qc if _sel(2, i, j, k) - 1 < 0 else q[i, j, k - 1]
                        c0, c1, c2, d0, d1, d2, c3, c4, c5, d3, d4, d5 = _edges(2, i, j, k, li, lj, lk, nx, ny, nz)
                        mu_p = 0.25 * (mu[i, j, k] + mu[li, lj, lk] + mu[c0, c1, c2] + mu[d0, d1, d2])
                        mu_m = 0.25 * (mu[i, j, k] + mu[li, lj, lk] + mu[c3, c4, c5] + mu[d3, d4, d5])
                    adv, visc = _accumulate(adv, visc, vel2, qc, qp, qm, mu_p, mu_m, h2, advect)
                r2 = (k + (0.0 if ax == 2 else 0.5)) * h2 - z0
                wr0 = om[1] * r2 - om[2] * r1
                wr1 = om[2] * r0 - om[0] * r2
                wr2 = om[0] * r1 - om[1] * r0
                if ax == 0:
                    cen = om[1] * wr2 - om[2] * wr1
                    eul = alph[1] * r2 - alph[2] * r1
                    cor = om[1] * vel2 - om[2] * vel1
                elif ax == 1:
                    cen = om[2] * wr0 - om[0] * wr2
                    eul = alph[2] * r0 - alph[0] * r2
                    cor = om[2] * vel0 - om[0] * vel2
                else:
                    cen = om[0] * wr1 - om[1] * wr0
                    eul = alph[0] * r1 - alph[1] * r0
                    cor = om[0] * vel1 - om[1] * vel0
                body = g_ax - eul - cen - 2.0 * cor
                out[i, j, k] = base[i, j, k] + dt * (-adv + visc / rho_f + body)


@njit(cache=True)
def predict_all(u, v, w, us, vs, ws, rho, mu, h, ext, sgn, G, alph, om, dt, solve_u, solve_v, advect):
    """u* of every solved component: ``us``, ``vs`` (if ``solve_u``, ``solve_v``) and ``ws`` (always).

    ``advect`` False (consistent transport): us, vs, ws hold the transported velocity and are
    updated in place; True (upwind): they receive u^n + dt (-adv + ...). The terms are evaluated
    from u, v, w (time level n); arguments as :func:`tanksim_vof.momentum.predict_component`.
    """
    if solve_u:
        _predict_axis(0, u, v, w, us, rho, mu, h, ext, sgn, G, alph, om, dt, us if not advect else u, advect)
    if solve_v:
        _predict_axis(1, u, v, w, vs, rho, mu, h, ext, sgn, G, alph, om, dt, vs if not advect else v, advect)
    _predict_axis(2, u, v, w, ws, rho, mu, h, ext, sgn, G, alph, om, dt, ws if not advect else w, advect)


@njit(cache=True, inline="always")
def _all_finite(a):
    r = a.ravel()   # a view of a contiguous array (a.flat is an n-d iterator: several times slower)
    for c in range(r.size):
        if not math.isfinite(r[c]):
            return False
    return True


@njit(cache=True)
def abs_maxima(u, v, w, factors):
    """(max |u| factors[0], max |v| factors[1], max |w| factors[2]) [m/s]: the Courant speeds of
    :meth:`tanksim_vof.backend.VofBackend._stable_dt` in one call (a maximum is exact in any order:
    the same numbers as numpy's max and min)."""
    return (_abs_max(u) * factors[0], _abs_max(v) * factors[1], _abs_max(w) * factors[2])


@njit(cache=True, inline="always")
def _abs_max(a):
    """max |a|: four running maxima side by side (one would wait on its own comparison every element)."""
    f = a.ravel()
    n = f.shape[0]
    m0 = m1 = m2 = m3 = 0.0
    n4 = n - n % 4
    for c in range(0, n4, 4):
        m0 = max(m0, abs(f[c]))
        m1 = max(m1, abs(f[c + 1]))
        m2 = max(m2, abs(f[c + 2]))
        m3 = max(m3, abs(f[c + 3]))
    for c in range(n4, n):
        m0 = max(m0, abs(f[c]))
    return max(max(m0, m1), max(m2, m3))


@njit(cache=True)
def scan_fields(p, u, v, w, f, theta, use_theta):
    """(0 if p, u, v, w, f are all finite else 1 + the index of the first non-finite one,
    min f, max f, sum f (or sum f theta if ``use_theta``)), in one pass each."""
    if not _all_finite(p):
        return 1, 0.0, 0.0, 0.0
    if not _all_finite(u):
        return 2, 0.0, 0.0, 0.0
    if not _all_finite(v):
        return 3, 0.0, 0.0, 0.0
    if not _all_finite(w):
        return 4, 0.0, 0.0, 0.0
    fmin = math.inf
    fmax = -math.inf
    vol = 0.0
    ff = f.ravel()
    tt = theta.ravel()
    for c in range(ff.size):
        x = ff[c]
        if not math.isfinite(x):
            return 5, 0.0, 0.0, 0.0
        fmin = min(fmin, x)
        fmax = max(fmax, x)
        vol += x * tt[c] if use_theta else x
    return 0, fmin, fmax, vol


@njit(cache=True)
def properties(f, rho_l, rho_a, mu_l, mu_a, rho, mu):
    """rho, mu <- the arithmetic mixture f rho_l + (1 - f) rho_a (as (rho_l - rho_a) f + rho_a) [kg/m^3, Pa s]."""
    dr = rho_l - rho_a
    dm = mu_l - mu_a
    ff = f.ravel()
    rr = rho.ravel()
    mm = mu.ravel()
    for c in range(ff.size):
        rr[c] = ff[c] * dr + rho_a
        mm[c] = ff[c] * dm + mu_a


@njit(cache=True)
def advect_transport(f, u, v, w, us, vs, ws, mqu, mqv, mqw, bu, bv, bw, cc, m, alpha, cu, cv, cw, fu, fv, fw,
                     h, dt, rho_l, rho_a, parity, swept, solve, cut, theta, au, av, aw, acu, acv, acw,
                     small, anchor, theta_flat, members, start, ring, ring_start, merge_counts):
    """The ``vof`` and consistent momentum phases of a step in one call (the backend's per-sweep loop).

    f is advected in place by the split sweeps (:mod:`tanksim_vof.advection`; order x-y-z if
    ``parity`` is 0, else z-y-x; axis d only if ``swept[d]``), and after each sweep the momentum rho_f q
    of every solved component (``solve[a]``; mqu, mqv, mqw) is transported with its fluxes
    (:func:`tanksim_vof.momentum.transport_sweep`), us, vs, ws receiving the transported velocity.
    cu, cv, cw and fu, fv, fw receive the Courant numbers and fluxes; ``cut``: cut cells with open
    fractions ``theta`` and apertures au, av, aw (acu, acv, acw receive a C), else those are unused.
    Merged small cut cells (:class:`tanksim_vof.merging.CellMerging`'s arrays ``small``, ``anchor``,
    ``theta_flat``, ``members``, ``start``, ``ring``, ``ring_start``; empty: none) take their group's
    indicator, and every cut sweep is followed by the groups' redistribution; ``merge_counts`` (3) accumulates
    its groups corrected, groups spilled and volume spilled.
    """
    indicator(f, cc)
    if len(small):
        anchor_indicator(cc.reshape(-1), small, anchor)
    if solve[0]:
        if cut:
            face_momentum_cut(0, u, f, theta, rho_l, rho_a, mqu)
        else:
            face_momentum(0, u, f, rho_l, rho_a, mqu)
        us[...] = u
    if solve[1]:
        if cut:
            face_momentum_cut(1, v, f, theta, rho_l, rho_a, mqv)
        else:
            face_momentum(1, v, f, rho_l, rho_a, mqv)
        vs[...] = v
    if solve[2]:
        if cut:
            face_momentum_cut(2, w, f, theta, rho_l, rho_a, mqw)
        else:
            face_momentum(2, w, f, rho_l, rho_a, mqw)
        ws[...] = w
    for s in range(3):
        d = s if parity == 0 else 2 - s
        if not swept[d]:
            continue
        vel = _pick(d, u, v, w)
        cour = _pick(d, cu, cv, cw)
        flux = _pick(d, fu, fv, fw)
        cour[...] = vel * (dt / h[d])
        if cut:
            ap = _pick(d, au, av, aw)
            sweep_cut(f, cc, cour, d, m, alpha, flux, ap, theta)
            if len(start) > 1:   # small cells: their groups back into [0, 1] (merging.py)
                fixed, spilled, vol = redistribute(f.reshape(-1), theta_flat, members, start, ring, ring_start)
                merge_counts[0] += fixed
                merge_counts[1] += spilled
                merge_counts[2] += vol
            ac = _pick(d, acu, acv, acw)
            ac[...] = cour * ap   # the momentum moves with the open part of each face's Courant number
        else:
            sweep(f, cc, cour, d, m, alpha, flux)
            ac = cour
        hd = h[d] / dt
        if solve[0]:
            transport_sweep(0, d, mqu, us, u, f, cc, ac, flux, rho_l, rho_a, hd, bu)
            if cut:
                face_velocity_cut(0, mqu, us, f, theta, rho_l, rho_a)
        if solve[1]:
            transport_sweep(1, d, mqv, vs, v, f, cc, ac, flux, rho_l, rho_a, hd, bv)
            if cut:
                face_velocity_cut(1, mqv, vs, f, theta, rho_l, rho_a)
        if solve[2]:
            transport_sweep(2, d, mqw, ws, w, f, cc, ac, flux, rho_l, rho_a, hd, bw)
            if cut:
                face_velocity_cut(2, mqw, ws, f, theta, rho_l, rho_a)
