"""Small cut cells merged for the VOF (tanksim_vof.merging): the groups, the redistribution kernel, the step
count of a curved tank against the box's, and volume conservation and boundedness with the merged cells
in the y-z, x-z (compartments, baffle) and 3-D grids."""

import math

import numpy as np
import pytest

from tanksim.fluid.contract import LIQUID_PRESETS, TankGeometry, TankMotion
from tanksim.tank import Baffle, CircularShape, Compartment
from tanksim.tank.sections import CircularSection, PolygonSection
from tanksim_vof import VofBackend
from tanksim_vof.cutcells import CutCellGeometry
from tanksim_vof.grid import Grid
from tanksim_vof.merging import MERGE_OPEN_FRACTION, redistribute

WATER = LIQUID_PRESETS["water"]
BOX = TankGeometry(4.0, 2.0, 1.76)
# the circle of the box's section area (benchmarks/bench_vof.py's curved case)
CIRCLE = CircularShape(CircularSection(math.sqrt(4.0 * 2.0 * 1.76 / math.pi)), 4.0)
NOTCHED = PolygonSection([(0.0, 0.0), (2.0, 0.0), (2.0, 1.0), (1.0, 0.4), (0.0, 1.0)])


def _geometry(section, cells, compartments=(), length=6.0):
    return CutCellGeometry(Grid.for_tank(cells, length, section.width_m, section.height_m), section, compartments)


@pytest.mark.parametrize("section, cells", [(CIRCLE.section, (1, 64, 64)), (CIRCLE.section, (1, 20, 16)),
                                            (CIRCLE.section, (64, 1, 28)), (CIRCLE.section, (6, 24, 24)),
                                            (NOTCHED, (1, 33, 17))],
                         ids=["yz64", "yz20x16", "xz", "3d", "polygon"])
def test_groups_cover_the_small_cells_and_bound_the_face_factors(section, cells):
    geo = _geometry(section, cells)
    m = geo.merging
    th = geo.theta.ravel()
    grouped = np.zeros(th.size, dtype=bool)
    grouped[m.members] = True
    # every small open cell is in a group, every group holds a small cell, no solid cell is in one
    small = (th > 0.0) & (th < MERGE_OPEN_FRACTION)
    assert np.all(grouped[small]) and np.all(th[m.members] > 0.0)
    for g in range(m.n_groups):
        mem = m.members[m.start[g]:m.start[g + 1]]
        assert len(mem) >= 2 and np.any(th[mem] < MERGE_OPEN_FRACTION)
        assert m.group_volume.ravel()[mem] == pytest.approx(th[mem].sum(), rel=1e-15)
    # Theta >= the threshold in every group on these grids (measured min 0.63), so no face factor
    # a_f / min(Theta) exceeds 1 / threshold = 2 (the unmerged 64x64 circle had 39.9)
    assert m.group_volume.ravel()[m.members].min() >= MERGE_OPEN_FRACTION
    assert m.max_factors().max() <= 1.0 / MERGE_OPEN_FRACTION
    assert np.all(np.concatenate([k.ravel() for k in m.face_factors]) >= 1.0)


def test_groups_do_not_cross_a_bulkhead():
    sec = CIRCLE.section
    comps = (Compartment(-3.0, -1.0, baffles=(Baffle(-2.0, 0.4),)), Compartment(-1.0, 3.0))
    geo = _geometry(sec, (12, 16, 16), comps)  # 3-D: a group may also link cells along x
    m = geo.merging
    col = geo.compartment[np.unravel_index(m.members, geo.theta.shape)[0]]
    for g in range(m.n_groups):
        assert len(set(col[m.start[g]:m.start[g + 1]])) == 1


