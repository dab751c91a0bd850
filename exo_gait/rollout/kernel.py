"""The walker's step: what happens to one simulation before each MuJoCo step, written once.

Per physics step (dt, 0.5 ms on the default physics) of simulation i, on its state at time t:

    foot contact of the current state (contact_row, Hunt–Crossley) → xfrc_applied, GRF, leg load;
    sensing: DoF positions and velocities, leg load, foot positions relative to the pelvis;
    the reflex controller's update when its schedule is due (every step, or every
    `control_every` steps for SCONE's fixed control step), with that step's delay jitter;
    the excitations the muscles receive (with jitter: those of 0..j updates before);
    the pelvis push due at t; with a drive, the torque it applies this step (drive_row);
    physics_row: inputs sanitized (a non-finite excitation or torque: minimal excitation, no
    torque, the simulation reported as diverged), muscles, exoskeleton, joint limits, push;
    the fall test: the first t at which the pelvis is below its fall height.

`walker_row` is that step. The fused path (rollout.fused) calls it from MuJoCo's control callback
inside `Batch.step(nstep)`; the stepped path calls `walker_rows` (the same function row by row)
before each one-step `Batch.step`. Both read and write the walker's own arrays through a
`StepContext`: an int64 array of their addresses and sizes, so that a compiled callback reaches
them from a bare MuJoCo pointer. The kernel allocates nothing (inside MuJoCo's step, arrays made by
numba's runtime lost their writes silently); its scratch rows (sensor values) live in the context.
"""
from __future__ import annotations

from dataclasses import dataclass

import numba as nb
import numpy as np
from numba import types
from numba.core.extending import intrinsic

from exo_gait.control.actuator import EXO_DOF, N_DRIVE_PARAMS, drive_row
from exo_gait.control.reflex import N_ICOLS, N_THRESHOLDS, update_row
from exo_gait.physics.contact import MUJOCO, N_CONTACT_PARAMS, contact_row
from exo_gait.physics.model import DOF_NAMES
from exo_gait.physics.muscles import N_LAW
from exo_gait.physics.sim import NDOF, NEXO, NMUSCLE, physics_row

# context slots: array addresses, then sizes and flags
(C_GAINS, C_THRESH, C_INTS, C_HISTORY, C_LEG_STATE, C_STEP_COUNT, C_EXCITATION,
 C_LCE, C_ACT, C_FMAX, C_LOPT, C_LSLACK, C_COSP, C_VMAX, C_FORCE, C_FNORM, C_LNORM, C_VNORM,
 C_EXO_IN, C_EXO_APPLIED, C_LIMITS, C_SIM_EXCITATION, C_BAD, C_DOF_QPOS, C_DOF_QVEL, C_SENSOR_ADR, C_FOOT_BODIES,
 C_PUSH, C_PELVIS_PUSH, C_INITIAL_HEIGHT, C_FALL_AT, C_SCALARS,
 C_NSIM, C_NPARAM_ROWS, C_NROW, C_HISTORY_LEN, C_NSUB, C_NLIMIT, C_PELVIS_BODY, C_PUSH_DOF, C_PELVIS_TY,
 C_NQ, C_NV, C_NU, C_NBODY, C_NSENSORDATA, C_DOF_POS, C_DOF_VEL, C_LEG_LOAD, C_FOOT_X,
 C_SPHERES, C_CONTACT_P, C_MUSCLE_LAW, C_GRF, C_CONTACT_LOAD, C_CONTACT_LAW, C_LIMIT_LAW, C_NGEOM, C_NSPHERE,
 C_CONTROL_EVERY,
 C_DRIVE, C_DRIVE_COMMAND, C_DRIVE_RING, C_DRIVE_RING_LEN, C_DRIVE_HEAD, C_DRIVE_LAG,
 C_DRIVE_PARAMS, C_DRIVE_FILTERED, C_DRIVE_LAST, C_EXO_QVEL, C_DRIVE_VELOCITY,
 C_JITTER_STEPS, C_JITTER_SENSING, C_JITTER_LATE, C_RECENT, C_CALL_STEP) = range(76)
N_CONTEXT = 76
# float scalars (context slot C_SCALARS)
S_DT, S_LEG_LENGTH, S_BODY_WEIGHT, S_FALL_FRACTION, S_PUSH_DURATION = range(5)
N_SCALARS = 5


def _pointer_from_address(element):
    """A numba intrinsic: an integer address (intp) as a pointer to `element` values."""

    @intrinsic
    def as_pointer(typingctx, addr):
        sig = types.CPointer(element)(types.intp)

        def codegen(context, builder, signature, args):
            return builder.inttoptr(args[0], context.get_value_type(signature.return_type))

        return sig, codegen

    return as_pointer


