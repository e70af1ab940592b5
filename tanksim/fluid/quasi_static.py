"""The ``quasi-static`` backend: the liquid's free surface always normal to the apparent gravity.

The classic load-shift model of tank-vehicle rollover analysis (Rakheja, Sankar & Ranganathan's
quasi-static roll plane of partly filled tank vehicles; the SRT-versus-fill curves of the tank-truck
literature): at every step each compartment's liquid takes the equilibrium it would have under the
tank's present apparent gravity g - a (translational, at the tank-frame origin), its volume kept, its
mass centre and inertia those of the shifted liquid (:meth:`tanksim.tank.TankShape.quasi_static_cargo`,
exact for a lateral tilt, ~1e-12 with a longitudinal part; a small longitudinal slope is taken to first
order, see :data:`SMALL_SLOPE`). Its load is that rigid body's Newton-Euler
load in the tank's motion. No slosh dynamics: no overshoot, no frequency; it is the limit the sloshing
backends reach under a slow manoeuvre (a tilt table, a slow ramp steer), and the reference a study
compares them with. Baffles do not change the equilibrium and are accepted; every shape and
compartment layout is.
"""

from __future__ import annotations

import numpy as np

from ..tank.cross_section import normal_from_apparent_gravity, prism_mass_properties
from ..tank.load_shift import surface_normal_3d
from ..tank.prismatic import total_cargo
from .contract import ANY_SHAPE, FluidBackend, FluidLoads, RigidCargo, TankMotion
from .surface import planar_surface


SMALL_SLOPE = 0.02
"""Up to this slope of the free surface along x (1.1 degrees: the pitch of a vehicle standing or turning,
not braking) the longitudinal shift is taken to first order. Measured at 0.0195 against the exact sliced
solution (box 4 m, circle 6 m in three compartments, ellipse 11.7 m; fills 0.3-0.9): the mass centre's x
within 2e-3 of its shift (1e-2 where the surface meets the roof), y and z within 4 mm (the 11.7 m tank),
the inertia within 2 %; at slope 5e-3 within 6e-4, 0.3 mm and 0.25 %."""


class QuasiStaticBackend(FluidBackend):
    """The liquid in quasi-static equilibrium with the apparent gravity (module docstring)."""

    name = "quasi-static"
    plot_style = "-."
    supported_shapes = (ANY_SHAPE,)
    supports_compartments = True
    supports_baffles = True
    #: the motions that tilt the apparent gravity: the liquid follows them, without dynamics
    resolved_motions = frozenset({"surge", "sway", "roll", "pitch"})

    @classmethod
    def relative_cost(cls, options: dict) -> float:
        """About 2.5 (wall time per simulated second over a rigid-cargo run's, measured in the rollover study)."""
        return 2.5

    @classmethod
    def describe_model(cls, options: dict, tank=None) -> str:
        return "quasi-static load shift: the free surface normal to the apparent gravity at every step"

    def _cargo_for(self, motion: TankMotion) -> RigidCargo:
        self._gravity = g = motion.apparent_gravity_mps2()
        n = surface_normal_3d(g)
        lateral = float(np.hypot(n[1], n[2]))
        if hasattr(self.tank, "section") and abs(n[0]) <= SMALL_SLOPE * lateral:
            shifted = self._nearly_lateral(n, lateral)
        else:
            shifted = self.tank.quasi_static_cargo(self.liquid.density_kgpm3, self.fill_ratio, g)
        return RigidCargo.empty() + shifted     # the contract's cargo class, which computes loads

    def _nearly_lateral(self, n: np.ndarray, lateral: float) -> RigidCargo:
        """The shifted liquid when the surface slopes along x by at most SMALL_SLOPE: each compartment's
        exact lateral solution (the section's segment under the surface's y-z normal) moved along x by
        s w l^2 / (12 A), the first-order shift of a free surface of chord w sloping by s = -n_x / |n_yz|
        over a compartment of length l holding a liquid section A (the box's trapezoid for small tilts);
        the neglected terms are of second order in s (:data:`SMALL_SLOPE`), while the exact sliced solution
        along x costs about a hundred times as much per step."""
        section = self.tank.section
        slope = -n[0] / lateral
        rho = self.liquid.density_kgpm3
        parts = []
        for c, f in zip(self.tank.compartments, self.tank.compartment_fills(self.fill_ratio)):
            if f <= 0.0:
                continue
            region = section.liquid_normal(f, n[1:] / lateral)
            mass, com, inertia = prism_mass_properties(region.properties, c.length_m, rho,
                                                       0.5 * (c.x_start_m + c.x_end_m))
            chord = float(np.sum(np.linalg.norm(region.surface_m[:, 1] - region.surface_m[:, 0], axis=1))) \
                if len(region.surface_m) else 0.0
            com = com + np.array([slope * chord * c.length_m ** 2 / (12.0 * region.properties.area_m2), 0.0, 0.0])
            parts.append(RigidCargo(mass, com, inertia))
        return total_cargo(parts) if parts else RigidCargo.empty()

    def initialize(self, motion: TankMotion) -> FluidLoads:
        return self._cargo_for(motion).loads(motion)

    def advance(self, motion: TankMotion, dt_s: float) -> FluidLoads:
        return self._cargo_for(motion).loads(motion)

    def free_surface(self):
        """The surface tilted in the cross-section by the last apparent gravity's lateral part (the
        longitudinal part is not drawn: each compartment's surface is drawn level along x)."""
        g = getattr(self, "_gravity", np.array([0.0, 0.0, -1.0]))
        mesh = getattr(self.tank, "free_surface_mesh", None)
        if mesh is None:        # a shape without a cross-section: its level surface
            return planar_surface(self.tank, self.tank.surface_height_m(self.fill_ratio))
        return mesh(self.fill_ratio, normal_from_apparent_gravity(g[1:]))