def test_redistribute_keeps_the_volume_and_the_bounds():
    theta = np.array([0.004, 0.8, 0.6, 1.0, 1.0, 0.01, 0.9])
    members = np.array([0, 1, 2, 5, 6], dtype=np.int64)
    start = np.array([0, 3, 5], dtype=np.int64)
    ring = np.array([3, 4], dtype=np.int64)
    ring_start = np.array([0, 2, 2], dtype=np.int64)
    f = np.array([40.0, 0.3, 0.95, 0.5, 0.2, 0.7, 0.1])  # group 0: its small cell overfilled; group 1 in bounds
    before = f.copy()
    assert redistribute(f, theta, members, start, ring, ring_start) [:2] == (1, 0)
    assert np.dot(theta, f) == pytest.approx(np.dot(theta, before), rel=1e-15, abs=0)
    assert f.min() >= 0.0 and f.max() <= 1.0
    assert np.array_equal(f[[3, 4, 5, 6]], before[[3, 4, 5, 6]])  # room in the group: the ring untouched
    # no room left in the group (all full after the clip): the rest goes to its open neighbours
    f = np.array([1.0 + 0.2 / 0.004, 1.0, 1.0, 0.5, 0.2, 0.7, 0.1])
    before = f.copy()
    assert redistribute(f, theta, members, start, ring, ring_start) [:2] == (1, 1)
    assert np.dot(theta, f) == pytest.approx(np.dot(theta, before), rel=1e-15, abs=0)
    assert f.max() <= 1.0 and f[3] + f[4] == pytest.approx(0.7 + 0.2)
    # a deficit (a small donor that passed more liquid than it held)
    f = np.array([-30.0, 0.3, 0.95, 0.5, 0.2, 0.7, 0.1])
    before = f.copy()
    redistribute(f, theta, members, start, ring, ring_start)
    assert np.dot(theta, f) == pytest.approx(np.dot(theta, before), rel=1e-15, abs=0)
    assert f.min() >= 0.0


def _lateral_run(tank, grid, t_end_s, plane="yz", axis=1, comps=False, force_s=None):
    """3 m/s^2 along ``axis`` for ``force_s`` (default: the first half), then free; per 10 ms call the worst
    volume error (whole and per compartment) and bound violation; returns (backend, worst volume error,
    worst bound violation)."""
    b = VofBackend(tank, WATER, 0.5, grid=grid, **({"plane": plane} if plane else {}))
    b.initialize(TankMotion.at_rest())
    theta = b._theta
    per0 = None
    if comps:
        per0 = np.bincount(b.geo.compartment, weights=(b.f * theta).sum(axis=(1, 2)))
    verr = fbad = 0.0
    for i in range(int(round(t_end_s / 0.01))):
        t = (i + 1) * 0.01
        acc = [0.0, 0.0, 0.0]
        acc[axis] = 3.0 if t <= (0.5 * t_end_s if force_s is None else force_s) else 0.0
        b.advance(TankMotion(time_s=t, acceleration_mps2=acc), 0.01)
        d = b.diagnostics()
        verr = max(verr, abs(d["volume_error_rel"]))
        fbad = max(fbad, float(b.f.max()) - 1.0, -float(b.f.min()))
        if comps:
            per = np.bincount(b.geo.compartment, weights=(b.f * theta).sum(axis=(1, 2)))
            verr = max(verr, float(np.max(np.abs(per - per0) / per0)))
    return b, verr, fbad


def test_circular_yz_steps_within_twice_the_box_and_conservative():
    # the box's section area, 32x32, 3 m/s^2 lateral for 1 s then free (bench_vof.py's case, coarser and
    # shorter). The merged face factors are <= 2 (test above), so at the same flow the step is at least half
    # the box's: steps <= 2x the box's (measured 290 against 278, 1.04x; unmerged 1778, 6.4x).
    box, _, _ = _lateral_run(BOX, "32x32", 2.0)
    circ, verr, fbad = _lateral_run(CIRCLE, "32x32", 2.0)
    assert circ.steps <= 2 * box.steps
    # the redistribution did act (measured 22 groups corrected), and kept the liquid volume to round-off
    # (measured 6e-15; the bound 1e-12) and every fraction in [0, 1] (measured 2.2e-16 outside,
    # the box's own round-off)
    assert circ.geo.merging.corrections > 0
    assert verr < 1e-12 and fbad < 1e-12


@pytest.mark.parametrize("grid, plane, axis, comps", [("48x20", None, 0, True), ("6x16x16", None, 1, False)],
                         ids=["xz-compartments-baffle", "3d"])
