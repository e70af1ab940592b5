"""The liquid's load on the tank from the wall stress (eq. 29-31), and volume integrals.

Eq. 29-31 of the seed paper: F_L = int_Sw tau ds, M_L = int_Sw r x tau ds with the
traction of the fluid on the wall ``tau = p n - mu (grad u + grad u^T) n`` (n the
outward normal of the fluid, pointing into the wall). On each wall patch of
:class:`tanksim_vof.walls.WallElements`:

- pressure: the cell-centre pressure felt by the phase in the cell (see
  :func:`tanksim_vof.pressure.effective_pressure`) extrapolated to the wall by
  the normal momentum balance at a wall, where u . n = 0:
  ``p_w = P_c + rho_c g_app . (r_w - r_c)``, g_app = g - a - alpha x r - omega x (omega x r).
  With arithmetic face densities this makes the patch sums telescope exactly:
  at rest the walls carry sum(rho_c V_c) g to round-off. The mass-momentum consistent
  transport moves momentum into the half cells between the last velocity faces and a
  wall, whose wall-normal velocity stays zero; that flux (``bu, bv, bw``, a pressure
  ~ rho u_n^2 at the wall faces) is what the wall must take up and is added to p_w,
  so that the patch sums equal the discrete momentum balance of the fluid;
- viscous: on no-slip walls the tangential shear ``mu_c u_t,c / d`` (u_t,c the
  cell-centre tangential velocity, d the distance to the wall); the normal
  viscous stress vanishes on a no-slip wall (du_n/dn = 0 by continuity).

Air: the walls also carry the air (~0.1 % of the liquid's weight for water at
half fill). The reported loads are the liquid's: the air's apparent weight
``sum rho_air (1 - f) V g_app(r_c)`` (and its moment) is subtracted, which is
exact at rest and leaves only the air's relative-motion inertia (order
rho_air / rho_L of the dynamic load) in the result.

2-D mode: the walls normal to the flat axis c (y in the x-z plane, x in the y-z
plane) see no variation; their load is that of a column rigid along it,
``sum rho_c V g_app,c(r_c)`` at the centre line.

Cut cells (:mod:`tanksim_vof.cutcells`, :func:`cut_wall_loads`): each cut cell's wall (section
wall, plates, end walls) has the exact area vector N and first-moment tensor M about the cell
centre; with the pressure linear in the cell, P_c + rho_c g_app . (r - r_c), its force is
``P_c N + rho_c M^T g_app`` (exact at rest) and its moment ``r_c x F + P_c eps : M`` (the
second-moment term, O(rho g h^3) per cell, neglected); the no-slip shear as on the box walls.
Volumes carry the open fraction theta.

Moments are about the tank-frame origin (the tank centre) [N m]; forces [N];
both in the tank frame.
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, inline="always")
def _gapp(G, al, om, r0, r1, r2):
    """g_app = G - alpha x r - omega x (omega x r) at r [m/s^2]; G, al, om are 3-tuples (tuples, not arrays:
    an array argument in the callers' loops would cost a reference count per cell)."""
    wr0 = om[1] * r2 - om[2] * r1
    wr1 = om[2] * r0 - om[0] * r2
    wr2 = om[0] * r1 - om[1] * r0
    c0 = om[1] * wr2 - om[2] * wr1
    c1 = om[2] * wr0 - om[0] * wr2
    c2 = om[0] * wr1 - om[1] * wr0
    e0 = al[1] * r2 - al[2] * r1
    e1 = al[2] * r0 - al[0] * r2
    e2 = al[0] * r1 - al[1] * r0
    return G[0] - e0 - c0, G[1] - e1 - c1, G[2] - e2 - c2


@njit(cache=True, inline="always")
def _add_load(out, r0, r1, r2, F0, F1, F2):
    """out[0:3] += F [N], out[3:6] += r x F [N m] (force F applied at r)."""
    out[0] += F0
    out[1] += F1
    out[2] += F2
    out[3] += r1 * F2 - r2 * F1
    out[4] += r2 * F0 - r0 * F2
    out[5] += r0 * F1 - r1 * F0


@njit(cache=True, inline="always")
def _plus_load(acc, r0, r1, r2, F0, F1, F2):
    """The 6-tuple acc (F [N], M [N m]) plus the force F applied at r: :func:`_add_load` on scalars (the same
    additions), for the loops over cells, where an array argument would cost a reference count per cell."""
    return (acc[0] + F0, acc[1] + F1, acc[2] + F2, acc[3] + (r1 * F2 - r2 * F1), acc[4] + (r2 * F0 - r0 * F2),
            acc[5] + (r0 * F1 - r1 * F0))


@njit(cache=True)
def wall_loads(cell, normal, area, centre, dist, noslip, P, rho, mu, f, u, v, w, bu, bv, bw,
               xc, yc, zc, vcell, rho_air, G, al, om, flat_axis, out):
    """out[0:3] = F_L [N], out[3:6] = M_L [N m] (liquid on tank, weight included).

    flat_axis : the 2-D grid's flat axis (1: x-z plane, 0: y-z plane), whose load is the rigid
    column's; -1 in 3-D."""
    for q in range(6):
        out[q] = 0.0
    Gt = (G[0], G[1], G[2])
    at = (al[0], al[1], al[2])
    ot = (om[0], om[1], om[2])
    acc = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    for e in range(cell.shape[0]):
        i = cell[e, 0]
        j = cell[e, 1]
        k = cell[e, 2]
        rc0 = xc[i]
        rc1 = yc[j]
        rc2 = zc[k]
        rw0 = centre[e, 0]
        rw1 = centre[e, 1]
        rw2 = centre[e, 2]
        g0, g1, g2 = _gapp(Gt, at, ot, 0.5 * (rc0 + rw0), 0.5 * (rc1 + rw1), 0.5 * (rc2 + rw2))
        pw = P[i, j, k] + rho[i, j, k] * (g0 * (rw0 - rc0) + g1 * (rw1 - rc1) + g2 * (rw2 - rc2))
        n0 = normal[e, 0]
        n1 = normal[e, 1]
        n2 = normal[e, 2]
        # momentum flux into the wall half cell (consistent transport; zero otherwise)
        if n0 != 0.0:
            pw += bu[i + (1 if n0 > 0.0 else 0), j, k]
        elif n1 != 0.0:
            pw += bv[i, j + (1 if n1 > 0.0 else 0), k]
        else:
            pw += bw[i, j, k + (1 if n2 > 0.0 else 0)]
        a = area[e]
        F0 = pw * n0 * a
        F1 = pw * n1 * a
        F2 = pw * n2 * a
        if noslip[e] > 0.0:
            uc0 = 0.5 * (u[i, j, k] + u[i + 1, j, k])
            uc1 = 0.5 * (v[i, j, k] + v[i, j + 1, k])
            uc2 = 0.5 * (w[i, j, k] + w[i, j, k + 1])
            un = uc0 * n0 + uc1 * n1 + uc2 * n2
            s = mu[i, j, k] * a / dist[e]
            F0 += s * (uc0 - un * n0)
            F1 += s * (uc1 - un * n1)
            F2 += s * (uc2 - un * n2)
        acc = _plus_load(acc, rw0, rw1, rw2, F0, F1, F2)
    nx, ny, nz = f.shape
    for i in range(nx):
        for j in range(ny):
            for k in range(nz):
                r0 = xc[i]
                r1 = yc[j]
                r2 = zc[k]
                g0, g1, g2 = _gapp(Gt, at, ot, r0, r1, r2)
                ma = rho_air * (1.0 - f[i, j, k]) * vcell
                F0 = -ma * g0
                F1 = -ma * g1
                F2 = -ma * g2
                if flat_axis == 1:
                    F1 += rho[i, j, k] * vcell * g1
                elif flat_axis == 0:
                    F0 += rho[i, j, k] * vcell * g0
                acc = _plus_load(acc, r0, r1, r2, F0, F1, F2)
    for q in range(6):
        out[q] = acc[q]


@njit(cache=True)
def cut_wall_loads(cell, area_vec, moment, sh_n, sh_a, sh_d, P, rho, mu, f, theta, u, v, w,
                   xc, yc, zc, vcell, rho_air, G, al, om, out):
    """out[0:3] = F_L [N], out[3:6] = M_L [N m] on a cut-cell tank (liquid on tank, weight included).

    A collapsed axis (one cell, closed outer faces) needs nothing here: its walls' M_dd = theta V
    carry the column rigid along it (the 2-D lateral load of :func:`wall_loads`)."""
    for q in range(6):
        out[q] = 0.0
    Gt = (G[0], G[1], G[2])
    at = (al[0], al[1], al[2])
    ot = (om[0], om[1], om[2])
    acc = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    for e in range(cell.shape[0]):
        i = cell[e, 0]
        j = cell[e, 1]
        k = cell[e, 2]
        r0 = xc[i]
        r1 = yc[j]
        r2 = zc[k]
        g0, g1, g2 = _gapp(Gt, at, ot, r0, r1, r2)
        pc = P[i, j, k]
        rc = rho[i, j, k]
        F0 = pc * area_vec[e, 0] + rc * (g0 * moment[e, 0, 0] + g1 * moment[e, 1, 0] + g2 * moment[e, 2, 0])
        F1 = pc * area_vec[e, 1] + rc * (g0 * moment[e, 0, 1] + g1 * moment[e, 1, 1] + g2 * moment[e, 2, 1])
        F2 = pc * area_vec[e, 2] + rc * (g0 * moment[e, 0, 2] + g1 * moment[e, 1, 2] + g2 * moment[e, 2, 2])
        uc0 = 0.5 * (u[i, j, k] + u[i + 1, j, k])
        uc1 = 0.5 * (v[i, j, k] + v[i, j + 1, k])
        uc2 = 0.5 * (w[i, j, k] + w[i, j, k + 1])
        for s in range(2):
            a = sh_a[e, s]
            if a > 0.0:
                n0 = sh_n[e, s, 0]
                n1 = sh_n[e, s, 1]
                n2 = sh_n[e, s, 2]
                un = uc0 * n0 + uc1 * n1 + uc2 * n2
                c = mu[i, j, k] * a / sh_d[e, s]
                F0 += c * (uc0 - un * n0)
                F1 += c * (uc1 - un * n1)
                F2 += c * (uc2 - un * n2)
        acc = _plus_load(acc, r0, r1, r2, F0, F1, F2)
        # the pressure's couple about the cell centre: P_c * (eps : M)
        acc = (acc[0], acc[1], acc[2], acc[3] + pc * (moment[e, 1, 2] - moment[e, 2, 1]),
               acc[4] + pc * (moment[e, 2, 0] - moment[e, 0, 2]), acc[5] + pc * (moment[e, 0, 1] - moment[e, 1, 0]))
    nx, ny, nz = f.shape
    for i in range(nx):
        for j in range(ny):
            for k in range(nz):
                th = theta[i, j, k]
                if th <= 0.0:
                    continue
                r0 = xc[i]
                r1 = yc[j]
                r2 = zc[k]
                g0, g1, g2 = _gapp(Gt, at, ot, r0, r1, r2)
                ma = rho_air * (1.0 - f[i, j, k]) * th * vcell
                F0 = -ma * g0
                F1 = -ma * g1
                F2 = -ma * g2
                acc = _plus_load(acc, r0, r1, r2, F0, F1, F2)
    for q in range(6):
        out[q] = acc[q]


@njit(cache=True)
def column_inertia_loads(out, J0, al, om, c):
    """out[3:6] -= the moment of the column rigid along the flat axis c of a 2-D grid, about the two
    other axes, from its inertia J0 [kg m^2] along c: J alpha + omega x (J omega) with
    J = J0 (I - e_c e_c^T), i.e. M -= J0 (alpha - omega_c (omega x e_c)) (``al``, ``om``: the tank's
    angular acceleration [rad/s^2] and velocity [rad/s]; omega x e_c as numpy's cross)."""
    e0 = 1.0 if c == 0 else 0.0
    e1 = 1.0 if c == 1 else 0.0
    e2 = 1.0 if c == 2 else 0.0
    w0, w1, w2 = om[0], om[1], om[2]
    wxe = (w1 * e2 - w2 * e1, w2 * e0 - w0 * e2, w0 * e1 - w1 * e0)
    for a in range(3):
        if a != c:
            out[3 + a] -= J0 * (al[a] - om[c] * wxe[a])


@njit(cache=True)
def liquid_integrals(f, u, v, w, xc, yc, zc, vcell, rho_liq, out):
    """out = [volume m^3, com x, y, z (volume-weighted sums m^4), momentum x, y, z kg m/s,
    kinetic energy J, max speed all cells m/s, max speed liquid cells m/s, f min, f max]."""
    for q in range(out.shape[0]):
        out[q] = 0.0
    out[10] = 1e300
    out[11] = -1e300
    nx, ny, nz = f.shape
    for i in range(nx):
        for j in range(ny):
            for k in range(nz):
                fc = f[i, j, k]
                uc0 = 0.5 * (u[i, j, k] + u[i + 1, j, k])
                uc1 = 0.5 * (v[i, j, k] + v[i, j + 1, k])
                uc2 = 0.5 * (w[i, j, k] + w[i, j, k + 1])
                s2 = uc0 * uc0 + uc1 * uc1 + uc2 * uc2
                vol = fc * vcell
                out[0] += vol
                out[1] += vol * xc[i]
                out[2] += vol * yc[j]
                out[3] += vol * zc[k]
                out[4] += rho_liq * vol * uc0
                out[5] += rho_liq * vol * uc1
                out[6] += rho_liq * vol * uc2
                out[7] += 0.5 * rho_liq * vol * s2
                sp = np.sqrt(s2)
                if sp > out[8]:
                    out[8] = sp
                if fc > 0.5 and sp > out[9]:
                    out[9] = sp
                if fc < out[10]:
                    out[10] = fc
                if fc > out[11]:
                    out[11] = fc


@njit(cache=True)
def _face_flux_loads(ax, outer, closed, mask, scale, h, ext, out):
    """Add the momentum carried into the faces of axis ``ax`` that the liquid cannot cross: on the outer faces
    the consistent transport's wall flux ``outer`` [Pa] (outward), on closed interior faces (``mask`` 0) the
    momentum ``closed`` that reached them in the step times ``scale`` = V / dt [N per unit]; at face centres."""
    fs = outer.shape
    e0 = 1 if ax == 0 else 0
    e1 = 1 if ax == 1 else 0
    e2 = 1 if ax == 2 else 0
    area = h[0] * h[1] * h[2] / h[ax]
    for i in range(fs[0]):
        for j in range(fs[1]):
            for k in range(fs[2]):
                idx = (i, j, k)[ax]
                if idx == 0 or idx == fs[ax] - 1:
                    F = outer[i, j, k] * area * (1.0 if idx > 0 else -1.0)
                elif mask[i, j, k] == 0.0:
                    F = closed[i, j, k] * scale
                else:
                    continue
                if F == 0.0:
                    continue
                r0 = (i + (0.0 if e0 else 0.5)) * h[0] - 0.5 * ext[0]
                r1 = (j + (0.0 if e1 else 0.5)) * h[1] - 0.5 * ext[1]  # a collapsed axis: its centre, 0
                r2 = (k + (0.0 if e2 else 0.5)) * h[2] - 0.5 * ext[2]
                _add_load(out, r0, r1, r2, F if ax == 0 else 0.0, F if ax == 1 else 0.0, F if ax == 2 else 0.0)


def closed_face_loads(outer, closed, masks, vcell, dt, h, ext, out):
    """Add to ``out`` (F [N], M [N m]) the momentum flux the consistent transport carries into the outer walls
    (``outer``: the wall-flux pressures per axis) and into closed faces (``closed``: their momentum per
    cell volume after the step's sweeps), the cut-cell counterpart of the box walls' ``bnd`` term."""
    scale = vcell / dt if dt > 0.0 else 0.0
    for ax in range(3):
        _face_flux_loads(ax, outer[ax], closed[ax], masks[ax], scale, h, ext, out)
