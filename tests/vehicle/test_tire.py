"""Tests of the Magic Formula tire (tanksim.vehicle.tires.pac2002) against independent calculations.

The reference below evaluates PAC2002 (Pacejka 2006, sec. 4.3.2, zero camber)
straight from the formulas with the math module and the TOML read by tomllib,
sharing no code with the numba kernel. Agreement is asked to 1e-10 relative:
both evaluate the same closed-form expression in float64, so only rounding
(~1e-15 per operation, amplified by at most ~1e3 through Bx ~ 20 and the
nested atan) separates them.
"""

from __future__ import annotations

import dataclasses
import math
import tomllib

import numpy as np
import pytest
try:  # property-based variant of the ellipse test; the grid variant always runs
    from hypothesis import given, settings
    from hypothesis import strategies as st
except ImportError:  # pragma: no cover - hypothesis is in the [test] extra; without it the test fails
    given = None

from tanksim.vehicle.tires import (
    DEFAULT_TIRE_FILE,
    MagicFormulaCoefficients,
    MagicFormulaTire,
    slip_quantities,
)

REL = 1e-10

with open(DEFAULT_TIRE_FILE, "rb") as _fh:
    _TOML = tomllib.load(_fh)
RAW = {k: v for table in _TOML.values() for k, v in table.items()}

SHIFTS = ("PHX1", "PHX2", "PVX1", "PVX2", "RHX1", "PHY1", "PHY2", "PVY1", "PVY2",
          "RBY3", "RHY1", "RHY2", "RVY1", "RVY2")


def ref_coeffs(symmetric=True, mu_scale=1.0, **override):
    c = dict(RAW)
    c.update(override)
    if symmetric:
        for k in SHIFTS:
            c[k] = 0.0
    c["LMUX"] *= mu_scale
    c["LMUY"] *= mu_scale
    return c


def _sgn(x):
    return (x > 0) - (x < 0)


def _magic(B, C, D, E, x):
    return D * math.sin(C * math.atan(B * x - E * (B * x - math.atan(B * x))))


def _weight(B, C, E, x):
    return math.cos(C * math.atan(B * x - E * (B * x - math.atan(B * x))))


def ref_forces(c, Fz, kappa, alpha):
    """(Fx, Fy) [N] by PAC2002, tanksim alpha = -alpha_ISO, Fz within the fitted range."""
    fz0 = c["FNOMIN"] * c["LFZO"]
    dfz = (Fz - fz0) / fz0
    # pure longitudinal
    shx = (c["PHX1"] + c["PHX2"] * dfz) * c["LHX"]
    kx = kappa + shx
    Cx = c["PCX1"] * c["LCX"]
    Dx = (c["PDX1"] + c["PDX2"] * dfz) * c["LMUX"] * Fz
    Ex = min(1.0, (c["PEX1"] + c["PEX2"] * dfz + c["PEX3"] * dfz ** 2) * (1 - c["PEX4"] * _sgn(kx)) * c["LEX"])
    Kx = Fz * (c["PKX1"] + c["PKX2"] * dfz) * math.exp(c["PKX3"] * dfz) * c["LKX"]
    svx = Fz * (c["PVX1"] + c["PVX2"] * dfz) * c["LVX"] * c["LMUX"]
    Fx0 = _magic(Kx / (Cx * Dx), Cx, Dx, Ex, kx) + svx
    # pure lateral, in the ISO slip angle of the data
    a = -alpha
    shy = (c["PHY1"] + c["PHY2"] * dfz) * c["LHY"]
    ay = a + shy
    Cy = c["PCY1"] * c["LCY"]
    muy = (c["PDY1"] + c["PDY2"] * dfz) * c["LMUY"]
    Dy = muy * Fz
    Ey = min(1.0, (c["PEY1"] + c["PEY2"] * dfz) * (1 - c["PEY3"] * _sgn(ay)) * c["LEY"])
    Ky = c["PKY1"] * fz0 * math.sin(2 * math.atan(Fz / (c["PKY2"] * fz0))) * c["LKY"]
    svy = Fz * (c["PVY1"] + c["PVY2"] * dfz) * c["LVY"] * c["LMUY"]
    Fy0 = _magic(Ky / (Cy * Dy), Cy, Dy, Ey, ay) + svy
    # combined
    bxa = c["RBX1"] * math.cos(math.atan(c["RBX2"] * kappa)) * c["LXAL"]
    exa = min(1.0, c["REX1"] + c["REX2"] * dfz)
    gxa = _weight(bxa, c["RCX1"], exa, a + c["RHX1"]) / _weight(bxa, c["RCX1"], exa, c["RHX1"])
    byk = c["RBY1"] * math.cos(math.atan(c["RBY2"] * (a - c["RBY3"]))) * c["LYKA"]
    eyk = min(1.0, c["REY1"] + c["REY2"] * dfz)
    shyk = c["RHY1"] + c["RHY2"] * dfz
    gyk = _weight(byk, c["RCY1"], eyk, kappa + shyk) / _weight(byk, c["RCY1"], eyk, shyk)
    dvyk = muy * Fz * (c["RVY1"] + c["RVY2"] * dfz) * math.cos(math.atan(c["RVY4"] * a))
    svyk = dvyk * math.sin(c["RVY5"] * math.atan(c["RVY6"] * kappa)) * c["LVYKA"]
    return gxa * Fx0, gyk * Fy0 + svyk


