"""Momentum predictor on the MAC grid: advection, viscosity and the apparent body force.

Eq. 27 of the seed paper written in the tank frame (x fwd, y left, z up), for
the velocity ``u`` relative to the tank [m/s]:

    du/dt + (u . grad) u = -(1/rho) grad p + (1/rho) div(mu grad u)
                           + g - a - alpha x r - omega x (omega x r) - 2 omega x u

with g the gravity in the tank frame, a the frame's linear acceleration, alpha
its angular acceleration (Euler term), omega its angular velocity (centrifugal
and Coriolis terms), all from :class:`tanksim.fluid.TankMotion`. One explicit
(forward Euler) predictor step gives u* without the pressure gradient; the
projection (:mod:`tanksim_vof.pressure`) adds it.

Discretisation (per face-normal component, at its face):

- advection: by default (``momentum_advection="consistent"``) not in this
  predictor but before it, by :func:`transport_sweep`: the momentum rho_f u is
  moved with the VOF's own mass fluxes, sweep by sweep (mass-momentum
  consistent, conservative; the only form that keeps the wall loads equal to the
  fluid's momentum balance at a density ratio ~ 830). ``"upwind"``: first-order
  upwind in advective form ``(u . grad) u`` here (not conservative across the
  interface: 4.6 % momentum-balance error in the test slosh);
- viscosity ``(1/rho_f) div(mu grad u)``: five/seven-point form with mu averaged
  arithmetically to cell centres and edges. With a divergence-free velocity and
  piecewise constant mu it equals eq. 27's ``div mu (grad u + grad u^T)``; the
  neglected ``div(mu grad u^T)`` term lives only in the interface band and is of
  the size of the air viscosity there. Wall ghost values ``s * u`` (no-slip
  ``s = -1``, slip ``s = +1``) come from :mod:`tanksim_vof.walls`;
- body force: the apparent acceleration at the face centre, *not* weighted by
  density, so that with face densities rho_f = (rho_L + rho_R)/2 the discrete
  hydrostatic state ``(p_R - p_L)/h = rho_f g`` is reproduced exactly by the
  projection (the balanced-force property, Francois et al., J. Comput. Phys. 213,
  2006; Popinet, Annu. Rev. Fluid Mech. 50, 2018): a level liquid at rest stays
  at rest to round-off.
"""

from __future__ import annotations

from numba import njit, prange

from .faces import unit_offsets


@njit(cache=True)
def _vel(ax, u, v, w):
    if ax == 0:
        return u
    if ax == 1:
        return v
    return w


