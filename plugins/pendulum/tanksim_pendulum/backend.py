"""The ``pendulum`` fluid backend: frozen liquid plus one planar pendulum per slosh mode.

Parameters come from linear potential theory: in closed form for a rectangular tank
(:mod:`tanksim_pendulum.params`, equations and references there), from the computed
modes of the cross-section for every prismatic shape (:mod:`tanksim_pendulum.prismatic`;
the tank shapes it models are the keys of :data:`tanksim_pendulum.params.SHAPE_MODELS`
and any tank with the prismatic interface); the dynamics and loads are large-angle
pendulums in the moving tank frame (:mod:`tanksim_pendulum.kernel`). Longitudinal modes
swing in the x-z plane, lateral modes in the y-z plane. The box's pendulums hang from the
tank's vertical centre line, a compartment's above its middle.

Loads (tank frame, about the tank centre, weight included)::

    F = F_frozen + sum_i (F_i - m_i f(r_i0)),   M = M_frozen + sum_i (r_i x F_i - r_i0 x m_i f(r_i0))

where F_frozen, M_frozen are the Newton-Euler loads of the frozen liquid
(:class:`tanksim.fluid.RigidCargo`), F_i the load of pendulum i and r_i0 its bob's
rest position. At rest every pendulum hangs at r_i0 and the loads are exactly
the frozen liquid's: F = m g, M = r_com x m g.
"""

from __future__ import annotations

import math

import numpy as np
from tanksim.fluid.contract import (STANDARD_GRAVITY_MPS2, FluidBackend, FluidBackendError,
                                    FluidLoads, TankMotion, require_in_range)
from tanksim.fluid.surface import planar_surface

from . import kernel
from .params import SHAPE_MODELS, DirectionModes, PendulumSet, pendulum_sets_function
from .prismatic import check_no_baffles

DIRECTIONS = ("xy", "x", "y")
LOAD_LIMIT_G = 10.0
"""A liquid load over this many times the liquid's weight stops the run (:meth:`PendulumBackend._check_load`)."""
#: Tank motions each pendulum set responds to: swing in x-z (surge, pitch) and in y-z (sway, roll).
_DIRECTION_MOTIONS = {"x": frozenset({"surge", "pitch"}), "y": frozenset({"sway", "roll"})}


def _pack(motion: TankMotion) -> np.ndarray:
    out = np.empty(kernel.MOTION_SIZE)
    np.subtract(motion.gravity_mps2, motion.acceleration_mps2, out=out[0:3])
    out[3:6] = motion.angular_acceleration_radps2
    out[6:9] = motion.angular_velocity_radps
    return out


def _reach_m(tank, axis: str, mode) -> float:
    """How far [m] the liquid of one pendulum set can move its mass centre along ``axis`` from rest: piled
    against the wall. Along x (a prismatic compartment, the section the same everywhere): the liquid filling
    the front (1 - fill) ... end, so (1 - fill) l / 2; across (y): the section's liquid on one side of a
    vertical free surface, its centroid's distance from the rest centroid (the larger side)."""
    section = getattr(tank, "section", None)
    fill = tank.fill_ratio_at_depth(mode.depth_m) if hasattr(tank, "fill_ratio_at_depth") else None
    if fill is None or section is None:
        return 0.5 * mode.length_m
    if axis == "x":
        return (1.0 - fill) * 0.5 * mode.length_m
    if fill <= 0.0 or fill >= 1.0:
        return 0.0
    rest = section.liquid_normal(fill, (0.0, 1.0)).properties.centroid_m[0]
    return max(abs(section.liquid_normal(fill, (s, 0.0)).properties.centroid_m[0] - rest) for s in (1.0, -1.0))