def one(tire, Fz, kappa, alpha, vx=10.0):
    Fx, Fy, My = tire.forces([Fz], [kappa], [alpha], [vx])
    return Fx[0], Fy[0], My[0]


@pytest.fixture(scope="module")
def tire():
    return MagicFormulaTire()


@pytest.fixture(scope="module")
def tire_measured():
    return MagicFormulaTire(symmetric=False)


# --- data ---------------------------------------------------------------------

def test_default_coefficients_are_the_chrono_citybus_tir():
    c = MagicFormulaCoefficients.default()
    # spot values of CityBus_Pac02Tire.tir (projectchrono/chrono)
    assert (c.FNOMIN, c.UNLOADED_RADIUS, c.PDX1, c.PKX1, c.PKY1, c.QSY1) == (
        35000.0, 0.548, 0.77751, 14.848, -10.289, 0.008)
    assert MagicFormulaTire().unloaded_radius_m == 0.548


# --- pure slip against the independent reference ------------------------------

@pytest.mark.parametrize("symmetric", [True, False])
@pytest.mark.parametrize("Fz", [2500.0, 12000.0, 30000.0, 35000.0, 61000.0])
@pytest.mark.parametrize("kappa", [-1.0, -0.3, -0.04, 0.015, 0.1, 0.7])
def test_pure_longitudinal_matches_reference(symmetric, Fz, kappa):
    t = MagicFormulaTire(symmetric=symmetric)
    Fx, _, _ = one(t, Fz, kappa, 0.0)
    Fx_ref, _ = ref_forces(ref_coeffs(symmetric), Fz, kappa, 0.0)
    assert Fx == pytest.approx(Fx_ref, rel=REL)


@pytest.mark.parametrize("symmetric", [True, False])
@pytest.mark.parametrize("Fz", [2500.0, 12000.0, 30000.0, 35000.0, 61000.0])
@pytest.mark.parametrize("alpha", [-0.6, -0.08, -0.01, 0.004, 0.05, 0.25, 1.2])
def test_pure_lateral_matches_reference(symmetric, Fz, alpha):
    t = MagicFormulaTire(symmetric=symmetric)
    _, Fy, _ = one(t, Fz, 0.0, alpha)
    _, Fy_ref = ref_forces(ref_coeffs(symmetric), Fz, 0.0, alpha)
    assert Fy == pytest.approx(Fy_ref, rel=REL)


@pytest.mark.parametrize("symmetric", [True, False])
@pytest.mark.parametrize("kappa, alpha", [(-0.9, 0.1), (-0.1, -0.05), (0.05, 0.2), (0.3, -0.7), (-0.02, 0.02)])
def test_combined_slip_matches_reference(symmetric, kappa, alpha):
    t = MagicFormulaTire(symmetric=symmetric)
    Fx, Fy, _ = one(t, 27000.0, kappa, alpha)
    Fx_ref, Fy_ref = ref_forces(ref_coeffs(symmetric), 27000.0, kappa, alpha)
    assert Fx == pytest.approx(Fx_ref, rel=REL)
    assert Fy == pytest.approx(Fy_ref, rel=REL)