f64_ptr = _pointer_from_address(types.float64)
i64_ptr = _pointer_from_address(types.int64)
i32_ptr = _pointer_from_address(types.int32)
bool_ptr = _pointer_from_address(types.boolean)


@nb.njit(inline="always")
def _row(c, slot, width, i):
    """Row i of the (nsim, width) float64 array in context slot `slot`."""
    return nb.carray(f64_ptr(c[slot]), (c[C_NSIM], width))[i]


@nb.njit(cache=True)
def walker_row(c, i, time, qpos, qvel, ctrl, qfrc, ten_length, ten_velocity, xipos, sensordata,
               geom_xpos, cvel, subtree_com, xfrc):
    """One physics step's work before MuJoCo's step of simulation `i` at `time` s (the module
    docstring): `c` its StepContext array, the rest the simulation's own MuJoCo arrays (qpos (nq,),
    qvel (nv,), ctrl (nu,), qfrc_applied (nv,), ten_length and ten_velocity (≥ 14,), xipos
    (nbody, 3), sensordata, geom_xpos (ngeom, 3), cvel (nbody, 6), subtree_com (nbody, 3),
    xfrc_applied (nbody, 6))."""
    nsim, nrow, hlen = c[C_NSIM], c[C_NROW], c[C_HISTORY_LEN]
    sc = nb.carray(f64_ptr(c[C_SCALARS]), (N_SCALARS,))

    # foot contact of the current state
    contact_load = _row(c, C_CONTACT_LOAD, 2, i)
    if c[C_CONTACT_LAW] != MUJOCO:
        nsphere = c[C_NSPHERE]
        contact_row(
            geom_xpos, cvel, subtree_com, xipos,
            nb.carray(f64_ptr(c[C_SPHERES]), (nsphere, 5)), nb.carray(f64_ptr(c[C_CONTACT_P]), (N_CONTACT_PARAMS,)),
            sc[S_BODY_WEIGHT], xfrc, nb.carray(f64_ptr(c[C_GRF]), (nsim, nsphere, 3))[i], contact_load,
        )

    # sensing (BatchSim.q, qd, leg_load, foot_x)
    dof_qpos = nb.carray(i64_ptr(c[C_DOF_QPOS]), (NDOF,))
    dof_qvel = nb.carray(i64_ptr(c[C_DOF_QVEL]), (NDOF,))
    dof_pos = _row(c, C_DOF_POS, NDOF, i)
    dof_vel = _row(c, C_DOF_VEL, NDOF, i)
    for j in range(NDOF):
        dof_pos[j] = qpos[dof_qpos[j]]
        dof_vel[j] = qvel[dof_qvel[j]]
    adr = nb.carray(i64_ptr(c[C_SENSOR_ADR]), (2, 2))
    feet = nb.carray(i64_ptr(c[C_FOOT_BODIES]), (2,))
    leg_load = _row(c, C_LEG_LOAD, 2, i)
    foot_x = _row(c, C_FOOT_X, 2, i)
    for leg in range(2):
        if c[C_CONTACT_LAW] != MUJOCO:
            leg_load[leg] = contact_load[leg]
        else:
            leg_load[leg] = (sensordata[adr[leg, 0]] + sensordata[adr[leg, 1]]) / sc[S_BODY_WEIGHT]
        foot_x[leg] = xipos[feet[leg], 0] - xipos[c[C_PELVIS_BODY], 0]

    # this call's step of simulation i, and its delay jitter
    call_step = nb.carray(i64_ptr(c[C_CALL_STEP]), (nsim,))
    k_call = call_step[i]
    call_step[i] = k_call + 1
    nring = c[C_JITTER_STEPS] + 1
    sensing_jitter = 0
    late = 0
    if nring > 1:
        sensing_jitter = nb.carray(i64_ptr(c[C_JITTER_SENSING]), (k_call + 1, nsim))[k_call, i]
        late = nb.carray(i64_ptr(c[C_JITTER_LATE]), (k_call + 1, nsim))[k_call, i]

    # the reflex controller (ReflexController.step), on its schedule
    p = i if c[C_NPARAM_ROWS] > 1 else 0
    gains = nb.carray(f64_ptr(c[C_GAINS]), (c[C_NPARAM_ROWS], nrow, 11))[p]
    thresholds = nb.carray(f64_ptr(c[C_THRESH]), (c[C_NPARAM_ROWS], N_THRESHOLDS))[p]
    ints = nb.carray(i64_ptr(c[C_INTS]), (nrow, N_ICOLS))
    history = nb.carray(f64_ptr(c[C_HISTORY]), (nsim, hlen, 3 * NMUSCLE + 2 * NDOF))[i]
    leg_state = nb.carray(i64_ptr(c[C_LEG_STATE]), (nsim, 2))[i]
    step_count = nb.carray(i64_ptr(c[C_STEP_COUNT]), (nsim,))
    excitation = _row(c, C_EXCITATION, NMUSCLE, i)
    fnorm, lnorm, vnorm = _row(c, C_FNORM, NMUSCLE, i), _row(c, C_LNORM, NMUSCLE, i), _row(c, C_VNORM, NMUSCLE, i)
    every = c[C_CONTROL_EVERY]
    if every == 1 or int(np.rint(time / sc[S_DT])) % every == 0:
        k = step_count[i]
        update_row(gains, thresholds, sc[S_LEG_LENGTH], ints, sensing_jitter, history, leg_state, k, excitation,
                   fnorm, lnorm, vnorm, dof_pos, dof_vel, leg_load, foot_x)
        step_count[i] = k + 1
    received = excitation
    if nring > 1:  # the muscles receive the excitations of `late` updates before
        recent = nb.carray(f64_ptr(c[C_RECENT]), (nring, nsim, NMUSCLE))
        slot = step_count[i] % nring
        for j in range(NMUSCLE):
            recent[slot, i, j] = excitation[j]
        received = recent[(slot - late + nring) % nring, i]

    # the pelvis push due now (Walker.push)
    push = nb.carray(f64_ptr(c[C_PUSH]), (nsim, 2))[i]
    force = 0.0
    if time >= push[0] and time < push[0] + sc[S_PUSH_DURATION]:
        force = push[1]
    nb.carray(f64_ptr(c[C_PELVIS_PUSH]), (nsim,))[i] = force

    # the exoskeleton's torque: the held command, or what the drive applies this step
    exo_in = _row(c, C_EXO_IN, NEXO, i)
    if c[C_DRIVE]:
        velocity = _row(c, C_DRIVE_VELOCITY, NEXO, i)
        exo_qvel = nb.carray(i64_ptr(c[C_EXO_QVEL]), (NEXO,))
        for j in range(NEXO):
            velocity[j] = qvel[exo_qvel[j]]
        head = nb.carray(i64_ptr(c[C_DRIVE_HEAD]), (nsim,))
        exo_in = _row(c, C_DRIVE_LAST, NEXO, i)
        head[i] = drive_row(
            _row(c, C_DRIVE_COMMAND, NEXO, i), velocity,
            nb.carray(f64_ptr(c[C_DRIVE_RING]), (nsim, c[C_DRIVE_RING_LEN], NEXO))[i], head[i],
            nb.carray(i64_ptr(c[C_DRIVE_LAG]), (nsim,))[i], _row(c, C_DRIVE_PARAMS, N_DRIVE_PARAMS, i),
            _row(c, C_DRIVE_FILTERED, NEXO, i), exo_in,
        )

    # the physics' inputs: sanitized, muscles, exoskeleton, joint limits, push
    if not physics_row(
        received, exo_in, force, ten_length, ten_velocity,
        _row(c, C_LCE, NMUSCLE, i), _row(c, C_ACT, NMUSCLE, i), _row(c, C_FMAX, NMUSCLE, i), _row(c, C_LOPT, NMUSCLE, i),
        _row(c, C_LSLACK, NMUSCLE, i), _row(c, C_COSP, NMUSCLE, i), _row(c, C_VMAX, NMUSCLE, i), sc[S_DT], c[C_NSUB],
        nb.carray(f64_ptr(c[C_MUSCLE_LAW]), (N_LAW,)),
        _row(c, C_FORCE, NMUSCLE, i), fnorm, lnorm, vnorm,
        _row(c, C_SIM_EXCITATION, NMUSCLE, i), _row(c, C_EXO_APPLIED, NEXO, i),
        ctrl, qpos, qvel, nb.carray(f64_ptr(c[C_LIMITS]), (c[C_NLIMIT], 6)), c[C_LIMIT_LAW], qfrc, c[C_PUSH_DOF],
    ):
        nb.carray(bool_ptr(c[C_BAD]), (nsim,))[i] = True

    # the fall test (Walker.below_fall_height) of the state at `time`
    fall_at = nb.carray(f64_ptr(c[C_FALL_AT]), (nsim,))
    height = nb.carray(f64_ptr(c[C_INITIAL_HEIGHT]), (nsim,))[i]
    if np.isnan(fall_at[i]) and qpos[c[C_PELVIS_TY]] < sc[S_FALL_FRACTION] * height:
        fall_at[i] = time


