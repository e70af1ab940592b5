"""PLIC geometry of the volume fraction: interface normals and plane/cube volumes.

In each interface cell the interface is the plane ``m . xi = alpha`` in the
cell's *index space* (the unit cube ``xi in [0, 1]^3``; a plane stays a plane
under the affine map to the physical cell, so anisotropic cells need no special
treatment), the liquid being the side ``m . xi <= alpha``.

- Normals: Youngs' method (Youngs 1982), ``m = -grad f`` from the 3x3x3
  neighbourhood with weights (1, 2, 1) in the transverse directions, computed in
  index space. Neighbours beyond a wall are mirrored (zero normal gradient), so
  a level surface stays level against the walls; with ``ny = 1`` the y-component
  vanishes and the stencil is the 2-D Youngs stencil.
- ``plane_volume(m, alpha)``: volume of ``{m . xi <= alpha}`` inside the unit cube,
  the exact analytic formula of Scardovelli & Zaleski (J. Comput. Phys. 164, 2000),
  in the form used by Basilisk's ``geometry.h``.
- ``plane_alpha(f, m)``: its inverse for ``|m|_1 = 1`` (same references), with a
  bisection fallback for degenerate branches.

Kernels are numba ``@njit(cache=True)`` without fastmath (bit-for-bit deterministic).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

VOF_EPS = 1.0e-12
"""Cells with f <= VOF_EPS are empty and f >= 1 - VOF_EPS are full for the geometry."""


@njit(cache=True, inline="always")
def is_interface(fc):
    """True for an interface cell, VOF_EPS < fc < 1 - VOF_EPS (neither empty nor full; NaN counts as interface)."""
    return not (fc <= VOF_EPS or fc >= 1.0 - VOF_EPS)


@njit(cache=True, inline="always")
def _sort3(x, y, z):
    """(x, y, z) in ascending order."""
    lo = min(x, y)
    hi = max(x, y)
    mid = z
    if mid < lo:
        t = lo
        lo = mid
        mid = t
    elif mid > hi:
        t = hi
        hi = mid
        mid = t
    return lo, mid, hi


@njit(cache=True, inline="always")
def _cubic_root(p, q, shift):
    """The root ``sqrt(p) (sqrt(3 (1 - c^2)) - c) + shift``, c = cos(acos(q / p^1.5) / 3), of the
    trigonometric branch of the plane_alpha cubic (Scardovelli & Zaleski 2000); -1 where it does not exist."""
    if p > 1e-30:
        p12 = math.sqrt(p)
        arg = q / (p * p12)
        if -1.0 <= arg <= 1.0:
            teta = math.acos(arg) / 3.0
            cs = math.cos(teta)
            return p12 * (math.sqrt(3.0 * (1.0 - cs * cs)) - cs) + shift
    return -1.0


@njit(cache=True)
def plane_volume(m0, m1, m2, alpha):
    """Volume of {m . xi <= alpha} in the unit cube [0,1]^3 (Scardovelli & Zaleski 2000)."""
    al = alpha + max(0.0, -m0) + max(0.0, -m1) + max(0.0, -m2)
    if al <= 0.0:
        return 0.0
    tmp = abs(m0) + abs(m1) + abs(m2)
    if al >= tmp:
        return 1.0
    if tmp < 1e-300:
        return 0.0
    n1 = abs(m0) / tmp
    n2 = abs(m1) / tmp
    n3 = abs(m2) / tmp
    al = max(0.0, min(1.0, al / tmp))
    al0 = min(al, 1.0 - al)
    b1, b2, b3 = _sort3(n1, n2, n3)
    b12 = b1 + b2
    bm = min(b12, b3)
    pr = max(6.0 * b1 * b2 * b3, 1e-50)
    if al0 < b1:
        v = al0 * al0 * al0 / pr
    elif al0 < b2:
        v = 0.5 * al0 * (al0 - b1) / (b2 * b3) + b1 * b1 * b1 / pr
    elif al0 < bm:
        v = (al0 * al0 * (3.0 * b12 - al0) + b1 * b1 * (b1 - 3.0 * al0)
             + b2 * b2 * (b2 - 3.0 * al0)) / pr
    elif b12 < b3:
        v = (al0 - 0.5 * bm) / b3
    else:
        v = (al0 * al0 * (3.0 - 2.0 * al0) + b1 * b1 * (b1 - 3.0 * al0)
             + b2 * b2 * (b2 - 3.0 * al0) + b3 * b3 * (b3 - 3.0 * al0)) / pr
    vol = v if al <= 0.5 else 1.0 - v
    return min(1.0, max(0.0, vol))


@njit(cache=True)
def _alpha_bisect(f, m0, m1, m2):
    lo = -(abs(m0) + abs(m1) + abs(m2))
    hi = -lo
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if plane_volume(m0, m1, m2, mid) < f:
            lo = mid
        else:
            hi = mid
        if hi - lo < 1e-15:
            break
    return 0.5 * (lo + hi)


@njit(cache=True)
def plane_alpha(f, m0, m1, m2):
    """alpha such that plane_volume(m, alpha) = f, for |m0|+|m1|+|m2| = 1 (Scardovelli & Zaleski 2000)."""
    a0 = abs(m0)
    a1 = abs(m1)
    a2 = abs(m2)
    q1, q2, q3 = _sort3(a0, a1, a2)
    q12 = q1 + q2
    pr = max(6.0 * q1 * q2 * q3, 1e-50)
    V1 = q1 * q1 * q1 / pr
    V2 = V1 + (q2 - q1) / (2.0 * q3)
    if q3 < q12:
        mm = q3
        V3 = (q3 * q3 * (3.0 * q12 - q3) + q1 * q1 * (q1 - 3.0 * q3) + q2 * q2 * (q2 - 3.0 * q3)) / pr
    else:
        mm = q12
        V3 = mm / (2.0 * q3)
    ch = min(f, 1.0 - f)
    if ch < V1:
        alpha = (pr * ch) ** (1.0 / 3.0)
    elif ch < V2:
        alpha = 0.5 * (q1 + math.sqrt(q1 * q1 + 8.0 * q2 * q3 * (ch - V1)))
    elif ch < V3:
        p = 2.0 * q1 * q2
        q = 3.0 * q1 * q2 * (q12 - 2.0 * q3 * ch) / 2.0
        alpha = _cubic_root(p, q, q12)
        if alpha < 0.0:
            return _alpha_bisect(f, m0, m1, m2)
    elif q12 < q3:
        alpha = q3 * ch + mm / 2.0
    else:
        p = q1 * (q2 + q3) + q2 * q3 - 0.25
        q = 3.0 * q1 * q2 * q3 * (0.5 - ch) / 2.0
        alpha = _cubic_root(p, q, 0.5)
        if alpha < 0.0:
            return _alpha_bisect(f, m0, m1, m2)
    if f > 0.5:
        alpha = 1.0 - alpha
    if m0 < 0.0:
        alpha += m0
    if m1 < 0.0:
        alpha += m1
    if m2 < 0.0:
        alpha += m2
    return alpha


@njit(cache=True)
def youngs_normals(f, m):
    """Youngs normals m = -grad f (index space), normalised to |m|_1 = 1, into m (nx, ny, nz, 3).

    Only interface cells (VOF_EPS < f < 1 - VOF_EPS) get a normal; others get 0.
    Neighbours outside the domain are mirrored (walls).
    """
    nx, ny, nz = f.shape
    for i in prange(nx):
        for j in range(ny):
            for k in range(nz):
                if not is_interface(f[i, j, k]):
                    m[i, j, k, 0] = 0.0
                    m[i, j, k, 1] = 0.0
                    m[i, j, k, 2] = 0.0
                    continue
                gx = 0.0
                gy = 0.0
                gz = 0.0
                for a in range(-1, 2):
                    ii = min(max(i + a, 0), nx - 1)
                    wa = 2.0 if a == 0 else 1.0
                    for b in range(-1, 2):
                        jj = min(max(j + b, 0), ny - 1)
                        wb = 2.0 if b == 0 else 1.0
                        for c in range(-1, 2):
                            kk = min(max(k + c, 0), nz - 1)
                            wc = 2.0 if c == 0 else 1.0
                            val = f[ii, jj, kk]
                            gx += a * wb * wc * val
                            gy += b * wa * wc * val
                            gz += c * wa * wb * val
                mx = -gx
                my = -gy
                mz = -gz
                s = abs(mx) + abs(my) + abs(mz)
                if s < 1e-300:
                    mx = 0.0
                    my = 0.0
                    mz = 1.0
                    s = 1.0
                m[i, j, k, 0] = mx / s
                m[i, j, k, 1] = my / s
                m[i, j, k, 2] = mz / s


@njit(cache=True)
def plane_alphas(f, m, alpha):
    """Plane constants alpha (nx, ny, nz) of the interface cells for normals m."""
    nx, ny, nz = f.shape
    for i in prange(nx):
        for j in range(ny):
            for k in range(nz):
                fc = f[i, j, k]
                if is_interface(fc):
                    alpha[i, j, k] = plane_alpha(fc, m[i, j, k, 0], m[i, j, k, 1], m[i, j, k, 2])
                else:
                    alpha[i, j, k] = 0.0


@njit(cache=True)
def halfspace_fractions(n, s, x0, y0, z0, dx, dy, dz, f):
    """Exact volume fractions of the half-space {n . x <= s} (tank frame [m]) in every cell.

    Cell (i, j, k) spans [x0 + i dx, x0 + (i+1) dx] x ...; in its index space the
    plane is (n0 dx) xi + (n1 dy) eta + (n2 dz) zeta <= s - n . corner.
    """
    nx, ny, nz = f.shape
    for i in range(nx):
        for j in range(ny):
            for k in range(nz):
                c = n[0] * (x0 + i * dx) + n[1] * (y0 + j * dy) + n[2] * (z0 + k * dz)
                f[i, j, k] = plane_volume(n[0] * dx, n[1] * dy, n[2] * dz, s - c)


def level_fractions(grid, normal, volume_m3):
    """Volume fractions of a liquid bounded by the plane normal to ``normal`` holding ``volume_m3``.

    normal : unit vector pointing from the liquid into the air (against the apparent gravity)
    Returns (f, s) with the plane {normal . x = s}; s found by bisection on the (monotonic)
    total volume, to round-off.
    """
    n = np.asarray(normal, dtype=float)
    f = np.zeros(grid.shape)
    x0, y0, z0 = -0.5 * grid.lx, -0.5 * grid.ly, -0.5 * grid.lz
    half = 0.5 * (abs(n[0]) * grid.lx + abs(n[1]) * grid.ly + abs(n[2]) * grid.lz)
    lo, hi = -half, half
    vcell = grid.cell_volume_m3
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        halfspace_fractions(n, mid, x0, y0, z0, grid.dx, grid.dy, grid.dz, f)
        if f.sum() * vcell < volume_m3:
            lo = mid
        else:
            hi = mid
        if hi - lo <= 1e-15 * max(1.0, half):
            break
    s = 0.5 * (lo + hi)
    halfspace_fractions(n, s, x0, y0, z0, grid.dx, grid.dy, grid.dz, f)
    return f, s
