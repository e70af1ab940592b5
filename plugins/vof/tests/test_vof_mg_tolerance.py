"""The multigrid PCG's default tolerance by dimension: 1e-11 on 2-D grids, 1e-9 on 3-D grids, where the
projected velocity stays divergence-free to the level the volume and the loads need."""

import numpy as np
import pytest


def _tank(name):
    import math

    from tanksim.fluid.contract import TankGeometry
    from tanksim.tank import CircularShape
    from tanksim.tank.sections import CircularSection
    if name == "box":
        return TankGeometry(4.0, 2.0, 1.76)
    return CircularShape(CircularSection(math.sqrt(4.0 * 2.0 * 1.76 / math.pi)), 4.0)   # the box's section area


def _decelerating_run(tank, grid, rtol=None, t_end_s=0.5):
    """Loads, the largest per-step volume change max |div u| dt (cell volumes; with cut cells the open
    faces' fluxes) and the volume error of a 4 m/s^2 deceleration from rest; rtol None: the default."""
    from tanksim.fluid.contract import LIQUID_PRESETS, TankMotion
    from tanksim_vof import VofBackend
    from tanksim_vof.pressure import divergence, divergence_cut
    b = VofBackend(_tank(tank), LIQUID_PRESETS["water"], 0.5, grid=grid)
    b.initialize(TankMotion.at_rest())   # at rest: the initial pressure is hydrostatic either way
    if rtol is not None:
        b.proj.mg.rtol = rtol
    div = np.zeros(b.grid.shape)
    loads, worst = [], 0.0
    for i in range(int(round(t_end_s / 0.01))):
        ld = b.advance(TankMotion(time_s=(i + 1) * 0.01, acceleration_mps2=[-4.0, 0.0, 0.0]), 0.01)
        loads.append(np.concatenate((ld.force_N, ld.moment_Nm)))
        if b.geo is None:
            divergence(b.u, b.v, b.w, b.h, div)
        else:
            divergence_cut(b.u, b.v, b.w, *b.geo.apertures, b.h, div)
        worst = max(worst, float(np.abs(div).max()) * b.last_dt_s)
    return np.array(loads), worst, abs(b.diagnostics()["volume_error_rel"]), b.proj.mg.rtol


def test_default_tolerance_by_dimension_and_range():
    from tanksim.errors import InputError
    from tanksim_vof.multigrid import RTOL_2D, RTOL_3D, MultigridPCG
    assert MultigridPCG((8, 1, 6), (0.5, 2.0, 0.3)).rtol == RTOL_2D == 1e-11
    assert MultigridPCG((8, 4, 6), (0.5, 0.5, 0.3)).rtol == RTOL_3D == 1e-9
    with pytest.raises(InputError, match="rtol"):
        MultigridPCG((8, 4, 6), (0.5, 0.5, 0.3), rtol=0.1)


@pytest.mark.parametrize("tank, grid", [("box", "16x8x12"), ("circular", "16x8x8")])
def test_3d_default_tolerance_keeps_the_projection_divergence_free(tank, grid):
    """The 3-D default rtol (1e-9 of |b|) against 1e-11 over 0.5 s, in a box and in a circular tank (cut
    cells). Measured (box; circular): the largest per-step volume change |div u| dt 2.5e-11; 2.0e-11 cell
    volumes (1e-11: 2.8e-13; 3.0e-13), the volume error 1e-13; 1.5e-13, the loads 3.8e-12; 4.1e-12 of the
    largest apart; rtol 1e-8 gives |div u| dt 2.1e-10; 1.7e-10 and 1e-7 2.3e-9; 1.5e-9. Tolerances:
    |div u| dt below 1e-10 (4x the measured, so 1e-8 fails), the volume error below 1e-12 (the 2-D tests'
    bound), the loads within 1e-9 of the largest (the margin the reference-load tests give a changed
    pressure solve)."""
    loads, worst, verr, rtol = _decelerating_run(tank, grid)
    ref, worst_ref, verr_ref, _ = _decelerating_run(tank, grid, rtol=1e-11)
    print(f"{tank} rtol {rtol:.0e}: max |div u| dt {worst:.2e} (1e-11: {worst_ref:.2e}), volume error {verr:.1e} "
          f"({verr_ref:.1e}), loads {np.abs(loads - ref).max() / np.abs(ref).max():.1e} of the largest apart")
    assert worst < 1e-10
    assert verr < 1e-12
    assert np.abs(loads - ref).max() < 1e-9 * np.abs(ref).max()
