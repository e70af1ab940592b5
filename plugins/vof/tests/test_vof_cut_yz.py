"""Curved-wall tanks in the y-z cross-section plane (``plane="yz"``: the section cutting the cells of a
(1, ny, nz) grid): at rest quiescent; the first lateral slosh frequency against the finite-element
modes at three fills; the quasi-static load shift; and the same answer as a 3-D grid."""

import numpy as np
import pytest

from tanksim.fluid.contract import LIQUID_PRESETS, TankMotion
from tanksim.tank import CircularShape, EllipticShape, ModifiedOvalShape
from tanksim.tank.sections import CircularSection, EllipticSection, ModifiedOvalSection
from tanksim_vof import VofBackend

import test_vof_cut_slosh as cut

WATER = LIQUID_PRESETS["water"]
CIRCLE = CircularShape(CircularSection(2.0), 1.0)
ELLIPSE = EllipticShape(EllipticSection(2.4, 1.6), 1.0)
OVAL = ModifiedOvalShape(ModifiedOvalSection(2.4, 1.6, 0.5), 6.0)


def yz(grid):
    """A VofBackend factory with the y-z plane on ``grid`` ("NYxNZ")."""
    return lambda tank, liquid, fill, **_: VofBackend(tank, liquid, fill, grid=grid, plane="yz")


@pytest.fixture
def in_yz(monkeypatch):
    """Run test_vof_cut_slosh's helpers with the y-z backend: ``use(grid)``."""
    def use(grid):
        monkeypatch.setattr(cut, "VofBackend", yz(grid))
    return use


@pytest.mark.parametrize("tank, fill", [(CircularShape(CircularSection(2.0), 6.0), 0.6), (OVAL, 0.35)],
                         ids=["circular", "modified-oval"])
def test_rest_stays_at_rest(tank, fill):
    # as on the x-z and 3-D grids (test_vof_cut_hydrostatics.py): the bounds 1e-8 m/s, 1e-8 m g, 1e-10
    b = VofBackend(tank, WATER, fill, grid="20x16", plane="yz")
    m = TankMotion.at_rest()
    b.initialize(m)
    for _ in range(40):
        loads = b.advance(m, 0.05)  # 2 s
    d = b.diagnostics()
    mg = b.liquid_mass_kg * 9.81
    assert d["max_speed_mps"] < 1e-8 and abs(d["volume_error_rel"]) < 1e-10
    assert np.allclose(loads.force_N, b.frozen_cargo.loads(m).force_N, rtol=0, atol=1e-8 * mg)


@pytest.mark.parametrize("tank", [CIRCLE, ELLIPSE], ids=["circular", "elliptic"])
def test_half_full_frequency_converges(in_yz, tank):
    # measured against the FE mode: circular +0.99 % (16x16), +0.585 % (24x24); elliptic +0.34 % (24x24),
    # with the small cut cells merged (+0.83 / +0.47 / +0.24 % before: the longer step, not the merging,
    # moved them): within the 1.5 % and shrinking with the cell size
    errors = []
    for grid in ("16x16", "24x24"):
        in_yz(grid)
        err, verr = cut.free_slosh_period_error(tank, 0.5, grid)
        assert abs(err) < 0.015 and verr < 1e-10
        errors.append(abs(err))
    assert errors[1] < errors[0]


@pytest.mark.slow
@pytest.mark.parametrize("tank, fill", [(CIRCLE, 0.3), (CIRCLE, 0.7), (ELLIPSE, 0.3), (ELLIPSE, 0.7)],
                         ids=["circular-0.3", "circular-0.7", "elliptic-0.3", "elliptic-0.7"])
def test_low_and_high_fill_frequency_on_40_cells(in_yz, tank, fill):
    # measured on 32 / 40 / 48 / 64 cells before the small cut cells were merged: circular 0.3 +1.38 / +0.63 /
    # -0.34 / +0.52 %, 0.7 -1.66 / -0.27 / +1.01 / -0.35 %; elliptic 0.3 +0.71 / +0.45 / -0.22 / +0.23 %, 0.7
    # -0.77 / -0.26 / +0.65 / +0.05 % (merged, on 40 cells: circular +0.62 / -0.24 %, elliptic +0.29 / -0.21 %;
    # circular 0.7 on 48: +1.10 %): the
    # error swings with where the surface lies in its cell row (as the box's without any cut cell) inside
    # an envelope that narrows with the grid; from 40 cells within the 1.5 %
    in_yz("40x40")
    err, verr = cut.free_slosh_period_error(tank, fill, "40x40")
    assert abs(err) < 0.015 and verr < 1e-10


def test_quasi_static_load_shift(in_yz):
    # 3 m/s^2 to the left, ramped: the liquid's centre, force and roll moment equal the shape's exact
    # quasi-static cargo within 1 % (test_vof_cut_slosh.test_quasi_static_load_shift's checks)
    in_yz("16x16")
    cut.test_quasi_static_load_shift(CircularShape(CircularSection(2.0), 1.0), "16x16", 1)


def test_the_plane_and_a_3d_grid_agree_under_a_lateral_acceleration():
    # a prismatic tank under a purely lateral acceleration: nothing varies along x, so the y-z plane and a
    # 3-D grid over the same section cells give the same loads (the issue asks 1 %; measured ~1e-6)
    tank = CircularShape(CircularSection(2.0), 4.0)
    out = []
    for opts in ({"grid": "16x16", "plane": "yz"}, {"grid": "4x16x16"}):
        b = VofBackend(tank, WATER, 0.5, **opts)
        b.initialize(TankMotion.at_rest())
        for i in range(100):
            t = (i + 1) * 0.02
            loads = b.advance(TankMotion(time_s=t, acceleration_mps2=[0.0, 2.0 * min(t, 1.0), 0.0]), 0.02)
        out.append(np.concatenate([loads.force_N, loads.moment_Nm]))
    scale = np.linalg.norm(out[0][:3])
    assert np.allclose(out[0][:3], out[1][:3], rtol=0, atol=0.01 * scale)
    assert abs(out[0][3] - out[1][3]) < 0.01 * abs(out[0][3]) + 1e-6 * scale
