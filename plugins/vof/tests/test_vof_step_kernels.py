"""The fused step kernels (tanksim_vof.step_kernels) and their threaded copies (tanksim_vof.threads) equal
the reference kernels bit for bit, and a run repeats.

The fused kernels promise the reference kernels' arithmetic in the same order, so on random fields
(random velocities, fractions, densities, viscosities and a rotating, accelerating frame, so that
every term is non-zero) the results must be *equal*, not merely close; the threaded copies compute
every cell and face as the serial kernels do, on 1 thread or 2 alike. Two runs of the backend from the
same start give identical loads and fields (no fastmath, no uninitialised buffers, no order that
depends on the threads).
"""

from types import SimpleNamespace

import numpy as np
import pytest

from tanksim.fluid.contract import LIQUID_PRESETS, TankMotion
from tanksim_vof import VofBackend
from tanksim_vof.advection import VofAdvection
from tanksim_vof.merging import kernel_args as merging_kernel_args
from tanksim_vof.momentum import (face_momentum, face_momentum_cut, face_velocity_cut, predict_component,
                                  transport_sweep)
from tanksim_vof import step_kernels, threads
from tanksim_vof.step_kernels import scan_fields
from vof_case import TANK

# the serial kernels, and the threaded copies on numba's default thread count and on one thread
KERNELS = {"serial": (step_kernels, None), "threads": (threads, None), "threads-1": (threads, 1)}


@pytest.fixture(params=sorted(KERNELS))
def kernels(request):
    """The kernel module to test (advect_transport, predict_all), with numba's thread count set for it."""
    import numba
    module, n = KERNELS[request.param]
    before = numba.get_num_threads()
    numba.set_num_threads(n or before)
    yield module
    numba.set_num_threads(before)

SHAPES = {"xz": ((12, 1, 9), 1), "yz": ((1, 10, 7), 0), "3d": ((6, 5, 7), -1)}


def _fields(shape, seed):
    rng = np.random.default_rng(seed)
    nx, ny, nz = shape
    u = rng.normal(size=(nx + 1, ny, nz))
    v = rng.normal(size=(nx, ny + 1, nz))
    w = rng.normal(size=(nx, ny, nz + 1))
    f = rng.uniform(size=shape)
    rho = 1.2 + 998.0 * f
    mu = 1.8e-5 + 1e-3 * rng.uniform(size=shape)
    return rng, u, v, w, f, rho, mu


@pytest.mark.parametrize("plane", sorted(SHAPES))
@pytest.mark.parametrize("advect", [False, True])
def test_predict_all_equals_predict_component(plane, advect, kernels):
    shape, flat = SHAPES[plane]
    rng, u, v, w, f, rho, mu = _fields(shape, 1)
    h = np.array([0.3, 0.2, 0.15])
    ext = h * np.array(shape)
    sgn = np.array([1.0 if a == flat else -1.0 for a in range(3)])
    G = rng.normal(size=3)
    al = rng.normal(size=3)
    om = rng.normal(size=3)
    dt = 0.01
    comps = [a for a in range(3) if a != flat]
    start = [rng.normal(size=q.shape) for q in (u, v, w)]   # the transported velocity (advect False)
    ref = [s.copy() for s in start]
    for a in comps:
        base = ref[a] if not advect else (u, v, w)[a]
        predict_component(a, u, v, w, ref[a], rho, mu, h, ext, sgn, G, al, om, dt, base, advect)
    new = [s.copy() for s in start]
    kernels.predict_all(u, v, w, *new, rho, mu, h, ext, sgn, G, al, om, dt, 0 in comps, 1 in comps, advect)
    for a in comps:
        assert np.array_equal(new[a], ref[a]), f"component {a}: max diff {np.abs(new[a] - ref[a]).max():.3e}"


