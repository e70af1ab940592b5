"""The per-step exchanges between the Exudyn model and what is computed outside it.

:class:`FluidCoupling`: the fluid backend and the frozen liquid. The carrying body's Exudyn
mass already holds the liquid frozen at rest, so the body gets the backend's loads minus the
frozen liquid's rigid-body loads for the same motion (this split removes the added-mass
instability of an explicit coupling).

:class:`WheelLoads`: the wheels' results applied to the model, the tire connectors'
horizontal damping and the axle force and torque loads (see :mod:`tanksim.vehicle.wheels`).

Each Exudyn parameter write costs about a microsecond at the solver rate, so writes that would
not change a value are skipped: the connectors only where the wheel kernel reports a change,
the net fluid loads only when they differ bit for bit (with rigid cargo they are exactly zero).
The rigid backend is not called per step at all: its loads are its frozen cargo's Newton-Euler
loads (:meth:`~tanksim.fluid.contract.RigidCargo.loads`), the very numbers the coupled step
has already computed for the frozen part, so the step's own are taken.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ..fluid.contract import FluidBackend, FluidLoads, RigidCargo, TankMotion
from ..fluid.rigid import RigidBackend
from ..kinematics import rigid_loads
from ..vehicle.wheels import CONTACT


@njit(cache=True)
def net_loads(force, moment, frozen_force, frozen_moment, applied):
    """The net fluid loads force - frozen_force, moment - frozen_moment into rows 0, 1 of ``applied``
    (2, 3); returns 1 if the force row changed, + 2 if the moment row did (bit for bit: a zero that
    changes sign counts)."""
    changed = 0
    for a in range(3):
        f = force[a] - frozen_force[a]
        m = moment[a] - frozen_moment[a]
        if f != applied[0, a] or math.copysign(1.0, f) != math.copysign(1.0, applied[0, a]):
            changed |= 1
        if m != applied[1, a] or math.copysign(1.0, m) != math.copysign(1.0, applied[1, a]):
            changed |= 2
        applied[0, a] = f
        applied[1, a] = m
    return changed


class FluidCoupling:
    """``backend`` coupled to the carrying body of ``model`` (its fluid force and torque loads);
    ``frozen``: the backend's frozen cargo that the body's mass holds."""

    def __init__(self, backend: FluidBackend, frozen: RigidCargo, model):
        self.backend = backend
        self.frozen = frozen
        self._mbs = model.mbs
        self._force_load, self._torque_load = model.fluid_force_load, model.fluid_torque_load
        self._mass = float(self.frozen.mass_kg)
        self._com = np.ascontiguousarray(self.frozen.com_m, float)
        self._inertia = np.ascontiguousarray(self.frozen.inertia_kgm2, float)
        self.cargo = np.zeros((5, 3))
        """The frozen cargo packed for tanksim.vehicle.state.step_state_kernel: com, inertia, mass."""
        self.cargo[0], self.cargo[1:4], self.cargo[4, 0] = self._com, self._inertia, self._mass
        self.loads: FluidLoads | None = None
        """The backend's latest loads (tank frame, weight included)."""
        self._applied = np.full((2, 3), np.nan)   # the net loads last set (NaN: none yet)
        self._zero_applied = False   # frozen cargo with its zero net load set (see advance_frozen)
        # the builtin rigid backend, unmodified: its loads are the frozen cargo's (same kernel, same motion)
        kind = type(backend)
        self._loads_are_frozen = (kind.advance is RigidBackend.advance and kind.initialize is RigidBackend.initialize
                                  and kind.frozen_cargo is RigidBackend.frozen_cargo)

    def initialize(self, motion: TankMotion) -> FluidLoads:
        """Start the backend at the initial tank motion."""
        self.loads = self.backend.initialize(motion)
        return self.loads

    def advance(self, motion: TankMotion, dt_s: float) -> FluidLoads:
        """Advance the backend by ``dt_s`` [s] from ``motion`` and set the carrying body's loads."""
        F0, M0 = rigid_loads(self._mass, self._com, self._inertia, motion.acceleration_mps2,
                             motion.angular_acceleration_radps2, motion.angular_velocity_radps, motion.gravity_mps2)
        return self.advance_frozen(motion, dt_s, F0, M0)

    def advance_frozen(self, motion: TankMotion, dt_s: float, frozen_force_N, frozen_moment_Nm) -> FluidLoads:
        """:meth:`advance` with the frozen liquid's loads for ``motion`` given (tank frame, [N], [N m];
        the coupled step computes them with the motion)."""
        if self._loads_are_frozen:   # what RigidBackend.advance would return, bit for bit
            loads = FluidLoads.trusted(frozen_force_N, frozen_moment_Nm)
            if self._zero_applied:   # the net load frozen - frozen is zero and already set
                self.loads = loads
                return loads
        else:
            loads = self.backend.advance(motion, dt_s)
        # each Exudyn call costs about a microsecond: set only what changed (a rigid backend's net
        # load is zero throughout)
        applied = self._applied
        changed = net_loads(loads.force_N, loads.moment_Nm, frozen_force_N, frozen_moment_Nm, applied)
        if changed & 1:
            self._mbs.SetLoadParameter(self._force_load, "loadVector", applied[0])
        if changed & 2:
            self._mbs.SetLoadParameter(self._torque_load, "loadVector", applied[1])
        # frozen cargo: once its (exactly zero) net load is set, nothing more to compute or set; a
        # non-finite state would give NaN, but the step's speed check stops the run on it first
        self._zero_applied = self._loads_are_frozen and not applied.any()
        self.loads = loads
        return loads


