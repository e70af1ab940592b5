"""Drivers: what steers, brakes and holds the speed of the vehicle, one protocol for all.

A driver gives the inputs for each coupled step from the time and the vehicle's state
(:class:`~tanksim.sim.view.RunView`): ``inputs(t_s, view) -> DriverInputs``. The run calls
it once per step at the step's mid-point ``t_s = t + dt/2`` (so a brake step at t0 acts from
exactly t0 on, whatever dt), with ``view`` showing the state at the start of the step.
:class:`OpenLoopDriver` plays a :class:`~tanksim.sim.manoeuvre.Manoeuvre` (time tables);
a closed-loop driver (path follower, speed controller) reads the view.

Assumption: the front-wheel steering angle of a truck stays within
:data:`MAX_STEER_RAD` = 45 degrees (beyond the lock of any road tractor); a larger angle
is an input error.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, NamedTuple

import numpy as np

from ..validation import require_in_range

if TYPE_CHECKING:  # pragma: no cover
    from .manoeuvre import Manoeuvre
    from .view import RunView

MAX_STEER_RAD = math.radians(45.0)
"""Largest front-wheel steering angle magnitude accepted [rad] (45 degrees, see the module docstring)."""


def check_steer(name: str, steer_rad: float) -> float:
    """``steer_rad`` if finite and within +-:data:`MAX_STEER_RAD`, else an InputError naming ``name``."""
    return require_in_range(name, steer_rad, -MAX_STEER_RAD, MAX_STEER_RAD, unit="rad (+-45 degrees)")


class DriverInputs(NamedTuple):
    """The driver's inputs for one step.

    steer_rad: front-wheel steering angle, + left [rad], |steer| <= MAX_STEER_RAD;
    brake_Nm: brake torque per wheel [N m] >= 0, an array (n_wheels,) in the order of
    ``view.wheel_names`` or one value for every wheel; hold_speed: the driver holds the speed,
    idealised as a drive torque on every wheel equal to its rolling-resistance moment;
    drive_Nm: a further drive torque per wheel [N m] (+ forward), an array (n_wheels,) or one
    value for every wheel, reacted by the wheel's axle (a speed controller's output, see
    :class:`SpeedHold`). (A named tuple: one is made every step.)
    """

    steer_rad: float = 0.0
    brake_Nm: np.ndarray | float = 0.0
    hold_speed: bool = False
    drive_Nm: np.ndarray | float = 0.0


class Driver:
    """Base of every driver (the driver protocol).

    Subclasses implement :meth:`inputs`; :meth:`start` (bind to the vehicle, reset state),
    :meth:`as_dict` (for the run's configuration record) and :attr:`brake_start_s` have
    defaults (any object with an ``inputs`` method is accepted as a driver; the run uses these
    defaults for what it lacks). ``inputs`` is also called once with ``t_s = 0`` before the first step, where only
    its ``hold_speed`` is used (it sets the initial tire loads); a stateful driver should
    tolerate that call.

    Optional hooks a driver may have: ``gravity_mps2(t_s)`` -> gravity in the world frame
    [m/s^2] for the step with mid-point ``t_s`` (a tilt table rotates it; the run applies it to
    every body and to the fluid backend); ``lateral_g(view)`` -> the lateral load in g the
    roll-plane metrics report (default: the rolling unit's a_y / g); ``tilt_rad(t_s)``.
    """

    brake_start_s: float = 0.0
    """When braking starts [s]: the braking metrics measure the stop from here, and a standstill
    before it does not count."""

    inputs_in_range: bool = False
    """True if the driver's inputs were checked when it was built (the run then skips its per-step
    range check of steering and brake)."""

    def start(self, view: "RunView") -> None:
        """Called once when the Simulation is built (``view`` shows the initial state)."""

    def inputs(self, t_s: float, view: "RunView") -> DriverInputs:
        """The inputs for the step whose mid-point is ``t_s`` [s]; ``view`` shows the state at its start."""
        raise NotImplementedError

    def as_dict(self) -> dict:
        """A JSON-able description for the run's configuration record."""
        return {"driver": type(self).__name__}


def brake_start_of(driver) -> float:
    """The driver's ``brake_start_s`` [s] (0 for a driver that does not say)."""
    return float(getattr(driver, "brake_start_s", 0.0))


class OpenLoopDriver(Driver):
    """Plays a :class:`~tanksim.sim.manoeuvre.Manoeuvre`: brake and steering from its time tables,
    the speed held until its ``hold_speed_end_s``; the vehicle's state is not read."""

    inputs_in_range = True   # the Manoeuvre checked its tables

    def __init__(self, manoeuvre: "Manoeuvre"):
        self.manoeuvre = manoeuvre
        self.brake_start_s = manoeuvre.brake_start_s
        self._hold_until = manoeuvre.hold_speed_end_s
        self._mask = self._brake = None

    def start(self, view: "RunView") -> None:
        """Check the braked-wheel mask against the vehicle's wheels and allocate the brake buffer."""
        names = view.wheel_names
        mask = self.manoeuvre.braked_wheels
        if mask is not None and len(mask) != len(names):
            raise ValueError(f"braked_wheels has {len(mask)} entries; this vehicle has {len(names)} wheels "
                             f"({', '.join(names)})")
        self._mask = np.ones(len(names)) if mask is None else np.asarray(mask, float)
        self._brake = np.zeros(len(names))

    def inputs(self, t_s: float, view: "RunView") -> DriverInputs:
        man = self.manoeuvre
        np.multiply(self._mask, man.brake_Nm(t_s), out=self._brake)
        return DriverInputs(man.steer_rad(t_s), self._brake, t_s < self._hold_until)

    @property
    def brake_mask(self) -> np.ndarray:
        """Each wheel's share of the brake table's torque (n_wheels,), set by :meth:`start`."""
        return self._mask

    def table_inputs(self, t_s: float) -> tuple[float, float, bool]:
        """:meth:`inputs` as plain values: (brake torque of the table [N m], before the per-wheel
        :attr:`brake_mask`; steer_rad; hold_speed). The coupled step uses it to skip building the
        per-wheel array while the table's value stays the same."""
        man = self.manoeuvre
        return man.brake_Nm(t_s), man.steer_rad(t_s), t_s < self._hold_until

    def as_dict(self) -> dict:
        m = self.manoeuvre
        return {"brake_Nm": {"times_s": list(m.brake_Nm.times_s), "values": list(m.brake_Nm.values)},
                "steer_rad": {"times_s": list(m.steer_rad.times_s), "values": list(m.steer_rad.values)},
                "braked_wheels": list(m.braked_wheels) if m.braked_wheels is not None else "all",
                "hold_speed_until_s": m.hold_speed_end_s}


class SpeedHold:
    """A proportional-integral speed controller on the driven axles (the tractor's unsteered ones).

    It adds to ``hold_speed`` (which cancels rolling resistance only) the drive torque that keeps
    the tractor's CG forward speed at ``set_speed_mps`` against the tires' cornering drag: a
    commanded acceleration a = k_p e + k_i integral(e) (e = set - measured speed [m/s]), times
    the vehicle's mass (its static wheel loads / g) and the wheel radius, shared equally by the
    driven wheels, limited to +-``max_accel_mps2``. Gains k_p = 1 1/s, k_i = 0.25 1/s^2
    (assumption: a speed loop of about 1 s time constant, critically damped, slow against the
    vehicle's pitch and tire modes and fast against a turn's drag build-up); limit 2 m/s^2
    (assumption: a loaded truck's traction limit is of this order).
    """

    def __init__(self, set_speed_mps: float, kp_per_s: float = 1.0, ki_per_s2: float = 0.25,
                 max_accel_mps2: float = 2.0):
        self.set_speed_mps = float(set_speed_mps)
        self.kp, self.ki, self.max_accel = kp_per_s, ki_per_s2, max_accel_mps2

    def start(self, view: "RunView") -> None:
        """Pick the driven wheels and the torque per m/s^2; reset the integral."""
        L = view.layout
        tractor = L.axles[0].body
        driven = [j for j, a in enumerate(L.axles) if a.body == tractor and not a.steered]
        axle = np.asarray(view.wheel_axle)
        self._mask = np.isin(axle, driven).astype(float)
        mass_kg = sum(2.0 * a.wheel_load_N for a in L.axles) / L.gravity_mps2
        radius = np.array([L.axles[j].radius_m for j in axle])
        self._torque_per_accel = self._mask * mass_kg * radius / self._mask.sum()
        self._integral, self._t = 0.0, None
        self._drive = np.zeros(len(axle))

    def drive_Nm(self, t_s: float, view: "RunView") -> np.ndarray:
        """Drive torque per wheel [N m] for the step with mid-point ``t_s``."""
        from .view import heading_unit
        hx, hy = heading_unit(view.node_rotations[0])
        v = view.node_velocities_mps[0]
        e = self.set_speed_mps - (v[0] * hx + v[1] * hy)
        dt = 0.0 if self._t is None else max(0.0, t_s - self._t)
        self._t = t_s
        a = self.kp * e + self.ki * (self._integral + e * dt)
        if abs(a) < self.max_accel:          # anti-windup: integrate only while not saturated
            self._integral += e * dt
        a = max(-self.max_accel, min(self.max_accel, a))
        np.multiply(self._torque_per_accel, a, out=self._drive)
        return self._drive