def test_sign_conventions_from_velocities(tire):
    """Physical signs, independent of any formula: forces oppose the sliding."""
    r, v = 0.5, 20.0
    # locked wheel moving forward: braking force backwards
    k, a = slip_quantities([v], [0.0], [0.0], r, 1.0)
    assert one(tire, 30000.0, k[0], a[0], v)[0] < 0.0
    # wheel driven faster than the ground: forward force
    k, a = slip_quantities([v], [0.0], [1.05 * v / r], r, 1.0)
    assert one(tire, 30000.0, k[0], a[0], v)[0] > 0.0
    # contact point drifting left (vy > 0): alpha < 0 and side force to the right
    k, a = slip_quantities([v], [0.5], [v / r], r, 1.0)
    assert a[0] < 0.0
    assert one(tire, 30000.0, k[0], a[0], v)[1] < 0.0
    # rolling forward: My opposes the spin
    assert one(tire, 30000.0, 0.0, 0.0, v)[2] < 0.0


# --- symmetry ------------------------------------------------------------------

def test_zero_slip_gives_zero_force_when_symmetric(tire, tire_measured):
    Fz = np.array([2000.0, 30000.0, 78750.0])
    z = np.zeros(3)
    Fx, Fy, _ = tire.forces(Fz, z, z, z + 10.0)
    assert np.all(Fx == 0.0) and np.all(Fy == 0.0)
    # any kappa at alpha = 0 gives no side force, any alpha at kappa = 0 no Fx
    Fx, _, _ = tire.forces(Fz, z, z + 0.3, z + 10.0)
    _, Fy, _ = tire.forces(Fz, z - 0.8, z, z + 10.0)
    assert np.all(Fx == 0.0) and np.all(Fy == 0.0)
    # the measured shifts do not give equilibrium: the reason for symmetric=True
    Fx, Fy, _ = tire_measured.forces(Fz, z, z, z + 10.0)
    assert np.all(np.abs(Fx) > 10.0) and np.all(np.abs(Fy) > 10.0)


def test_odd_symmetry_only_without_curvature_asymmetry():
    """Fx and Fy are odd in their slip only if PEX4 = PEY3 = 0 (sgn terms in Ex, Ey)."""
    c0 = MagicFormulaCoefficients.default()
    odd = MagicFormulaTire(dataclasses.replace(c0, PEX4=0.0, PEY3=0.0))
    s = np.array([0.01, 0.05, 0.2, 0.7, 1.0])
    n = s.size
    Fz, vx = np.full(n, 30000.0), np.full(n, 10.0)
    zero = np.zeros(n)
    Fxp = odd.forces(Fz, s, zero, vx)[0].copy()
    Fxm = odd.forces(Fz, -s, zero, vx)[0].copy()
    Fyp = odd.forces(Fz, zero, s, vx)[1].copy()
    Fym = odd.forces(Fz, zero, -s, vx)[1].copy()
    np.testing.assert_allclose(Fxm, -Fxp, rtol=1e-14)
    np.testing.assert_allclose(Fym, -Fyp, rtol=1e-14)
    # with the file's PEY3 = 0.29 the lateral curve is measurably asymmetric,
    # by the amount the formula gives
    t = MagicFormulaTire()
    c = ref_coeffs(True)
    for a in (0.1, 0.3):
        asym = one(t, 30000.0, 0.0, a)[1] + one(t, 30000.0, 0.0, -a)[1]
        asym_ref = ref_forces(c, 30000.0, 0.0, a)[1] + ref_forces(c, 30000.0, 0.0, -a)[1]
        assert abs(asym) > 10.0
        assert asym == pytest.approx(asym_ref, rel=1e-8)


def test_combined_weighting_is_even_when_symmetric(tire):
    # Gxa is even in alpha and Gyk even in kappa once the shifts are zero
    for k, a in [(-0.2, 0.1), (0.05, 0.4), (-0.9, 0.02)]:
        assert one(tire, 30000.0, k, a)[0] == pytest.approx(one(tire, 30000.0, k, -a)[0], rel=1e-13)
        assert one(tire, 30000.0, k, a)[1] == pytest.approx(one(tire, 30000.0, -k, a)[1], rel=1e-13)


