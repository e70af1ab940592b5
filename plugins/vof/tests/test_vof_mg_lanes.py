"""The 3-D multigrid solve's reductions (``lanes``, tanksim_vof.mgkernels.dot8 and kin): a documented fixed
order, the value of the sum, bit-identical repeats; 2-D grids keep the index-order reductions."""

import math

import numpy as np
import pytest

from tanksim_vof import mgkernels as K
from tanksim_vof.multigrid import MultigridPCG

EPS = 2.3e-16   # a little above the unit round-off 2^-53 = 1.1e-16 times 2 (one product, one sum per term)


def _eight_lanes(terms):
    """The documented order: term n of the first len - len % 8 into sum n % 8, the sums combined
    ((0 + 1) + (2 + 3)) + ((4 + 5) + (6 + 7)), then the rest in index order."""
    top = len(terms) - len(terms) % 8
    acc = [0.0] * 8
    for n in range(top):
        acc[n % 8] += float(terms[n])
    s = ((acc[0] + acc[1]) + (acc[2] + acc[3])) + ((acc[4] + acc[5]) + (acc[6] + acc[7]))
    for t in terms[top:]:
        s += float(t)
    return s


@pytest.mark.parametrize("n", [1, 7, 8, 61, 1003])
def test_reductions_sum_in_the_documented_order(n):
    rng = np.random.default_rng(n)
    a, b = rng.standard_normal(n), rng.standard_normal(n)
    assert K.dot8(a, b) == _eight_lanes(a * b)
    assert K.sum8(a) == _eight_lanes(a)
    # the value is the sum: within n eps of sum |a b| (the bound of any summation order)
    assert abs(K.dot8(a, b) - math.fsum(a * b)) <= n * EPS * np.abs(a * b).sum()
    x, r, d, q = (rng.standard_normal(n) for _ in range(4))
    x_ref, r_ref = x + 0.3 * d, r - 0.3 * q
    assert K.cg_update8(x, r, d, q, 0.3) == _eight_lanes(r_ref * r_ref)
    assert np.array_equal(x, x_ref) and np.array_equal(r, r_ref)
    z = rng.standard_normal(n)
    z_ref = z - _eight_lanes(z) / n
    assert K.deflate_dot8(z, r, np.zeros(0, dtype=np.int64), np.ones(1), np.zeros(1)) == _eight_lanes(r * z_ref)
    assert np.array_equal(z, z_ref)


def test_operator_with_its_dot_equals_the_operator_and_the_sum():
    rng = np.random.default_rng(2)
    shape = (7, 5, 9)
    nx, ny, nz = shape
    tx, ty, tz = (rng.uniform(0.1, 2.0, size=s) for s in ((nx + 1, ny, nz), (nx, ny + 1, nz), (nx, ny, nz + 1)))
    tx[0], tx[-1], ty[:, 0], ty[:, -1], tz[..., 0], tz[..., -1] = 0.0, 0.0, 0.0, 0.0, 0.0, 0.0   # walls
    x = rng.standard_normal(shape)
    ref, out = np.zeros(shape), np.zeros(shape)
    K.operator_fast(tx, ty, tz, x, ref)
    xax = K.operator_dot(tx, ty, tz, x, out)
    assert np.array_equal(out, ref)
    assert abs(xax - math.fsum((x * ref).ravel())) <= x.size * EPS * np.abs(x * ref).sum()


def _layered(shape):
    rho = np.full(shape, 1.2)
    rho[..., : shape[2] // 2] = 998.0
    rho[: shape[0] // 3, :, shape[2] // 2] = 998.0   # a step in the surface
    b = np.random.default_rng(3).standard_normal(shape)
    return rho, b - b.mean()


def test_lanes_on_3d_only_and_a_3d_solve_repeats_bit_for_bit():
    assert not MultigridPCG((16, 1, 12), (0.25, 2.0, 0.15)).lanes
    shape, h = (16, 8, 12), (0.25, 0.25, 0.15)
    rho, b = _layered(shape)
    xs = []
    for _ in range(2):
        mg = MultigridPCG(shape, h)
        assert mg.lanes
        x = np.zeros(shape)
        mg.solve(rho, b, x)
        xs.append(x)
    assert np.array_equal(xs[0], xs[1])
    # and it solves the same system as the index-order reductions: both stop at 1e-9 of |b|, which bounds
    # their difference at ~1e-9 relative for this well-conditioned preconditioned system (measured 2e-16:
    # the same 17 iterations, the CG scalars apart by round-off)
    mg = MultigridPCG(shape, h)
    mg.lanes = False
    y = np.zeros(shape)
    mg.solve(rho, b, y)
    assert np.abs((xs[0] - xs[0].mean()) - (y - y.mean())).max() < 1e-9 * np.abs(y - y.mean()).max()