@pytest.mark.parametrize("plane", sorted(SHAPES))
@pytest.mark.parametrize("cut", [False, True])
def test_advect_transport_equals_the_per_sweep_loop(plane, cut, kernels):
    """One call of advect_transport = the per-sweep Python loop of VofAdvection.sweeps + transport_sweep
    (+ face_velocity_cut on cut cells), on random fields with an interface."""
    shape, flat = SHAPES[plane]
    rng, u, v, w, f, rho, mu = _fields(shape, 2)
    f = np.clip(rng.uniform(-0.5, 1.5, size=shape), 0.0, 1.0)   # empty, full and interface cells
    vel = (u, v, w)
    for a in range(3):
        vel[a][...] = 0.4 * vel[a]                                # |u| dt / h <= 0.5 below
        idx = [slice(None)] * 3
        for end in (0, -1):
            idx[a] = end
            vel[a][tuple(idx)] = 0.0                             # closed walls
    h = np.array([0.3, 0.2, 0.15])
    dt = 0.1 * h.min()
    comps = [a for a in range(3) if a != flat]
    rl, ra = 998.2, 1.2
    theta = rng.uniform(0.2, 1.0, size=shape) if cut else np.ones(shape)
    aps = tuple(rng.uniform(0.0, 1.0, size=q.shape) * (q != 0.0) for q in vel) if cut else None
    ref_f = f.copy()
    adv = VofAdvection(shape, 2 if flat >= 0 else 3, None)
    if cut:
        adv.geometry = SimpleNamespace(apertures=aps, theta=theta)
    ref_m = [np.zeros_like(q) for q in vel]
    ref_q = [q.copy() for q in vel]
    ref_b = [np.zeros_like(q) for q in vel]
    for a in comps:
        (face_momentum_cut(a, vel[a], ref_f, theta, rl, ra, ref_m[a]) if cut
         else face_momentum(a, vel[a], ref_f, rl, ra, ref_m[a]))
    for d, cour, flux in adv.sweeps(ref_f, u, v, w, dt, h):
        c_t = cour * aps[d] if cut else cour
        for a in comps:
            transport_sweep(a, d, ref_m[a], ref_q[a], vel[a], ref_f, adv.cc, c_t, flux, rl, ra, h[d] / dt, ref_b[a])
            if cut:
                face_velocity_cut(a, ref_m[a], ref_q[a], ref_f, theta, rl, ra)
    new_f = f.copy()
    new_m = [np.full_like(q, 7.0) for q in vel]   # garbage: the fused kernel must overwrite what it uses
    new_q = [np.zeros_like(q) for q in vel]
    new_b = [np.zeros_like(q) for q in vel]
    work = VofAdvection(shape, 2 if flat >= 0 else 3, None)
    none = np.zeros((1, 1, 1))
    cut_args = (theta,) + (aps + tuple(np.zeros_like(q) for q in vel) if cut else (none,) * 6)
    solve = np.array([a in comps for a in range(3)])
    kernels.advect_transport(new_f, u, v, w, *new_q, *new_m, *new_b, work.cc, work.m, work.alpha, *work.cour,
                             *work.flux, h, dt, rl, ra, 0, solve, solve, cut, *cut_args, *merging_kernel_args(None),
                             np.zeros(3))
    assert np.array_equal(new_f, ref_f)
    assert not np.array_equal(new_f, f)
    for a in comps:
        assert np.array_equal(new_m[a], ref_m[a])
        assert np.array_equal(new_q[a], ref_q[a])
        assert np.array_equal(new_b[a], ref_b[a])


def test_scan_fields_finds_what_numpy_finds():
    rng, u, v, w, f, rho, mu = _fields((5, 1, 4), 3)
    p = rng.normal(size=f.shape)
    theta = rng.uniform(size=f.shape)
    bad, fmin, fmax, vol = scan_fields(p, u, v, w, f, theta, False)
    assert (bad, fmin, fmax) == (0, f.min(), f.max())
    assert vol == pytest.approx(f.sum(), rel=1e-14)    # a serial sum of 20 numbers in [0, 1]: a few ulp
    assert scan_fields(p, u, v, w, f, theta, True)[3] == pytest.approx(np.vdot(f, theta), rel=1e-14)
    for i, a in enumerate((p, u, v, w, f)):
        keep = a.flat[3]
        a.flat[3] = np.nan
        assert scan_fields(p, u, v, w, f, theta, False)[0] == i + 1
        a.flat[3] = keep


@pytest.mark.parametrize("shape", [(5, 1, 4), (3, 1, 7), (2, 3, 5), (1, 1, 3)])
def test_abs_maxima_are_numpys_maxima(shape):
    """The step size's Courant speeds, max |q| times its factor, equal numpy's max(q.max(), -q.min())
    exactly (a maximum has no rounding) whatever the length's remainder by the kernel's four lanes;
    the largest |q| placed last, negative, and alone in an all-negative array."""
    rng = np.random.default_rng(sum(shape))
    factors = np.array([1.0, 0.75, 2.5])
    arrays = [rng.normal(size=shape) for _ in range(3)]
    arrays[1].flat[-1] = -10.0                  # the largest magnitude in the remainder, negative
    arrays[2] = -np.abs(arrays[2]) - 0.1        # no positive value at all
    expected = tuple(max(float(q.max()), -float(q.min())) * k for q, k in zip(arrays, factors))
    assert step_kernels.abs_maxima(*arrays, factors) == expected
    zeros = [np.zeros(shape)] * 3
    assert step_kernels.abs_maxima(*zeros, factors) == (0.0, 0.0, 0.0)