# --- combined slip bound ---------------------------------------------------------

_PEAKS = {}


def _pure_peaks(tire, Fz):
    """Dense-scan pure-slip peaks |Fx0|max, |Fy0|max [N]."""
    if Fz not in _PEAKS:
        s = np.linspace(-1.5, 1.5, 20001)
        n = s.size
        Fx0 = tire.forces(np.full(n, Fz), s, np.zeros(n), np.full(n, 10.0))[0]
        Dx = np.abs(Fx0).max()
        Fy0 = tire.forces(np.full(n, Fz), np.zeros(n), s, np.full(n, 10.0))[1]
        _PEAKS[Fz] = (Dx, np.abs(Fy0).max())
    return _PEAKS[Fz]


ELLIPSE_DOC = """(Fx/Dx)^2 + (Fy/Dy)^2 <= 1 with Dx, Dy the pure-slip peaks.

Gxa, Gyk <= 1 give each component below its own peak; the ellipse is the
stronger, physical bound (the contact cannot exceed its friction in any
direction). Tolerance 1e-9 for rounding and the scan's peak resolution
(relative error (dk)^2 ~ 1e-8 times the curvature at the peak, ~1e-10).
"""

LOADS = [1750.0, 8000.0, 20000.0, 30000.0, 45000.0, 78750.0]


def _assert_inside_ellipse(tire, Fz, kappa, alpha):
    Dx, Dy = _pure_peaks(tire, Fz)
    n = np.size(kappa)
    Fx, Fy, _ = tire.forces(np.full(n, Fz), kappa, alpha, np.full(n, 10.0))
    assert np.all((Fx / Dx) ** 2 + (Fy / Dy) ** 2 <= 1.0 + 1e-9)
    assert np.all(np.hypot(Fx, Fy) <= max(Dx, Dy) * (1.0 + 1e-9))


@pytest.mark.parametrize("Fz", LOADS)
def test_combined_force_inside_friction_ellipse_grid(tire, Fz):
    K, A = np.meshgrid(np.linspace(-1.5, 1.5, 301), np.linspace(-1.5, 1.5, 301))
    _assert_inside_ellipse(tire, Fz, K.ravel(), A.ravel())


test_combined_force_inside_friction_ellipse_grid.__doc__ = ELLIPSE_DOC

if given is not None:
    @settings(max_examples=300, deadline=None)
    @given(Fz=st.sampled_from(LOADS), kappa=st.floats(-1.5, 1.5), alpha=st.floats(-1.5, 1.5))
    def test_combined_force_inside_friction_ellipse_hypothesis(Fz, kappa, alpha):
        _assert_inside_ellipse(MagicFormulaTire(), Fz, np.array([kappa]), np.array([alpha]))

    test_combined_force_inside_friction_ellipse_hypothesis.__doc__ = ELLIPSE_DOC
else:
    def test_combined_force_inside_friction_ellipse_hypothesis():
        """Stands in for the property-based test: fails loudly instead of vanishing."""
        pytest.fail("hypothesis is not installed, so the property-based friction-ellipse test cannot run: "
                    "install the test extra (pip install -e '.[test]', or make setup)")


# --- characteristic values -------------------------------------------------------

@pytest.mark.parametrize("Fz", [3000.0, 30000.0, 70000.0])
def test_slip_stiffnesses_match_finite_differences(tire, Fz):
    # central differences, h = 1e-6: truncation ~ (B h)^2 ~ 1e-9, rounding ~ eps F/(K h) ~ 1e-10
    h = 1e-6
    Fxp, Fxm = one(tire, Fz, h, 0.0)[0], one(tire, Fz, -h, 0.0)[0]
    Fyp, Fym = one(tire, Fz, 0.0, h)[1], one(tire, Fz, 0.0, -h)[1]
    assert tire.longitudinal_slip_stiffness(Fz) == pytest.approx((Fxp - Fxm) / (2 * h), rel=1e-7)
    assert tire.cornering_stiffness(Fz) == pytest.approx((Fyp - Fym) / (2 * h), rel=1e-7)
    assert tire.cornering_stiffness(Fz) > 0.0


