"""Geometric, mass-conserving advection of the volume fraction (eq. 28).

``df/dt + div(u f) - f div(u) = 0`` is split by direction (Weymouth & Yue,
J. Comput. Phys. 229, 2010, "Conservative volume-of-fluid method for
free-surface simulations on Cartesian grids"). One sweep along axis d:

    f* = f - (F_{d+1/2} - F_{d-1/2}) + c_cc (C_{d+1/2} - C_{d-1/2})

with C the face Courant numbers (u dt / h, index space), F the PLIC fluxes
(the liquid volume, in cell volumes, that the donor cell's reconstructed
interface puts in the strip crossing the face during dt), and c_cc the
*cell-centred indicator* c_cc = 1 if f > 1/2 at the start of the step, else 0,
fixed for all sweeps. Because the discrete divergence of the projected
velocity vanishes, the c_cc terms sum to zero over the sweeps and the liquid
volume is conserved to round-off; for |C| <= 1/2 the fractions stay in [0, 1]
(Weymouth & Yue's proof), so nothing is clipped. The interface (Youngs normals,
exact plane constants) is reconstructed before every sweep, and the sweep order
alternates step by step (x-y-z, then z-y-x), as in Basilisk's ``vof.h``.

Cut cells (:mod:`tanksim_vof.cutcells`): f is the liquid fraction of a cell's *open*
volume theta V, the cell treated as a porous cube (the interface reconstructed in the
whole cube), and a face of aperture a passes a c of the Courant number. The liquid in the
strip that crosses the face, of open volume a |c| V, is the donor's PLIC liquid in the strip
of index-space width a |c| / theta_donor; the sweep updates the open volumes,

    theta f* = theta f - (a F_{d+1/2} - a F_{d-1/2}) + c_cc (a C_{d+1/2} - a C_{d-1/2}),

so with the projected velocity's discrete divergence div(a u) = 0 the liquid volume
sum theta f V is conserved to round-off, and no liquid enters a solid cell (all its
apertures are 0). Small cut cells are merged with a neighbour (:mod:`tanksim_vof.merging`: their
indicator, and after each sweep their groups' fractions brought back into [0, 1], exactly).
"""

from __future__ import annotations

import numpy as np
from numba import njit, prange

from .plic import VOF_EPS, plane_alphas, plane_volume, youngs_normals


@njit(cache=True)
def sweep(f, cc, cour, axis, m, alpha, flux):
    """One Weymouth-Yue sweep along ``axis`` in place on f; cour has f.shape + 1 along axis."""
    youngs_normals(f, m)
    plane_alphas(f, m, alpha)
    nx, ny, nz = f.shape
    di = 1 if axis == 0 else 0
    dj = 1 if axis == 1 else 0
    dk = 1 if axis == 2 else 0
    fx, fy, fz = cour.shape
    for i in prange(fx):
        for j in range(fy):
            for k in range(fz):
                flux[i, j, k] = 0.0
                c = cour[i, j, k]
                if c == 0.0:
                    continue
                up = 1 if c > 0.0 else 0   # the donor: the cell below the face if the flow is upward
                i0 = i - up * di   # (one expression: a threaded copy's prange index keeps one integer type)
                j0 = j - up * dj
                k0 = k - up * dk
                if i0 < 0 or j0 < 0 or k0 < 0 or i0 >= nx or j0 >= ny or k0 >= nz:
                    continue  # wall face (its Courant number is zero anyway)
                fd = f[i0, j0, k0]
                if fd <= VOF_EPS:
                    continue
                if fd >= 1.0 - VOF_EPS:
                    flux[i, j, k] = c
                    continue
                a = alpha[i0, j0, k0]
                m0 = m[i0, j0, k0, 0]
                m1 = m[i0, j0, k0, 1]
                m2 = m[i0, j0, k0, 2]
                ac = abs(c)
                if axis == 0:
                    md = m0
                    m0 = m0 * ac
                elif axis == 1:
                    md = m1
                    m1 = m1 * ac
                else:
                    md = m2
                    m2 = m2 * ac
                if c > 0.0:
                    a = a - md * (1.0 - ac)
                vol = plane_volume(m0, m1, m2, a)
                flux[i, j, k] = c * vol
    for i in prange(nx):
        for j in range(ny):
            for k in range(nz):
                c_lo = cour[i, j, k]
                c_hi = cour[i + di, j + dj, k + dk]
                f[i, j, k] += (flux[i, j, k] - flux[i + di, j + dj, k + dk]) + cc[i, j, k] * (c_hi - c_lo)


