"""The 3-D multigrid solve on threads (tanksim_vof.mgplanes): Gauss-Seidel in the documented block order,
a symmetric V-cycle, plane-ordered sums, the same solution as the lexicographic solve to its tolerance,
and results that do not depend on the thread count."""

import math

import numba
import numpy as np
import pytest

from tanksim_vof import mgkernels as K
from tanksim_vof import mgplanes as P
from tanksim_vof.multigrid import MultigridPCG
from vof_case import random_coefficients

EPS = 2.3e-16   # a little above the unit round-off 2^-53 = 1.1e-16 times 2 (one product, one sum per term)


def _block_order(nx, ny, nz):
    """The documented forward order: planes [0, m - 1), then [m, nx), then m - 1 (m the even number nearest
    nx / 2), each plane in ascending (j, k)."""
    m = 2 * round(nx / 4 + 1e-9)   # nx / 4 = k + 1/2 rounds up
    assert m % 2 == 0 and abs(m - nx / 2) <= 1
    planes = list(range(0, m - 1)) + list(range(m, nx)) + [m - 1]
    return [(i, j, k) for i in planes for j in range(ny) for k in range(nz)]


def _gauss_seidel(tx, ty, tz, dinv, b, x, order):
    """Gauss-Seidel updates of x in the given cell order (the definition, cell by cell)."""
    nx, ny, nz = x.shape
    for i, j, k in order:
        s = b[i, j, k]
        if i > 0:
            s += tx[i, j, k] * x[i - 1, j, k]
        if i < nx - 1:
            s += tx[i + 1, j, k] * x[i + 1, j, k]
        if j > 0:
            s += ty[i, j, k] * x[i, j - 1, k]
        if j < ny - 1:
            s += ty[i, j + 1, k] * x[i, j + 1, k]
        if k > 0:
            s += tz[i, j, k] * x[i, j, k - 1]
        if k < nz - 1:
            s += tz[i, j, k + 1] * x[i, j, k + 1]
        x[i, j, k] = s * dinv[i, j, k]


