"""The units' traces seen from above: where the kingpin and the semitrailer's CG and last axle went, from a
run's series (the tractor's reference point ``x_m``, ``y_m``, its ``yaw_rad`` and the trailer's
``trailer_yaw_rad``) and the vehicle's geometry.

The tractor's reference point is its CG's place at rest (:mod:`tanksim.vehicle.layout`: the tractor node);
the kingpin sits ``tractor.kingpin_x_m`` ahead of it along the tractor's heading, the trailer's CG
``trailer.cg_behind_kingpin_m`` and its axles ``-axles.x_m`` behind the kingpin along the trailer's. The
points are projected on the road: roll and pitch are neglected, which moves a point by its height times
sin(roll), a few centimetres at the roll angles of a lane change (tests/stability/test_traces.py measures it).
"""

from __future__ import annotations

import numpy as np


def geometry(vehicle: str) -> dict:
    """The distances the traces need [m]: ``kingpin_ahead_m`` (kingpin ahead of the tractor's reference
    point), ``cg_behind_m`` (trailer CG behind the kingpin), ``last_axle_behind_m`` (the trailer's last axle
    behind the kingpin); None for a vehicle without a trailer."""
    from ..params import VehicleParams
    from ..vehicle.layout import SINGLE_UNIT_VARIANTS
    if vehicle in SINGLE_UNIT_VARIANTS:
        return None
    p = VehicleParams.load(vehicle=vehicle)
    trailer = p.axles.indices("trailer")
    return {"kingpin_ahead_m": float(p.tractor.kingpin_x_m), "cg_behind_m": float(p.trailer.cg_behind_kingpin_m),
            "last_axle_behind_m": float(-min(p.axles.x_m[i] for i in trailer))}


def unit_traces(x_m, y_m, yaw_rad, trailer_yaw_rad, geo: dict) -> dict:
    """name -> (x [m], y [m]) arrays of the road-plane traces ``tractor``, ``kingpin``, ``trailer_cg`` and
    ``trailer_last_axle`` (``geo``: :func:`geometry`)."""
    x, y, yaw, yaw2 = (np.asarray(a, float) for a in (x_m, y_m, yaw_rad, trailer_yaw_rad))
    kx = x + geo["kingpin_ahead_m"] * np.cos(yaw)
    ky = y + geo["kingpin_ahead_m"] * np.sin(yaw)
    out = {"tractor": (x, y), "kingpin": (kx, ky)}
    for name, d in (("trailer_cg", geo["cg_behind_m"]), ("trailer_last_axle", geo["last_axle_behind_m"])):
        out[name] = (kx - d * np.cos(yaw2), ky - d * np.sin(yaw2))
    return out


def series_traces(series: dict, vehicle: str) -> dict | None:
    """:func:`unit_traces` of a run's ``series`` (None without a trailer or its yaw in the series)."""
    geo = geometry(vehicle)
    if geo is None or "trailer_yaw_rad" not in series:
        return None
    return unit_traces(series["x_m"], series["y_m"], series["yaw_rad"], series["trailer_yaw_rad"], geo)


def off_tracking_m(traces: dict) -> float:
    """The largest lateral distance [m] between the trailer's last axle and the tractor's path at the same x
    (the tractor's y interpolated at the axle's x; the path must advance in x)."""
    tx, ty = traces["tractor"]
    ax, ay = traces["trailer_last_axle"]
    inside = (ax >= tx.min()) & (ax <= tx.max())
    if not inside.any():
        return 0.0
    return float(np.max(np.abs(ay[inside] - np.interp(ax[inside], tx, ty))))