class PendulumBackend(FluidBackend):
    """Equivalent mechanical model: frozen liquid + large-angle pendulums for the first modes.

    Options (keyword arguments):

    modes : int >= 1, default 3
        antisymmetric modes per direction.
    damping_ratio : float >= 0 or None, default None
        viscous damping ratio zeta of every mode; None takes the laminar
        boundary-layer value of each mode (Keulegan 1959; ~1e-3 for water in a
        road tank; see :mod:`tanksim_pendulum.params`).
    directions : "xy" (default), "x" or "y"
        longitudinal and lateral sets, or only one of them.
    """

    name = "pendulum"
    # report (tanksim.report): line style of its curves; what kind of model it is
    plot_style = "--"
    model_kind = "linear"
    fill_range = (0.0, 1.0, True, True)
    supported_shapes = tuple(SHAPE_MODELS)
    supports_compartments = True   # one pendulum set per compartment (prismatic.py)
    resolved_motions = _DIRECTION_MOTIONS["x"] | _DIRECTION_MOTIONS["y"]
    option_specs = {
        "modes": "antisymmetric slosh modes per direction, integer >= 1 (default 3)",
        "damping_ratio": "viscous damping ratio of every mode, >= 0 (default: laminar boundary-layer value)",
        "directions": "pendulum sets: 'xy' (default), 'x' (longitudinal) or 'y' (lateral)",
    }

    @classmethod
    def relative_cost(cls, options: dict) -> float:
        """About 1.2 (wall time per simulated second over a rigid-cargo run's, measured in the rollover study)."""
        return 1.2

    @classmethod
    def check_shape(cls, tank) -> None:
        """Accept the shapes of :data:`SHAPE_MODELS` and any tank with the prismatic interface, with
        compartments (one pendulum set each) but no baffles."""
        if pendulum_sets_function(tank) is None:
            super().check_shape(tank)
        else:
            check_no_baffles(tank)
            cls.check_layout(tank)

    def __init__(self, tank, liquid, fill_ratio: float, modes: int = 3, damping_ratio=None,
                 directions: str = "xy", **options):
        self.check_options(options)
        super().__init__(tank, liquid, fill_ratio)
        if isinstance(modes, bool) or not isinstance(modes, (int, np.integer)) or modes < 1:
            raise ValueError(f"modes = {modes!r} is not allowed: must be an integer >= 1")
        if damping_ratio is not None:
            damping_ratio = require_in_range("damping_ratio", damping_ratio, 0.0, math.inf,
                                             hi_open=True)
        if directions not in DIRECTIONS:
            raise ValueError(f"directions = {directions!r} is not allowed: must be one of {DIRECTIONS}")
        self.n_modes = int(modes)
        self.directions = directions
        self.resolved_motions = frozenset().union(*(_DIRECTION_MOTIONS[axis] for axis in directions))
        g = STANDARD_GRAVITY_MPS2
        cargo = self.frozen_cargo
        self._cargo = cargo
        h = tank.fill_depth_m(fill_ratio)
        self.depth_m = h
        m = cargo.mass_kg
        floor = tank.floor_z_m
        make_sets = pendulum_sets_function(tank)
        #: every pendulum set (one per direction and compartment), in the order of the state rows
        self.pendulum_sets: list[PendulumSet] = []
        #: the first set of each direction (the only one of a tank without compartments)
        self.modes: dict[str, DirectionModes] = {}
        self.damping_ratios: dict[str, np.ndarray] = {}
        dirs, lengths, masses, hx, hy, zh, cdamp = [], [], [], [], [], [], []
        #: per set (first row, end row, axis, liquid mass [kg], half-extent [m], the farthest its liquid's mass
        #: centre can shift, piled against the wall [m]): the model's range checks
        self._ranges: list[tuple[int, int, str, float, float, float]] = []
        #: the first time [s] a set's mass centre passed where its liquid can reach (None: not yet)
        self.range_exceeded_s = None
        for axis, d in (("x", 0), ("y", 1)):
            if axis not in directions:
                continue
            for one in make_sets(tank, axis, fill_ratio, cargo, liquid, self.n_modes, g):
                mode = one.modes
                count = len(mode.omega_radps)
                zeta = one.damping_ratio if damping_ratio is None else np.full(count, damping_ratio)
                self.pendulum_sets.append(PendulumSet(axis, mode, zeta, one.hinge_x_m, one.hinge_y_m))
                self._ranges.append((len(dirs), len(dirs) + count, axis, mode.liquid_mass_kg, 0.5 * mode.length_m,
                                     _reach_m(tank, axis, mode)))
                self.modes.setdefault(axis, mode)
                self.damping_ratios.setdefault(axis, zeta)
                dirs += [d] * count
                lengths += list(mode.pendulum_length_m)
                masses += list(mode.mass_kg)
                hx += [one.hinge_x_m] * count
                hy += [one.hinge_y_m] * count
                zh += list(floor + mode.hinge_height_m)
                cdamp += list(2.0 * zeta * mode.omega_radps)
        self._dirs = np.array(dirs, dtype=np.int64)
        self._lengths = np.array(lengths, dtype=float)
        self._masses = np.array(masses, dtype=float)
        self._hx = np.array(hx, dtype=float)
        self._hy = np.array(hy, dtype=float)
        self._zh = np.array(zh, dtype=float)
        self._cdamp = np.array(cdamp, dtype=float)
        self._frozen = np.concatenate([[m], cargo.com_m, cargo.inertia_kgm2.ravel()]).astype(float)
        self._state = np.zeros((len(dirs), 2))
        # the range checks' per-step operands: m_n L_n (the same products each step) and a view of theta
        self._range_checks = [(self._masses[first:end] * self._lengths[first:end], self._state[first:end, 0], axis,
                               mass, half, reach) for first, end, axis, mass, half, reach in self._ranges if mass > 0.0]
        self._out = np.zeros(6)
        self._diag = np.zeros(2)
        self._initialized = False

    @classmethod
    def contract_test_options(cls) -> dict:
        """Options for the shared contract tests (the defaults are already cheap)."""
        return {}

    @classmethod
    def report_notes(cls, options: dict) -> dict[str, str]:
        """The report's clauses on this model (see :meth:`FluidBackend.report_notes`)."""
        notes = {"nonlinear_frequency": "the pendulum model (large-angle pendulums) softens"}
        if options.get("damping_ratio") is None:
            notes["laminar_damping"] = "the pendulum backend's default"
        return notes

    # -- the contract ---------------------------------------------------------

    def initialize(self, motion: TankMotion) -> FluidLoads:
        mv = _pack(motion)
        for i in range(self._state.shape[0]):
            # hang along the apparent gravity at the bob (fixed point; converges for
            # any rotation rate well below the pendulum frequency)
            th = 0.0
            for _ in range(50):
                rx, ry, rz, _s, _c = kernel._bob(self._dirs[i], self._lengths[i], self._hx[i], self._hy[i],
                                                 self._zh[i], th)
                fx, fy, fz = kernel._apparent(mv, rx, ry, rz)
                new = math.atan2(fx if self._dirs[i] == 0 else fy, -fz)
                if abs(new - th) < 1e-15:
                    break
                th = new
            self._state[i] = (th, 0.0)
        self._initialized = True
        ok = kernel.loads_kernel(self._state, self._dirs, self._lengths, self._masses, self._hx, self._hy,
                                 self._zh, self._cdamp, mv, self._frozen, self._out, self._diag)
        if not ok:
            raise FluidBackendError("pendulum: non-finite loads at initialisation", motion.time_s)
        return FluidLoads(self._out[:3].copy(), self._out[3:].copy())

    def advance(self, motion: TankMotion, dt_s: float) -> FluidLoads:
        """Advance by ``dt_s`` [s] under ``motion``, the tank's motion at the start of the interval,
        held over it (the contract); return the loads at the end of the interval."""
        if not self._initialized:
            raise RuntimeError("pendulum backend: call initialize(motion) before advance()")
        dt = float(dt_s)
        if not (math.isfinite(dt) and dt > 0.0):
            raise ValueError(f"dt_s = {dt_s!r} is not allowed: must be finite and > 0")
        mv = _pack(motion)
        ok = kernel.advance_kernel(self._state, self._dirs, self._lengths, self._masses, self._hx, self._hy,
                                   self._zh, self._cdamp, mv, dt, self._frozen, self._out, self._diag)
        if not ok:
            raise FluidBackendError("pendulum: state became non-finite", motion.time_s)
        self._check_range(motion.time_s + dt)
        self._check_load(motion.time_s + dt)
        return FluidLoads(self._out[:3].copy(), self._out[3:].copy())

    def _check_load(self, time_s: float) -> None:
        """A liquid load over :data:`LOAD_LIMIT_G` times the liquid's weight means the coupled run has gone
        unstable (no road manoeuvre comes near it: at rest the load is 1 weight, a 1 g stop in a 0.5 g turn
        about 1.6): :class:`FluidBackendError` naming the time, and when the slosh left the model's range.
        Seen on tanker-5axle's 11.7 m tank half full braked at 11000 N m per wheel: the first pendulum
        (18 m, 80 % of the liquid) swings to 0.3 rad, its bob 5 m forward and 0.8 m up, and the load the
        staggered coupling applies one step late for it (the bob's mass along its swing, which the frozen
        liquid in the vehicle's mass holds rigid) grows step by step with alternating sign, at 1 ms and
        3 ms alike."""
        m = self._cargo.mass_kg
        f = self._out
        load = math.sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2])
        if m > 0.0 and load > LOAD_LIMIT_G * m * STANDARD_GRAVITY_MPS2:
            since = ("" if self.range_exceeded_s is None else
                     f"; the slosh left the linear model's range at t = {self.range_exceeded_s:.3f} s (the liquid's "
                     "mass centre past where the liquid piled against the wall can put it)")
            raise FluidBackendError(
                f"pendulum: the liquid's load reached {load:.3g} N, over {LOAD_LIMIT_G:g} times its weight, at "
                f"t = {time_s:.3f} s: the coupled run has gone unstable{since}; the vof backend resolves such "
                "sloshing", time_s)

    def _check_range(self, time_s: float) -> None:
        """The model's range. The pendulums shift the liquid's mass centre by m x_c = sum m_n L_n sin(theta_n).
        Past ``reach`` (the shift of the liquid piled against the wall: (1 - fill) l / 2 along a prismatic
        compartment of length l) the linear slosh model has left its range: the time is kept in
        :attr:`range_exceeded_s` and, once it happened, :meth:`diagnostics` (the stop of a braking run
        usually stays right: it is set by the momentum the liquid takes, not by where it is). Past half the
        extent the mass centre is outside the compartment: :class:`FluidBackendError`, whose loads would
        mean nothing."""
        for ml, theta, axis, mass, half, reach in self._range_checks:
            shift = float(np.dot(ml, np.sin(theta))) / mass
            if abs(shift) > reach and self.range_exceeded_s is None:
                self.range_exceeded_s = time_s
            if abs(shift) > half:
                raise FluidBackendError(
                    f"pendulum: the slosh left the model's range at t = {time_s:.3f} s: its pendulums put the "
                    f"liquid's mass centre {shift:+.2f} m from the middle of its compartment along {axis}, "
                    f"beyond the liquid's {half:.2f} m half-extent (linear sloshing theory does not hold for this "
                    "excitation of this liquid; the vof backend resolves it)", time_s)

    def surface_slopes(self) -> tuple[float, float]:
        """(dz/dx, dz/dy) of the recorded free surface [-].

        The least-squares plane of the modal surface elevations, which is the plane
        giving the same centre-of-mass shift: ``slope = 12 h sum_n m_n L_n tan(theta_n) / (m a^2)``
        (first mode dominant: 98.6 % of the quasi-static tilt; tan rather than the linear
        theta so that a bob hanging along a steady apparent gravity gives the exact
        static slope -a/g; |theta| is capped at 1.4 rad). For a prismatic tank the same with
        the free surface's second moment: ``slope = sum shift / sum tilt_moment`` over its sets
        (:attr:`DirectionModes.tilt_moment_kgm2`).
        """
        shifts = {"x": 0.0, "y": 0.0}
        tilts = {"x": 0.0, "y": 0.0}
        slopes = {"x": 0.0, "y": 0.0}
        i = 0
        for one in self.pendulum_sets:
            mode = one.modes
            count = len(mode.omega_radps)
            th = self._state[i:i + count, 0]
            shift = float(np.sum(mode.mass_kg * mode.pendulum_length_m * np.tan(np.clip(th, -1.4, 1.4))))
            i += count
            if mode.tilt_moment_kgm2 is None:
                slopes[one.axis] = 12.0 * mode.depth_m * shift / (mode.liquid_mass_kg * mode.length_m ** 2)
            else:
                shifts[one.axis] += shift
                tilts[one.axis] += mode.tilt_moment_kgm2
        for axis in ("x", "y"):
            if tilts[axis] > 0.0:
                slopes[axis] = shifts[axis] / tilts[axis]
        return slopes["x"], slopes["y"]

    def free_surface(self):
        sx, sy = self.surface_slopes()
        return planar_surface(self.tank, self.tank.floor_z_m + self.depth_m, sx, sy)

    def diagnostics(self) -> dict[str, float]:
        diag = {"liquid_mass_kg": self._cargo.mass_kg,
                "slosh_kinetic_energy_J": float(self._diag[0]),
                "slosh_potential_energy_J": float(self._diag[1])}
        i = 0
        seen = {"x": 0, "y": 0}
        for one in self.pendulum_sets:
            count = len(one.modes.omega_radps)
            seen[one.axis] += 1
            tag = "" if seen[one.axis] == 1 else f"c{seen[one.axis]}_"  # later compartments' sets
            for n in range(count):
                diag[f"theta_{tag}{one.axis}{n + 1}_rad"] = float(self._state[i, 0])
                i += 1
        sx, sy = self.surface_slopes()
        diag["surface_slope_x"] = sx
        diag["surface_slope_y"] = sy
        if self.range_exceeded_s is not None:
            diag["range_exceeded_s"] = float(self.range_exceeded_s)
        return diag

    def describe(self) -> str:
        """A table of the model parameters (heights above the tank floor)."""
        lines = [f"pendulum model: m = {self._cargo.mass_kg:.1f} kg, h = {self.depth_m:.3f} m"]
        for one in self.pendulum_sets:
            axis, mode = one.axis, one.modes
            where = "" if (one.hinge_x_m, one.hinge_y_m) == (0.0, 0.0) else f" (hinged at x = {one.hinge_x_m:.3f} m)"
            lines.append(f" {axis}: a = {mode.length_m:.3f} m, m0 = {mode.fixed_mass_kg:.1f} kg at "
                         f"z0 = {mode.fixed_height_m:.3f} m, I0 = {mode.fixed_inertia_kgm2:.1f} kg m^2{where}")
            for n in range(len(mode.omega_radps)):
                lines.append(
                    f"   n={n + 1}: f = {mode.omega_radps[n] / (2 * math.pi):.4f} Hz, m_n = {mode.mass_kg[n]:.1f} kg, "
                    f"L_n = {mode.pendulum_length_m[n]:.4f} m, bob z = {mode.bob_height_m[n]:.4f} m, "
                    f"zeta = {one.damping_ratio[n]:.2e}")
        return "\n".join(lines)
