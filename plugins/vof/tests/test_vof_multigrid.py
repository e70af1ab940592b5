"""The multigrid-preconditioned CG solves the same variable-density system as the sparse LU."""

import numpy as np
import pytest
import scipy.sparse.linalg as spla
from vof_case import FILL, TANK, accel

from tanksim.fluid.contract import LIQUID_PRESETS
from tanksim_vof import VofBackend
from tanksim_vof.grid import Grid
from tanksim_vof.multigrid import MultigridPCG
from tanksim_vof.pressure import ExactProjection


@pytest.mark.parametrize("cells", [(128, 56), (40, 17), (12, 5, 9), (16, 8, 12)])
def test_matches_sparse_lu_across_a_1000_to_1_density_jump(cells):
    g = Grid.for_tank(cells, TANK.length_m, TANK.width_m, TANK.height_m)
    rng = np.random.default_rng(1)
    zc = g.centres(2)
    xc = g.centres(0)
    surf = 0.2 * np.sin(2.0 * xc)[:, None, None]
    rho = np.where(zc[None, None, :] < surf, 998.0, 1.2) * np.ones(g.shape)
    b = rng.standard_normal(g.shape)
    b -= b.mean()
    mg = MultigridPCG(g.shape, g.spacing)
    x = np.zeros(g.shape)
    its = mg.solve(rho, b, x)
    ref = ExactProjection(g, 1.2)
    A = ref._matrix(rho)
    y = spla.splu(A).solve(b.ravel() / np.prod(g.spacing)).reshape(g.shape)
    x -= x.mean()
    y -= y.mean()
    print(f"{cells}: {its} iterations, levels {[lv.shape for lv in mg.levels]}")
    assert its < 40
    assert np.abs(x - y).max() < 1e-8 * np.abs(y).max()


def test_backend_loads_same_with_either_solver():
    out = []
    for solver in ("mgcg", "exact"):
        b = VofBackend(TANK, LIQUID_PRESETS["water"], FILL, grid="40x17", solver=solver)
        b.initialize(accel(0.0))
        for i in range(60):
            loads = b.advance(accel(-3.0, 0.01 * i), 0.01)
        out.append((loads.force_N, b.diagnostics()["volume_error_rel"]))
    assert np.allclose(out[0][0], out[1][0], rtol=0, atol=1e-6 * np.abs(out[1][0]).max())
    assert abs(out[0][1]) < 1e-12


def _layered_rho(g):
    zc, xc = g.centres(2), g.centres(0)
    surf = 0.2 * np.sin(2.0 * xc)[:, None, None]
    return np.where(zc[None, None, :] < surf, 998.0, 1.2) * np.ones(g.shape)


@pytest.mark.parametrize("cells, sweeps", [((128, 56), 1), ((12, 5, 9), 1), ((16, 8, 12), 1), ((40, 17), 2)])
def test_fused_solver_equals_the_level_by_level_reference(cells, sweeps):
    """The fused numba solve (band Cholesky on the coarsest level, one call for every iteration) and the
    Python-driven reference (dense LAPACK Cholesky) are the same preconditioned CG: the same iteration
    count and the same solution to round-off in the preconditioner (which CG stopped at 1e-11 of |b| may
    amplify): 1e-10 of its largest value, measured 2e-15 with one sweep, 2e-13 with two.

    The count may differ by one where the last residual lands within round-off of the threshold: LAPACK's
    kernels depend on the CPU (OpenBLAS picks them at run time), and on an AVX-512 EPYC the 40x17 system
    with two sweeps stops at 19 iterations with the reference, at 20 fused (1e-12: 22 both, solutions
    equal to 9e-16). At 1e-12, off that edge here, every case takes the same count both ways."""
    g = Grid.for_tank(cells, TANK.length_m, TANK.width_m, TANK.height_m)
    rho = _layered_rho(g)
    b = np.random.default_rng(2).standard_normal(g.shape)
    b -= b.mean()
    for rtol in (1e-11, 1e-12):
        out = []
        for fused in (False, True):
            x = np.zeros(g.shape)
            its = MultigridPCG(g.shape, g.spacing, sweeps=sweeps, fused=fused, rtol=rtol).solve(rho, b, x)
            out.append((its, x - x.mean()))
        assert abs(out[0][0] - out[1][0]) <= (1 if rtol == 1e-11 else 0), rtol
        assert np.abs(out[0][1] - out[1][1]).max() < 1e-10 * np.abs(out[0][1]).max()


