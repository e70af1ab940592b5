"""The ``vof`` backend: two-phase Navier-Stokes + PLIC-VOF in the moving tank frame.

One time step of length dt (the phases, in order; see each module's docstring):

1. ``vof``: advect the volume fraction with the projected velocity u^n
   (Weymouth-Yue split PLIC, :mod:`tanksim_vof.advection`);
2. ``properties``: rho, mu at t^{n+1} from f^{n+1} (arithmetic mixture);
   and, sweep by sweep with the same mass fluxes, the momentum rho_f u (mass-momentum
   consistent transport, :func:`tanksim_vof.momentum.transport_sweep`);
3. ``predictor``: u* adding viscosity and the apparent body force of the tank frame
   (:mod:`tanksim_vof.momentum`);
4. ``projection``: variable-density Poisson solve (multigrid-preconditioned CG, the
   default in 2-D and 3-D, or sparse LU) or the Dodd-Ferrante split with a DCT solve
   (option); u^{n+1} divergence-free (:mod:`tanksim_vof.pressure`).

The phases are the methods ``_transport`` (1 and 2), ``_predict`` and ``_project``, then ``_check`` and
``_step_loads`` (``benchmarks/bench_vof.py --profile`` times each); their kernels are fused into one call per
phase (:mod:`tanksim_vof.step_kernels`), working in arrays allocated once in ``_alloc``.

Planes: a 2-D grid is the x-z plane (braking: surge, heave, pitch resolved; the column
rigid across the width) or, with ``plane="yz"``, the y-z plane (lateral slosh: sway,
heave, roll resolved; the column rigid along the tank's length); a 3-D grid resolves all
six motions. Arrays and loads are in tank axes in every mode (:mod:`tanksim_vof.grid`).

Advancing f with the old velocity and the velocity with the new f makes the
free-surface oscillator symplectic (no numerical growth or decay of sloshing).

Sub-cycling: ``advance(motion, dt)`` holds the supplied motion over the interval
and takes as many adaptive steps as needed (or, for an interval much shorter than
the stable step, one step that runs ahead of the caller; see :meth:`VofBackend.advance`),
and returns the mean wall load over the interval. Each step is

    dt_step = cfl * 2 / ((C + V) + sqrt((C + V)^2 + 4 G))

(Kang, Fedkiw & Liu, J. Sci. Comput. 15, 2000) with C = sum |u|max / h
(advection), V = 2 nu_max sum 1/h^2 (viscosity) and G = |g_app|max / h_min
(body force), further capped by the per-direction Courant number
``|u| dt / h <= cfl <= 0.5`` that keeps the VOF bounded, and by ``max_dt_s``.

Failures (non-finite fields, a time step collapsing below ``min_dt_s``, a
volume error above ``volume_tolerance``, fractions leaving [0, 1]) raise
:class:`tanksim.fluid.FluidBackendError` with the time and the cell; the
backend's state is then rolled back to the end of the last completed
``advance`` call, so diagnostics and the free surface remain readable.
"""

from __future__ import annotations

import math

import numpy as np

from tanksim.fluid.contract import (FluidBackend, FluidBackendError, FluidLoads, TankMotion,
                                    require_in_range, require_positive)

from .advection import VofAdvection
from .grid import DEFAULT_GRID_2D, DEFAULT_GRID_YZ, Grid
from .loads import closed_face_loads, column_inertia_loads, cut_wall_loads, liquid_integrals, wall_loads
from .planes import PLANE_MOTIONS, describe, options_for_motions, plane_of
from .plic import level_fractions
from .pressure import ExactProjection, SplitProjection, effective_pressure
from .surface import surface_mesh
from .cutcells import bulkhead_aligned_cells, cut_courant_factors, width_inertia_kgm2
from .merging import kernel_args as merging_kernel_args
from . import threads
from .step_kernels import abs_maxima, advect_transport, predict_all, properties, scan_fields
from .walls import WALL_MODELS

AIR_DENSITY_KGPM3 = 1.2
AIR_VISCOSITY_PAS = 1.8e-5


