"""BatchSim: `nsim` H0914 simulations on `mujoco.batch.Batch`, with muscles, foot contact, soft
joint limits and the exoskeleton, stepped together.

One `step(excitation, exo_torque)` advances every simulation by `dt` (1 ms):
1. a compiled kernel computes the Hunt–Crossley foot contact of the current state (contact.py) into
   `xfrc_applied`, integrates the 14 MTUs from the current tendon lengths and velocities
   (muscles.py, activation.py), writes their forces and the exoskeleton torques (N·m, clipped to
   the motors' ±50 N·m) into `ctrl`, and the soft joint-limit torques (joint_limits.py) into
   `qfrc_applied`;
2. MuJoCo steps the batch and brings positions and velocities of the new state up to date;
3. the contact of the new state is computed again for sensing.

Which law computes each force is `SimConfig.physics` (hyfydy.py): Hyfydy's as SCONE configures it,
or the previous MuJoCo physics (MuJoCo's soft contact, whose touch sensors lag the state by one
physics step), kept for comparison.

Sensing (`q`, `qd`, `leg_load`, `foot_x`, `observation`, the muscle sensors) reads the new state.

A simulation whose state turns non-finite (or that MuJoCo resets on its own after an instability)
is reported by index from `step()`; the others go on, and `reset(ids)` restarts it alone.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import mujoco
import mujoco.batch
import numba as nb
import numpy as np

from exo_gait.physics.contact import CONTACT_LAWS, MUJOCO, contact_row
from exo_gait.physics.hyfydy import PhysicsConfig, default_physics
from exo_gait.physics.joint_limits import JOINT_LIMIT_LAWS, joint_limit_row
from exo_gait.physics.model import (
    CONTACT_SENSORS,
    DOF_NAMES,
    EXO_TORQUE_LIMIT,
    MUSCLE_NAMES,
    ModelInfo,
    load_model,
)
from exo_gait.physics.muscles import MIN_ACTIVATION, MuscleParams, Muscles, muscle_row

MAX_QVEL = 1e3  # rad/s or m/s: beyond this a simulation counts as diverged
NDOF = len(DOF_NAMES)
NMUSCLE = len(MUSCLE_NAMES)
NEXO = 4


@dataclass(frozen=True)
class SimConfig:
    """Numerical settings of the batched simulator."""

    dt: float | None = None  # s, physics (and muscle, and reflex) step; None: the physics' own (params/physics.yaml)
    muscle_substeps: int | None = None  # CE sub-steps per physics step; None: the physics' own
    nthread: int = 1  # MuJoCo batch threads (0: all CPUs)
    persistent: bool = True  # keep one MjData per simulation between calls
    physics: PhysicsConfig = field(default_factory=default_physics)  # the laws of contact, activation, limits, muscles

    def __post_init__(self):
        physics = PhysicsConfig.named(self.physics)  # a name is taken too
        object.__setattr__(self, "physics", physics)
        if self.dt is None:
            object.__setattr__(self, "dt", physics.dt)
        if self.muscle_substeps is None:
            object.__setattr__(self, "muscle_substeps", physics.muscle_substeps)


@nb.njit(cache=True)
def physics_row(
    excitation_in, exo_in, push_force, ten_length, ten_velocity,
    lce, act, fmax, lopt, lslack, cos_p, vmax, dt, nsub, law,
    force, force_norm, lce_norm, vce_norm,
    excitation, exo_torque, ctrl, qpos, qvel, limits, limit_law, qfrc, push_dof,
):
    """The work before MuJoCo's step of one simulation (rows of the BatchSim arrays) after its
    contact. Its inputs, sanitized: a non-finite excitation (14,) or exoskeleton torque (4,) N·m
    in `excitation_in` / `exo_in` makes minimal excitations and no torque, and returns False
    (the simulation is then reported as diverged). The applied inputs go to `excitation` and
    `exo_torque` (N·m, clipped to ±EXO_TORQUE_LIMIT; either may be the input row itself); then
    muscles, the exoskeleton into ctrl, joint limits into qfrc and the horizontal pelvis push
    `push_force` (N) at dof `push_dof`. Allocates nothing (the fused step calls it inside MuJoCo's
    step)."""
    finite = True
    for j in range(excitation_in.shape[0]):
        finite &= math.isfinite(excitation_in[j])
    for j in range(exo_in.shape[0]):
        finite &= math.isfinite(exo_in[j])
    for j in range(excitation_in.shape[0]):
        excitation[j] = excitation_in[j] if finite else MIN_ACTIVATION
    for j in range(exo_in.shape[0]):
        exo_torque[j] = min(max(exo_in[j], -EXO_TORQUE_LIMIT), EXO_TORQUE_LIMIT) if finite else 0.0
    muscle_row(
        ten_length, ten_velocity, excitation, lce, act, fmax, lopt, lslack, cos_p, vmax, dt, nsub, law,
        force, force_norm, lce_norm, vce_norm,
    )
    nm = force.shape[0]
    for j in range(nm):
        ctrl[j] = force[j]
    for j in range(exo_torque.shape[0]):
        ctrl[nm + j] = exo_torque[j]
    joint_limit_row(qpos, qvel, limits, limit_law, qfrc)
    qfrc[push_dof] = push_force
    return finite


@nb.njit(cache=True)
def _physics_step(
    ids, excitation_in, exo_in, push_force, ten_length, ten_velocity,
    lce, act, fmax, lopt, lslack, cos_p, vmax, dt, nsub, law,
    force, force_norm, lce_norm, vce_norm,
    excitation, exo_torque, ctrl, qpos, qvel, limits, limit_law, qfrc, push_dof, bad,
):
    """physics_row for simulations `ids`; bad[i] is set where its inputs were not finite."""
    for i in ids:
        if not physics_row(
            excitation_in[i], exo_in[i], push_force[i], ten_length[i], ten_velocity[i],
            lce[i], act[i], fmax[i], lopt[i], lslack[i], cos_p[i], vmax[i], dt, nsub, law,
            force[i], force_norm[i], lce_norm[i], vce_norm[i],
            excitation[i], exo_torque[i], ctrl[i], qpos[i], qvel[i], limits, limit_law, qfrc[i], push_dof,
        ):
            bad[i] = True


@nb.njit(cache=True)
def _contact_step(ids, geom_xpos, cvel, subtree_com, xipos, spheres, p, body_weight, xfrc, grf, leg_load):
    """contact_row for simulations `ids`."""
    for i in ids:
        contact_row(geom_xpos[i], cvel[i], subtree_com[i], xipos[i], spheres, p, body_weight, xfrc[i], grf[i], leg_load[i])


@nb.njit(cache=True)
def _flag_diverged(qpos, qvel, time, expected_time, stepped, half_dt, bad):
    """bad[i] |= state non-finite, runaway velocity, or (if stepped) time not advanced by dt —
    MuJoCo restarts an unstable simulation on its own."""
    for i in range(qpos.shape[0]):
        ok = True
        for j in range(qpos.shape[1]):
            ok &= math.isfinite(qpos[i, j])
        for j in range(qvel.shape[1]):
            ok &= math.isfinite(qvel[i, j]) and abs(qvel[i, j]) <= MAX_QVEL
        if stepped[i] and abs(time[i] - expected_time[i]) > half_dt:
            ok = False
        bad[i] |= not ok


def observation(q: np.ndarray, qd: np.ndarray) -> np.ndarray:
    """The 18-d policy observation (docs/learning.md, "The environment"): DoF positions with pelvis_tx set to 0, then the
    9 velocities, in DOF_NAMES order. q, qd (nsim, 9) -> (nsim, 18)."""
    obs = np.concatenate([q, qd], axis=-1)
    obs[..., DOF_NAMES.index("pelvis_tx")] = 0.0
    return obs


class BatchSim:
    """`nsim` H0914 simulations with per-simulation muscle parameters (each one a patient)."""

    def __init__(
        self,
        nsim: int,
        muscle_params: MuscleParams | None = None,
        config: SimConfig = SimConfig(),
        model: mujoco.MjModel | None = None,
    ):
        if nsim < 1:
            raise ValueError(f"nsim must be >= 1, got {nsim}")
        self.nsim = int(nsim)
        self.config = config
        self.model = model if model is not None else load_model()
        self.model.opt.timestep = config.dt
        self.info = ModelInfo(self.model)
        self._check_layout()
        physics = config.physics
        self.contact_law = CONTACT_LAWS[physics.contact.law]
        self._contact_params = physics.contact.vector
        self._limit_law = JOINT_LIMIT_LAWS[physics.joint_limits]
        self.contact_spheres = self._contact_layout()
        """(4, 5): geom id, body id, root body id, leg (0 right, 1 left), radius (m) of each foot sphere."""
        if self.contact_law != MUJOCO:  # our Hunt–Crossley law replaces MuJoCo's contact for the feet
            geoms = self.contact_spheres[:, 0].astype(np.int64)
            self.model.geom_contype[geoms] = 0
            self.model.geom_conaffinity[geoms] = 0
        params = muscle_params if muscle_params is not None else MuscleParams.h0914(nsim)
        if params.nsim != nsim:
            raise ValueError(f"muscle_params hold {params.nsim} simulations, expected nsim = {nsim}")
        self.muscles = Muscles(params, dt=config.dt, nsub=config.muscle_substeps, law=physics.muscle_law())
        self.batch = mujoco.batch.Batch(self.model, self.nsim, nthread=config.nthread, persistent=config.persistent)
        # bind every field read later, now (a field bound after a call reads zeros until the next)
        b = self.batch
        self._qpos = b.bind("qpos")
        self._qvel = b.bind("qvel")
        self._ctrl = b.bind("ctrl")
        self._qfrc = b.bind("qfrc_applied")
        self._time = b.bind("time")
        self._ten_length = b.bind("ten_length")
        self._ten_velocity = b.bind("ten_velocity")
        self._xipos = b.bind("xipos")
        self._sensordata = b.bind("sensordata")
        self._geom_xpos = b.bind("geom_xpos")
        self._cvel = b.bind("cvel")
        self._subtree_com = b.bind("subtree_com")
        self._xfrc = b.bind("xfrc_applied")
        self._grf = np.zeros((self.nsim, len(self.contact_spheres), 3))  # N, per foot sphere, world frame
        self._contact_load = np.zeros((self.nsim, 2))  # |GRF| / body weight per leg (Hunt–Crossley)
        self._limits = np.ascontiguousarray(self.info.joint_limits)
        self._dof_qpos = self.info.dof_qpos
        self._dof_qvel = self.info.dof_qvel
        self._torque_in = np.zeros((self.nsim, NEXO))  # exo torque input of the current step (sanitized copy)
        self._bad = np.zeros(self.nsim, dtype=np.bool_)
        self._all = np.ones(self.nsim, dtype=np.bool_)
        self._ids_all = np.arange(self.nsim)
        self.excitation = np.full((self.nsim, NMUSCLE), MIN_ACTIVATION)
        self.exo_torque = np.zeros((self.nsim, NEXO))
        self.pelvis_push = np.zeros(self.nsim)
        """(nsim,) N: horizontal force on the pelvis (a push; forward positive) applied in every step
        until changed; reset() sets it to 0."""
        self._push_dof = int(self.info.dof_qvel[DOF_NAMES.index("pelvis_tx")])
        self._limited = np.isin(self._dof_qvel, self._limits[:, 5].astype(np.int64)).astype(np.float64)
        self.reset()

    def _contact_layout(self) -> np.ndarray:
        m = self.model
        rows = []
        for leg, names in enumerate(CONTACT_SENSORS):
            for name in names:
                g = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, name)
                if g < 0 or m.geom_type[g] != mujoco.mjtGeom.mjGEOM_SPHERE:
                    raise ValueError(f"model layout: contact sphere geom {name!r} missing")
                body = m.geom_bodyid[g]
                rows.append([g, body, m.body_rootid[body], leg, m.geom_size[g, 0]])
        return np.asarray(rows, dtype=np.float64)

    def _update_contact(self, ids: np.ndarray | None = None) -> None:
        """Hunt–Crossley contact of the current state of simulations `ids` (all when None) into
        the sensed GRF and leg load (and xfrc_applied, which the next step overwrites the same)."""
        if self.contact_law == MUJOCO:
            return
        idx = self._ids_all if ids is None else np.atleast_1d(np.asarray(ids, dtype=np.int64))
        _contact_step(idx, self._geom_xpos, self._cvel, self._subtree_com, self._xipos, self.contact_spheres,
                      self._contact_params, self.info.body_weight, self._xfrc, self._grf, self._contact_load)

    def _check_layout(self) -> None:
        """The kernel writes muscles to ctrl[:, :14] and the exo to ctrl[:, 14:18]."""
        info = self.info
        if not (
            np.array_equal(info.muscle_tendons, np.arange(NMUSCLE))
            and np.array_equal(info.muscle_actuators, np.arange(NMUSCLE))
            and np.array_equal(info.exo_actuators, NMUSCLE + np.arange(NEXO))
        ):
            raise ValueError("model layout: tendons/actuators must be the 14 muscles in MUSCLE_NAMES order, then the 4 exo motors")

    # ------------------------------------------------------------------------------ state --
    @property
    def time(self) -> np.ndarray:
        """(nsim,) s."""
        return self._time.copy()

    @property
    def q(self) -> np.ndarray:
        """DoF positions (nsim, 9) in DOF_NAMES order, rad or m."""
        return self._qpos[:, self._dof_qpos]

    @property
    def qd(self) -> np.ndarray:
        """DoF velocities (nsim, 9) in DOF_NAMES order, rad/s or m/s."""
        return self._qvel[:, self._dof_qvel]

    @property
    def observation(self) -> np.ndarray:
        """(nsim, 18), see `observation()`."""
        return observation(self.q, self.qd)

    @property
    def leg_load(self) -> np.ndarray:
        """Ground force under each foot (r, l) in body weights, (nsim, 2): |GRF| of the current
        state under Hunt–Crossley contact; the normal force of MuJoCo's touch sensors (one
        physics step behind) under MuJoCo's."""
        if self.contact_law != MUJOCO:
            return self._contact_load.copy()
        adr = self.info.contact_sensor_adr
        return self._sensordata[:, adr].sum(axis=-1) / self.info.body_weight

    @property
    def grf(self) -> np.ndarray:
        """Ground reaction force of each leg (r, l), (nsim, 2, 3) N in world axes (x forward, z up),
        of the current state (Hunt–Crossley contact only; zeros under MuJoCo's)."""
        right = self.contact_spheres[:, 3] == 0
        return np.stack([self._grf[:, right].sum(axis=1), self._grf[:, ~right].sum(axis=1)], axis=1)

    @property
    def foot_x(self) -> np.ndarray:
        """Calcaneus COM x minus pelvis COM x (r, l), m, (nsim, 2)."""
        return self._xipos[:, self.info.foot_bodies, 0] - self._xipos[:, self.info.pelvis_body, 0][:, None]

    @property
    def pelvis_height(self) -> np.ndarray:
        """pelvis_ty (nsim,), m: the absolute pelvis height."""
        return self._qpos[:, self._dof_qpos[DOF_NAMES.index("pelvis_ty")]].copy()

    @property
    def joint_limit_torque(self) -> np.ndarray:
        """Soft joint-limit torques (nsim, 9) N·m in DOF_NAMES order of the latest step (0 at
        the unlimited pelvis DoFs)."""
        return self._qfrc[:, self._dof_qvel] * self._limited

    def reset(self, ids=None, qpos: np.ndarray | None = None, qvel: np.ndarray | None = None) -> None:
        """Restart simulations `ids` (all when None) at DoF positions/velocities (n, 9) in DOF_NAMES
        order (model defaults when None), muscles at static equilibrium with the physics'
        equilibration activation (0.05, SCONE's; 0.01 under the previous MuJoCo physics)."""
        idx = np.arange(self.nsim) if ids is None else np.atleast_1d(np.asarray(ids, dtype=np.int64))
        if idx.size == 0:
            return
        self.batch.reset(idx, stage=mujoco.mjtStage.mjSTAGE_NONE)
        self._write_dofs(idx, qpos, qvel)
        self._ctrl[idx] = 0.0
        self._qfrc[idx] = 0.0
        self.batch.forward(idx)
        self._update_contact(idx)
        self.muscles.equilibrate(self._ten_length, idx, self.config.physics.equilibration_activation)
        self.excitation[idx] = MIN_ACTIVATION
        self.exo_torque[idx] = 0.0
        self.pelvis_push[idx] = 0.0

    def equilibrate_muscles(self, ids, activation: np.ndarray) -> None:
        """Re-equilibrate the muscles of simulations `ids` at their current lengths with activation
        `activation` (n, 14) (SCONE's second initialization step: the controller's first
        excitations)."""
        idx = np.atleast_1d(np.asarray(ids, dtype=np.int64))
        self.muscles.equilibrate(self._ten_length, idx, np.clip(activation, MIN_ACTIVATION, 1.0))

    def set_dof_state(self, ids, qpos: np.ndarray, qvel: np.ndarray) -> None:
        """Overwrite the DoF positions/velocities (n, 9) in DOF_NAMES order of running simulations
        `ids`, keeping their time, muscle states and inputs: a state perturbation in mid-walk
        (reset() instead restarts them). Sensing reads the new state at once."""
        idx = np.atleast_1d(np.asarray(ids, dtype=np.int64))
        self._write_dofs(idx, qpos, qvel)
        self.batch.forward(idx)
        self._update_contact(idx)

    def _write_dofs(self, idx: np.ndarray, qpos: np.ndarray | None, qvel: np.ndarray | None) -> None:
        """Write DoF positions/velocities (n, 9) in DOF_NAMES order, where given, into simulations
        `idx` (ValueError on non-finite values)."""
        if qpos is not None:
            qpos = np.broadcast_to(np.asarray(qpos, dtype=np.float64), (idx.size, NDOF))
            self._check_finite("qpos", qpos)
            self._qpos[np.ix_(idx, self._dof_qpos)] = qpos
        if qvel is not None:
            qvel = np.broadcast_to(np.asarray(qvel, dtype=np.float64), (idx.size, NDOF))
            self._check_finite("qvel", qvel)
            self._qvel[np.ix_(idx, self._dof_qvel)] = qvel

    def height_for_load(self, qpos: np.ndarray, load: np.ndarray | float, ids=None, iterations: int = 40) -> np.ndarray:
        """Pelvis heights (n,) m at which the pose `qpos` (n, 9) at rest carries `load` body
        weights on its feet (SCONE's `initial_load`), by bisection over the contact forces.
        MuJoCo's contact force at rest jumps when a foot's second sphere touches, so there the height
        brackets the load (more just below, less just above) rather than always matching it;
        Hunt–Crossley's grows continuously with depth and is matched.
        Uses simulations `ids` (all when None) as scratch space: reset them afterwards."""
        idx = np.arange(self.nsim) if ids is None else np.atleast_1d(np.asarray(ids, dtype=np.int64))
        qpos = np.array(np.broadcast_to(qpos, (idx.size, NDOF)), dtype=np.float64)
        load = np.broadcast_to(np.asarray(load, dtype=np.float64), (idx.size,))
        ty = DOF_NAMES.index("pelvis_ty")
        lo = np.full(idx.size, -0.5)  # surely deep in the ground: huge load
        hi = np.full(idx.size, 2.0)  # surely in the air: no load
        adr = self.info.contact_sensor_adr.ravel()
        for _ in range(iterations):
            mid = 0.5 * (lo + hi)
            qpos[:, ty] = mid
            self.batch.reset(idx, stage=mujoco.mjtStage.mjSTAGE_NONE)
            self._qpos[np.ix_(idx, self._dof_qpos)] = qpos
            self.batch.forward(idx)
            if self.contact_law == MUJOCO:
                carried = self._sensordata[np.ix_(idx, adr)].sum(axis=1) / self.info.body_weight
            else:
                self._update_contact(idx)
                carried = self._contact_load[idx].sum(axis=1)
            too_low = carried > load
            lo = np.where(too_low, mid, lo)
            hi = np.where(too_low, hi, mid)
        return 0.5 * (lo + hi)

    @staticmethod
    def _check_finite(name: str, value: np.ndarray) -> None:
        if not np.isfinite(value).all():
            raise ValueError(f"{name} holds non-finite values; give finite DoF values in DOF_NAMES order")

    # ------------------------------------------------------------------------------- step --
    def step(
        self, excitation: np.ndarray, exo_torque: np.ndarray | None = None, active: np.ndarray | None = None
    ) -> np.ndarray:
        """Advance every simulation (or the `active` ones, an index array) by dt.

        excitation: (nsim, 14) muscle excitations in MUSCLE_NAMES order (clipped to [0.01, 1]).
        exo_torque: (nsim, 4) N·m in EXO_JOINTS order, clipped to the motors' ±EXO_TORQUE_LIMIT
            (what was applied is `self.exo_torque`). None: no exo torque.
        Returns the indices of simulations that diverged during this step (non-finite or runaway
        state, non-finite input, or reset by MuJoCo); their state is meaningless until reset().
        Inactive simulations keep their whole state (muscles included).
        """
        self.load_inputs(excitation, exo_torque)
        ids = self._ids_all if active is None else np.ascontiguousarray(active, dtype=np.int64)
        self.prepare_step(ids)
        return self.run_batch(active, 1)

    def prepare_step(self, ids: np.ndarray) -> None:
        """physics_row of simulations `ids` from the loaded inputs (`excitation`, the exo torque of
        load_inputs) and `pelvis_push`: the inputs of their next MuJoCo step. The contact of the
        current state is in xfrc_applied already: every change of state ends with _update_contact
        (reset, set_dof_state, run_batch)."""
        m, p = self.muscles, self.muscles.params
        _physics_step(
            ids, self.excitation, self._torque_in, self.pelvis_push, self._ten_length, self._ten_velocity,
            m.state.lce, m.state.act, p.fmax, p.lopt, p.lslack, m.cos_pennation, p.vmax, m.dt, m.nsub, m.law,
            m.force, m.force_norm, m.lce_norm, m.vce_norm,
            self.excitation, self.exo_torque, self._ctrl, self._qpos, self._qvel, self._limits, self._limit_law,
            self._qfrc, self._push_dof, self._bad,
        )

    def load_inputs(self, excitation: np.ndarray | None, exo_torque: np.ndarray | None) -> None:
        """Take a step's inputs, shapes checked (excitation None: keep `self.excitation`;
        exo_torque None: none), and clear the flags of bad inputs that the step sets."""
        if excitation is not None:
            self.excitation[:] = self._input("excitation", excitation, NMUSCLE)
        if exo_torque is None:
            self._torque_in[:] = 0.0
        else:
            self._torque_in[:] = self._input("exo_torque", exo_torque, NEXO)
        self._bad[:] = False

    def run_batch(self, active: np.ndarray | None, nstep: int) -> np.ndarray:
        """`nstep` MuJoCo steps of every (or every `active`) simulation, with the inputs already
        in ctrl and qfrc_applied (or computed by a control callback, the fused step); returns the
        indices whose inputs were flagged non-finite since `load_inputs`, or that diverged (see `step`)."""
        bad = self._bad
        expected_time = self._time + nstep * self.config.dt
        if active is None:
            stepped = self._all
        else:
            stepped = np.zeros(self.nsim, dtype=np.bool_)
            stepped[active] = True
        try:
            self.batch.step(active, nstep=nstep, stage=mujoco.mjtStage.mjSTAGE_VEL)
        except mujoco.batch.SimulationError as err:
            bad[np.asarray(err.ids, dtype=np.int64)] = True
        _flag_diverged(self._qpos, self._qvel, self._time, expected_time, stepped, 0.5 * self.config.dt, bad)
        self._update_contact()
        return np.flatnonzero(bad)

    def _input(self, name: str, value: np.ndarray, width: int) -> np.ndarray:
        value = np.asarray(value, dtype=np.float64)
        if value.shape != (self.nsim, width):
            raise ValueError(f"{name} must have shape (nsim, {width}) = ({self.nsim}, {width}), got {value.shape}")
        return value
