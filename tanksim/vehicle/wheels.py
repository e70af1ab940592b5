"""Wheels: kinematics, spin dynamics and tire/brake loads, one compiled kernel per step.

For each wheel, from its axle body's (predicted end-of-step) state: the
wheel-centre height and vertical speed give the normal load
Fz = k (r0 - z) - c dz/dt (the radial spring-damper Exudyn integrates; one-sided,
see below); the centre's horizontal velocity in the wheel-heading frame (road
plane, x along the heading including steering, y left) and the spin give the
slips; the tire model gives Fx, Fy and the rolling-resistance moment My.

Spin (paper eq. 20), integrated here by backward Euler:

    I_w (w_new - w) / dt = T_tire(w_new) + T_b,   T_tire(w) = -r Fx(kappa(w)) + My

with the brake as implicit Coulomb friction, |T_b| <= M_b: if holding the wheel
(w_new = 0) needs no more than M_b, it sticks and T_b is that holding torque;
otherwise it slips with T_b = -M_b sign(w_new) and Newton solves the smooth
rest. No regularisation, so a held wheel neither creeps nor chatters. An unbraked turning wheel
skips the stick test (it could only stick with |T_b| <= 0, i.e. the holding torque zero to the
last bit): one tire evaluation of about six saved, the result unchanged.

The spin mode is very stiff at low speed (time constant I_w v / (K_x r^2),
tens of microseconds near standstill), so it needs an L-stable step; and a
consistent one: the slip pairs the end-of-step spin with the end-of-step
vehicle speed, so the quasi-static lag is exact and the stopping distance does
not drift with dt. The brake's reaction torque goes into the axle.

At low speed the tire is a stiff viscous contact for the whole vehicle too
(dF/dv = K / v_low per wheel), too stiff for loads held over a step. So the
horizontal tire force enters Exudyn linearly implicitly: the tire connector
gets a horizontal damping D >= dF/dv, and the applied force is
F(v_pred) + D v_pred, so that the net force is F(v_pred) - D (v_new - v_pred).
D is only changed when it moves by more than 5 % (each change is an Exudyn
call); the load always uses the D in force, so the scheme stays consistent.

One-sided contact: a tire only pushes. A wheel is in contact when its predicted end-of-step
centre is below the free radius r0 and the spring-damper force is compressive (Fz > 0); row
CONTACT is then 1.0, else 0.0 and Fz = 0, so the tire model's forces vanish with the load (the
Magic Formula's are proportional to it near zero). The radial spring-damper is a linear Exudyn
connector; the coupling switches its vertical stiffness and damping off for a step in which the
wheel is out of contact and on again when it touches down (tanksim.sim.coupling.WheelLoads), so
a lifted wheel carries no force at all. While every wheel stays in contact nothing changes.

The kernel takes a few packed arrays (per-wheel constants, per-wheel state, outputs, the axles'
predicted state and loads) rather than one argument per quantity: numba's dispatch costs per
argument (1.4 us for 26 of them in a warm loop, 0.5 us for 11; more inside a run, where the
solver's work between calls evicts the caches).

The step kernel and its helpers are plain functions calling the global
``TIRE_FORCES``; :func:`wheel_step_kernel_for` compiles them per tire model with
that global bound to the model's force kernel (:mod:`tanksim.vehicle.tires.specialise`),
so any registered model runs at the speed of a hand-written kernel.
"""

from __future__ import annotations

import math

import numpy as np

from .tires.model import TireModel
from .tires.slip import vfloor
from .tires.specialise import specialise

# rows of the kernel's output
FX, FY, FZ, KAPPA, ALPHA, BRAKE, VX, MY, CONTACT = range(9)
N_ROWS = 9
# rows of the kernel's per-wheel constants and state (WheelSet.const, WheelSet.state)
OX, OY, OZ, STEERED, RADIUS, INERTIA, NTIRE, K_TIRE, C_TIRE, AXLE = range(10)
N_CONST = 10
OMEGA, SPIN, BRAKE_CMD, DRIVE, DAMPING, DAMPING_CHANGED, APPLIED_CONTACT = range(7)
N_STATE = 7
DAMPING_HYSTERESIS = 0.05