class VofBackend(FluidBackend):
    """Full volume-of-fluid Navier-Stokes backend (liquid and air) for box and prismatic tanks.

    The tank shapes it models are the keys of :data:`tanksim_vof.walls.WALL_MODELS`: the box, and the
    circular, elliptic and modified-oval sections on cut cells (:mod:`tanksim_vof.cutcells`),
    which also carry compartments (bulkheads, each its own fill) and transverse baffles (a box with
    any of these takes the cut cells of its rectangular section). With cut cells the solver is
    ``mgcg`` (or ``exact``; not ``split``); the consistent momentum transport moves the momentum with
    the open part of each face, and the momentum it carries into closed faces (bulkheads, the outer
    walls) is the walls' load (:func:`tanksim_vof.loads.closed_face_loads`).

    Options (keyword arguments):

    grid : str or tuple of int, default ``"128x56"`` (x-z), ``"48x40"`` (y-z)
        ``"NXxNZ"`` for the 2-D x-z plane model (braking; forces for the full
        tank width, nothing varying across it), ``"NYxNZ"`` with ``plane="yz"``
        or ``"NXxNYxNZ"`` for 3-D. With bulkheads, NX is raised to the first count (up to 4 NX)
        that puts them on cell faces (:func:`tanksim_vof.cutcells.bulkhead_aligned_cells`; e.g.
        32 -> 33 for three equal compartments).
    plane : ``"xz"`` (default with a 2-D grid) or ``"yz"``
        The 2-D plane: ``yz`` is the cross-section (lateral slosh: sway, heave, roll;
        the liquid column along x moves with the tank, rigid along it). Not allowed
        with a 3-D grid.
    cfl : float in (0, 0.5], default 0.5
        Courant number of the adaptive step (0.5 is the Weymouth-Yue bound).
    max_dt_s : float > 0, default 0.01 (mgcg, exact), 0.0025 (split solver)
        Upper bound of the internal step [s].
    air_density_kgpm3 : float > 0, default 1.2
    air_viscosity_Pas : float >= 0, default 1.8e-5
    volume_tolerance : float > 0, default 1e-9
        Relative liquid-volume error that stops the run.
    min_dt_s : float > 0, default 1e-7
        A stable step below this stops the run (unrecoverable CFL collapse).
    solver : ``"mgcg"`` (default), ``"exact"`` or ``"split"`` (not with cut cells)
        Pressure solver (:mod:`tanksim_vof.pressure`): ``mgcg`` and ``exact`` are the
        same variable-density projection, solved by multigrid-preconditioned CG
        (:mod:`tanksim_vof.multigrid`, relative residual 1e-11 in 2-D, 1e-9 in 3-D; ~15 iterations and
        ~4 ms on 128x56; 3-D figures in ``benchmarks/bench_vof.py``) or by a sparse LU
        per step (~10 ms on 128x56, but ~2 s per step on 64x24x28); ``split`` is the
        Dodd-Ferrante split with
        a DCT solve (~1 ms in 3-D), divergence-free to round-off and exact at
        rest, but its wall loads carry step-to-step noise (the liquid pressure is
        recovered as p_hat + (rho/rho0) delta) and it was unstable above
        ~5 ms steps in a 0.05 g slosh, so keep ``max_dt_s`` at or below 0.0025 with it.
    momentum_advection : ``"consistent"`` (default) or ``"upwind"``
        ``consistent``: the momentum rho_f u is transported with the VOF's own mass fluxes
        (:func:`tanksim_vof.momentum.transport_sweep`), which conserves the fluid's momentum
        and keeps the wall loads equal to its momentum balance; ``upwind``: first-order
        upwind advective form (u . grad) u, not conservative across the interface (kept for
        comparison).
    """

    name = "vof"
    # report (tanksim.report): line style of its curves; what kind of model it is
    plot_style = "-"
    model_kind = "flow"
    fill_range = (0.0, 1.0, True, True)
    supported_shapes = tuple(WALL_MODELS)
    supports_compartments = True
    supports_baffles = True
    #: with the default 2-D (x-z) grid; the y-z plane resolves sway, heave, roll, a 3-D grid all six
    #: (the instance's attribute)
    resolved_motions = PLANE_MOTIONS["xz"]
    option_specs = {
        "grid": "cells 'NXxNZ' (2-D, x-z plane), 'NYxNZ' (plane=yz) or 'NXxNYxNZ' (3-D), default "
                + "x".join(map(str, DEFAULT_GRID_2D)) + " (x-z), " + "x".join(map(str, DEFAULT_GRID_YZ)) + " (y-z)",
        "plane": "2-D plane: 'xz' (default, braking) or 'yz' (cross-section, lateral slosh); not with a 3-D grid",
        "cfl": "Courant number of the adaptive step, in (0, 0.5] (default 0.5)",
        "max_dt_s": "upper bound of the internal step [s] (default 0.01; 0.0025 with solver=split)",
        "air_density_kgpm3": "air density [kg/m^3] (default 1.2)",
        "air_viscosity_Pas": "air dynamic viscosity [Pa s] (default 1.8e-5)",
        "volume_tolerance": "relative liquid-volume error that stops the run (default 1e-9)",
        "min_dt_s": "a stable step below this stops the run [s] (default 1e-7)",
        "solver": "pressure solver: 'mgcg' (default), 'exact' or 'split' (not with cut cells)",
        "momentum_advection": "'consistent' (default) or 'upwind'",
    }

    def __init__(self, tank, liquid, fill_ratio, **options):
        super().__init__(tank, liquid, fill_ratio, **options)
        self.cells, self.plane = plane_of(options)   # a bad plane, or a plane with a 3-D grid: InputError
        self.resolved_motions = PLANE_MOTIONS[self.plane]
        walls = WALL_MODELS[tank.name]
        if self.plane == "xz":   # bulkheads are normal to x: on cell faces along x (no x cells in y-z)
            self.cells = bulkhead_aligned_cells(self.cells, tank)
        self.grid = Grid.for_tank(self.cells, *walls.domain_m(tank), plane=self.plane)
        self.walls = walls.for_tank(self.grid, tank)
        self.geo = self.walls.geometry  # cut cells (curved walls, bulkheads, baffles), or None
        cut = self.geo is not None
        self.solver = options.get("solver", "mgcg")
        if cut and self.solver == "split":
            raise ValueError(f"solver = 'split' is not allowed for a {tank.name} tank with cut cells (curved "
                             f"walls, bulkheads or baffles): use 'mgcg' or 'exact', which have the apertures")
        if self.solver not in ("split", "exact", "mgcg"):
            raise ValueError(f"solver = {self.solver!r} is not allowed: must be 'mgcg' (variable-density "
                             f"projection, multigrid-preconditioned CG), 'exact' (the same, sparse LU) or "
                             f"'split' (Dodd-Ferrante + DCT)")
        self.momentum_advection = options.get("momentum_advection", "consistent")
        if self.momentum_advection not in ("consistent", "upwind"):
            raise ValueError(f"momentum_advection = {self.momentum_advection!r} is not allowed: must be "
                             f"'consistent' (mass-momentum consistent transport) or 'upwind'")
        self.cfl = require_in_range("cfl", options.get("cfl", 0.5), 0.0, 0.5, lo_open=True)
        default_max_dt = 0.0025 if self.solver == "split" else 0.01
        self.max_dt_s = require_positive("max_dt_s", options.get("max_dt_s", default_max_dt))
        self.rho_air = require_positive("air_density_kgpm3", options.get("air_density_kgpm3", AIR_DENSITY_KGPM3))
        mu_air = float(options.get("air_viscosity_Pas", AIR_VISCOSITY_PAS))
        if not math.isfinite(mu_air) or mu_air < 0.0:
            raise ValueError(f"air_viscosity_Pas = {mu_air!r} is not allowed: must be finite and >= 0")
        self.mu_air = mu_air
        self.volume_tolerance = require_positive("volume_tolerance", options.get("volume_tolerance", 1e-9))
        self.min_dt_s = require_positive("min_dt_s", options.get("min_dt_s", 1e-7))
        self.rho_liq = float(liquid.density_kgpm3)
        self.mu_liq = float(liquid.dynamic_viscosity_Pas)
        self._initialized = False

    @classmethod
    def contract_test_options(cls) -> dict:
        """Cheap options for the shared backend contract tests: a coarse 2-D grid."""
        return {"grid": "32x16"}

    @classmethod
    def study_options(cls, quick: bool, grid: str | None) -> dict:
        """The study's grid, if it asks for one (see :meth:`FluidBackend.study_options`)."""
        return {"grid": grid} if grid else {}

    @classmethod
    def relative_cost(cls, options: dict) -> float:
        """1 + cells x (cells along the longest axis) / 40000 (see :meth:`FluidBackend.relative_cost`): a step
        costs about the cell count and the stable step shrinks with the cell size. Measured wall time per
        simulated second over a rigid-cargo run's: 3.4 on 64x28, 12.6 on 96x42, 2.8 on 48x40 (y-z)."""
        cells, _ = plane_of(options)
        return 1.0 + math.prod(cells) * max(cells) / 40000.0

    @classmethod
    def options_for_motions(cls, motions) -> dict:
        """Options for a run exciting ``motions`` (see :meth:`FluidBackend.options_for_motions`): the
        y-z plane on its default grid when a lateral motion (sway, roll) is excited, else none (x-z)."""
        return options_for_motions(motions)

    @classmethod
    def describe_model(cls, options: dict, tank=None) -> str:
        """One line on the model with ``options`` (see :meth:`FluidBackend.describe_model`)."""
        return describe(options, tank)

    @classmethod
    def report_notes(cls, options: dict) -> dict[str, str]:
        """The report's clauses on this model (see :meth:`FluidBackend.report_notes`)."""
        if plane_of(options)[1] == "xz":
            return {"lateral": "the 2-D vof model has no y dimension at all"}
        return {}

    # -- set-up -----------------------------------------------------------------

    def _alloc(self):
        g = self.grid
        nx, ny, nz = g.shape
        self.f = np.zeros(g.shape)
        self.u = np.zeros((nx + 1, ny, nz))
        self.v = np.zeros((nx, ny + 1, nz))
        self.w = np.zeros((nx, ny, nz + 1))
        self.us = np.zeros_like(self.u)
        self.vs = np.zeros_like(self.v)
        self.ws = np.zeros_like(self.w)
        self.mq = (np.zeros_like(self.u), np.zeros_like(self.v), np.zeros_like(self.w))
        self.bnd = (np.zeros_like(self.u), np.zeros_like(self.v), np.zeros_like(self.w))
        self.comps = tuple(a for a in range(3) if a != g.flat_axis)  # the velocity components solved for
        self.rho = np.zeros(g.shape)
        self.mu = np.zeros(g.shape)
        self.P = np.zeros(g.shape)
        self.vof = VofAdvection(g.shape, g.dim, self.geo)
        if self.solver in ("exact", "mgcg"):
            self.proj = ExactProjection(g, min(self.rho_air, self.rho_liq),
                                        method="lu" if self.solver == "exact" else "mgcg", geometry=self.geo)
        else:
            self.proj = SplitProjection(g, min(self.rho_air, self.rho_liq))
        self.h = g.spacing
        self.ext = np.array([g.lx, g.ly, g.lz])
        self._half_diagonal_m = 0.5 * float(np.linalg.norm(self.ext))   # bounds |r| in the tank (step size)
        self._h_min_m = float(self.h.min())
        self.xc, self.yc, self.zc = g.centres(0), g.centres(1), g.centres(2)
        self._sums = np.zeros(12)
        self._load_buf = np.zeros(6)
        nu_max = max(self.mu_liq / self.rho_liq, self.mu_air / self.rho_air)
        self._visc_rate = 2.0 * nu_max * float(np.sum(1.0 / self.h ** 2))  # V of the step formula [1/s]
        # per axis the largest a_f / theta of an open face's cells: the VOF's Courant bound in cut cells
        self._cut_courant = np.ones(3) if self.geo is None else cut_courant_factors(self.geo)
        # cut cells: per face max(1, a_f / min(Theta_L, Theta_R)), small cells counted with their merged group's
        # open volume Theta (merging.py); the bound then takes each face's own speed (None: the box's, as above)
        self._face_courant = None if self.geo is None else self.geo.merging.face_factors
        self._theta = np.ones(g.shape) if self.geo is None else self.geo.theta
        self._acour = None if self.geo is None else tuple(np.zeros_like(a) for a in self.geo.apertures)
        self._closed_mq = None if self.geo is None else tuple(np.zeros_like(a) for a in self.geo.apertures)
        # 2-D: the liquid column's inertia along the flat axis: x-z, int y^2 dm across the width (box:
        # m b^2 / 12; a section: its wetted izz); y-z, m L^2 / 12 along the prismatic tank's length
        if g.flat_axis == 1:
            self._column_inertia_kgm2 = self.liquid_mass_kg * g.ly ** 2 / 12.0 if self.geo is None else \
                width_inertia_kgm2(self.tank, self.rho_liq, self.fill_ratio)
        else:
            self._column_inertia_kgm2 = self.liquid_mass_kg * g.lx ** 2 / 12.0 if g.flat_axis == 0 else 0.0
        # snapshot buffers of the fields (f, u, v, w, p, p_old, phat, P) for the rollback
        self._snap_fields = tuple(np.zeros_like(a) for a in self._fields())
        # the step kernels' flags and the cut-cell arrays they take (1-element stand-ins for the box)
        self._solve = np.array([a in self.comps for a in range(3)])
        self._sweep_axes = np.array([not flat for flat in self.vof.flat])
        # 3-D grids: the predictor and the box's VOF sweeps on numba's threads (bit-identical to the serial
        # kernels, which the 2-D grids keep: there the threads do not pay, measured on the 128x56 x-z case)
        three_d = self.grid.dim == 3
        self._advect_transport = threads.advect_transport if three_d else advect_transport
        self._predict_all = threads.predict_all if three_d else predict_all
        none = np.zeros((1, 1, 1))
        self._cut_args = (self._theta,) + (self.geo.apertures + self._acour if self.geo is not None else (none,) * 6)
        self._merge_args = merging_kernel_args(None if self.geo is None else self.geo.merging)
        self._merge_counts = np.zeros(3)

    def _properties(self):
        properties(self.f, self.rho_liq, self.rho_air, self.mu_liq, self.mu_air, self.rho, self.mu)

    def initialize(self, motion: TankMotion) -> FluidLoads:
        """Level liquid perpendicular to the apparent gravity at the tank centre, at rest, hydrostatic."""
        self._alloc()
        g = self.grid
        G = motion.gravity_mps2 - motion.acceleration_mps2
        nrm = -G.copy()
        if g.flat_axis >= 0:
            nrm[g.flat_axis] = 0.0
        if np.linalg.norm(nrm) < 1e-12:
            nrm = np.array([0.0, 0.0, 1.0])
        nrm /= np.linalg.norm(nrm)
        if self.geo is None:
            self.volume0_m3 = self.fill_ratio * g.lx * g.ly * g.lz
            self.f, _ = level_fractions(g, nrm, self.volume0_m3)
        else:
            fills = np.array(self.tank.compartment_fills(self.fill_ratio))
            volumes = fills * self.geo.compartment_volumes_m3()
            self.volume0_m3 = float(volumes.sum())
            self.f = self.geo.level_fractions(nrm, volumes)
        self._properties()
        # hydrostatic pressure: discrete column integration (exact balance for a level surface)
        rho = self.rho
        nz = g.nz
        p = np.zeros(g.shape)
        X, Y = np.meshgrid(self.xc, self.yc, indexing="ij")
        p[:, :, nz - 1] = rho[:, :, nz - 1] * (G[0] * X + G[1] * Y)
        for k in range(nz - 2, -1, -1):
            rho_f = 0.5 * (rho[:, :, k] + rho[:, :, k + 1])
            p[:, :, k] = p[:, :, k + 1] - rho_f * G[2] * g.dz
        self.proj.set_pressure(p)
        self.P[...] = self.proj.p
        self.time_s = float(motion.time_s)
        self.steps = 0
        self.last_dt_s = 0.0
        self._motion = motion
        self._initialized = True
        self._t_call = self.time_s
        loads = self._loads(motion)
        fz = self.frozen_cargo.loads(motion)
        self._history = [(-math.inf, self.time_s, np.concatenate([loads.force_N, loads.moment_Nm]),
                          np.concatenate((fz.force_N, fz.moment_Nm)))]
        self._save_state(fields=True)
        return loads

    # -- state save/restore (for readable state after a failure) -----------------

    def _fields(self):
        pr = self.proj
        return (self.f, self.u, self.v, self.w, pr.p, pr.p_old, pr.phat, self.P)

    def _save_state(self, fields: bool):
        """Snapshot for the rollback. The fields change only when a step is taken, so they are
        copied (into preallocated buffers) only if ``fields``; the scalars every call."""
        if fields:
            for buf, a in zip(self._snap_fields, self._fields()):
                np.copyto(buf, a)
        self._snapshot = (self.proj.dt_old, self.time_s, self.steps, self.vof.parity, self._motion,
                          self._t_call, list(self._history))

    def _restore_state(self):
        pr = self.proj
        (pr.dt_old, self.time_s, self.steps, self.vof.parity, self._motion, self._t_call,
         hist) = self._snapshot
        self._history = list(hist)
        f, u, v, w, p, po, ph, P = self._snap_fields
        self.f[...] = f
        self.u[...] = u
        self.v[...] = v
        self.w[...] = w
        # separate arrays (the projection may alias phat and p, and rotates its buffers)
        pr.p = p.copy()
        pr.p_old = po.copy()
        pr.phat = ph.copy()
        self.P[...] = P
        self._properties()

    # -- time stepping ------------------------------------------------------------

    def _body(self, motion):
        """(g - a, alpha, omega) of ``motion`` (tank frame). In 2-D the predictor uses only the
        in-plane part; the rest acts on the column rigid along the flat axis through its
        load (loads.py)."""
        G = np.ascontiguousarray(motion.gravity_mps2 - motion.acceleration_mps2, dtype=float)
        al = np.ascontiguousarray(motion.angular_acceleration_radps2, dtype=float)
        om = np.ascontiguousarray(motion.angular_velocity_radps, dtype=float)
        return G, al, om

    def _accel_bound(self, G, al, om):
        """max |g - a + alpha x r + omega x (omega x r)| over the tank [m/s^2], bounded with |r| <= half
        its diagonal (the step size's body-force term; one value per call of :meth:`advance`)."""
        rmax = self._half_diagonal_m
        return float(np.linalg.norm(G) + np.linalg.norm(al) * rmax + np.dot(om, om) * rmax)

    def _stable_dt(self, gmax):
        """The adaptive step [s] (module docstring) under the body-force bound ``gmax`` (:meth:`_accel_bound`).
        Cut cells: the Courant speeds are each face's |u| times
        max(1, a_f / min(Theta_L, Theta_R)), small cells counted with their merged group's open volume, and the
        cut cells' inflow through both faces along an axis (:meth:`tanksim_vof.merging.CellMerging.courant_speeds`)."""
        h = self.h
        if self._face_courant is None:
            umax = abs_maxima(self.u, self.v, self.w, self._cut_courant)
        else:  # cut cells: each face's |u| a_f / min(Theta_L, Theta_R) (merged groups' Theta), two-sided inflow
            umax = self.geo.merging.courant_speeds(self.u, self.v, self.w)
        C = sum(um / hh for um, hh in zip(umax, h))
        V = self._visc_rate
        Gt = gmax / self._h_min_m
        cv = C + V
        den = cv + math.sqrt(cv * cv + 4.0 * Gt)
        dt = self.cfl * 2.0 / den if den > 0.0 else self.max_dt_s
        for um, hh in zip(umax, h):
            if um > 0.0:
                dt = min(dt, self.cfl * hh / um)
        return min(dt, self.max_dt_s)

    def _step(self, G, al, om, dt):
        """One step of length dt [s]: its phases (each one method, so that a benchmark can time them)."""
        self._transport(dt)
        self._predict(G, al, om, dt)
        self._project(dt)
        self.time_s += dt
        self.steps += 1
        self.last_dt_s = dt

    def _transport(self, dt):
        """``vof`` and ``properties``: f^{n+1}, and (consistent) the transported momentum in us, vs, ws."""
        if self.momentum_advection == "consistent":
            vof = self.vof
            parity = vof.parity
            vof.parity ^= 1
            self._advect_transport(self.f, self.u, self.v, self.w, self.us, self.vs, self.ws, *self.mq, *self.bnd,
                                   vof.cc, vof.m, vof.alpha, *vof.cour, *vof.flux, self.h, dt, self.rho_liq,
                                   self.rho_air, parity, self._sweep_axes, self._solve, self.geo is not None,
                                   *self._cut_args, *self._merge_args, self._merge_counts)
            if self.geo is not None:  # what reached the closed faces: the walls' share of the momentum (loads)
                mc = self._merge_counts
                if mc[0]:
                    mg = self.geo.merging
                    mg.corrections += int(mc[0])
                    mg.spills += int(mc[1])
                    mg.spilled_volume += float(mc[2])
                    mc[:] = 0.0
                for a in self.comps:
                    np.copyto(self._closed_mq[a], self.mq[a])
        else:
            self.vof.advect(self.f, self.u, self.v, self.w, dt, self.h)
        self._properties()

    def _predict(self, G, al, om, dt):
        """``predictor``: u* into us, vs, ws, then swapped with u, v, w."""
        self._predict_all(self.u, self.v, self.w, self.us, self.vs, self.ws, self.rho, self.mu, self.h, self.ext,
                          self.walls.tangential_sign, G, al, om, dt, bool(self._solve[0]), bool(self._solve[1]),
                          self.momentum_advection != "consistent")
        comps = self.comps
        if 0 in comps:
            self.u, self.us = self.us, self.u
        if 1 in comps:
            self.v, self.vs = self.vs, self.v
        self.w, self.ws = self.ws, self.w

    def _project(self, dt):
        """``projection``: u^{n+1} divergence-free, and the pressure."""
        try:
            self.proj.project(self.u, self.v, self.w, self.rho, dt)
        except FluidBackendError as exc:  # the solver does not know the time
            t = self.time_s + dt
            raise FluidBackendError(f"vof: pressure solve failed in the step to t = {t:.6f} s on grid "
                                    f"{self.grid.label()}: {exc}", time_s=t) from exc

    def _check(self):
        t = self.time_s
        bad, fmin, fmax, vsum = scan_fields(self.proj.p, self.u, self.v, self.w, self.f, self._theta,
                                            self.geo is not None)
        if bad:
            name, arr = (("pressure", self.proj.p), ("x-velocity", self.u), ("y-velocity", self.v),
                         ("z-velocity", self.w), ("volume fraction", self.f))[bad - 1]
            idx = np.unravel_index(np.argmin(np.isfinite(arr)), arr.shape)
            raise FluidBackendError(f"vof: non-finite {name} at t = {t:.6f} s in cell {tuple(map(int, idx))} "
                                    f"of grid {self.grid.label()}", time_s=t)
        if fmin < -1e-9 or fmax > 1.0 + 1e-9:
            idx = np.unravel_index(np.argmin(self.f) if fmin < -1e-9 else np.argmax(self.f), self.f.shape)
            raise FluidBackendError(f"vof: volume fraction {self.f[idx]:.3e} outside [0, 1] at t = {t:.6f} s "
                                    f"in cell {tuple(map(int, idx))}", time_s=t)
        vol = vsum * self.grid.cell_volume_m3
        err = abs(vol - self.volume0_m3) / self.volume0_m3
        if err > self.volume_tolerance:
            raise FluidBackendError(f"vof: liquid volume error {err:.3e} (tolerance {self.volume_tolerance:.1e}) "
                                    f"at t = {t:.6f} s", time_s=t)

    def _step_loads(self, motion, body=None):
        """The effective pressure and the wall loads at the end of a step (see :meth:`_loads_array`)."""
        effective_pressure(self.proj.p, self.proj.phat, self.rho, self.f, self.proj.rho0, self.P)
        return self._loads_array(motion, body)

    def _fail_dt(self, dt):
        umax_cells = [np.unravel_index(np.argmax(np.abs(a)), a.shape) for a in (self.u, self.v, self.w)]
        speeds = [abs(float(a[i])) for a, i in zip((self.u, self.v, self.w), umax_cells)]
        ax = int(np.argmax(speeds))
        raise FluidBackendError(
            f"vof: stable time step {dt:.3e} s below min_dt_s = {self.min_dt_s:.1e} s at t = {self.time_s:.6f} s "
            f"(|u| = {speeds[ax]:.3e} m/s on the {'xyz'[ax]}-face {tuple(map(int, umax_cells[ax]))}); "
            f"the flow has blown up", time_s=self.time_s)

    def advance(self, motion: TankMotion, dt_s: float) -> FluidLoads:
        """Advance the caller's clock by dt_s [s] under ``motion``; return the mean load over the interval.

        The backend steps on its own clock (``diagnostics()["time_s"]``), each step holding
        the motion of the call in which it is taken. While the interval is long compared
        with the stable step it is sub-cycled to end exactly at the interval's end. When the
        rest of the interval is shorter than half the stable step, one full stable step is
        taken instead, running ahead of the caller by less than one step, and later calls
        that fall inside it take no step: a vehicle stepping at 1 ms does not force a
        pressure solve every millisecond. The returned load is the mean over the
        caller's interval of the step loads (each step's wall-stress integral with its own
        end-of-step pressure), i.e. the impulse the walls received divided by dt_s; in
        sync it is the time average of the sub-steps. A step taken in an earlier call held
        that call's motion: its loads are shifted by the frozen liquid's load change
        between that motion and this one, so that the liquid's rigid-body response always
        follows the current motion (a coupling that subtracts the frozen loads of the
        current motion, as tanksim's does, would otherwise feed back the whole liquid mass
        times the change of acceleration with a lag: the added-mass instability).
        """
        if not self._initialized:
            raise RuntimeError("vof: call initialize(motion) before advance()")
        if not (type(dt_s) is float and 0.0 < dt_s < math.inf):   # (the check costs at the vehicle's rate)
            dt_s = require_positive("dt_s", dt_s)
        body = G, al, om = self._body(motion)
        gmax = None   # the body-force bound of the step size, once the call takes a step
        t0 = self._t_call
        t_end = t0 + dt_s
        tol = 1e-9 * dt_s
        stepped = False
        fz = self.frozen_cargo.loads(motion)
        frozen_now = np.concatenate((fz.force_N, fz.moment_Nm))
        try:
            while True:
                remaining = t_end - self.time_s
                if remaining <= tol:
                    break
                if gmax is None:
                    gmax = self._accel_bound(G, al, om)
                h = self._stable_dt(gmax)
                if h < self.min_dt_s:
                    self._fail_dt(h)
                if dt_s < 0.5 * h:
                    pass  # a short interval: run ahead by one full stable step
                elif h >= remaining * (1.0 - 1e-9):
                    h = remaining
                elif h > 0.5 * remaining:
                    h = 0.5 * remaining
                ts = self.time_s
                stepped = True
                self._step(G, al, om, h)
                self._check()
                if abs(self.time_s - t_end) <= tol:
                    self.time_s = t_end
                self._history.append((ts, self.time_s, self._step_loads(motion, body), frozen_now))
        except FluidBackendError:
            self._restore_state()
            raise
        self._motion = motion
        self._t_call = t_end
        acc = np.zeros(6)
        keep = []
        for (a, b, ld, frozen_then) in self._history:
            lo, hi = max(a, t0), min(b, t_end)
            if hi > lo:
                acc += (hi - lo) * (ld + (frozen_now - frozen_then))
            if b > t_end + tol:
                keep.append((a, b, ld, frozen_then))
        if not keep:
            keep.append(self._history[-1])
        self._history = keep
        acc /= dt_s
        self._save_state(fields=stepped)
        return FluidLoads.trusted(acc[:3], acc[3:])

    # -- outputs ------------------------------------------------------------------

    def _loads(self, motion) -> FluidLoads:
        ld = self._loads_array(motion)
        return FluidLoads(ld[:3], ld[3:])

    def _loads_array(self, motion, body=None) -> np.ndarray:
        """Wall-stress loads [F_L (N), M_L (N m)] of the current state under ``motion`` (``body``: its
        :meth:`_body`, if the caller has it)."""
        G, al, om = self._body(motion) if body is None else body
        e = self.walls.elements
        if self.geo is not None:
            cut_wall_loads(e.cell, e.area_vec, e.moment, e.shear_normal, e.shear_area_m2, e.shear_dist_m, self.P,
                           self.rho, self.mu, self.f, self._theta, self.u, self.v, self.w, self.xc, self.yc, self.zc,
                           self.grid.cell_volume_m3, self.rho_air, G, al, om, self._load_buf)
            if self.momentum_advection == "consistent":
                closed_face_loads(self.bnd, self._closed_mq, self.geo.open_mask, self.grid.cell_volume_m3,
                                  self.last_dt_s, self.h, self.ext, self._load_buf)
        else:
            wall_loads(e.cell, e.normal, e.area_m2, e.centre_m, e.dist_m, e.noslip, self.P, self.rho, self.mu,
                       self.f, self.u, self.v, self.w, self.bnd[0], self.bnd[1], self.bnd[2], self.xc, self.yc,
                       self.zc, self.grid.cell_volume_m3, self.rho_air, G, al, om, self.grid.flat_axis,
                       self._load_buf)
        c = self.grid.flat_axis
        if c >= 0:
            # the column rigid along the flat axis c also has its inertia J0 along c (x-z: int y^2 dm across
            # the width, m b^2 / 12 for the box; y-z: m L^2 / 12 along the length) about the two other axes
            column_inertia_loads(self._load_buf, self._column_inertia_kgm2, al, om, c)
        return self._load_buf.copy()

    def free_surface(self):
        """PLIC facets as triangles (vertices [m], tank frame); 2-D: extruded along the flat axis."""
        if not self._initialized:
            raise RuntimeError("vof: call initialize(motion) before free_surface()")
        return surface_mesh(self.f, self.grid)

    def diagnostics(self) -> dict[str, float]:
        d = {"liquid_mass_kg": self.liquid_mass_kg}
        if not self._initialized:
            return d
        s = self._sums
        liquid = self.f if self.geo is None else self.f * self._theta  # cut cells: fraction of the whole cell
        liquid_integrals(liquid, self.u, self.v, self.w, self.xc, self.yc, self.zc, self.grid.cell_volume_m3,
                         self.rho_liq, s)
        vol = s[0]
        d.update({
            "time_s": self.time_s,
            "liquid_volume_m3": vol,
            "volume_error_rel": (vol - self.volume0_m3) / self.volume0_m3,
            "liquid_mass_vof_kg": self.rho_liq * vol,
            "com_x_m": s[1] / vol, "com_y_m": s[2] / vol, "com_z_m": s[3] / vol,
            "momentum_x_kgmps": s[4], "momentum_y_kgmps": s[5], "momentum_z_kgmps": s[6],
            "kinetic_energy_J": s[7],
            "max_speed_mps": s[8],
            "max_liquid_speed_mps": s[9],
            "volume_fraction_min": s[10] if self.geo is None else float(self.f.min()),
            "volume_fraction_max": s[11] if self.geo is None else float(self.f.max()),
            "substeps": float(self.steps),
            "last_dt_s": self.last_dt_s,
            "cells": float(self.grid.n_cells),
        })
        return d