def test_slip_stiffness_closed_form(tire):
    # symmetric: dFx/dkappa(0) = Bx Cx Dx = Kx, dFy/dalpha(0) = -Ky (ISO sign of the data)
    Fz = 30000.0
    dfz = (Fz - 35000.0) / 35000.0
    Kx = Fz * (14.848 - 9.8161 * dfz) * math.exp(0.15818 * dfz)
    Ky = -10.289 * 35000.0 * math.sin(2 * math.atan(Fz / (3.3343 * 35000.0)))
    assert tire.longitudinal_slip_stiffness(Fz) == pytest.approx(Kx, rel=1e-12)
    assert tire.cornering_stiffness(Fz) == pytest.approx(-Ky, rel=1e-12)


@pytest.mark.parametrize("Fz", [2000.0, 30000.0, 78750.0])
def test_peak_and_sliding_match_dense_scan(tire, Fz):
    # scan step 3e-6 in kappa: peak error ~ |F''| dk^2 / 8 / Fz ~ 1e-9 of mu
    k = np.linspace(-1.5, 1.5, 1_000_001)
    n = k.size
    Fx = tire.forces(np.full(n, Fz), k, np.zeros(n), np.zeros(n))[0]
    assert tire.peak_friction_coefficient(Fz) == pytest.approx(np.abs(Fx).max() / Fz, rel=1e-8)
    assert tire.peak_friction_coefficient(Fz) >= np.abs(Fx).max() / Fz * (1 - 1e-14)
    slide_ref = abs(ref_forces(ref_coeffs(), Fz, -1.0, 0.0)[0]) / Fz
    assert tire.sliding_friction_coefficient(Fz) == pytest.approx(slide_ref, rel=REL)
    # Cx > 1, so the sine reaches 1 inside the slip range: peak = mux (symmetric)
    dfz = (Fz - 35000.0) / 35000.0
    assert tire.peak_friction_coefficient(Fz) == pytest.approx(0.77751 - 0.24431 * dfz, rel=1e-9)


def test_rolling_resistance_coefficient(tire):
    # QSY1 = 0.008, QSY2..4 = 0: mu_r = 0.008 above VXLOW, viscous below it
    assert tire.rolling_resistance_coefficient(30000.0, 20.0) == pytest.approx(0.008, rel=1e-14)
    assert tire.rolling_resistance_coefficient(30000.0, -3.0) == pytest.approx(0.008, rel=1e-14)
    v, vl = 0.25, 1.0
    assert tire.rolling_resistance_coefficient(30000.0, v) == pytest.approx(
        0.008 * 2 * vl * v / (v * v + vl * vl), rel=1e-14)
    assert one(tire, 30000.0, 0.0, 0.0, 0.0)[2] == 0.0


# --- low speed ---------------------------------------------------------------------

def test_slip_quantities_finite_at_standstill():
    vx = np.array([0.0, 0.0, 0.0, -0.0, 1e-300])
    vy = np.array([0.0, 0.3, 0.0, -1e-3, 0.0])
    om = np.array([0.0, 0.0, 2.0, 0.0, 0.0])
    k, a = slip_quantities(vx, vy, om, 0.5, 0.5)
    assert np.all(np.isfinite(k)) and np.all(np.isfinite(a))
    assert k[0] == 0.0 and a[0] == 0.0
    assert k[2] == pytest.approx(2.0 * 0.5 / (0.5 / 2.0), rel=1e-14)  # omega r / (v_low/2)


def test_slip_quantities_exact_above_v_low():
    vx = np.array([2.0, -5.0, 30.0])
    vy = np.array([0.1, 0.2, -1.0])
    om = np.array([4.2, -9.0, 55.0])
    r = np.array([0.5, 0.5, 0.55])
    k, a = slip_quantities(vx, vy, om, r, 1.0)
    np.testing.assert_allclose(k, (om * r - vx) / np.abs(vx), rtol=1e-15)
    np.testing.assert_allclose(a, -np.arctan(vy / np.abs(vx)), rtol=1e-15)


