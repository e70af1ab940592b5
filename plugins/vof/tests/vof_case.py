"""Shared helpers of the vof backend tests: tank, motions, theory (imported by the test modules)."""

import numpy as np

from tanksim.fluid.contract import TankGeometry, TankMotion

G = 9.81
TANK = TankGeometry(4.0, 2.0, 1.76)
FILL = 0.5


def slosh_omega(length_m=TANK.length_m, depth_m=FILL * TANK.height_m, g=G):
    """First-mode linear sloshing frequency of a rectangular tank [rad/s]: w^2 = g k tanh(k h), k = pi/a."""
    k = np.pi / length_m
    return float(np.sqrt(g * k * np.tanh(k * depth_m)))


def accel(ax, t=0.0):
    return TankMotion(time_s=t, acceleration_mps2=[ax, 0.0, 0.0])



def random_coefficients(shape, seed):
    """(rng, tx, ty, tz, dinv) of a random pressure system on ``shape``: face coefficients in [0.1, 2]
    with closed walls (0) and their inverse diagonal (the multigrid kernels' tests)."""
    from tanksim_vof import mgkernels
    rng = np.random.default_rng(seed)
    nx, ny, nz = shape
    tx, ty, tz = (rng.uniform(0.1, 2.0, size=s) for s in ((nx + 1, ny, nz), (nx, ny + 1, nz), (nx, ny, nz + 1)))
    tx[0], tx[-1], ty[:, 0], ty[:, -1], tz[..., 0], tz[..., -1] = 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    dinv = np.zeros(shape)
    mgkernels.inverse_diagonal(tx, ty, tz, dinv)
    return rng, tx, ty, tz, dinv