class WheelLoads:
    """Applies a :class:`~tanksim.vehicle.wheels.WheelSet`'s results to ``model``: the tire connectors'
    horizontal damping, their vertical spring-damper switched off while the wheel is off the road
    (one-sided contact), and the axle loads."""

    def __init__(self, model, wheels):
        self.model = model
        self.wheels = wheels
        self.in_contact = np.ones(wheels.n, bool)
        wheels.applied_contact[:] = 1.0
        self._k = [float(v) for v in wheels.k]
        # (load, vector) pairs; the vectors are views of the wheels' axle-load buffer, filled in place
        self._axle_loads = [(load, vec) for j in range(len(model.axles))
                            for load, vec in ((model.axle_force_loads[j], wheels.axle_force[j]),
                                              (model.axle_torque_loads[j], wheels.axle_torque[j]))]

    def apply(self, all_damping: bool = False) -> None:
        """Set the tire connectors' damping (only where it changed, unless ``all_damping``), their
        vertical stiffness and damping where the contact changed, and the axle loads."""
        if all_damping or self.wheels.updates:
            self._update_connectors(all_damping)
        set_load = self.model.mbs.SetLoadParameter
        for load, vec in self._axle_loads:
            set_load(load, "loadVector", vec)

    def _update_connectors(self, all_damping: bool) -> None:
        m, wh = self.model, self.wheels
        mbs = m.mbs
        contact = wh.out[CONTACT] > 0.0
        switched = contact != self.in_contact
        if switched.any():
            self.in_contact[switched] = contact[switched]
            wh.applied_contact[:] = self.in_contact
            for i in np.flatnonzero(switched):
                mbs.SetObjectParameter(m.tire_connectors[i], "stiffness",
                                       [0.0, 0.0, self._k[i] if contact[i] else 0.0])
        changed = range(wh.n) if all_damping else np.flatnonzero((wh.damping_changed != 0.0) | switched)
        for i in changed:
            d = float(wh.damping[i])
            cz = m.tire_vertical_damping[i] if self.in_contact[i] else 0.0
            mbs.SetObjectParameter(m.tire_connectors[i], "damping", [d, d, cz])