def test_locked_wheel_force_is_viscous_near_standstill(tire):
    """Below v_low the locked-wheel force is linear in vx and never changes sign."""
    Fz, r, v_low = 30000.0, 0.5, 0.5
    vx = np.concatenate([-np.logspace(-7, 0, 200) * v_low, np.logspace(-7, 0, 200) * v_low])
    n = vx.size
    k, a = slip_quantities(vx, np.zeros(n), np.zeros(n), r, v_low)
    Fx, Fy, My = tire.forces(np.full(n, Fz), k, a, vx)
    assert np.all(np.isfinite(Fx))
    assert np.all(np.sign(Fx) == -np.sign(vx))  # opposes motion everywhere: no chatter
    # viscous limit: Fx/vx -> -dFx/dkappa * dkappa/dvx = -2 Kx / v_low
    c_visc = -2.0 * tire.longitudinal_slip_stiffness(Fz) / v_low
    tiny = np.abs(vx) <= 1e-6 * v_low
    np.testing.assert_allclose(Fx[tiny] / vx[tiny], c_visc, rtol=1e-4)
    # rolling resistance moment also vanishes linearly (smooth sign below VXLOW = 1 m/s)
    np.testing.assert_allclose(My[tiny] / vx[tiny], -2.0 * 0.008 * Fz * 0.548 / 1.0, rtol=1e-6)


def test_lateral_force_is_viscous_at_standstill(tire):
    Fz, v_low = 30000.0, 0.5
    vy = np.array([-1e-6, -1e-7, 1e-7, 1e-6])
    k, a = slip_quantities(np.zeros(4), vy, np.zeros(4), 0.5, v_low)
    Fy = tire.forces(np.full(4, Fz), k, a, np.zeros(4))[1]
    # alpha = -atan(vy/(v_low/2)) ~ -2 vy/v_low, Fy ~ C_alpha alpha
    np.testing.assert_allclose(Fy / vy, -2.0 * tire.cornering_stiffness(Fz) / v_low, rtol=1e-4)


# --- load and friction ---------------------------------------------------------------

def test_no_load_gives_zero(tire):
    Fz = np.array([0.0, -0.0, -1.0, -1e6])
    k = np.array([0.1, -1.0, 5.0, 0.0])
    a = np.array([0.2, -0.3, 0.0, 1.5])
    Fx, Fy, My = tire.forces(Fz, k, a, np.array([0.0, 5.0, -5.0, 30.0]))
    assert np.all(Fx == 0.0) and np.all(Fy == 0.0) and np.all(My == 0.0)


def test_non_finite_input_is_not_hidden(tire):
    # NaN must propagate (a bug upstream), not be clamped into a plausible force
    Fx, Fy, My = tire.forces([3e4, 3e4, np.nan], [np.nan, 0.1, 0.1], [0.1, np.nan, 0.1], [1.0, 1.0, 1.0])
    assert np.all(np.isnan(Fx[[0, 2]])) and np.all(np.isnan(Fy))


def test_small_load_tends_to_zero_without_nan(tire):
    Fx, Fy, My = tire.forces(np.array([1e-9, 1e-3]), np.array([-1.0, 0.1]), np.array([0.1, -0.1]), np.ones(2))
    assert np.all(np.isfinite(Fx)) and np.all(np.abs(Fx) < 2e-3) and np.all(np.abs(Fy) < 2e-3)


def test_load_above_fitted_range_extrapolates_linearly(tire):
    fzmax = 78750.0
    f1 = np.array(one(tire, fzmax, -0.2, 0.1))
    f2 = np.array(one(tire, 2 * fzmax, -0.2, 0.1))
    np.testing.assert_allclose(f2, 2 * f1, rtol=1e-14)


@pytest.mark.parametrize("mu", [0.1, 0.35, 1.2])
def test_mu_scale_scales_peak_force_linearly(tire, mu):
    t = MagicFormulaTire(mu_scale=mu)
    for Fz in (8000.0, 30000.0):
        assert t.peak_friction_coefficient(Fz) == pytest.approx(mu * tire.peak_friction_coefficient(Fz), rel=1e-9)
        # slip stiffness is a tire property, not a road property (MF-Tyre)
        assert t.longitudinal_slip_stiffness(Fz) == pytest.approx(tire.longitudinal_slip_stiffness(Fz), rel=1e-12)
    # and matches the independent reference with LMUX, LMUY scaled
    Fx, Fy, _ = one(t, 30000.0, -0.5, 0.2)
    Fx_ref, Fy_ref = ref_forces(ref_coeffs(True, mu_scale=mu), 30000.0, -0.5, 0.2)
    assert Fx == pytest.approx(Fx_ref, rel=REL) and Fy == pytest.approx(Fy_ref, rel=REL)