TIRE_FORCES = None  # bound to each model's force kernel by specialise()
TIRE_PREPARE = None  # bound to the model's prepare kernel, or _prepare_any (wheel_step_kernel_for)
TIRE_AT = None       # bound to the model's prepared force kernel, or _forces_at_any
TIRE_AT_X = None     # bound to the model's prepared longitudinal kernel, or _longitudinal_at_any
TIRE_AT_Y = None     # bound to the model's prepared lateral kernel, or _lateral_at_any


def _prepare_any(p, Fz, alpha, vx):
    """The split of a model without one: its inputs, for :func:`_forces_at_any`."""
    return (Fz, alpha, vx)


def _forces_at_any(p, q, kappa):
    """``TIRE_FORCES`` at slip ``kappa`` for ``q = _prepare_any(p, Fz, alpha, vx)``."""
    return TIRE_FORCES(p, q[0], kappa, q[1], q[2])


def _longitudinal_at_any(p, q, kappa):
    """Fx, My of ``TIRE_AT`` (a model without a longitudinal-only kernel)."""
    Fx, _, My = TIRE_AT(p, q, kappa)
    return Fx, My


def _lateral_at_any(p, q, kappa):
    """Fy of ``TIRE_AT`` (a model without a lateral-only kernel)."""
    return TIRE_AT(p, q, kappa)[1]


def _tire_torque(p, q, omega, r, vx, d, ntire, hold, drive):
    """(T_tire [N m], Fx, My, kappa) of one wheel at spin rate omega (its load, slip angle and
    speed prepared in ``q``), the drive torque ``drive`` [N m] included; hold = 1 adds a drive torque
    cancelling the rolling-resistance moment (speed held), 0 none. The side force is not needed
    for the spin and is left out (the spin solve evaluates it once, at its result)."""
    kappa = (omega * r - vx) / d
    Fx, My = TIRE_AT_X(p, q, kappa)
    Fx, My = ntire * Fx, ntire * My
    return -r * Fx + (1.0 - hold) * My + drive, Fx, My, kappa


def _spin_step(p, q, w0, m, r, vx, d, ntire, hold, brake, drive):
    """Backward-Euler spin update with Coulomb brake (``q``: the wheel's prepared tire state).

    Returns (w_new, T_b, Fx, Fy, My, kappa, dT/dw): the forces at w_new, and the tire
    torque's slope (a chord slope of the last solve; 0 if the wheel stuck)."""
    if brake == 0.0 and w0 != 0.0:
        # no brake on a turning wheel: it could only stick if -m w0 were the tire torque at rest
        # to the last bit, so the stick test (one tire evaluation) is skipped; T_b = 0 as it gives
        Tb = 0.0
    else:
        # stick: the torque that holds the wheel at rest, if the brake can supply it
        T0, Fx, My, kappa = _tire_torque(p, q, 0.0, r, vx, d, ntire, hold, drive)
        Tb = -m * w0 - T0
        if abs(Tb) <= brake:
            return 0.0, Tb, Fx, ntire * TIRE_AT_Y(p, q, kappa), My, kappa, 0.0
        Tb = brake if Tb > 0.0 else -brake      # slipping; the wheel turns against T_b
    # chord Newton from the last spin rate: one slope, then cheap iterations
    wn = w0
    T, Fx, My, kappa = _tire_torque(p, q, wn, r, vx, d, ntire, hold, drive)
    h = 1e-6 * max(1.0, abs(wn))
    slope = (_tire_torque(p, q, wn + h, r, vx, d, ntire, hold, drive)[0] - T) / h
    dg = m - slope
    if dg < m:
        dg = m              # dT/dw > 0 (beyond the force peak): damped step, still converges
    for _ in range(50):
        step = (m * (wn - w0) - T - Tb) / dg
        wn -= step
        T, Fx, My, kappa = _tire_torque(p, q, wn, r, vx, d, ntire, hold, drive)
        if abs(step) < 1e-11 * max(1.0, abs(wn)):
            break
    return wn, Tb, Fx, ntire * TIRE_AT_Y(p, q, kappa), My, kappa, slope


