"""Reading the vehicle's state from Exudyn in one go.

Instead of one ``GetNodeOutput`` call per body and quantity, the system's ODE2
coordinate vectors (displacements, velocities, accelerations) are read once per
step and the rigid-body states are rebuilt in a compiled kernel. Rigid nodes
use Euler parameters p = (e0, e1, e2, e3) (Exudyn's NodeRigidBodyEP; current
value = reference + coordinate). With G(p) = [[-e1, e0, -e3, e2],
[-e2, e3, e0, -e1], [-e3, -e2, e1, e0]] the world angular velocity is
omega = 2 G p_t, and the angular acceleration is alpha = 2 G p_tt: the term
2 G(p_t) p_t vanishes identically (G(q) q = 0 for any q).

The coupled step needs more from the same read: :func:`step_state_kernel` also predicts the
axles, builds the tank frame's motion and the frozen cargo's loads in the same compiled call
(each call from Python costs about a microsecond), with the very operations of the separate
kernels of :mod:`tanksim.kinematics`, so the numbers are the same to the last bit.
"""

from __future__ import annotations

import exudyn as exu
import numpy as np
from numba import njit

from ..kinematics import predict_states, rigid_loads, tank_frame_motion

# vector rows of StateReader.vec; rows of the step kernel's output (StateReader.step_out)
POS, VEL, OMEGA, ACC, ALPHA = range(5)
M_ROT, M_POS, M_VEL, M_OMEGA, M_ACC, M_ALPHA, M_GRAVITY, M_FORCE, M_MOMENT = 0, 3, 4, 5, 6, 7, 8, 9, 10
M_AXLE_VEL, M_TRACTOR = 11, 12
N_STEP_OUT = 15


@njit(cache=True)
def rigid_states_kernel(q, q_t, q_tt, q_ref, idx, pos, rot, vel, omega, acc, alpha):
    """For node k with first ODE2 index idx[k]: position, rotation (body->world), velocity,
    angular velocity, acceleration and angular acceleration of the node point (world)."""
    for k in range(idx.shape[0]):
        i = idx[k]
        for a in range(3):
            pos[k, a] = q_ref[i + a] + q[i + a]
            vel[k, a] = q_t[i + a]
            acc[k, a] = q_tt[i + a]
        e0 = q_ref[i + 3] + q[i + 3]
        e1 = q_ref[i + 4] + q[i + 4]
        e2 = q_ref[i + 5] + q[i + 5]
        e3 = q_ref[i + 6] + q[i + 6]
        rot[k, 0, 0] = e0 * e0 + e1 * e1 - e2 * e2 - e3 * e3
        rot[k, 0, 1] = 2.0 * (e1 * e2 - e0 * e3)
        rot[k, 0, 2] = 2.0 * (e1 * e3 + e0 * e2)
        rot[k, 1, 0] = 2.0 * (e1 * e2 + e0 * e3)
        rot[k, 1, 1] = e0 * e0 - e1 * e1 + e2 * e2 - e3 * e3
        rot[k, 1, 2] = 2.0 * (e2 * e3 - e0 * e1)
        rot[k, 2, 0] = 2.0 * (e1 * e3 - e0 * e2)
        rot[k, 2, 1] = 2.0 * (e2 * e3 + e0 * e1)
        rot[k, 2, 2] = e0 * e0 - e1 * e1 - e2 * e2 + e3 * e3
        for src, dst in ((q_t, omega), (q_tt, alpha)):
            p0, p1, p2, p3 = src[i + 3], src[i + 4], src[i + 5], src[i + 6]
            dst[k, 0] = 2.0 * (-e1 * p0 + e0 * p1 - e3 * p2 + e2 * p3)
            dst[k, 1] = 2.0 * (-e2 * p0 + e3 * p1 + e0 * p2 - e1 * p3)
            dst[k, 2] = 2.0 * (-e3 * p0 - e2 * p1 + e1 * p2 + e0 * p3)


@njit(cache=True)
def step_state_kernel(q, q_t, q_tt, q_ref, idx, vec, rot, pred, axles, carrier, dt, frame, cargo, out):
    """The state one coupled step needs, in one call: the rigid-node states (``vec`` rows POS..ALPHA,
    ``rot``; :func:`rigid_states_kernel`); the axles' predicted end-of-step position, velocity and
    angular velocity into ``pred`` (3, n_axles, 3) (:func:`~tanksim.kinematics.predict_states`;
    ``axles``: (first, end) node row of the axles); into ``out`` (N_STEP_OUT, 3) the tank frame's
    motion (:func:`~tanksim.kinematics.tank_frame_motion`, node row ``carrier``; ``frame``: the tank
    offset in body axes [m] and gravity in the world frame [m/s^2]: rows M_ROT..M_GRAVITY), the
    frozen cargo's load on it (:func:`~tanksim.kinematics.rigid_loads`; ``cargo``: rows com [m],
    three of inertia about the com [kg m^2], then the mass [kg] first: rows M_FORCE, M_MOMENT),
    the axles' mean world velocity (row M_AXLE_VEL; x, y components, summed in axle order as
    numpy's mean does) and what the step record needs of node 0, the tractor (rows M_TRACTOR..
    M_TRACTOR + 2: R[0, 0], R[1, 0], x; velocity x, y, 0; acceleration x, y, 0)."""
    rigid_states_kernel(q, q_t, q_tt, q_ref, idx, vec[POS], rot, vec[VEL], vec[OMEGA], vec[ACC], vec[ALPHA])
    a0, a1 = axles[0], axles[1]
    predict_states(vec[POS], vec[VEL], vec[OMEGA], vec[ACC], vec[ALPHA], a0, a1, dt, pred[0], pred[1], pred[2])
    k = carrier
    p, v, w, a, al, g = tank_frame_motion(vec[POS, k], rot[k], vec[VEL, k], vec[OMEGA, k], vec[ACC, k],
                                          vec[ALPHA, k], frame[0], frame[1])
    for r in range(3):
        for c in range(3):
            out[M_ROT + r, c] = rot[k, r, c]
    out[M_POS], out[M_VEL], out[M_OMEGA], out[M_ACC], out[M_ALPHA], out[M_GRAVITY] = p, v, w, a, al, g
    F0, M0 = rigid_loads(cargo[4, 0], cargo[0], cargo[1:4], a, al, w, g)
    out[M_FORCE], out[M_MOMENT] = F0, M0
    sx = 0.0
    sy = 0.0
    for j in range(a0, a1):
        sx += vec[VEL, j, 0]
        sy += vec[VEL, j, 1]
    out[M_AXLE_VEL, 0] = sx / (a1 - a0)
    out[M_AXLE_VEL, 1] = sy / (a1 - a0)
    out[M_AXLE_VEL, 2] = 0.0
    out[M_TRACTOR, 0], out[M_TRACTOR, 1], out[M_TRACTOR, 2] = rot[0, 0, 0], rot[0, 1, 0], vec[POS, 0, 0]
    out[M_TRACTOR + 1, 0], out[M_TRACTOR + 1, 1], out[M_TRACTOR + 1, 2] = vec[VEL, 0, 0], vec[VEL, 0, 1], 0.0
    out[M_TRACTOR + 2, 0], out[M_TRACTOR + 2, 1], out[M_TRACTOR + 2, 2] = vec[ACC, 0, 0], vec[ACC, 0, 1], 0.0


