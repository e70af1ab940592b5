"""What the stability study runs: its cases by study, in the full and the quick (CI) form.

srt       tilt-table static rollover threshold vs fill for every shape, vehicle and backend, and
          the full tank (rigid and quasi-static only: no free surface left)
payload   tanker-5axle at a constant payload, its design load (petrol at 0.84 fill): the tank full of
          a liquid light enough to weigh the same, against each fill with one dense enough to
          weigh the same
ramp      ramp-steer threshold beside the tilt table's, per shape, at 1/2 fill
lane      tanker-5axle's single lane change (SAE J2179 / ISO 14791: 88 km/h, 0.4 Hz, 0.15 g): peak load
          transfer ratio and rearward amplification vs fill, per shape and backend
severity  the same at 1/2 fill with the amplitude raised until the tanker rolls over
dlc       tanker-5axle's double lane change (ISO 3888-1 path, path-following driver) at rising speeds:
          the highest speed without rollover, per shape at 1/2 fill and for the box at every fill
turn      tanker-5axle braking in a turn: a steady 0.2 g turn at 20 m/s, then 20 kN m per wheel, with and
          without ABS, per shape at 1/2 fill
braking   tanker-5axle braking from 20 m/s at 1/2 fill (vof, x-z plane): one open tank, three compartments,
          baffles in the open tank (:mod:`.braking`), with rolling wheels (and, full study, friction-limited),
          beside the rigid cargo's stop
"""

from __future__ import annotations

from .cases import SHAPES, StabilityCase

VEHICLES = ("semitrailer", "tanker-5axle")
FILLS = (0.3, 0.5, 0.7, 0.9)
DEFAULT_BACKENDS = ("rigid", "quasi-static", "pendulum", "vof")
"""The rigid cargo, the quasi-static load shift, the sloshing liquid of the pendulum model and the flow (vof,
where installed)."""

FULL_TANK_BACKENDS = ("rigid", "quasi-static")
PAYLOAD_FILL = 0.84
"""The fill at which the payload study's vehicle carries its liquid by design (tanker-5axle: petrol)."""
"""Backends run with the tank full (a backend whose fill range excludes 1, like the pendulum's, is not)."""
LANE_VEHICLE = "tanker-5axle"
SEVERITIES_G = tuple(round(0.2 + 0.05 * k, 2) for k in range(11))
"""Lateral-acceleration amplitudes of the severity ladder, 0.2-0.7 g [g]."""
DLC_SPEEDS_KMH = tuple(range(55, 91, 5))
"""Double-lane-change speeds, 55-90 km/h [km/h]."""
QUICK = {"vehicles": ("semitrailer",), "shapes": ("box", "circular"), "fills": (0.5,),
         "payload_vehicles": (), "payload_shapes": (), "ramp_shapes": ("box",), "lane_shapes": ("box",),
         "lane_fills": (0.5,),
         "severities": (0.3, 0.6), "dlc_speeds": (60, 80), "dlc_fill_shapes": (), "turn_shapes": ("box",),
         "turn_rigid_only": True, "brake_moments": ("rolling",)}
FULL = {"vehicles": VEHICLES, "shapes": SHAPES, "fills": FILLS, "payload_vehicles": ("tanker-5axle",),
        "payload_shapes": ("box", "circular"),
        "ramp_shapes": SHAPES, "lane_shapes": SHAPES, "lane_fills": FILLS, "severities": SEVERITIES_G,
        "dlc_speeds": DLC_SPEEDS_KMH, "dlc_fill_shapes": ("box",), "turn_shapes": SHAPES,
        "turn_rigid_only": False, "brake_moments": ("rolling", "limited")}


LATERAL = frozenset({"sway", "roll"})
"""The motions every case of the study excites (a tilt table, a slow ramp steer)."""


