"""The fluid-backend contract: what a backend receives and what it returns.

Frame convention (the *tank frame*): origin at the tank's geometric centre,
x forward, y left, z up, fixed to the tank. Every vector in these types is
expressed in the tank frame unless its docstring says otherwise.

A backend is built for a tank (a :class:`tanksim.tank.TankShape`; ``TankGeometry`` is the
box), sees only :class:`TankMotion` and returns :class:`FluidLoads`; it never imports the
vehicle, and the vehicle never imports a backend. What a backend can do is declared in class
attributes (:class:`FluidBackend`: shapes, resolved motions, options).
"""

from __future__ import annotations

import abc
import math
from dataclasses import dataclass, field
from functools import cached_property
from typing import ClassVar

import numpy as np

from ..errors import FluidBackendError, InputError, NonFiniteError, UnsupportedShapeError  # noqa: F401  (API)
from ..kinematics import rigid_loads
from ..mass import RigidCargo as MassProperties
from ..tank.box import TankGeometry  # noqa: F401  (the box under its historical name, re-exported)
from ..tank.shape import TankShape
from ..validation import require_in_range, require_nonnegative, require_positive  # noqa: F401

STANDARD_GRAVITY_MPS2 = 9.81
"""Gravitational acceleration used throughout [m/s^2] (the paper's value, not the
standard 9.80665). Backends may derive parameters from it (slosh-mode frequencies);
the vehicle's ``gravity_mps2`` must equal it (the Simulation checks)."""


def _vec3(value, name: str) -> np.ndarray:
    arr = np.asarray(value, dtype=float)
    if arr.shape != (3,):
        arr = arr.reshape(-1)
        if arr.shape != (3,):
            raise ValueError(f"{name} must have 3 components, got shape {np.shape(value)}")
    if not math.isfinite(arr[0] + arr[1] + arr[2]):  # a sum is finite only if every term is
        raise NonFiniteError(f"{name} must be finite, got {arr.tolist()}")
    return arr


@dataclass(frozen=True)
class Liquid:
    """Liquid properties. density_kgpm3 [kg/m^3], dynamic_viscosity_Pas [Pa s]."""

    name: str = "water"
    density_kgpm3: float = 1000.0
    dynamic_viscosity_Pas: float = 1.0e-3

    def __post_init__(self):
        require_positive("liquid.density_kgpm3", self.density_kgpm3)
        require_nonnegative("liquid.dynamic_viscosity_Pas", self.dynamic_viscosity_Pas)


LIQUID_PRESETS: dict[str, Liquid] = {
    # Properties at about 15-20 C: water (CRC Handbook), diesel and petrol (EN 590 /
    # EN 228 typical densities; viscosities from typical datasheet values).
    "water": Liquid("water", 998.0, 1.0e-3),
    "diesel": Liquid("diesel", 835.0, 2.9e-3),
    "petrol": Liquid("petrol", 745.0, 0.5e-3),
}