def test_out_array_is_filled_in_place(tire):
    out = np.full((3, 6), np.nan)
    Fx, Fy, My = tire.forces(np.full(6, 30000.0), np.linspace(-1, 1, 6), np.linspace(-0.2, 0.2, 6),
                             np.full(6, 10.0), out=out)
    assert Fx.base is out and np.all(np.isfinite(out))
    assert np.array_equal(out[0], tire.forces(np.full(6, 30000.0), np.linspace(-1, 1, 6),
                                              np.linspace(-0.2, 0.2, 6), np.full(6, 10.0))[0])


# --- validation ----------------------------------------------------------------------

def _write(tmp_path, text):
    p = tmp_path / "tire.toml"
    p.write_text(text)
    return p


def test_malformed_toml_raises_value_error(tmp_path):
    p = _write(tmp_path, "[longitudinal]\nPDX1 = = 0.7\n")
    with pytest.raises(ValueError, match="malformed TOML"):
        MagicFormulaCoefficients.from_toml(p)


@pytest.mark.parametrize("line, replacement, key", [
    ("PDX1 = 0.77751", "PDX1 = nan", "PDX1"),
    ("PKY1 = -10.289", "PKY1 = inf", "PKY1"),
    ("QSY1 = 0.008", "QSY1 = 'small'", "QSY1"),
    ("RCY1 = 1.01", "", "RCY1"),                       # missing
    ("LMUY = 1.0", "LMUY = 1.0\nLMUZ = 1.0", "LMUZ"),  # unknown
    ("FNOMIN = 35000.0", "FNOMIN = -35000.0", "FNOMIN"),
])
def test_bad_coefficient_raises_value_error_naming_key(tmp_path, line, replacement, key):
    text = DEFAULT_TIRE_FILE.read_text()
    assert line in text
    with pytest.raises(ValueError, match=key):
        MagicFormulaCoefficients.from_toml(_write(tmp_path, text.replace(line, replacement)))


def test_direct_construction_is_validated():
    c = MagicFormulaCoefficients.default()
    with pytest.raises(ValueError, match="PKX1"):
        dataclasses.replace(c, PKX1=float("nan"))
    with pytest.raises(ValueError, match="mu_scale"):
        MagicFormulaTire(c, mu_scale=float("inf"))
    with pytest.raises(dataclasses.FrozenInstanceError):
        c.PDX1 = 1.0  # type: ignore[misc]


@pytest.mark.parametrize("symmetric", [True, False])
def test_prepared_halves_give_the_full_kernels_numbers(symmetric):
    """The spin solve's longitudinal half (Fx, My) and the side force alone are the very numbers of
    the full force kernel, to the last bit: loads lifted, inside and above the fitted range (FZMAX),
    slips inside and beyond the validity range (clamped), both speed regimes of My."""
    from tanksim.vehicle.tires.pac2002 import (pac2002_force_kernel, pac2002_forces_at, pac2002_lateral_at,
                                               pac2002_longitudinal_at, pac2002_prepare)
    tire = MagicFormulaTire(symmetric=symmetric)
    p = tire.packed_coefficients
    checked = 0
    for Fz in (-10.0, 0.0, 900.0, 30000.0, 1.5 * tire.coefficients.FZMAX):
        for alpha in (-0.9, -0.03, 0.0, 0.004, 0.2):
            for vx in (0.05, 3.0, 22.0):
                q = pac2002_prepare(p, Fz, alpha, vx)
                for kappa in (-2.0, -1.0, -0.07, 0.0, 1e-4, 0.3, 1.7):
                    full = pac2002_forces_at(p, q, kappa)
                    assert full == pac2002_force_kernel(p, Fz, kappa, alpha, vx)
                    assert pac2002_longitudinal_at(p, q, kappa) == (full[0], full[2])
                    assert pac2002_lateral_at(p, q, kappa) == full[1]
                    checked += Fz > 0.0 and full[0] != 0.0 and full[1] != 0.0 and full[2] != 0.0
    assert checked > 100   # the loaded cases carry all three forces