def wheel_step_kernel(p, pred, axle_rot, const, state, out, axle_loads, steer, hold, v_low, dt):
    """Advance the wheel spins (rows OMEGA [rad/s], SPIN [rad] of ``state``, in place) by ``dt`` [s] and
    fill ``out`` (N_ROWS, n) and ``axle_loads`` (2, n_axles, 3): force and torque [N, N m, world
    frame, about the axle centre], the tire forces moved to the axle centre plus the brake
    reactions. Returns how many wheels need their tire connector updated: damping changed
    (row DAMPING_CHANGED set to 1.0) or contact differing from row APPLIED_CONTACT.

    Template: :func:`wheel_step_kernel_for` compiles it per tire model (``TIRE_FORCES``).
    Packed arrays (few arguments: each costs a fraction of a microsecond to pass from Python):
    p: packed tire coefficients; pred: (3, n_axles, 3) predicted world-frame position, velocity
    and angular velocity of the axles; axle_rot: (n_axles, 3, 3); const: (N_CONST, n) rows
    OX, OY, OZ (wheel centre in axle axes [m]), STEERED (1.0 steered), RADIUS [m], INERTIA (spin,
    [kg m^2]), NTIRE (tires per wheel: 1 single, 2 twin), K_TIRE [N/m], C_TIRE [N s/m], AXLE
    (axle index); state: (N_STATE, n) rows OMEGA, SPIN, BRAKE_CMD (commanded brake torque
    magnitude [N m]), DRIVE (drive torque [N m], + forward, reacted by its axle like the brake:
    a live axle's differential), DAMPING (horizontal damping [N s/m] of each tire connector,
    in/out), DAMPING_CHANGED, APPLIED_CONTACT (the contact the connectors are set to, kept by the
    coupling); steer [rad]; hold: 1.0 while the driver holds the speed (drive torque =
    rolling-resistance moment), else 0.0.
    """
    axle_pos, axle_vel, axle_w = pred[0], pred[1], pred[2]
    axle_force, axle_torque = axle_loads[0], axle_loads[1]
    omega, spin, damping = state[OMEGA], state[SPIN], state[DAMPING]
    axle_force[:] = 0.0
    axle_torque[:] = 0.0
    cs, sn = math.cos(steer), math.sin(steer)
    updates = 0
    for i in range(omega.shape[0]):
        j = int(const[AXLE, i])
        R = axle_rot[j]
        o0, o1, o2 = const[OX, i], const[OY, i], const[OZ, i]
        rx = R[0, 0] * o0 + R[0, 1] * o1 + R[0, 2] * o2
        ry = R[1, 0] * o0 + R[1, 1] * o1 + R[1, 2] * o2
        rz = R[2, 0] * o0 + R[2, 1] * o1 + R[2, 2] * o2
        w = axle_w[j]
        vxw = axle_vel[j, 0] + w[1] * rz - w[2] * ry
        vyw = axle_vel[j, 1] + w[2] * rx - w[0] * rz
        vzw = axle_vel[j, 2] + w[0] * ry - w[1] * rx
        z = axle_pos[j, 2] + rz
        hx, hy = R[0, 0], R[1, 0]
        hn = math.sqrt(hx * hx + hy * hy)
        hx /= hn
        hy /= hn
        if const[STEERED, i] > 0.0:
            hx, hy = cs * hx - sn * hy, sn * hx + cs * hy
        vx = vxw * hx + vyw * hy
        vy = -vxw * hy + vyw * hx
        r = const[RADIUS, i]
        Fz = const[K_TIRE, i] * (r - z) - const[C_TIRE, i] * vzw
        if Fz < 0.0 or z >= r:     # one-sided: off the road, or the damper would pull
            Fz = 0.0
        d = vfloor(vx, v_low)
        alpha = -math.atan2(vy, d)
        nt = const[NTIRE, i]
        drive = state[DRIVE, i]
        q = TIRE_PREPARE(p, Fz / nt, alpha, vx)   # what the spin solve's evaluations share
        wn, Mb, Fx, Fy, My, kappa, slope = _spin_step(p, q, omega[i], const[INERTIA, i] / dt, r, vx, d,
                                                      nt, hold, state[BRAKE_CMD, i], drive)
        omega[i] = wn
        spin[i] += dt * wn
        # horizontal damping of the contact: slip slopes over the slip denominator; dFx/dkappa
        # from the spin solve's slope (dT/dw = -r^2/d dFx/dkappa) when it has one
        hk = 1e-5
        if slope != 0.0:
            dFx = -slope * d / (r * r)
        else:
            dFx = (nt * TIRE_AT_X(p, q, kappa + hk)[0] - Fx) / hk
        dFy = (nt * TIRE_AT_Y(p, TIRE_PREPARE(p, Fz / nt, alpha + hk, vx), kappa) - Fy) / hk
        Dn = max(dFx, dFy, 0.0) / d
        state[DAMPING_CHANGED, i] = 0.0
        if abs(Dn - damping[i]) > DAMPING_HYSTERESIS * damping[i]:
            damping[i] = Dn
            state[DAMPING_CHANGED, i] = 1.0
        contact = 1.0 if Fz > 0.0 else 0.0
        if state[DAMPING_CHANGED, i] != 0.0 or contact != state[APPLIED_CONTACT, i]:
            updates += 1
        out[FX, i] = Fx
        out[FY, i] = Fy
        out[FZ, i] = Fz
        out[KAPPA, i] = kappa
        out[ALPHA, i] = alpha
        out[BRAKE, i] = Mb
        out[VX, i] = vx
        out[MY, i] = My
        out[CONTACT, i] = contact
        fx = Fx * hx - Fy * hy + damping[i] * vxw
        fy = Fx * hy + Fy * hx + damping[i] * vyw
        axle_force[j, 0] += fx
        axle_force[j, 1] += fy
        # r x f (f has no z component) plus the brake reaction -Mb about the axle's y axis, plus
        # the moment of the side force acting at the contact point, z below the wheel centre:
        # (0, 0, -z) x Fy (-hy, hx, 0). The matching -z Fx about the spin axis is taken by the
        # wheel (-r Fx in its spin equation) and reaches the axle through the brake.
        Mw = Mb + drive          # torque on the wheel from its axle: brake and drive
        axle_torque[j, 0] += -rz * fy - Mw * R[0, 1] + z * Fy * hx
        axle_torque[j, 1] += rz * fx - Mw * R[1, 1] + z * Fy * hy
        axle_torque[j, 2] += rx * fy - ry * fx - Mw * R[2, 1]
    return updates


