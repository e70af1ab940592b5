"""The units' traces from above, reconstructed from the series (tractor point and both yaws) and the
geometry, against the model's own trailer CG and last-axle positions at every step of a lane change."""

import dataclasses

import numpy as np
import pytest

from tanksim.kinematics import yaw_pitch_roll
from tanksim.sim.metrics import Metric
from tanksim.sim.simulation import Simulation
from tanksim.stability.cases import StabilityCase
from tanksim.stability.traces import geometry, off_tracking_m, series_traces, unit_traces


class Probe(Metric):
    """Every step: the traces from the tractor node and the yaws, and the model's trailer node and last axle."""

    def start(self, view, driver):
        self.rows = []

    def step(self, view):
        pos, rot = view.node_positions_m, view.node_rotations
        self.rows.append((*pos[0, :2], yaw_pitch_roll(rot[0])[0], yaw_pitch_roll(rot[1])[0], *pos[1, :2],
                          *pos[-1, :2], abs(yaw_pitch_roll(rot[1])[2])))

    def finish(self, view, series):
        return {}


def test_straight_ahead_the_trailer_points_trail_by_their_distances():
    geo = geometry("tanker-5axle")
    tr = unit_traces([10.0], [2.0], [0.0], [np.pi / 2], geo)     # trailer turned 90 deg left of the tractor
    assert tr["kingpin"][0][0] == pytest.approx(10.0 - 2.16) and tr["kingpin"][1][0] == pytest.approx(2.0)
    # behind the kingpin along the trailer's heading (+y): at -y
    assert tr["trailer_last_axle"][0][0] == pytest.approx(10.0 - 2.16)
    assert tr["trailer_last_axle"][1][0] == pytest.approx(2.0 - 8.91)
    assert geometry("tractor") is None


@pytest.mark.slow
def test_traces_follow_the_models_trailer_in_a_lane_change():
    probe = Probe()
    cfg = StabilityCase("tanker-5axle", "box", 0.5, "rigid", manoeuvre="lane-change").config(3e-3)
    r = Simulation(dataclasses.replace(cfg, metrics=tuple(cfg.metrics) + (probe,))).run()
    a = np.array(probe.rows)
    tr = unit_traces(a[:, 0], a[:, 1], a[:, 2], a[:, 3], geometry("tanker-5axle"))
    err_cg = np.hypot(tr["trailer_cg"][0] - a[:, 4], tr["trailer_cg"][1] - a[:, 5])
    err_axle = np.hypot(tr["trailer_last_axle"][0] - a[:, 6], tr["trailer_last_axle"][1] - a[:, 7])
    # roll and pitch are neglected: a point at height h above the kingpin's moves by ~h sin(roll) (the trailer
    # CG is 0.85 m above the kingpin, the last axle ~0.6 m below it). Measured: 0.028 m (CG) and 0.015 m (axle)
    # at 1.6 deg of trailer roll; the bound 0.1 m is h sin(roll) at 0.85 m and 6.7 deg
    print(f"max roll {np.degrees(a[:, 8].max()):.2f} deg, CG error {err_cg.max():.3f} m, axle error "
          f"{err_axle.max():.3f} m")
    assert err_cg.max() < 0.1 and err_axle.max() < 0.1
    # the same from the saved series, and the off-tracking it shows is larger than that error
    traces = series_traces(r.series, "tanker-5axle")
    off = off_tracking_m(traces)
    print(f"off-tracking of the last axle {off:.3f} m")
    assert off > 2 * err_axle.max()