@nb.njit(cache=True)
def walker_rows(c, ids, time, qpos, qvel, ctrl, qfrc, ten_length, ten_velocity, xipos, sensordata,
                geom_xpos, cvel, subtree_com, xfrc):
    """walker_row of simulations `ids` on the batch's bound arrays (nsim, ...): the stepped path."""
    for i in ids:
        walker_row(c, i, time[i], qpos[i], qvel[i], ctrl[i], qfrc[i], ten_length[i], ten_velocity[i], xipos[i],
                   sensordata[i], geom_xpos[i], cvel[i], subtree_com[i], xfrc[i])


@dataclass
class StepContext:
    """The context array of one advance call and the arrays it points to (kept alive while in use)."""

    array: np.ndarray
    keep: list


def _contiguous(a: np.ndarray, dtype) -> np.ndarray:
    if a.dtype != dtype or not a.flags.c_contiguous:
        raise TypeError(f"walker step: array of dtype {a.dtype} (contiguous: {a.flags.c_contiguous}); need contiguous {dtype}")
    return a


class StepScratch:
    """The kernel's per-simulation scratch rows and index tables for one walker (made once)."""

    def __init__(self, walker):
        sim = walker.sim
        info = sim.info
        n = walker.nsim
        self.ints = {
            "dof_qpos": np.ascontiguousarray(info.dof_qpos, dtype=np.int64),
            "dof_qvel": np.ascontiguousarray(info.dof_qvel, dtype=np.int64),
            "sensor_adr": np.ascontiguousarray(info.contact_sensor_adr, dtype=np.int64),
            "feet": np.ascontiguousarray(info.foot_bodies, dtype=np.int64),
            "exo_qvel": np.ascontiguousarray(info.dof_qvel[EXO_DOF], dtype=np.int64),
        }
        self.rows = {"dof_pos": np.zeros((n, NDOF)), "dof_vel": np.zeros((n, NDOF)),
                     "leg_load": np.zeros((n, 2)), "foot_x": np.zeros((n, 2)),
                     "drive_command": np.zeros((n, NEXO)), "drive_velocity": np.zeros((n, NEXO))}
        self.fall_at = np.full(n, np.nan)
        self.call_step = np.zeros(n, dtype=np.int64)
        self.no_jitter = np.zeros((1, n), dtype=np.int64)
        m = sim.model
        self.sizes = {C_NQ: m.nq, C_NV: m.nv, C_NU: m.nu, C_NBODY: m.nbody, C_NSENSORDATA: m.nsensordata,
                      C_NGEOM: m.ngeom, C_NSPHERE: len(sim.contact_spheres)}