def test_fused_solver_is_bit_identical_run_to_run():
    g = Grid.for_tank((40, 17), TANK.length_m, TANK.width_m, TANK.height_m)
    rho = _layered_rho(g)
    b = np.random.default_rng(3).standard_normal(g.shape)
    b -= b.mean()
    x0 = np.random.default_rng(4).standard_normal(g.shape)
    xs = []
    for _ in range(2):
        x = x0.copy()
        MultigridPCG(g.shape, g.spacing).solve(rho, b, x)
        xs.append(x)
    assert np.array_equal(xs[0], xs[1])


def test_coarsest_band_cholesky_solves_the_pinned_coarse_system():
    """The fused coarsest-level solve (band Cholesky, half-bandwidth ny nz) against numpy's dense solve of
    the same pinned matrix: 1e-12 relative (the matrix's condition number ~1e3 after coarsening)."""
    from tanksim_vof import mgkernels as K
    g = Grid.for_tank((16, 8, 12), TANK.length_m, TANK.width_m, TANK.height_m)
    mg = MultigridPCG(g.shape, g.spacing)
    mg.solve(_layered_rho(g), np.zeros(g.shape), np.zeros(g.shape))  # sets the coefficients (b = 0: no iteration)
    A = mg._coarse_matrix()
    A[0, 0] += np.abs(np.diag(A)).max()
    K.factor_coarse(mg._shp, mg._of, *mg._T, mg._pins, mg._empty, mg._lb)
    rhs = np.random.default_rng(5).standard_normal(mg._coarse_n)
    x = np.zeros_like(rhs)
    K.band_solve(mg._lb, rhs, x)
    y = np.linalg.solve(A, rhs)
    assert np.abs(x - y).max() < 1e-12 * np.abs(y).max()


def test_compartments_are_separate_null_spaces():
    """Cut cells with a bulkhead at mid-length (two compartments, solid cells outside the circle): the
    multigrid solution equals the sparse LU's up to one constant per compartment (removed: each
    compartment's open-cell mean) to 1e-8 of its largest value, as the uncut case; solid cells stay 0."""
    from tanksim.tank import CircularShape, Compartment
    from tanksim.tank.sections import CircularSection
    tank = CircularShape(CircularSection(2.0), 6.0, (Compartment(-3.0, 0.0), Compartment(0.0, 3.0)))
    bk = VofBackend(tank, LIQUID_PRESETS["water"], 0.5, grid="16x8x8")
    bk.initialize(accel(0.0))
    g, geo, proj = bk.grid, bk.geo, bk.proj
    label = np.where(geo.theta > 0.0, np.broadcast_to(geo.compartment[:, None, None], g.shape), -1)
    assert label.max() == 1 and (label < 0).any()
    b = np.random.default_rng(6).standard_normal(g.shape)
    b[label < 0] = 0.0
    for c in (0, 1):
        b[label == c] -= b[label == c].mean()
    x = np.zeros(g.shape)
    its = proj.mg.solve(bk.rho, b, x)
    y = spla.splu(proj._matrix(bk.rho).tocsc()).solve(b.ravel() / np.prod(g.spacing)).reshape(g.shape)
    for c in (0, 1):
        x[label == c] -= x[label == c].mean()
        y[label == c] -= y[label == c].mean()
    assert its < 60
    assert np.all(x[label < 0] == 0.0)
    assert np.abs(x - y).max() < 1e-8 * np.abs(y).max()