@njit(cache=True)
def step_state_packed(q, q_t, q_tt, ints, floats, vec, rot, pred, out):
    """:func:`step_state_kernel` with its constant arguments packed into two arrays (each argument
    costs from Python): ``ints`` = carrier row, first and end axle row, then ``idx``; ``floats`` =
    ``q_ref``, ``frame`` (6), ``cargo`` (15), dt (see :meth:`StateReader.bind_step`)."""
    n = q.shape[0]
    step_state_kernel(q, q_t, q_tt, floats[:n], ints[3:], vec, rot, pred, ints[1:3], ints[0], floats[n + 21],
                      floats[n:n + 6].reshape((2, 3)), floats[n + 6:n + 21].reshape((5, 3)), out)


class StateReader:
    """Reads rigid nodes (Euler parameters) from an assembled system.

    After :meth:`read`, the arrays ``pos, rot, vel, omega, acc, alpha`` (world frame, one
    row per rigid node in the order given) hold the state at the system's current time.
    """

    def __init__(self, mbs, rigid_nodes):
        self.mbs = mbs
        sd = mbs.systemData
        self.idx = np.array([mbs.GetNodeODE2Index(n) for n in rigid_nodes], np.int64)
        self.q_ref = np.asarray(sd.GetODE2Coordinates(configuration=exu.ConfigurationType.Reference), float)
        n = len(rigid_nodes)
        self.vec = np.zeros((5, n, 3))   # rows POS, VEL, OMEGA, ACC, ALPHA; the attributes are views
        self.pos, self.vel, self.omega = self.vec[POS], self.vec[VEL], self.vec[OMEGA]
        self.acc, self.alpha = self.vec[ACC], self.vec[ALPHA]
        self.rot = np.zeros((n, 3, 3))
        self.step_out = np.zeros((N_STEP_OUT, 3))
        self._coordinates = (sd.GetODE2Coordinates, sd.GetODE2Coordinates_t, sd.GetODE2Coordinates_tt)

    def read(self):
        sd = self.mbs.systemData
        q = np.asarray(sd.GetODE2Coordinates(), float)
        q_t = np.asarray(sd.GetODE2Coordinates_t(), float)
        q_tt = np.asarray(sd.GetODE2Coordinates_tt(), float)
        rigid_states_kernel(q, q_t, q_tt, self.q_ref, self.idx, self.pos, self.rot, self.vel, self.omega,
                            self.acc, self.alpha)

    def bind_step(self, pred, axles, carrier, dt, frame, cargo):
        """Pack :meth:`read_step`'s arguments once for :meth:`read_bound`. Returns the packed copy of
        ``frame`` (2, 3), a view the caller writes from then on (a new gravity); :attr:`step_dt`
        is dt, and may be set."""
        n = self.q_ref.shape[0]
        self._ints = np.concatenate(([carrier], np.asarray(axles), self.idx)).astype(np.int64)
        self._floats = np.concatenate((self.q_ref, np.ravel(frame), np.ravel(cargo), [dt])).astype(float)
        self._pred = pred
        return self._floats[n:n + 6].reshape(2, 3)

    @property
    def step_dt(self) -> float:
        """The step [s] :meth:`read_bound` predicts the axles over."""
        return float(self._floats[-1])

    @step_dt.setter
    def step_dt(self, dt: float) -> None:
        self._floats[-1] = dt

    def read_bound(self):
        """:meth:`read_step` with the arguments of :meth:`bind_step`."""
        q, q_t, q_tt = self._coordinates
        step_state_packed(q(), q_t(), q_tt(), self._ints, self._floats, self.vec, self.rot, self._pred, self.step_out)

    def read_step(self, pred, axles, carrier, dt, frame, cargo):
        """:meth:`read` and the rest of :func:`step_state_kernel` (its arguments), into ``pred`` and
        :attr:`step_out`."""
        q, q_t, q_tt = self._coordinates
        step_state_kernel(q(), q_t(), q_tt(), self.q_ref, self.idx, self.vec, self.rot, pred, axles, carrier, dt,
                          frame, cargo, self.step_out)