@njit(cache=True)
def predict_component(ax, u, v, w, out, rho, mu, h, ext, sgn, G, alph, om, dt, base, advect):
    """u* for the component normal to faces of ``ax`` into ``out`` (same shape as that component).

    out = base + dt (-adv + visc / rho_f + body), the terms evaluated from u, v, w (time
    level n); ``base`` is that component of u^n (``advect`` True: upwind advective form) or
    the velocity already transported by :func:`transport_sweep` (``advect`` False; ``out``
    may then be ``base`` itself).
    h, ext : cell size and domain extent per axis [m]; sgn : wall ghost sign per axis;
    G = g - a [m/s^2]; alph [rad/s^2]; om [rad/s] (tank frame); dt [s].
    Wall faces (first/last along ax) are left at zero.

    The readable reference form: the backend runs :func:`tanksim_vof.step_kernels.predict_all`, the same
    arithmetic ~10x faster (this loop binds an array per face and direction, ``_vel(b, ...)``, which numba
    reference-counts atomically every time, and branches on ``ax`` and ``b`` at run time).
    """
    q = _vel(ax, u, v, w)
    nx, ny, nz = rho.shape
    n = (nx, ny, nz)
    fs = q.shape
    for i in range(fs[0]):
        for j in range(fs[1]):
            for k in range(fs[2]):
                idx = (i, j, k)
                ia = idx[ax]
                if ia == 0 or ia == n[ax]:
                    out[i, j, k] = 0.0
                    continue
                # the two cells sharing the face
                li = i - (1 if ax == 0 else 0)
                lj = j - (1 if ax == 1 else 0)
                lk = k - (1 if ax == 2 else 0)
                qc = q[i, j, k]
                rho_f = 0.5 * (rho[li, lj, lk] + rho[i, j, k])
                # velocity vector at the face
                vel0 = 0.0
                vel1 = 0.0
                vel2 = 0.0
                adv = 0.0
                visc = 0.0
                for b in range(3):
                    if b == ax:
                        vb = qc
                    else:
                        qb = _vel(b, u, v, w)
                        ob = (1 if b == 0 else 0, 1 if b == 1 else 0, 1 if b == 2 else 0)
                        vb = 0.25 * (qb[li, lj, lk] + qb[li + ob[0], lj + ob[1], lk + ob[2]]
                                     + qb[i, j, k] + qb[i + ob[0], j + ob[1], k + ob[2]])
                    if b == 0:
                        vel0 = vb
                    elif b == 1:
                        vel1 = vb
                    else:
                        vel2 = vb
                    if n[b] == 1:
                        continue  # 2-D: nothing varies along the flat axis
                    # neighbours of q along b (ghost mirrored at walls)
                    ip = i + (1 if b == 0 else 0)
                    jp = j + (1 if b == 1 else 0)
                    kp = k + (1 if b == 2 else 0)
                    im = i - (1 if b == 0 else 0)
                    jm = j - (1 if b == 1 else 0)
                    km = k - (1 if b == 2 else 0)
                    if b == ax:
                        qp = q[ip, jp, kp]
                        qm = q[im, jm, km]
                        mu_p = mu[i, j, k]
                        mu_m = mu[li, lj, lk]
                    else:
                        ib = idx[b]
                        if ib + 1 >= fs[b]:
                            qp = sgn[b] * qc
                        else:
                            qp = q[ip, jp, kp]
                        if ib - 1 < 0:
                            qm = sgn[b] * qc
                        else:
                            qm = q[im, jm, km]
                        # edge viscosities: mean of the 4 cells around each edge (clamped at walls)
                        ipc = min(ip, nx - 1)
                        jpc = min(jp, ny - 1)
                        kpc = min(kp, nz - 1)
                        lip = min(li + (1 if b == 0 else 0), nx - 1)
                        ljp = min(lj + (1 if b == 1 else 0), ny - 1)
                        lkp = min(lk + (1 if b == 2 else 0), nz - 1)
                        imc = max(im, 0)
                        jmc = max(jm, 0)
                        kmc = max(km, 0)
                        lim = max(li - (1 if b == 0 else 0), 0)
                        ljm = max(lj - (1 if b == 1 else 0), 0)
                        lkm = max(lk - (1 if b == 2 else 0), 0)
                        mu_p = 0.25 * (mu[i, j, k] + mu[li, lj, lk] + mu[ipc, jpc, kpc] + mu[lip, ljp, lkp])
                        mu_m = 0.25 * (mu[i, j, k] + mu[li, lj, lk] + mu[imc, jmc, kmc] + mu[lim, ljm, lkm])
                    hb = h[b]
                    if advect:
                        if vb > 0.0:
                            adv += vb * (qc - qm) / hb
                        else:
                            adv += vb * (qp - qc) / hb
                    visc += (mu_p * (qp - qc) - mu_m * (qc - qm)) / (hb * hb)
                # face-centre position in the tank frame [m]
                r0 = (i + (0.0 if ax == 0 else 0.5)) * h[0] - 0.5 * ext[0]
                r1 = (j + (0.0 if ax == 1 else 0.5)) * h[1] - 0.5 * ext[1]
                r2 = (k + (0.0 if ax == 2 else 0.5)) * h[2] - 0.5 * ext[2]
                if n[0] == 1:
                    r0 = 0.0  # 2-D y-z: the column's centre line (x = 0)
                if n[1] == 1:
                    r1 = 0.0
                # omega x r, omega x (omega x r), alpha x r, omega x u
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
                body = G[ax] - eul - cen - 2.0 * cor
                out[i, j, k] = base[i, j, k] + dt * (-adv + visc / rho_f + body)


@njit(cache=True, inline="always")
def _face_density(f, rho_a, drho, i, j, k, e0, e1, e2):
    """rho_f = rho_a + drho (f_L + f_R) / 2 on face (i, j, k) between cells (i, j, k) - e and (i, j, k) [kg/m^3]."""
    return rho_a + drho * 0.5 * (f[i - e0, j - e1, k - e2] + f[i, j, k])


@njit(cache=True)
def face_momentum(a, q, f, rho_l, rho_a, mq):
    """mq <- rho_f q on the faces of axis a, rho_f = rho_a + (rho_l - rho_a) (f_L + f_R) / 2 [kg/(m^2 s)]."""
    fs = q.shape
    e0, e1, e2 = unit_offsets(a)
    mq[:] = 0.0  # the wall faces; the interior ones are overwritten
    for i in prange(e0, fs[0] - e0):
        for j in range(e1, fs[1] - e1):
            for k in range(e2, fs[2] - e2):
                mq[i, j, k] = _face_density(f, rho_a, rho_l - rho_a, i, j, k, e0, e1, e2) * q[i, j, k]


