"""Cut cells of a prismatic tank on the Cartesian grid: open volume fractions, face apertures, walls.

FAVOR (fractional area / volume obstacle representation: Hirt & Sicilian, "A porosity
technique for the definition of obstacles in rectangular cell meshes", 4th Int. Conf.
Ship Hydrodynamics, 1985): the tank's walls cut the cells of the box grid around it; each
cell ``c`` keeps its open volume fraction ``theta_c`` (open volume / cell volume) and each
face its open aperture ``a_f`` (open area / face area), and the solver weights volumes by
theta and fluxes by a (:mod:`tanksim_vof.walls`, :class:`~tanksim_vof.walls.SectionWalls`).

Geometry. The tank is a section S (y-z plane, :mod:`tanksim.tank.sections`) swept along x.
A cell is [x0, x1] x [y0, y1] x [z0, z1], where an axis of one cell spans the whole domain
along it (the 2-D x-z grid has ny = 1: the cell's y-range is the whole width; a y-z grid has
nx = 1), so every collapsed axis is averaged over exactly: theta = |R ∩ S| / |R| for the
rectangle R = [y0, y1] x [z0, z1] (in x-z with a circle: the band's mean chord width / W),
a z-face's aperture the part of its y-range inside S (the chord), a y-face's the part of its
z-range, an x-face's that of its cell (the section does not change along x). All are exact
to round-off for every built-in section (:mod:`tanksim_vof.section_clip`).

Internal walls normal to x, on the x-face nearest to their position (x = -L/2 + i dx):

- a bulkhead between compartments: aperture 0 (each compartment its own liquid);
- a transverse baffle of open-area ratio r: the opening is assumed to be the section
  shrunk about its centroid by sqrt(r) (a central opening of the section's shape, as
  :meth:`tanksim.tank.PrismaticShape.wireframe_m` draws it; road-tanker baffles commonly
  have one central orifice, the "conventional" baffle of Modaressi-Tehrani, Rakheja &
  Stiharu, Vehicle System Dynamics 45(6), 2007); its aperture in a cell is the exact part
  of the cell's face inside that opening, so the open area sums to r |S|. The plate has
  no thickness.

Walls in the load integral. The fluid part Omega_c of a cell is closed by its open face
parts and its wall (the section's boundary in the cell, the plates of bulkheads and baffles,
the end walls). By the divergence theorem the wall's area vector N = ∫ n dA and its first
moment tensor M_ed = ∫ (r_e - r_c,e) n_d dA follow exactly from the apertures:

    N_d = -(a_d,hi - a_d,lo) A_d,   M_dd = theta V - (h_d / 2)(a_d,lo + a_d,hi) A_d,
    M_ed = -sum over the open faces normal to d of n_d ∫ (r_e - r_c,e) dA   (e != d),

with the flow apertures (0 on the domain's outer faces and on bulkheads). The wall force of
a pressure linear in the cell, p = P_c + rho_c g_app . (r - r_c), is then exactly
``P_c N + rho_c M^T g_app``; at rest the walls carry the liquid's weight to round-off.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tanksim.validation import require

from .merging import CellMerging
from .plic import halfspace_fractions
from .section_clip import line_interval, rect_moments, scaled_rect_moments


@dataclass(frozen=True)
class CutWallElements:
    """The wall of each cut cell, lumped per cell (all arrays of length N).

    cell     : (N, 3) int, the cell
    area_vec : (N, 3) ∫ n dA over the cell's wall, n out of the fluid into the wall [m^2]
    moment   : (N, 3, 3) M[e, d] = ∫ (r_e - r_c,e) n_d dA about the cell centre [m^3]
    shear_normal, shear_area_m2, shear_dist_m : (N, 2, ...) per cell its section wall (0) and its
        plates normal to x (1): unit normal, area [m^2] and distance from the cell centre [m] for the
        no-slip shear mu u_t / d
    """

    cell: np.ndarray
    area_vec: np.ndarray
    moment: np.ndarray
    shear_normal: np.ndarray
    shear_area_m2: np.ndarray
    shear_dist_m: np.ndarray


def _snap_face(x_m: float, grid, what: str) -> int:
    """Index of the interior x-face nearest to ``x_m`` [m, tank frame]."""
    i = int(round((x_m + 0.5 * grid.lx) / grid.dx))
    require(what, x_m, lambda v: 1 <= i <= grid.nx - 1,
            f"at least one cell (dx = {grid.dx:g} m) from the tank ends on grid {grid.label()}")
    return i


class CutCellGeometry:
    """Open volume fractions, face apertures and wall elements of a prismatic tank on ``grid``.

    section : the tank's :class:`~tanksim.tank.cross_section.CrossSection` (its bounding box is
              the grid's y-z domain); compartments : :class:`~tanksim.tank.Compartment` s tiling
              the grid's x-range (bulkheads between them, baffles inside).

    Attributes: ``theta`` (nx, ny, nz) open volume fraction; ``apertures`` (ax, ay, az), the flow
    apertures of the faces (shapes of u, v, w; 0 on the outer faces and on bulkheads);
    ``compartment`` (nx,) compartment index of each cell column; ``elements``
    (:class:`CutWallElements`); ``open_volume_m3``; ``bulkhead_faces``, ``baffle_faces`` (x-face indices);
    ``merging`` (:class:`~tanksim_vof.merging.CellMerging`: the small cells' groups for the VOF).
    """

    def __init__(self, grid, section, compartments=()):
        self.grid = grid
        self.section = section
        nx, ny, nz = grid.shape
        dy, dz = grid.dy, grid.dz
        ye = -0.5 * grid.ly + dy * np.arange(ny + 1)
        ze = -0.5 * grid.lz + dz * np.arange(nz + 1)
        ye[-1], ze[-1] = 0.5 * grid.ly, 0.5 * grid.lz
        self._ye, self._ze = ye, ze
        raw = np.array([[rect_moments(section, ye[j], ye[j + 1], ze[k], ze[k + 1]) for k in range(nz)]
                        for j in range(ny)])                      # (ny, nz, 3): area, ∫y, ∫z
        self.section_raw = raw
        theta2 = np.clip(raw[:, :, 0] / (dy * dz), 0.0, 1.0)
        theta2[theta2 < 1e-12] = 0.0  # slivers of round-off size are solid
        # z-faces: (ny, nz+1) open length along y and its first moment; y-faces: (ny+1, nz) along z
        zf = np.array([[line_interval(section, 1, ze[k], ye[j], ye[j + 1]) for k in range(nz + 1)]
                       for j in range(ny)])
        yf = np.array([[line_interval(section, 0, ye[j], ze[k], ze[k + 1]) for k in range(nz)]
                       for j in range(ny + 1)])
        az2, ay2 = np.clip(zf[:, :, 0] / dy, 0.0, 1.0), np.clip(yf[:, :, 0] / dz, 0.0, 1.0)
        self.geometric_az, self.geometric_ay = az2.copy(), ay2.copy()
        az2[:, 0] = az2[:, -1] = 0.0
        ay2[0, :] = ay2[-1, :] = 0.0
        # a face on the section's boundary (a straight wall along a grid line) borders a solid cell: closed
        az2[:, 1:-1] *= (np.minimum(theta2[:, :-1], theta2[:, 1:]) > 0.0)
        ay2[1:-1, :] *= (np.minimum(theta2[:-1, :], theta2[1:, :]) > 0.0)
        self.theta = np.broadcast_to(theta2, (nx, ny, nz)).copy()
        ax = np.broadcast_to(theta2, (nx + 1, ny, nz)).copy()
        ax[0] = ax[-1] = 0.0
        self._zf_moment, self._yf_moment = zf[:, :, 1], yf[:, :, 1]
        self._zf_moment[:, 0] = self._zf_moment[:, -1] = 0.0
        self._yf_moment[0, :] = self._yf_moment[-1, :] = 0.0
        self.compartment = np.zeros(nx, dtype=np.int64)
        self.bulkhead_faces, self.baffle_faces = [], []
        self._hole_raw = {}
        comps = tuple(compartments)
        for n, c in enumerate(comps[1:], start=1):
            i = _snap_face(c.x_start_m, grid, "tank bulkhead x_m")
            self.bulkhead_faces.append(i)
            self.compartment[i:] = n
            ax[i] = 0.0
        for c in comps:
            for b in c.baffles:
                i = _snap_face(b.x_m, grid, "tank baffle x_m")
                if i in self.bulkhead_faces or i in self.baffle_faces:
                    raise ValueError(f"tank baffle x_m = {b.x_m!r} is not allowed on grid {grid.label()}: it falls on "
                                     f"the x-face {i} of another bulkhead or baffle (refine the grid along x)")
                hole = self._hole(b.open_area_ratio)
                self._hole_raw[i] = hole
                ax[i] = hole[:, :, 0] / (dy * dz)
                self.baffle_faces.append(i)
        self.apertures = (ax, np.broadcast_to(ay2[None], (nx, ny + 1, nz)).copy(),
                          np.broadcast_to(az2[None], (nx, ny, nz + 1)).copy())
        self.open_mask = tuple((a > 0.0).astype(float) for a in self.apertures)
        self.open_volume_m3 = float(self.theta.sum()) * grid.cell_volume_m3
        self.elements = self._elements()
        #: small cells merged with a neighbour for the VOF and its step bound (:mod:`tanksim_vof.merging`)
        self.merging = CellMerging(self)

    def compartment_volumes_m3(self) -> np.ndarray:
        """Open volume of each compartment [m^3]."""
        per_column = self.theta.sum(axis=(1, 2)) * self.grid.cell_volume_m3
        return np.bincount(self.compartment, weights=per_column, minlength=len(self.bulkhead_faces) + 1)

    def level_fractions(self, normal, volumes_m3) -> np.ndarray:
        """Open-volume fractions f of a liquid under the plane normal to ``normal`` (unit, from the liquid
        into the air) holding ``volumes_m3[c]`` [m^3] in compartment c: each compartment its own plane,
        found by bisection on its (monotone) volume sum theta f V, the cells porous cubes."""
        g = self.grid
        n = np.asarray(normal, dtype=float)
        f = np.zeros(g.shape)
        out = np.zeros(g.shape)
        x0, y0, z0 = -0.5 * g.lx, -0.5 * g.ly, -0.5 * g.lz
        half = 0.5 * (abs(n[0]) * g.lx + abs(n[1]) * g.ly + abs(n[2]) * g.lz)
        vcell = g.cell_volume_m3
        for c, target in enumerate(volumes_m3):
            cols = self.compartment == c
            if target <= 0.0:
                continue
            lo, hi = -half, half
            for _ in range(200):
                mid = 0.5 * (lo + hi)
                halfspace_fractions(n, mid, x0, y0, z0, g.dx, g.dy, g.dz, f)
                if float((f[cols] * self.theta[cols]).sum()) * vcell < target:
                    lo = mid
                else:
                    hi = mid
                if hi - lo <= 1e-15 * max(1.0, half):
                    break
            halfspace_fractions(n, 0.5 * (lo + hi), x0, y0, z0, g.dx, g.dy, g.dz, f)
            out[cols] = f[cols]
        out[self.theta <= 0.0] = 0.0
        return out

    def _hole(self, ratio: float) -> np.ndarray:
        """(ny, nz, 3) moments of the cells' rectangles ∩ the baffle opening (section shrunk by sqrt(ratio))."""
        ye, ze = self._ye, self._ze
        c = self.section.properties.centroid_m
        s = float(np.sqrt(ratio))
        return np.array([[scaled_rect_moments(self.section, c, s, ye[j], ye[j + 1], ze[k], ze[k + 1])
                          for k in range(len(ze) - 1)] for j in range(len(ye) - 1)])

    def _plate_raw(self, i: int) -> np.ndarray:
        """(ny, nz, 3) moments of the closed part of x-face i (the whole section part, or around a baffle's opening)."""
        if i in self._hole_raw:
            return self.section_raw - self._hole_raw[i]
        if self.apertures[0][i].any():
            return np.zeros_like(self.section_raw)
        return self.section_raw

    def _elements(self) -> CutWallElements:
        g = self.grid
        nx, ny, nz = g.shape
        dx, dy, dz = g.spacing
        vol = g.cell_volume_m3
        yc = g.centres(1)  # every axis in full: a collapsed one (one cell, closed outer faces) gives the
        # rigid column's load along it through M_dd = theta V, whichever axis it is (x-z, y-z or 3-D)
        zc = g.centres(2)
        ax, ay, az = self.apertures
        plates = {i: self._plate_raw(i) for i in range(nx + 1)}
        cells, avec, mom, sn, sa, sd = [], [], [], [], [], []
        for i in range(nx):
            lo_p, hi_p = plates[i], plates[i + 1]
            for j in range(ny):
                for k in range(nz):
                    th = self.theta[i, j, k]
                    if th <= 0.0:
                        continue
                    N = np.zeros(3)
                    M = np.zeros((3, 3))
                    # z: the section wall's vertical part
                    a_lo, a_hi = az[i, j, k], az[i, j, k + 1]
                    N[2] = -(a_hi - a_lo) * dx * dy
                    M[2, 2] = th * vol - 0.5 * dz * (a_lo + a_hi) * dx * dy
                    M[1, 2] = -dx * ((self._zf_moment[j, k + 1] - yc[j] * a_hi * dy)
                                     - (self._zf_moment[j, k] - yc[j] * a_lo * dy))
                    b_lo, b_hi = ay[i, j, k], ay[i, j + 1, k]
                    N[1] = -(b_hi - b_lo) * dx * dz
                    M[1, 1] = th * vol - 0.5 * dy * (b_lo + b_hi) * dx * dz
                    M[2, 1] = -dx * ((self._yf_moment[j + 1, k] - zc[k] * b_hi * dz)
                                     - (self._yf_moment[j, k] - zc[k] * b_lo * dz))
                    n_sec = N.copy()
                    # x: plates (end walls, bulkheads, baffles) on the cell's two x-faces
                    c_lo, c_hi = ax[i, j, k], ax[i + 1, j, k]
                    N[0] = -(c_hi - c_lo) * dy * dz
                    M[0, 0] = th * vol - 0.5 * dx * (c_lo + c_hi) * dy * dz
                    p_lo, p_hi = lo_p[j, k], hi_p[j, k]
                    M[2, 0] = (p_hi[2] - zc[k] * p_hi[0]) - (p_lo[2] - zc[k] * p_lo[0])
                    M[1, 0] = (p_hi[1] - yc[j] * p_hi[0]) - (p_lo[1] - yc[j] * p_lo[0])
                    if not (N.any() or abs(M[0, 0]) + abs(M[1, 1]) + abs(M[2, 2]) > 1e-14 * vol):
                        continue
                    cells.append((i, j, k))
                    avec.append(N)
                    mom.append(M)
                    a_sec = float(np.linalg.norm(n_sec))
                    plate = (p_lo[0] + p_hi[0])
                    sn.append([n_sec / a_sec if a_sec > 0 else np.zeros(3),
                               [np.sign(p_hi[0] - p_lo[0]) if plate > 0 else 0.0, 0.0, 0.0]])
                    sa.append([a_sec, abs(p_hi[0] - p_lo[0])])
                    sd.append([0.5 * float(np.abs(n_sec / a_sec) @ g.spacing) if a_sec > 0 else 1.0, 0.5 * dx])
        return CutWallElements(np.array(cells, dtype=np.int64).reshape(-1, 3), np.array(avec).reshape(-1, 3),
                               np.array(mom).reshape(-1, 3, 3), np.array(sn, float).reshape(-1, 2, 3),
                               np.array(sa, float).reshape(-1, 2), np.array(sd, float).reshape(-1, 2))


def cut_courant_factors(geometry) -> np.ndarray:
    """Per axis, max over the open interior faces of a_f / min(theta_L, theta_R) (at least 1): the factor by
    which a face's Courant number grows in the cut cells' open volume (the VOF's step bound)."""
    th = geometry.theta
    out = np.ones(3)
    for ax, a in enumerate(geometry.apertures):
        n = th.shape[ax]
        if n < 2:
            continue
        inner = a[tuple(slice(1, n) if d == ax else slice(None) for d in range(3))]
        lo = th[tuple(slice(0, n - 1) if d == ax else slice(None) for d in range(3))]
        hi = th[tuple(slice(1, n) if d == ax else slice(None) for d in range(3))]
        den = np.minimum(lo, hi)
        ok = inner > 0.0
        if ok.any():
            out[ax] = max(1.0, float((inner[ok] / den[ok]).max()))
    return out


def width_inertia_kgm2(tank, density_kgpm3: float, fill_ratio: float) -> float:
    """int y^2 dm [kg m^2] of the liquid at rest in a prismatic tank (each compartment its own fill): what
    the 2-D x-z model's column, rigid across the width, adds to the roll and yaw inertia."""
    from tanksim.tank.cross_section import UP
    total = 0.0
    for comp, fill in zip(tank.compartments, tank.compartment_fills(fill_ratio)):
        if fill > 0.0:
            p = tank.section.liquid_normal(fill, UP).properties
            total += density_kgpm3 * comp.length_m * (p.izz_m4 + p.area_m2 * p.centroid_m[0] ** 2)
    return total


def bulkhead_aligned_cells(cells: tuple[int, ...], tank) -> tuple[int, ...]:
    """``cells`` with the x count raised (to at most 4 times the asked one) to the first count that puts every
    bulkhead of ``tank`` on a cell face (to 1e-9 of a cell), so that each compartment's liquid volume and
    centre are the shape's exactly; unchanged if the tank has none or no such count exists (the bulkheads
    then sit on the nearest face). Baffles are placed on the nearest face, whatever the count."""
    comps = getattr(tank, "compartments", ())
    if len(comps) < 2:
        return tuple(cells)
    length = float(tank.length_m)
    pos = np.array([(c.x_start_m + 0.5 * length) / length for c in comps[1:]])
    for nx in range(int(cells[0]), 4 * int(cells[0]) + 1):
        s = pos * nx
        if np.all(np.abs(s - np.round(s)) <= 1e-9) and np.all((np.round(s) >= 1) & (np.round(s) <= nx - 1)):
            return (nx, *cells[1:])
    return tuple(cells)
