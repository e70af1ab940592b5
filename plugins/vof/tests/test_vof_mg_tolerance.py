"""The multigrid PCG's default tolerance by dimension: 1e-11 on 2-D grids, 1e-9 on 3-D grids, where the
projected velocity stays divergence-free to the level the volume and the loads need."""

import numpy as np
import pytest


def _decelerating_run(grid, rtol=None, t_end_s=0.5):
    """Loads, the largest per-step volume change max |div u| dt (cell volumes) and the volume error of a
    4 m/s^2 deceleration from rest; rtol None: the solver's default."""
    from tanksim.fluid.contract import LIQUID_PRESETS, TankGeometry, TankMotion
    from tanksim_vof import VofBackend
    from tanksim_vof.pressure import divergence
    b = VofBackend(TankGeometry(4.0, 2.0, 1.76), LIQUID_PRESETS["water"], 0.5, grid=grid)
    b.initialize(TankMotion.at_rest())   # at rest: the initial pressure is hydrostatic either way
    if rtol is not None:
        b.proj.mg.rtol = rtol
    div = np.zeros(b.grid.shape)
    loads, worst = [], 0.0
    for i in range(int(round(t_end_s / 0.01))):
        ld = b.advance(TankMotion(time_s=(i + 1) * 0.01, acceleration_mps2=[-4.0, 0.0, 0.0]), 0.01)
        loads.append(np.concatenate((ld.force_N, ld.moment_Nm)))
        divergence(b.u, b.v, b.w, b.h, div)
        worst = max(worst, float(np.abs(div).max()) * b.last_dt_s)
    return np.array(loads), worst, abs(b.diagnostics()["volume_error_rel"]), b.proj.mg.rtol


def test_default_tolerance_by_dimension_and_range():
    from tanksim.errors import InputError
    from tanksim_vof.multigrid import RTOL_2D, RTOL_3D, MultigridPCG
    assert MultigridPCG((8, 1, 6), (0.5, 2.0, 0.3)).rtol == RTOL_2D == 1e-11
    assert MultigridPCG((8, 4, 6), (0.5, 0.5, 0.3)).rtol == RTOL_3D == 1e-9
    with pytest.raises(InputError, match="rtol"):
        MultigridPCG((8, 4, 6), (0.5, 0.5, 0.3), rtol=0.1)


def test_3d_default_tolerance_keeps_the_projection_divergence_free():
    """The 3-D default rtol (1e-9 of |b|) against 1e-11 on a 16x8x12 box over 0.5 s (measured: the largest
    per-step volume change |div u| dt 2.5e-11 cell volumes vs 2.8e-13, the volume error 1e-13 vs 1e-14,
    the loads 4e-12 of the largest apart). Tolerances: |div u| dt below 1e-10 (4x the measured; rtol 1e-8
    gives ~2e-10, 1e-5 breaks the backend's 1e-9 volume tolerance), the volume error below 1e-12 (the
    2-D tests' bound), the loads within 1e-9 of the largest (the margin the reference-load tests give a
    changed pressure solve)."""
    loads, worst, verr, rtol = _decelerating_run("16x8x12")
    ref, worst_ref, verr_ref, _ = _decelerating_run("16x8x12", rtol=1e-11)
    print(f"rtol {rtol:.0e}: max |div u| dt {worst:.2e} (1e-11: {worst_ref:.2e}), volume error {verr:.1e} "
          f"({verr_ref:.1e}), loads {np.abs(loads - ref).max() / np.abs(ref).max():.1e} of the largest apart")
    assert worst < 1e-10
    assert verr < 1e-12
    assert np.abs(loads - ref).max() < 1e-9 * np.abs(ref).max()
