"""The 2-D grids' sweeps and operator (tanksim_vof.mgflat) equal the general kernels bit for bit: a 2-D
grid's solve gives the numbers it gave before they were written."""

import numpy as np
import pytest

from tanksim_vof import mgflat as F
from tanksim_vof import mgkernels as K
from vof_case import random_coefficients


@pytest.mark.parametrize("shape", [(12, 1, 9), (16, 1, 8), (1, 10, 7), (1, 8, 12)])
def test_flat_kernels_equal_the_general_kernels(shape):
    rng, tx, ty, tz, dinv = random_coefficients(shape, sum(shape))
    b = rng.standard_normal(shape)
    xz = shape[1] == 1
    ratio = tuple(2 if (n % 2 == 0 and n >= 4) else 1 for n in shape)
    coarse = tuple(n // r for n, r in zip(shape, ratio))
    x_ref, x = np.zeros(shape), np.full(shape, np.nan)   # from zero: nothing read before it is written
    rc_ref, rc = np.zeros(coarse), np.full(coarse, np.nan)
    K.gs_zero_restrict(tx, ty, tz, dinv, b, x_ref, *ratio, rc_ref)
    if xz:
        F.gs_zero_restrict_xz(tx, tz, dinv, b, x, ratio[0], ratio[2], rc)
    else:
        F.gs_zero_restrict_yz(ty, tz, dinv, b, x, ratio[1], ratio[2], rc)
    assert np.array_equal(x, x_ref) and np.array_equal(rc, rc_ref)
    start = rng.standard_normal(shape)
    x_ref, x = start.copy(), start.copy()
    K.gs_backward(tx, ty, tz, dinv, b, x_ref, np.zeros(shape[2]))
    (F.gs_backward_xz(tx, tz, dinv, b, x, np.zeros(shape[2])) if xz
     else F.gs_backward_yz(ty, tz, dinv, b, x, np.zeros(shape[2])))
    assert np.array_equal(x, x_ref)
    assert not np.array_equal(x, start)
    # the operator, with the dot of its input and output in the same pass: the same A x, and the dot's
    # sum in index order (mgkernels.dot), to the last bit
    out_ref, out = np.zeros(shape), np.full(shape, np.nan)
    K.operator_fast(tx, ty, tz, start, out_ref)
    got = F.operator_dot_xz(tx, tz, start, out) if xz else F.operator_dot_yz(ty, tz, start, out)
    assert np.array_equal(out, out_ref)
    assert got == K.dot(start, out_ref)