@dataclass(frozen=True)
class TankMotion:
    """Kinematic state of the tank frame at ``time_s``.

    time_s                      : simulation time [s]
    position_m                  : tank-frame origin in the world frame [m] (world: x fwd, y left, z up)
    rotation                    : 3x3 rotation matrix tank -> world (columns: tank axes in world)
    velocity_mps                : inertial velocity of the origin, in the tank frame [m/s]
    angular_velocity_radps      : inertial angular velocity, in the tank frame [rad/s]
    acceleration_mps2           : inertial acceleration of the origin, in the tank frame [m/s^2]
    angular_acceleration_radps2 : inertial angular acceleration, in the tank frame [rad/s^2]
    gravity_mps2                : gravitational acceleration vector in the tank frame [m/s^2]
                                  (at rest and level: (0, 0, -g))
    """

    time_s: float = 0.0
    position_m: np.ndarray = field(default_factory=lambda: np.zeros(3))
    rotation: np.ndarray = field(default_factory=lambda: np.eye(3))
    velocity_mps: np.ndarray = field(default_factory=lambda: np.zeros(3))
    angular_velocity_radps: np.ndarray = field(default_factory=lambda: np.zeros(3))
    acceleration_mps2: np.ndarray = field(default_factory=lambda: np.zeros(3))
    angular_acceleration_radps2: np.ndarray = field(default_factory=lambda: np.zeros(3))
    gravity_mps2: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, -STANDARD_GRAVITY_MPS2]))

    def __post_init__(self):
        for name in ("position_m", "velocity_mps", "angular_velocity_radps", "acceleration_mps2",
                     "angular_acceleration_radps2", "gravity_mps2"):
            object.__setattr__(self, name, _vec3(getattr(self, name), f"TankMotion.{name}"))
        rot = np.asarray(self.rotation, dtype=float)
        if rot.shape != (3, 3) or not np.all(np.isfinite(rot)):
            raise ValueError(f"TankMotion.rotation must be a finite 3x3 matrix, got shape {rot.shape}")
        object.__setattr__(self, "rotation", rot)

    @classmethod
    def trusted(cls, time_s, position_m, rotation, velocity_mps, angular_velocity_radps, acceleration_mps2,
                angular_acceleration_radps2, gravity_mps2) -> "TankMotion":
        """Build without validation, for callers that already hold float64 arrays of the
        right shapes (the coupling, every step)."""
        obj = object.__new__(cls)
        obj.__dict__.update(time_s=time_s, position_m=position_m, rotation=rotation, velocity_mps=velocity_mps,
                            angular_velocity_radps=angular_velocity_radps, acceleration_mps2=acceleration_mps2,
                            angular_acceleration_radps2=angular_acceleration_radps2, gravity_mps2=gravity_mps2)
        return obj

    @classmethod
    def at_rest(cls, time_s: float = 0.0, gravity_mps2: float = STANDARD_GRAVITY_MPS2) -> "TankMotion":
        """A level tank at rest under gravity ``gravity_mps2`` [m/s^2]."""
        return cls(time_s=time_s, gravity_mps2=np.array([0.0, 0.0, -gravity_mps2]))

    def apparent_gravity_mps2(self, r_m=None) -> np.ndarray:
        """Specific body force felt by liquid at point r (tank frame) [m/s^2], fluid at rest in the frame.

        g - a - alpha x r - omega x (omega x r); the Coriolis term needs the fluid
        velocity and is left to the backend.
        """
        f = self.gravity_mps2 - self.acceleration_mps2
        if r_m is not None:
            r = np.asarray(r_m, dtype=float)
            w = self.angular_velocity_radps
            f = f - np.cross(self.angular_acceleration_radps2, r) - np.cross(w, np.cross(w, r))
        return f


@dataclass(frozen=True)
class FluidLoads:
    """The liquid's load on the tank, weight included.

    force_N   : resultant force, in the tank frame [N]
    moment_Nm : resultant moment about the tank-frame origin (tank centre), in the tank frame [N m]
    """

    force_N: np.ndarray
    moment_Nm: np.ndarray

    def __post_init__(self):
        object.__setattr__(self, "force_N", _vec3(self.force_N, "FluidLoads.force_N"))
        object.__setattr__(self, "moment_Nm", _vec3(self.moment_Nm, "FluidLoads.moment_Nm"))

    @classmethod
    def trusted(cls, force_N: np.ndarray, moment_Nm: np.ndarray) -> "FluidLoads":
        """Build without validation from float64 arrays of shape (3,) (for hot loops)."""
        obj = object.__new__(cls)
        obj.__dict__.update(force_N=force_N, moment_Nm=moment_Nm)
        return obj

    @classmethod
    def zero(cls) -> "FluidLoads":
        return cls(np.zeros(3), np.zeros(3))

    def __sub__(self, other: "FluidLoads") -> "FluidLoads":
        return FluidLoads(self.force_N - other.force_N, self.moment_Nm - other.moment_Nm)

    def __add__(self, other: "FluidLoads") -> "FluidLoads":
        return FluidLoads(self.force_N + other.force_N, self.moment_Nm + other.moment_Nm)


class RigidCargo(MassProperties):
    """:class:`tanksim.mass.RigidCargo` (mass, centre of mass, inertia; tank frame) with its load
    on the tank under a :class:`TankMotion`: the type of a backend's :attr:`FluidBackend.frozen_cargo`."""

    @classmethod
    def of(cls, cargo: MassProperties) -> "RigidCargo":
        """The same mass properties as this contract's type."""
        return cls(cargo.mass_kg, cargo.com_m, cargo.inertia_kgm2)

    def loads(self, motion: TankMotion) -> FluidLoads:
        """Load a frozen cargo exerts on the tank under ``motion`` (weight included).

        Newton-Euler for a rigid body moving with the tank:
        F = m (g - a_c),  a_c = a + alpha x c + omega x (omega x c);
        M_O = c x F - (I_c alpha + omega x I_c omega).
        """
        force, moment = rigid_loads(self.mass_kg, self.com_m, self.inertia_kgm2, motion.acceleration_mps2,
                                    motion.angular_acceleration_radps2, motion.angular_velocity_radps,
                                    motion.gravity_mps2)
        return FluidLoads.trusted(force, moment)