@njit(cache=True)
def sweep_cut(f, cc, cour, axis, m, alpha, flux, ap, theta):
    """One Weymouth-Yue sweep along ``axis`` on cut cells: face apertures ``ap`` (shape of cour), open
    volume fractions ``theta``; flux receives the liquid volumes a c phi (cell volumes)."""
    youngs_normals(f, m)
    plane_alphas(f, m, alpha)
    nx, ny, nz = f.shape
    di = 1 if axis == 0 else 0
    dj = 1 if axis == 1 else 0
    dk = 1 if axis == 2 else 0
    fx, fy, fz = cour.shape
    for i in range(fx):
        for j in range(fy):
            for k in range(fz):
                flux[i, j, k] = 0.0
                c = cour[i, j, k]
                a_f = ap[i, j, k]
                if c == 0.0 or a_f == 0.0:
                    continue
                if c > 0.0:
                    i0 = i - di
                    j0 = j - dj
                    k0 = k - dk
                else:
                    i0 = i
                    j0 = j
                    k0 = k
                if i0 < 0 or j0 < 0 or k0 < 0 or i0 >= nx or j0 >= ny or k0 >= nz:
                    continue
                fd = f[i0, j0, k0]
                if fd <= VOF_EPS:
                    continue
                ac_open = a_f * c
                if fd >= 1.0 - VOF_EPS:
                    flux[i, j, k] = ac_open
                    continue
                ac = min(abs(ac_open) / theta[i0, j0, k0], 1.0)  # strip width in the donor's index space
                a = alpha[i0, j0, k0]
                m0 = m[i0, j0, k0, 0]
                m1 = m[i0, j0, k0, 1]
                m2 = m[i0, j0, k0, 2]
                if axis == 0:
                    md = m0
                    m0 = m0 * ac
                elif axis == 1:
                    md = m1
                    m1 = m1 * ac
                else:
                    md = m2
                    m2 = m2 * ac
                if c > 0.0:
                    a = a - md * (1.0 - ac)
                flux[i, j, k] = ac_open * plane_volume(m0, m1, m2, a)
    for i in range(nx):
        for j in range(ny):
            for k in range(nz):
                th = theta[i, j, k]
                if th <= 0.0:
                    continue
                c_lo = ap[i, j, k] * cour[i, j, k]
                c_hi = ap[i + di, j + dj, k + dk] * cour[i + di, j + dj, k + dk]
                f[i, j, k] += ((flux[i, j, k] - flux[i + di, j + dj, k + dk]) + cc[i, j, k] * (c_hi - c_lo)) / th


@njit(cache=True)
def indicator(f, cc):
    nx, ny, nz = f.shape
    for i in prange(nx):
        for j in range(ny):
            for k in range(nz):
                cc[i, j, k] = 1.0 if f[i, j, k] > 0.5 else 0.0


class VofAdvection:
    """Work arrays and the split sweeps for one grid."""

    def __init__(self, shape, dim, geometry=None):
        nx, ny, nz = shape
        self.dim = dim
        # a 2-D grid's flat axis (one cell, no flow along it): its sweep is skipped
        self.flat = tuple(n == 1 and dim == 2 for n in shape)
        self.geometry = geometry  # a CutCellGeometry, or None for the box
        self.merging = getattr(geometry, "merging", None)
        self.m = np.zeros((nx, ny, nz, 3))
        self.alpha = np.zeros((nx, ny, nz))
        self.cc = np.zeros((nx, ny, nz))
        self.flux = [np.zeros((nx + 1, ny, nz)), np.zeros((nx, ny + 1, nz)), np.zeros((nx, ny, nz + 1))]
        self.cour = [np.zeros_like(q) for q in self.flux]  # face Courant numbers of the current sweep
        self.parity = 0

    def sweeps(self, f, u, v, w, dt_s, spacing):
        """Advance f in place by dt_s [s] with face velocities u, v, w [m/s]; spacing (dx, dy, dz) [m].

        A generator: after each directional sweep it yields ``(axis, cour, flux)``, the face
        Courant numbers and the liquid volume fluxes (both in cell volumes) of that sweep, so
        that the momentum can be transported with the same fluxes
        (:func:`tanksim_vof.momentum.transport_sweep`). ``self.cc`` holds the cell-centred
        indicator of the step.
        """
        indicator(f, self.cc)
        if self.merging is not None:  # a merged small cell takes its group's largest cell's indicator (merging.py)
            self.merging.group_indicator(f, self.cc)
        vel = (u, v, w)
        axes = (0, 1, 2) if self.parity == 0 else (2, 1, 0)
        self.parity ^= 1
        for ax in axes:
            if self.flat[ax]:
                continue  # 2-D: no flow along the flat axis
            cour = self.cour[ax]
            np.multiply(vel[ax], dt_s / spacing[ax], out=cour)
            if self.geometry is None:
                sweep(f, self.cc, cour, ax, self.m, self.alpha, self.flux[ax])
            else:
                sweep_cut(f, self.cc, cour, ax, self.m, self.alpha, self.flux[ax], self.geometry.apertures[ax],
                           self.geometry.theta)
                if self.merging is not None:  # small cells: their groups back into [0, 1] (merging.py)
                    self.merging.redistribute(f)
            yield ax, cour, self.flux[ax]

    def advect(self, f, u, v, w, dt_s, spacing):
        """Advance f in place by dt_s [s] (all sweeps, fluxes discarded)."""
        for _ in self.sweeps(f, u, v, w, dt_s, spacing):
            pass