def wheel_step_kernel_for(tire: TireModel):
    """The jitted :func:`wheel_step_kernel` of ``tire``'s model (compiled once per model), with its split
    force kernels where it has them (``prepare_kernel``, ``prepared_force_kernel``; then
    ``prepared_longitudinal_kernel``, ``prepared_lateral_kernel``), else the plain one."""
    kind = type(tire)
    prepare, at = kind.prepare_kernel, kind.prepared_force_kernel
    at_x, at_y = kind.prepared_longitudinal_kernel, kind.prepared_lateral_kernel
    if prepare is None or at is None:
        prepare, at, at_x, at_y = _prepare_any, _forces_at_any, None, None
    return specialise(wheel_step_kernel, kind.force_kernel, (_tire_torque, _spin_step),
                      (("TIRE_PREPARE", prepare), ("TIRE_AT", at),
                       ("TIRE_AT_X", at_x or _longitudinal_at_any), ("TIRE_AT_Y", at_y or _lateral_at_any)))


class WheelSet:
    """Per-wheel constants, preallocated buffers and the tire; ``advance`` runs once per step.

    The per-wheel arrays (``offsets``, ``radius``, ..., ``omega``, ``spin``, ``damping``, ``brake``,
    ``drive``) are views of the packed kernel arrays ``const`` and ``state``; ``pred`` (3, n_axles, 3)
    holds the axles' predicted position, velocity and angular velocity, ``axle_loads`` (2, n_axles,
    3) the axle force and torque (``axle_force``, ``axle_torque``)."""

    def __init__(self, model, tire: TireModel, low_speed_mps: float):
        L = model.layout
        self.tire = tire
        self._step = wheel_step_kernel_for(tire)
        self.n = n = 2 * len(L.axles)
        na = len(L.axles)
        self.const = const = np.zeros((N_CONST, n))
        self.state = state = np.zeros((N_STATE, n))
        const[OX:OZ + 1] = np.asarray(model.wheel_offsets, float).T
        const[STEERED] = np.asarray(model.wheel_steered, float)
        const[RADIUS] = np.asarray(model.wheel_radius_m, float)
        const[INERTIA] = [a.wheel_inertia_kgm2 for a in L.axles for _ in (0, 1)]
        const[NTIRE] = [float(a.tires_per_wheel) for a in L.axles for _ in (0, 1)]
        const[K_TIRE] = [a.tire_stiffness_Npm for a in L.axles for _ in (0, 1)]
        const[C_TIRE] = [a.tire_damping_Nspm for a in L.axles for _ in (0, 1)]
        const[AXLE] = np.asarray(model.wheel_axle, float)
        self.offsets = np.ascontiguousarray(model.wheel_offsets, float)
        self.axle = np.asarray(model.wheel_axle, np.int64)
        self.steered, self.radius, self.inertia = const[STEERED], const[RADIUS], const[INERTIA]
        self.ntire, self.k, self.c = const[NTIRE], const[K_TIRE], const[C_TIRE]
        self.v_low = float(low_speed_mps)
        self.omega, self.spin, self.damping = state[OMEGA], state[SPIN], state[DAMPING]
        self.brake, self.drive = state[BRAKE_CMD], state[DRIVE]
        self.damping_changed, self.applied_contact = state[DAMPING_CHANGED], state[APPLIED_CONTACT]
        self.omega[:] = model.speed_mps / self.radius   # rolling at the initial speed
        self.applied_contact[:] = 1.0                     # the model's connectors start in contact
        self.out = np.zeros((N_ROWS, n))
        self.pred = np.zeros((3, na, 3))
        self.axle_loads = np.zeros((2, na, 3))
        self.axle_force, self.axle_torque = self.axle_loads[0], self.axle_loads[1]
        self.updates = 0
        """Wheels whose tire connector needs an update after the last step (see wheel_step_kernel)."""

    def advance(self, axle_pos, axle_rot, axle_vel, axle_angvel, brake_Nm, steer_rad, dt_s, hold_speed=False,
                drive_Nm=0.0):
        """Advance the spins by ``dt_s`` with the axles' (predicted end-of-step) state and fill
        ``out`` (rows FX..CONTACT), ``axle_force`` and ``axle_torque``; ``brake_Nm``, ``drive_Nm``:
        brake and drive torque per wheel [N m] (one value or (n,)). ``axle_rot`` must be float64
        and C-contiguous."""
        self.pred[0], self.pred[1], self.pred[2] = axle_pos, axle_vel, axle_angvel
        self.brake[:] = brake_Nm
        self.drive[:] = drive_Nm
        return self.advance_predicted(axle_rot, steer_rad, dt_s, hold_speed)

    def advance_predicted(self, axle_rot, steer_rad, dt_s, hold_speed=False):
        """:meth:`advance` with the axles' predicted state already in ``pred`` and the brake and
        drive torques in ``brake`` and ``drive`` (the coupled step fills them in place)."""
        self.updates = self._step(self.tire.packed_coefficients, self.pred, axle_rot, self.const, self.state,
                                  self.out, self.axle_loads, steer_rad, 1.0 if hold_speed else 0.0, self.v_low, dt_s)
        return self.out