def step_context(walker, scratch: StepScratch, push_duration: float, drive=None,
                 jitter_sensing: np.ndarray | None = None, jitter_late: np.ndarray | None = None) -> StepContext:
    """The StepContext of `walker`'s arrays for one advance call: its simulator's, controller's and
    reflex state's own buffers, read and written in place (private ones included: this kernel is
    their step, not a user of their public API), the drive's (an ActuatorState, or None: the held
    torque `sim._torque_in` is applied), and the call's delay jitter (steps, (nstep, nsim) int64:
    sensing offsets and excitation lateness; None: none)."""
    w = walker
    sim, ctrl, state = w.sim, w.controller, w.state
    mus, par = sim.muscles, sim.muscles.params
    f64, i64 = np.float64, np.int64
    scalars = np.array([sim.config.dt, ctrl.leg_length, sim.info.body_weight, w.config.fall_fraction, push_duration])
    rows = scratch.rows
    arrays = {
        C_GAINS: _contiguous(ctrl._gains, f64), C_THRESH: _contiguous(ctrl._thresholds, f64),
        C_INTS: _contiguous(ctrl.table.ints, i64), C_HISTORY: _contiguous(state.history, f64),
        C_LEG_STATE: _contiguous(state.leg_state, i64), C_STEP_COUNT: _contiguous(state.step_count, i64),
        C_EXCITATION: _contiguous(state.excitation, f64),
        C_LCE: _contiguous(mus.state.lce, f64), C_ACT: _contiguous(mus.state.act, f64),
        C_FMAX: _contiguous(par.fmax, f64), C_LOPT: _contiguous(par.lopt, f64),
        C_LSLACK: _contiguous(par.lslack, f64), C_COSP: _contiguous(mus.cos_pennation, f64),
        C_VMAX: _contiguous(par.vmax, f64), C_FORCE: _contiguous(mus.force, f64),
        C_FNORM: _contiguous(mus.force_norm, f64), C_LNORM: _contiguous(mus.lce_norm, f64),
        C_VNORM: _contiguous(mus.vce_norm, f64), C_EXO_IN: _contiguous(sim._torque_in, f64),
        C_EXO_APPLIED: _contiguous(sim.exo_torque, f64),
        C_LIMITS: _contiguous(sim._limits, f64), C_SIM_EXCITATION: _contiguous(sim.excitation, f64),
        C_BAD: _contiguous(sim._bad, np.bool_), C_DOF_QPOS: scratch.ints["dof_qpos"],
        C_DOF_QVEL: scratch.ints["dof_qvel"], C_SENSOR_ADR: scratch.ints["sensor_adr"],
        C_FOOT_BODIES: scratch.ints["feet"], C_PUSH: _contiguous(w._push, f64),
        C_PELVIS_PUSH: _contiguous(sim.pelvis_push, f64), C_INITIAL_HEIGHT: _contiguous(w.initial_height, f64),
        C_FALL_AT: scratch.fall_at, C_SCALARS: scalars,
        C_DOF_POS: rows["dof_pos"], C_DOF_VEL: rows["dof_vel"], C_LEG_LOAD: rows["leg_load"], C_FOOT_X: rows["foot_x"],
        C_SPHERES: _contiguous(sim.contact_spheres, f64), C_CONTACT_P: _contiguous(sim._contact_params, f64),
        C_MUSCLE_LAW: _contiguous(mus.law, f64), C_GRF: _contiguous(sim._grf, f64),
        C_CONTACT_LOAD: _contiguous(sim._contact_load, f64), C_CALL_STEP: scratch.call_step,
        C_JITTER_SENSING: scratch.no_jitter if jitter_sensing is None else _contiguous(jitter_sensing, i64),
        C_JITTER_LATE: scratch.no_jitter if jitter_late is None else _contiguous(jitter_late, i64),
        C_RECENT: _contiguous(w._recent, f64),
    }
    if drive is not None:
        n = w.nsim
        if drive.ring.shape[::2] != (n, NEXO) or drive.params.shape != (n, N_DRIVE_PARAMS):
            raise ValueError(f"walker step: a drive of {drive.ring.shape[0]} simulations for a walker of {n}; "
                             "make it with actuator.init_state(config, walker.nsim, dt)")
        arrays.update({
            C_DRIVE_COMMAND: rows["drive_command"], C_DRIVE_VELOCITY: rows["drive_velocity"],
            C_DRIVE_RING: _contiguous(drive.ring, f64), C_DRIVE_HEAD: _contiguous(drive.head, i64),
            C_DRIVE_LAG: _contiguous(drive.lag, i64), C_DRIVE_PARAMS: _contiguous(drive.params, f64),
            C_DRIVE_FILTERED: _contiguous(drive.filtered, f64), C_DRIVE_LAST: _contiguous(drive.last, f64),
            C_EXO_QVEL: scratch.ints["exo_qvel"],
        })
    ctx = np.zeros(N_CONTEXT, dtype=np.int64)
    for slot, a in arrays.items():
        ctx[slot] = a.ctypes.data
    ctx[C_NSIM] = w.nsim
    ctx[C_NPARAM_ROWS] = ctrl._gains.shape[0]
    ctx[C_NROW] = ctrl.table.ints.shape[0]
    ctx[C_HISTORY_LEN] = state.history.shape[1]
    ctx[C_NSUB] = mus.nsub
    ctx[C_NLIMIT] = sim._limits.shape[0]
    ctx[C_PELVIS_BODY] = sim.info.pelvis_body
    ctx[C_PUSH_DOF] = sim._push_dof
    ctx[C_PELVIS_TY] = sim.info.dof_qpos[DOF_NAMES.index("pelvis_ty")]
    ctx[C_CONTACT_LAW] = sim.contact_law
    ctx[C_CONTROL_EVERY] = w.control_every
    ctx[C_LIMIT_LAW] = sim._limit_law
    ctx[C_JITTER_STEPS] = 0 if jitter_sensing is None else w.jitter_steps
    if drive is not None:
        ctx[C_DRIVE] = 1
        ctx[C_DRIVE_RING_LEN] = drive.ring.shape[1]
    for slot, size in scratch.sizes.items():
        ctx[slot] = size
    scratch.fall_at[:] = np.nan
    scratch.call_step[:] = 0
    return StepContext(ctx, list(arrays.values()))
