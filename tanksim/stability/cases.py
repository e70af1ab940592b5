"""The runs of the tanker stability study: one :class:`StabilityCase` per vehicle, tank shape, fill,
liquid backend and manoeuvre, and the tanks it compares.

Tank shapes of one vehicle have its box's volume and length: the same cross-section area, the
tank centre where the vehicle's parameters put it. Elliptic and modified-oval sections are wider
than tall by :data:`ASPECT` (an assumption: the 2.4 m x 1.8 m of the elliptic road tank the
tanker-5axle preset's box stands for); the modified oval's side arcs have radius
:data:`SIDE_RADIUS_FRACTION` x its height (an assumption, within the construction's 0 < r < h / 2).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, replace

from scipy.optimize import brentq

from ..fluid.contract import LIQUID_PRESETS, STANDARD_GRAVITY_MPS2, Liquid
from ..tank.sections import ModifiedOvalSection

SHAPES = ("box", "circular", "elliptic", "modified-oval")
ASPECT = 2.4 / 1.8
"""Width / height of the elliptic and modified-oval sections [-] (assumption, module docstring)."""
SIDE_RADIUS_FRACTION = 0.3
"""Modified-oval side-arc radius / height [-] (assumption, module docstring)."""
VEHICLE_LIQUIDS = {"semitrailer": "water", "tanker-5axle": "petrol"}
"""The liquid each vehicle carries in the study: the paper's water; the tanker's design product."""
TILT_RATE_DEG_S = 1.0
"""Tilt-table rate [deg/s]: 4x SAE J2180's 0.25 deg/s, so that the study stays within its time; the
liquid's first lateral mode is fast against it (a period below 2 s against ~20 s to the threshold), and
halving the rate moves srt_g by 1.5 % (tests/sim/test_tilt_table_liquid.py)."""
STEER_RATE_DEG_S = 0.5
"""Ramp-steer rate of the front wheels [deg/s] (within 5 % of the tilt table, tests/sim)."""
RAMP_SPEED_MPS = 20.0
LANE_SPEED_MPS = 88.0 / 3.6
"""The single lane change's speed: 88 km/h, SAE J2179 / ISO 14791's [m/s]."""
LANE_FREQUENCY_HZ = 0.4
LANE_AMPLITUDE_G = 0.15
"""The single lane change's lateral-acceleration sine: 0.4 Hz, 0.15 g (SAE J2179 / ISO 14791)."""
TURN_LATERAL_G = 0.2
"""Braking in a turn: the steady turn's lateral acceleration at RAMP_SPEED_MPS [g] (radius v^2 / (0.2 g))."""
TURN_BRAKE_NM = 20000.0
"""... and the brake moment per wheel after it [N m]: past every axle's lock-up (10-16 kN m measured)."""


def tank_overrides(params, shape: str) -> dict:
    """``[tank]`` entries giving ``shape`` the section area and length of the vehicle's box (``params``:
    the vehicle's parameters, whose tank is the box)."""
    t = params.tank
    area = t.width_m * t.height_m
    if shape == "box":
        return {"shape": "box"}
    if shape == "circular":
        return {"shape": "circular", "diameter_m": math.sqrt(4.0 * area / math.pi)}
    if shape == "elliptic":
        h = math.sqrt(4.0 * area / (math.pi * ASPECT))
        return {"shape": "elliptic", "width_m": ASPECT * h, "height_m": h}
    if shape == "modified-oval":
        def area_error(h):
            return ModifiedOvalSection(ASPECT * h, h, SIDE_RADIUS_FRACTION * h).area_m2 - area
        h = brentq(area_error, 0.3 * t.height_m, 3.0 * t.height_m, xtol=1e-12)
        return {"shape": "modified-oval", "width_m": ASPECT * h, "height_m": h,
                "side_radius_m": SIDE_RADIUS_FRACTION * h}
    raise ValueError(f"shape = {shape!r} is not allowed: must be one of {SHAPES}")