def build_plan(backends=DEFAULT_BACKENDS, quick: bool = False, supports=None,
               options_for=None, braking_backend: str | None = None,
               flow_backends=()) -> dict[str, list[StabilityCase]]:
    """study id -> its cases. ``supports(backend, shape, fill)``: whether a backend takes that tank and
    fill (None: all do); cases it does not take are left out. ``options_for(backend, motions)``: the
    backend's options for a run exciting ``motions`` (a backend's ``options_for_motions``; None: none).
    ``braking_backend``: the flow backend of the compartments-and-baffles study (its own, whatever
    ``backends`` says; None: that study is left out). ``flow_backends``: the backends that solve the liquid's
    flow (``model_kind`` "flow"): of the lateral studies they run only the full study's tilt tables and single
    lane changes (a y-z run costs a few pendulum runs); the payload, ramp, ladders and turn are left to the
    others."""
    table = QUICK if quick else FULL
    ok = supports or (lambda b, s, f: True)
    backends = tuple(dict.fromkeys(backends))
    spot = tuple(b for b in backends if not (quick and b in flow_backends))   # the tilt table and the lane change
    fast = tuple(b for b in backends if b not in flow_backends)               # every other lateral study
    options = {b: tuple(sorted((options_for(b, LATERAL) if options_for else {}).items())) for b in backends}

    def case(v, s, f, b, **kw):
        return StabilityCase(v, s, f, b, options=options[b], **kw)
    srt = [case(v, s, f, b) for v in table["vehicles"] for s in table["shapes"] for f in table["fills"]
           for b in spot if ok(b, s, f)]
    srt += [case(v, s, 1.0, b) for v in table["vehicles"] for s in table["shapes"]
            for b in backends if b in FULL_TANK_BACKENDS and ok(b, s, 1.0)]
    payload = []
    for v in table["payload_vehicles"]:
        rho = _liquid_density(v) * PAYLOAD_FILL
        payload += [case(v, s, f, b, density_kgpm3=rho / f) for s in table["payload_shapes"] for f in table["fills"]
                    for b in fast if ok(b, s, f)]
        payload += [case(v, s, 1.0, b, density_kgpm3=rho) for s in table["payload_shapes"]
                    for b in backends if b in FULL_TANK_BACKENDS and ok(b, s, 1.0)]
    ramp = [case(v, s, 0.5, b, manoeuvre=m) for v in table["vehicles"] for s in table["ramp_shapes"]
            for b in fast if b != "quasi-static" and ok(b, s, 0.5) for m in ("ramp-steer", "tilt-table")]
    v = LANE_VEHICLE
    ladder = [b for b in fast if b != "quasi-static"]    # no dynamics: the ladders compare rigid and slosh
    lane = [case(v, s, f, b, manoeuvre="lane-change") for s in table["lane_shapes"] for f in table["lane_fills"]
            for b in spot if ok(b, s, f)]
    severity = [case(v, s, 0.5, b, manoeuvre="lane-change", amplitude_g=a) for s in table["lane_shapes"]
                for b in ladder if ok(b, s, 0.5) for a in table["severities"]]
    dlc = [case(v, s, 0.5, b, manoeuvre="double-lane-change", speed_mps=kmh / 3.6) for s in table["lane_shapes"]
           for b in ladder if ok(b, s, 0.5) for kmh in table["dlc_speeds"]]
    dlc += [case(v, s, f, b, manoeuvre="double-lane-change", speed_mps=kmh / 3.6) for s in table["dlc_fill_shapes"]
            for f in table["fills"] if f != 0.5 for b in ladder if ok(b, s, f) for kmh in table["dlc_speeds"]]
    # (quick: rigid cargo only; the pendulum model leaves its range in the tanker's hard stop, see the report)
    turn_backends = ["rigid"] if table["turn_rigid_only"] else ladder
    turn = [case(v, s, 0.5, b, manoeuvre="brake-in-turn", abs_brakes=a) for s in table["turn_shapes"]
            for b in turn_backends if ok(b, s, 0.5) for a in (False, True)]
    return {"srt": srt, "payload": payload, "ramp": ramp, "lane": lane, "severity": severity, "dlc": dlc,
            "turn": turn, "braking": _braking_cases(table, quick, braking_backend)}


def _braking_cases(table: dict, quick: bool, backend: str | None) -> list[StabilityCase]:
    """The compartments-and-baffles study: ``backend`` on each tank layout at each brake moment, and the
    rigid cargo's stop at it (the frozen liquid's force)."""
    from . import braking as B
    if backend is None:
        return []
    grid = (("grid", B.QUICK_GRID if quick else B.FULL_GRID),)
    moments = {"rolling": B.BRAKE_ROLLING_NM, "limited": B.BRAKE_LIMITED_NM}
    out = []
    for m in table["brake_moments"]:
        out += [StabilityCase(LANE_VEHICLE, "box", 0.5, backend, manoeuvre="brake", options=grid, tank_layout=lay,
                              brake_Nm=moments[m]) for lay in B.TANK_LAYOUTS]
        out.append(StabilityCase(LANE_VEHICLE, "box", 0.5, "rigid", manoeuvre="brake", brake_Nm=moments[m]))
    return out


def _liquid_density(vehicle: str) -> float:
    from ..fluid.contract import LIQUID_PRESETS
    from .cases import VEHICLE_LIQUIDS
    return LIQUID_PRESETS[VEHICLE_LIQUIDS[vehicle]].density_kgpm3


def unique_cases(plan: dict) -> dict[str, StabilityCase]:
    """key -> case over every study (a run two studies share is run once)."""
    out = {}
    for cases in plan.values():
        for c in cases:
            out.setdefault(c.key, c)
    return out