def frozen_liquid_cargo(tank: TankShape, liquid: Liquid, fill_ratio: float) -> RigidCargo:
    """The liquid of ``tank`` filled to ``fill_ratio``, at rest and frozen (the shape's
    :meth:`~tanksim.tank.TankShape.frozen_cargo`)."""
    return RigidCargo.of(tank.frozen_cargo(liquid.density_kgpm3, fill_ratio))


frozen_box_cargo = frozen_liquid_cargo
"""Historical name of :func:`frozen_liquid_cargo` (from when the box was the only shape)."""

ANY_SHAPE = "*"
"""In :attr:`FluidBackend.supported_shapes`: every registered shape (the backend uses only the
shape-independent :class:`~tanksim.tank.TankShape` API)."""

MOTIONS = ("surge", "sway", "heave", "roll", "pitch", "yaw")
"""The six rigid motions of the tank (translations along and rotations about x, y, z), the
vocabulary of :attr:`FluidBackend.resolved_motions`."""


def has_baffles(tank) -> bool:
    """Whether any compartment of ``tank`` holds a baffle."""
    return any(getattr(c, "baffles", ()) for c in getattr(tank, "compartments", ()))


class FluidBackend(abc.ABC):
    """Base class of every fluid backend.

    A backend is built for one tank, one liquid and one fill ratio. The
    coupling calls :meth:`initialize` once, then :meth:`advance` once per
    vehicle step. Subclasses set the class attribute ``name`` (the name users
    select it by), declare their capabilities below, and may accept the keyword
    options they list in ``option_specs``.
    """

    name: ClassVar[str] = ""
    #: Fill ratios the backend accepts: (low, high, low_open, high_open).
    fill_range: ClassVar[tuple[float, float, bool, bool]] = (0.0, 1.0, False, False)
    #: Tank shape names (:attr:`tanksim.tank.TankShape.name`) the backend models; ANY_SHAPE: all.
    supported_shapes: ClassVar[tuple[str, ...]] = ("box",)
    #: Whether the backend models a tank divided into compartments (own fills) or holding baffles
    #: (:attr:`tanksim.tank.PrismaticShape.is_compartmented`); False: one undivided tank only.
    supports_compartments: ClassVar[bool] = False
    #: Whether the backend models transverse baffles inside a compartment.
    supports_baffles: ClassVar[bool] = False
    #: The tank motions (of MOTIONS) the liquid responds to dynamically, with the default options;
    #: empty for a liquid that moves with the tank. An instance may narrow or widen it for its options.
    resolved_motions: ClassVar[frozenset[str]] = frozenset()
    #: Option name -> one-line help, for every keyword option the backend accepts.
    option_specs: ClassVar[dict[str, str]] = {}

    # -- what the studies and the report ask of a backend (tanksim.report) --------
    #: matplotlib line style of the backend's curves in the report's figures
    plot_style: ClassVar[str] = "-"
    #: How the backend models the liquid, which decides what the report compares it with:
    #: "frozen" (the liquid does not move in the tank: no slosh to measure), "linear" (linear
    #: sloshing theory, e.g. an equivalent mechanical model: no nonlinear waves), "flow" (solves
    #: the flow: nonlinear waves, a grid and its numerical damping); "" not declared (the liquid
    #: moves; compared with nothing).
    model_kind: ClassVar[str] = ""

    @classmethod
    def study_options(cls, quick: bool, grid: str | None) -> dict:
        """Options a study passes to this backend. ``grid``: the cell grid the study asks for
        (e.g. "64x28"), or None for the backend's default; ``quick``: the study is the reduced
        (CI) form. Default: none."""
        return {}

    @classmethod
    def relative_cost(cls, options: dict) -> float:
        """Rough wall time per simulated second of a run built with ``options``, relative to a run with
        rigid cargo (1). Used only to order runs on a cluster (the costliest first, so that no long run
        starts last), never for results. Default 1."""
        return 1.0

    @classmethod
    def options_for_motions(cls, motions) -> dict:
        """Default options for a run whose manoeuvre excites ``motions`` (names of MOTIONS), used
        when the user gives the backend no options (e.g. a 2-D model's plane). Default: none."""
        return {}

    @classmethod
    def describe_model(cls, options: dict, tank: TankShape | None = None) -> str:
        """One line on the model built with ``options`` (for ``tank`` if given), for the report's
        list of methods; "" if there is nothing to say beyond its name. (Not ``describe``: backends
        may have an instance method of that name, e.g. the pendulum's parameter table.)"""
        return ""

    @classmethod
    def report_notes(cls, options: dict) -> dict[str, str]:
        """Clauses the report may quote about the model built with ``options``, by topic:

        - ``"lateral"``: why its loads have no lateral part in a straight stop;
        - ``"laminar_damping"``: present only if its slosh modes are damped by exactly the
          laminar value of :func:`tanksim.tank.box_theory.laminar_damping_ratio`; says
          where that comes from (e.g. "the X backend's default");
        - ``"nonlinear_frequency"``: how its slosh frequency changes with the amplitude.

        Default: none."""
        return {}

    def __init__(self, tank: TankShape, liquid: Liquid, fill_ratio: float, **options):
        self.check_shape(tank)
        lo, hi, lo_open, hi_open = self.fill_range
        self.tank = tank
        self.liquid = liquid
        self.fill_ratio = require_in_range("fill_ratio", fill_ratio, lo, hi, lo_open, hi_open)
        self.check_options(options)

    @classmethod
    def supports_shape(cls, shape_name: str) -> bool:
        """Whether the backend models tanks of shape ``shape_name``."""
        return ANY_SHAPE in cls.supported_shapes or shape_name in cls.supported_shapes

    @classmethod
    def check_shape(cls, tank) -> None:
        """Raise :class:`~tanksim.errors.UnsupportedShapeError` unless the backend models ``tank``'s shape."""
        shape = getattr(tank, "name", None)
        if not cls.supports_shape(shape):
            raise UnsupportedShapeError(f"tank.shape = {shape!r} is not supported by backend {cls.name!r}; "
                                        f"it supports: {', '.join(cls.supported_shapes)}")
        cls.check_layout(tank)

    @classmethod
    def check_layout(cls, tank) -> None:
        """Raise :class:`~tanksim.errors.UnsupportedShapeError` if ``tank`` has compartments (or
        compartment fills) and the backend does not declare ``supports_compartments``, or baffles and
        it does not declare ``supports_baffles``."""
        if has_baffles(tank) and not cls.supports_baffles:
            raise UnsupportedShapeError(f"tank baffles are not supported by backend {cls.name!r}; it models tanks "
                                        "without baffles")
        if getattr(tank, "is_compartmented", False) and not cls.supports_compartments:
            raise UnsupportedShapeError(f"tank.compartments ({len(tank.compartments)} compartment(s), own fills or "
                                        f"baffles) are not supported by backend {cls.name!r}; it supports one "
                                        f"undivided tank of shape {', '.join(cls.supported_shapes)}")

    @classmethod
    def check_options(cls, options: dict) -> None:
        """Raise :class:`~tanksim.errors.InputError` naming the options not in ``option_specs``, listing those."""
        unknown = sorted(set(options) - set(cls.option_specs))
        if not unknown:
            return
        if not cls.option_specs:
            raise InputError(f"backend {cls.name!r} got unknown option(s) {unknown}; it takes none")
        allowed = "; ".join(f"{key}: {text}" for key, text in cls.option_specs.items())
        raise InputError(f"backend {cls.name!r} got unknown option(s) {unknown}; allowed: {allowed}")

    @cached_property
    def frozen_cargo(self) -> RigidCargo:
        """The liquid frozen at rest: what the coupling adds to the carrying body's mass."""
        return frozen_liquid_cargo(self.tank, self.liquid, self.fill_ratio)

    @property
    def liquid_mass_kg(self) -> float:
        return self.frozen_cargo.mass_kg

    @abc.abstractmethod
    def initialize(self, motion: TankMotion) -> FluidLoads:
        """Settle to the at-rest state for ``motion`` and return the loads in that state."""

    @abc.abstractmethod
    def advance(self, motion: TankMotion, dt_s: float) -> FluidLoads:
        """Advance the liquid by ``dt_s`` [s] under ``motion``, held over the interval, and return
        its loads for the interval: the loads at its end, or their mean over it (impulse / dt);
        the two agree to first order in dt.

        Which instant ``motion`` describes is the caller's: the vehicle coupling passes its
        state at the start of the step (the only one known before the step) and applies the
        loads over that step; the prescribed-motion driver (tanksim.slosh), which knows the
        motion in advance, passes the end of the interval and stores the loads at that time,
        so an instantaneous backend (rigid) is exact at every stored time."""

    @abc.abstractmethod
    def free_surface(self) -> tuple[np.ndarray, np.ndarray]:
        """Free surface as (vertices (N, 3) [m, tank frame], triangles (M, 3) int indices)."""

    def diagnostics(self) -> dict[str, float]:
        """Scalar diagnostics (SI units in the key names), e.g. liquid mass, kinetic energy."""
        return {"liquid_mass_kg": self.liquid_mass_kg}