@njit(cache=True, inline="always")
def _transport_body(a, d, mq, q, qn, f, cc, cour, flux, rho_l, rho_a, hd_over_dt, bnd):
    """:func:`transport_sweep` for constant ``a`` and ``d`` (inlined: the axes fold into the indices)."""
    fs = q.shape
    n = f.shape
    ea0, ea1, ea2 = unit_offsets(a)
    ed0, ed1, ed2 = unit_offsets(d)
    nd = n[d]
    dr = rho_l - rho_a
    for i in range(fs[0]):
        for j in range(fs[1]):
            for k in range(fs[2]):
                ia = (i, j, k)[a]
                if ia == 0 or ia == n[a]:
                    continue
                li = i - ea0
                lj = j - ea1
                lk = k - ea2
                rL = rho_a + dr * cc[li, lj, lk]
                rR = rho_a + dr * cc[i, j, k]
                if a == d:
                    # control-volume faces at the centres of cells L and R
                    im = i - ed0
                    jm = j - ed1
                    km = k - ed2
                    ip = i + ed0
                    jp = j + ed1
                    kp = k + ed2
                    Mm = rho_a * cour[im, jm, km] + dr * flux[im, jm, km]
                    M0 = rho_a * cour[i, j, k] + dr * flux[i, j, k]
                    Mp = rho_a * cour[ip, jp, kp] + dr * flux[ip, jp, kp]
                    ms_lo = 0.5 * (Mm + M0)
                    ms_hi = 0.5 * (M0 + Mp)
                    q_lo = q[im, jm, km] if ms_lo > 0.0 else q[i, j, k]
                    q_hi = q[i, j, k] if ms_hi > 0.0 else q[ip, jp, kp]
                    dil = 0.5 * (rL * (cour[i, j, k] - cour[im, jm, km]) + rR * (cour[ip, jp, kp] - cour[i, j, k]))
                    if ia == 1:
                        bnd[im, jm, km] = ms_lo * q_lo * hd_over_dt
                    if ia == n[a] - 1:
                        bnd[ip, jp, kp] = ms_hi * q_hi * hd_over_dt
                else:
                    # control-volume faces: halves of the d-faces of cells L and R
                    id_ = (i, j, k)[d]
                    MLl = rho_a * cour[li, lj, lk] + dr * flux[li, lj, lk]
                    MRl = rho_a * cour[i, j, k] + dr * flux[i, j, k]
                    CLh = cour[li + ed0, lj + ed1, lk + ed2]
                    CRh = cour[i + ed0, j + ed1, k + ed2]
                    MLh = rho_a * CLh + dr * flux[li + ed0, lj + ed1, lk + ed2]
                    MRh = rho_a * CRh + dr * flux[i + ed0, j + ed1, k + ed2]
                    ms_lo = 0.5 * (MLl + MRl)
                    ms_hi = 0.5 * (MLh + MRh)
                    if ms_lo > 0.0 and id_ > 0:
                        q_lo = q[i - ed0, j - ed1, k - ed2]
                    else:
                        q_lo = q[i, j, k]
                    if ms_hi < 0.0 and id_ < nd - 1:
                        q_hi = q[i + ed0, j + ed1, k + ed2]
                    else:
                        q_hi = q[i, j, k]
                    dil = 0.5 * (rL * (CLh - cour[li, lj, lk]) + rR * (CRh - cour[i, j, k]))
                mq[i, j, k] += ms_lo * q_lo - ms_hi * q_hi + dil * qn[i, j, k]
    for i in range(ea0, fs[0] - ea0):
        for j in range(ea1, fs[1] - ea1):
            for k in range(ea2, fs[2] - ea2):
                q[i, j, k] = mq[i, j, k] / _face_density(f, rho_a, dr, i, j, k, ea0, ea1, ea2)