@pytest.mark.parametrize("shape", [(8, 4, 6), (10, 5, 6), (7, 4, 5), (6, 3, 4), (5, 3, 4), (4, 3, 4)])
def test_block_sweeps_are_gauss_seidel_in_the_documented_order(shape):
    """Forward from zero with the restricted residual, and backward from any x in the reverse order."""
    rng, tx, ty, tz, dinv = random_coefficients(shape, 1)
    b = rng.standard_normal(shape)
    nx, ny, nz = shape
    order = _block_order(*shape)
    ref = np.zeros(shape)
    _gauss_seidel(tx, ty, tz, dinv, b, ref, order)
    x = np.full(shape, np.nan)   # the sweep from zero must not read a cell before it is written
    r = tuple(2 if (n % 2 == 0 and n >= 4) else 1 for n in shape)
    rc = np.full(tuple(n // q for n, q in zip(shape, r)), np.nan)
    P.block_zero_restrict(tx, ty, tz, dinv, b, x, *r, rc)
    # the same updates; the sums of a cell's terms in another order: round-off of a few terms of size ~|x|
    assert np.abs(x - ref).max() <= 1e-13 * np.abs(ref).max()
    Ax = np.zeros(shape)
    K.operator_fast(tx, ty, tz, ref, Ax)
    res = b - Ax
    rc_ref = res.reshape(rc.shape[0], r[0], rc.shape[1], r[1], rc.shape[2], r[2]).sum(axis=(1, 3, 5))
    assert np.abs(rc - rc_ref).max() <= 1e-12 * np.abs(b).max()
    assert np.abs(rc_ref).max() > 1e-3 * np.abs(b).max()   # a real residual, not zero
    # backward: from a random start, the reverse order
    start = rng.standard_normal(shape)
    ref, x = start.copy(), start.copy()
    _gauss_seidel(tx, ty, tz, dinv, b, ref, order[::-1])
    P.block_backward(tx, ty, tz, dinv, b, x, np.zeros((2, nz)))
    assert np.abs(x - ref).max() <= 1e-13 * np.abs(ref).max()


def _layered(shape):
    rho = np.full(shape, 1.2)
    rho[..., : shape[2] // 2] = 998.0
    rho[: shape[0] // 3, :, shape[2] // 2] = 998.0   # a step in the surface
    b = np.random.default_rng(3).standard_normal(shape)
    return rho, b - b.mean()


def _solver(shape, h, nblock=None):
    mg = MultigridPCG(shape, h)
    if nblock is not None:   # small test grids: blocks on more levels than BLOCK_MIN_CELLS gives
        mg._nblock = nblock
    return mg


def _vcycle(mg, r):
    z = np.zeros_like(r)
    P.vcycle_blocks(mg._shp, mg._rat, mg._of, mg._oc, *mg._T, mg._DINV, mg._B, mg._X, mg._lb, mg.omega, mg._tmp,
                    mg._tmp2, r.copy(), z, mg._nblock)
    return z


def test_block_vcycle_is_a_symmetric_preconditioner():
    """a . M^{-1} c = c . M^{-1} a (CG needs a symmetric M): holds to round-off when the backward sweep is
    the forward's exact reverse (measured 9e-18 of |a| |M^{-1} c|); another backward order (the blocks
    before the separator) leaves 2.4e-4."""
    shape, h = (16, 8, 12), (0.25, 0.25, 0.15)
    rho, b = _layered(shape)
    mg = _solver(shape, h, nblock=2)
    mg.solve(rho, b, np.zeros(shape))   # sets up the coefficients and the coarsest factor
    rng = np.random.default_rng(4)
    a, c = rng.standard_normal(shape), rng.standard_normal(shape)
    ma, mc = _vcycle(mg, a), _vcycle(mg, c)
    scale = np.linalg.norm(a) * np.linalg.norm(mc)
    assert abs(np.vdot(a, mc) - np.vdot(c, ma)) <= 1e-12 * scale
    assert np.vdot(a, ma) > 0.0


def test_plane_sums_are_in_the_documented_order():
    """Each reduction: per x-plane in ascending (j, k), the plane sums added in ascending i."""
    rng, tx, ty, tz, dinv = random_coefficients((7, 5, 9), 2)
    x = rng.standard_normal((7, 5, 9))
    ref, out, psum = np.zeros(x.shape), np.zeros(x.shape), np.zeros(7)

    def ordered(terms):   # terms (nx, ny, nz)
        total = 0.0
        for i in range(terms.shape[0]):
            acc = 0.0
            for t in terms[i].ravel():
                acc += float(t)
            total += acc
        return total

    K.operator_fast(tx, ty, tz, x, ref)
    xax = P.operator_dot_planes(tx, ty, tz, x, out, psum)
    assert np.array_equal(out, ref)
    assert xax == ordered(x * ref)
    assert abs(xax - math.fsum((x * ref).ravel())) <= x.size * EPS * np.abs(x * ref).sum()
    y = rng.standard_normal(x.shape)
    assert P.dot_planes(x, y, psum) == ordered(x * y)
    d, q = rng.standard_normal(x.shape), rng.standard_normal(x.shape)
    xs, rs = x.copy(), y.copy()
    rr = P.cg_update_planes(xs, rs, d, q, 0.3, psum)
    assert np.array_equal(xs, x + 0.3 * d) and np.array_equal(rs, y - 0.3 * q)
    assert rr == ordered(rs * rs)


def test_3d_solve_uses_blocks_and_agrees_with_the_lexicographic_solve():
    assert not MultigridPCG((16, 1, 12), (0.25, 2.0, 0.15)).blocks   # 2-D: the lexicographic solve
    shape, h = (16, 8, 12), (0.25, 0.25, 0.15)
    rho, b = _layered(shape)
    mg = _solver(shape, h, nblock=2)
    assert mg.blocks
    x = np.zeros(shape)
    mg.solve(rho, b, x)
    it_blocks = mg.iterations
    ref = MultigridPCG(shape, h)
    ref.blocks = False
    y = np.zeros(shape)
    ref.solve(rho, b, y)
    # both stop at 1e-9 of |b|, which bounds their difference at ~1e-9 relative for this well-conditioned
    # preconditioned system (measured: 1.2e-11; 17 iterations each)
    assert np.abs((x - x.mean()) - (y - y.mean())).max() < 1e-9 * np.abs(y - y.mean()).max()
    assert abs(it_blocks - ref.iterations) <= 2


@pytest.mark.skipif(numba.config.NUMBA_NUM_THREADS < 2, reason="numba has one thread here (NUMBA_NUM_THREADS)")
def test_3d_solve_and_run_bit_identical_on_one_and_two_threads_and_repeated():
    from tanksim.fluid.contract import LIQUID_PRESETS, TankMotion
    from tanksim_vof import VofBackend
    from vof_case import TANK

    shape, h = (16, 8, 12), (0.25, 0.25, 0.15)
    rho, b = _layered(shape)
    before = numba.get_num_threads()
    solutions, runs = [], []
    try:
        for n in (1, 2, 2):
            numba.set_num_threads(n)
            mg = _solver(shape, h, nblock=2)
            x = np.zeros(shape)
            mg.solve(rho, b, x)
            solutions.append(x)
            vb = VofBackend(TANK, LIQUID_PRESETS["water"], 0.5, grid="16x8x12")
            vb.initialize(TankMotion.at_rest())
            vb.proj.mg._nblock = 2   # both levels above the coarsest in blocks (a small grid)
            loads = [vb.advance(TankMotion(time_s=0.01 * (i + 1), acceleration_mps2=[-4.0, 1.5, 0.0],
                                           angular_velocity_radps=[0.0, 0.02, 0.05]), 0.01) for i in range(10)]
            runs.append((np.array([np.concatenate((ld.force_N, ld.moment_Nm)) for ld in loads]),
                         [a.copy() for a in (vb.f, vb.u, vb.v, vb.w, vb.proj.p)]))
    finally:
        numba.set_num_threads(before)
    for x in solutions[1:]:
        assert np.array_equal(x, solutions[0])
    for loads, fields in runs[1:]:
        assert np.array_equal(loads, runs[0][0])
        for a, ref in zip(fields, runs[0][1]):
            assert np.array_equal(a, ref)