def _run(grid, **opts):
    b = VofBackend(TANK, LIQUID_PRESETS["water"], 0.5, grid=grid, **opts)
    b.initialize(TankMotion.at_rest())
    out = []
    for i in range(15):
        t = 0.01 * (i + 1)
        m = TankMotion(time_s=t, acceleration_mps2=[-4.0, 1.0, 0.0], angular_velocity_radps=[0.0, 0.05, 0.1])
        ld = b.advance(m, 0.01)
        out.append(np.concatenate((ld.force_N, ld.moment_Nm)))
    return np.array(out), [a.copy() for a in (b.f, b.u, b.v, b.w, b.proj.p)]


@pytest.mark.parametrize("grid, opts", [("24x10", {}), ("16x12", {"plane": "yz"}), ("8x6x6", {}),
                                        ("24x10", {"momentum_advection": "upwind"})])
def test_repeated_runs_are_bit_identical(grid, opts):
    l1, f1 = _run(grid, **opts)
    l2, f2 = _run(grid, **opts)
    assert np.array_equal(l1, l2)
    for a, b in zip(f1, f2):
        assert np.array_equal(a, b)


# time-mean loads [F (N), M (N m)] of _run's cases computed by the per-component kernels these replaced
# (f6a6d8a), to the 11 digits printed (5e-11 relative); the tolerance 1e-9 of the largest component
# admits round-off of a changed pressure solver (its relative residual is 1e-11), not a changed term:
# dropping the Coriolis term moves the loads by 0.8e-3 (3-D) to 2e-3 (x-z) of the largest
REFERENCE_MEAN_LOADS = {
    ("24x10", ()): [1.2706819310e+04, 6.0419291891e-01, -7.2051433819e+04, -1.0887165615e-01, 1.0191682576e+04,
                    -1.8231061814e-03],
    ("16x12", (("plane", "yz"),)): [0.0, -1.5912190622e+04, -7.0828102415e+04, -9.5869432771e+02, 0.0, 0.0],
    ("24x10", (("momentum_advection", "upwind"),)): [9.1281649620e+03, 6.1472356314e-01, -7.0176006429e+04,
                                                      -1.0928279032e-01, 7.0133123393e+03, -1.2307096064e-04],
    ("8x6x6", ()): [9.0403906550e+03, -1.2723647958e+01, -6.9585326328e+04, 4.2664923227e-01, 5.4081112263e+03,
                    -6.4456468434e-01],
}
REFERENCE_SPAN_S = {"24x10": 0.5, "16x12": 0.5, "8x6x6": 0.2}


@pytest.mark.parametrize("grid, opts", sorted(REFERENCE_MEAN_LOADS))
def test_mean_loads_equal_the_reference_kernels(grid, opts):
    opts = dict(opts)
    b = VofBackend(TANK, LIQUID_PRESETS["water"], 0.5, grid=grid, **opts)
    b.initialize(TankMotion.at_rest())
    lateral = opts.get("plane") == "yz"
    span = 0.3 if "momentum_advection" in opts else REFERENCE_SPAN_S[grid]
    acc = [0.0, 3.0, 0.0] if lateral else [-4.0, 0.0, 0.0]
    loads = []
    for i in range(int(round(span / 0.01))):
        m = TankMotion(time_s=0.01 * (i + 1), acceleration_mps2=acc, angular_velocity_radps=[0.0, 0.02, 0.01])
        ld = b.advance(m, 0.01)
        loads.append(np.concatenate((ld.force_N, ld.moment_Nm)))
    mean = np.mean(loads, axis=0)
    ref = np.array(REFERENCE_MEAN_LOADS[(grid, tuple(sorted(opts.items())))])
    scale = np.abs(ref[:3]).max(), np.abs(ref[3:]).max()   # per-component round-off against the largest
    assert np.abs(mean[:3] - ref[:3]).max() <= 1e-9 * scale[0]
    assert np.abs(mean[3:] - ref[3:]).max() <= 1e-9 * scale[1]