@njit(cache=True)
def transport_sweep(a, d, mq, q, qn, f, cc, cour, flux, rho_l, rho_a, hd_over_dt, bnd):
    """Transport the momentum rho_f q of component ``a`` along axis ``d`` with the VOF sweep's mass fluxes.

    Mass-momentum consistent transport on the staggered control volumes (Rudman,
    Int. J. Numer. Meth. Fluids 24, 1997; Arrufat et al., J. Comput. Phys. 2021, "A
    mass-momentum consistent, volume-of-fluid method for incompressible flow on
    staggered grids"): the mass flux through a face of the control volume around
    a q-face is the mean of the two cell mass fluxes it is made of,

        M = rho_a C + (rho_l - rho_a) F        (cell faces, C Courant number, F PLIC flux),
        (rho_f q)^* = rho_f q - (Ms_hi q_hi - Ms_lo q_lo) + D q^n,

    q_hi, q_lo upwind by the sign of Ms, D the mean of the two half-cells'
    Weymouth-Yue dilatation terms r_cc (C_hi - C_lo), r_cc = rho_a + (rho_l - rho_a) c_cc.
    The same combination updates rho_f = (rho_L + rho_R)/2 exactly as the VOF
    updates the cell densities, so a uniform velocity stays uniform across the
    interface whatever the density ratio, and with div u^n = 0 the D terms sum to
    zero over the sweeps: the momentum of the fluid is conserved by advection to
    round-off, apart from the flux into the half cells next to the walls normal to a.

    mq : rho_f q on the a-faces, updated in place; q : the current (partly transported)
    velocity, set to mq / rho_f(f) on return; qn : the velocity at the start of the step;
    f : fractions after this sweep; cc : cell-centred indicator; cour, flux : Courant
    numbers and liquid volume fluxes on the d-faces (cell volumes);
    hd_over_dt : h_d / dt [m/s]; bnd : (a == d only) the momentum flux into the wall
    half cells as a pressure [Pa], at the wall faces of axis a (see :mod:`tanksim_vof.loads`).
    """
    if a == 0:
        if d == 0:
            _transport_body(0, 0, mq, q, qn, f, cc, cour, flux, rho_l, rho_a, hd_over_dt, bnd)
        elif d == 1:
            _transport_body(0, 1, mq, q, qn, f, cc, cour, flux, rho_l, rho_a, hd_over_dt, bnd)
        else:
            _transport_body(0, 2, mq, q, qn, f, cc, cour, flux, rho_l, rho_a, hd_over_dt, bnd)
    elif a == 1:
        if d == 0:
            _transport_body(1, 0, mq, q, qn, f, cc, cour, flux, rho_l, rho_a, hd_over_dt, bnd)
        elif d == 1:
            _transport_body(1, 1, mq, q, qn, f, cc, cour, flux, rho_l, rho_a, hd_over_dt, bnd)
        else:
            _transport_body(1, 2, mq, q, qn, f, cc, cour, flux, rho_l, rho_a, hd_over_dt, bnd)
    else:
        if d == 0:
            _transport_body(2, 0, mq, q, qn, f, cc, cour, flux, rho_l, rho_a, hd_over_dt, bnd)
        elif d == 1:
            _transport_body(2, 1, mq, q, qn, f, cc, cour, flux, rho_l, rho_a, hd_over_dt, bnd)
        else:
            _transport_body(2, 2, mq, q, qn, f, cc, cour, flux, rho_l, rho_a, hd_over_dt, bnd)


@njit(cache=True, inline="always")
def _face_mass_cut(f, theta, rho_a, drho, i, j, k, e0, e1, e2):
    """Mass per cell volume of a face's control volume on cut cells, (theta_L rho_L + theta_R rho_R) / 2 [kg/m^3]."""
    tl = theta[i - e0, j - e1, k - e2]
    tr = theta[i, j, k]
    return 0.5 * (tl * (rho_a + drho * f[i - e0, j - e1, k - e2]) + tr * (rho_a + drho * f[i, j, k]))


@njit(cache=True)
def face_momentum_cut(a, q, f, theta, rho_l, rho_a, mq):
    """mq <- m_f q on the faces of axis a with the open control-volume mass m_f of :func:`_face_mass_cut`:
    the cut-cell form of :func:`face_momentum` (:func:`transport_sweep` then moves it with the
    aperture-weighted Courant numbers a C and the VOF's fluxes, which update m_f exactly as the
    cut VOF updates theta rho; :func:`face_velocity_cut` divides it back)."""
    fs = q.shape
    e0, e1, e2 = unit_offsets(a)
    mq[:] = 0.0
    for i in range(e0, fs[0] - e0):
        for j in range(e1, fs[1] - e1):
            for k in range(e2, fs[2] - e2):
                mq[i, j, k] = _face_mass_cut(f, theta, rho_a, rho_l - rho_a, i, j, k, e0, e1, e2) * q[i, j, k]


@njit(cache=True)
def face_velocity_cut(a, mq, q, f, theta, rho_l, rho_a):
    """q <- mq / m_f on the interior faces of axis a (0 where the control volume has no open volume)."""
    fs = q.shape
    e0, e1, e2 = unit_offsets(a)
    for i in range(e0, fs[0] - e0):
        for j in range(e1, fs[1] - e1):
            for k in range(e2, fs[2] - e2):
                m = _face_mass_cut(f, theta, rho_a, rho_l - rho_a, i, j, k, e0, e1, e2)
                q[i, j, k] = mq[i, j, k] / m if m > 0.0 else 0.0