def test_merged_cells_conserve_and_stay_bounded_in_xz_and_3d(grid, plane, axis, comps):
    tank = CIRCLE
    if comps:  # two compartments (a bulkhead on a cell face) and a baffle: groups stay in their compartment
        tank = CircularShape(CIRCLE.section, 4.0, compartments=(Compartment(-2.0, -0.5, baffles=(Baffle(-1.25, 0.5),)),
                                                                Compartment(-0.5, 2.0)))
    # measured: x-z (96 groups; each compartment's volume) 5.4e-15, fractions 3.5e-18 outside [0, 1]; 3-D (72
    # groups, 6 corrected) 5.9e-15 and 2.2e-16; the bounds as in the y-z test
    b, verr, fbad = _lateral_run(tank, grid, 1.0, plane, axis, comps)
    assert b.geo.merging.n_groups > 0
    assert verr < 1e-12 and fbad < 1e-12


def test_the_anchor_indicator_keeps_the_liquid_in_its_group():
    # bench_vof.py's circular case on 64x64 to 1.4 s (3 m/s^2 lateral): at 1.325 s a sliver (theta 0.0034, merged
    # with a cell of 0.857) is filled through its aperture-0.136 face in the y sweep and emptied through its
    # z face in the next; with its own indicator (0) the y sweep piles 2.3x its open volume into it, more than
    # its full group has room for, and 6.8e-3 cell volumes went to the group's neighbours over 4 s. With its
    # anchor's indicator it is compensated within the sweep: what still leaves a group is the residue of a
    # sliver donor's strip wider than the sliver, measured 2.1e-8 cell volumes over 4 s; 1e-6 parts the two.
    b, verr, fbad = _lateral_run(CIRCLE, "64x64", 1.4, force_s=1.4)
    assert b.geo.merging.corrections > 0
    assert b.geo.merging.spilled_volume < 1e-6
    assert verr < 1e-12 and fbad < 1e-12


def test_step_speeds_against_a_hand_count():
    # independent count on the y-z 20x16 circle: one face's speed times its factor a / min(Theta), and the
    # two-sided inflow (a_lo v_lo + a_hi |v_hi|) / theta of an ungrouped cut cell whose two y-apertures differ
    geo = _geometry(CIRCLE.section, (1, 20, 16))
    m = geo.merging
    th, ay = geo.theta[0], geo.apertures[1][0]
    grouped = np.zeros(th.size, dtype=bool)
    grouped[m.members] = True
    grouped = grouped.reshape(th.shape)
    cand = [(j, k) for j in range(1, 19) for k in range(16) if 0.5 <= th[j, k] < 1.0 and not grouped[j, k]
            and not grouped[j - 1, k] and not grouped[j + 1, k] and ay[j, k] != ay[j + 1, k] and ay[j, k] > 0
            and ay[j + 1, k] > 0]
    j, k = cand[0]
    shape = (1, 20, 16)
    u, v, w = np.zeros((2, 20, 16)), np.zeros((1, 21, 16)), np.zeros((1, 20, 17))
    v[0, j, k], v[0, j + 1, k] = 0.3, -0.2  # into the cell from both sides
    expect_in = (ay[j, k] * 0.3 + ay[j + 1, k] * 0.2) / th[j, k]
    theta_l, theta_r = m.group_volume[0, j - 1, k], m.group_volume[0, j + 1, k]
    expect_face = max(0.3 * max(1.0, ay[j, k] / min(theta_l, th[j, k])),
                      0.2 * max(1.0, ay[j + 1, k] / min(th[j, k], theta_r)))
    assert m.max_inflow_speeds(u, v, w)[1] == pytest.approx(expect_in, rel=1e-14)
    assert m.courant_speeds(u, v, w)[1] == pytest.approx(max(expect_in, expect_face), rel=1e-14)
    assert m.courant_speeds(u, v, w)[2] == 0.0
    # a group: the faces inside it carry nothing, the ones around it count against Theta
    g0 = m.members[m.start[0]:m.start[1]]
    cells = [np.unravel_index(c, shape) for c in g0]
    v[...] = 0.0
    ins = 0.0
    for (_, jj, kk) in cells:
        for face, sign in ((jj, 1.0), (jj + 1, -1.0)):
            other = jj - 1 if face == jj else jj + 1
            inside = 0 <= other < 20 and (0, other, kk) in cells
            v[0, face, kk] = sign * 0.1
            if not inside:
                ins += 0.1 * ay[face, kk]
    got = m.max_inflow_speeds(u, v, w)[1]
    assert got == pytest.approx(ins / m.group_volume[cells[0]], rel=1e-14)