@dataclass(frozen=True)
class StabilityCase:
    """One run: ``vehicle``, tank ``shape``, ``fill_ratio``, ``backend`` (and its ``options``),
    ``manoeuvre`` ("tilt-table", "ramp-steer", "lane-change", "double-lane-change", "brake-in-turn" or
    "brake": a straight stop, :mod:`.braking`); ``density_kgpm3``: the liquid's density if not the
    vehicle's liquid's (the constant-payload comparison)."""

    vehicle: str
    shape: str
    fill_ratio: float
    backend: str
    manoeuvre: str = "tilt-table"
    density_kgpm3: float | None = None
    options: tuple = ()
    amplitude_g: float = LANE_AMPLITUDE_G      # lane-change: the lateral acceleration's amplitude [g]
    speed_mps: float | None = None              # lane changes: the speed [m/s] (None: LANE_SPEED_MPS)
    abs_brakes: bool = False                    # brake-in-turn: through the ABS controller
    tank_layout: str = "open"                   # brake: "open", "compartments" or "baffles" (stability.braking)
    brake_Nm: float = 0.0                       # brake: the brake moment per wheel [N m]

    @property
    def _manoeuvre_tag(self) -> str:
        if self.manoeuvre == "lane-change":
            return f"-{self.amplitude_g:.2f}g-{self.speed():.1f}mps"
        if self.manoeuvre == "double-lane-change":
            return f"-{self.speed():.1f}mps"
        if self.manoeuvre == "brake-in-turn":
            return "-abs" if self.abs_brakes else ""
        if self.manoeuvre == "brake":
            return f"-{self.tank_layout}-{self.brake_Nm:.0f}Nm"
        return ""

    def speed(self) -> float:
        """The run's speed [m/s]: a lane change's own, else the ramp steer's (a tilt table stands)."""
        if self.manoeuvre in ("lane-change", "double-lane-change"):
            return LANE_SPEED_MPS if self.speed_mps is None else float(self.speed_mps)
        return RAMP_SPEED_MPS

    @property
    def key(self) -> str:
        """Identifier of the run (file-name safe)."""
        opts = "".join(f"-{k}{v}" for k, v in self.options)
        rho = "" if self.density_kgpm3 is None else f"-rho{self.density_kgpm3:.0f}"
        return (f"{self.manoeuvre}{self._manoeuvre_tag}-{self.vehicle}-{self.shape}-fill{self.fill_ratio:.3f}{rho}"
                f"-{self.backend}{opts}")

    @property
    def label(self) -> str:
        rho = "" if self.density_kgpm3 is None else f", {self.density_kgpm3:.0f} kg/m^3"
        extra = {"lane-change": f" {self.amplitude_g:.2f} g at {3.6 * self.speed():.0f} km/h",
                 "double-lane-change": f" at {3.6 * self.speed():.0f} km/h",
                 "brake-in-turn": " with ABS" if self.abs_brakes else "",
                 "brake": f" {self.brake_Nm:.0f} N m, tank: {self.tank_layout}"}.get(self.manoeuvre, "")
        return (f"{self.manoeuvre}{extra}, {self.vehicle}, {self.shape}, fill {self.fill_ratio:.2f}{rho}, "
                f"{self.backend}")

    def liquid(self) -> Liquid:
        base = LIQUID_PRESETS[VEHICLE_LIQUIDS[self.vehicle]]
        return base if self.density_kgpm3 is None else replace(base, name=f"{base.name} at {self.density_kgpm3:.0f} "
                                                               "kg/m^3", density_kgpm3=float(self.density_kgpm3))

    def config(self, dt_s: float):
        """The run's SimulationConfig (coupling step ``dt_s`` [s])."""
        from ..params import VehicleParams
        from ..sim.manoeuvres import configure
        from ..sim.simulation import SimulationConfig

        box = VehicleParams.load(vehicle=self.vehicle)
        tank = tank_overrides(box, self.shape)
        if self.manoeuvre == "brake":
            from .braking import layout_overrides
            tank.update(layout_overrides(box, self.tank_layout))
        params = box.replace(tank=tank)
        cfg = SimulationConfig(vehicle=self.vehicle, params=params, backend=self.backend,
                               backend_options=dict(self.options), fill_ratio=self.fill_ratio, liquid=self.liquid(),
                               dt_s=dt_s, speed_mps=self.speed(), record_interval_s=0.02)
        if self.manoeuvre == "tilt-table":
            return configure(cfg, "tilt-table", tilt_rate_deg_s=TILT_RATE_DEG_S)
        if self.manoeuvre == "ramp-steer":
            return configure(cfg, "ramp-steer", steer_rate_deg_s=STEER_RATE_DEG_S)
        if self.manoeuvre == "lane-change":
            return configure(cfg, "lane-change", lane_frequency_hz=LANE_FREQUENCY_HZ, lane_amplitude_g=self.amplitude_g)
        if self.manoeuvre == "brake":
            from .braking import braking_config
            return braking_config(cfg, self.brake_Nm)
        if self.manoeuvre == "brake-in-turn":
            from ..sim.manoeuvres import brake_in_turn
            radius = self.speed() ** 2 / (TURN_LATERAL_G * STANDARD_GRAVITY_MPS2)
            return brake_in_turn.configure(dataclasses.replace(cfg, settle_after_stop_s=1.0), radius_m=radius,
                                           brake_Nm=TURN_BRAKE_NM, use_abs=self.abs_brakes)
        return configure(cfg, "double-lane-change")
