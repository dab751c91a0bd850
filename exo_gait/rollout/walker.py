"""Reflex-controlled walking: BatchSim + ReflexController over a batch of patients and gain sets.

Per physics step (dt of the physics): the controller reads the sensors of the current state and
returns the excitations; the simulator advances with them (and with the exoskeleton torques in
N·m, held over each control period by whoever calls). That step is rollout.kernel.walker_row,
fused into MuJoCo's step or run before it (Walker.advance). The RL environment, the optimizer,
evaluation and `exo-gait walk` run it; the simulator node runs its physics half (BatchSim.step,
physics_row) with the reflex controller in a node of its own.
"""
from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field

import numpy as np

from exo_gait.control.actuator import EXO_DOF, check_lags, step_rows
from exo_gait.control.reflex import ReflexController, ReflexSensors, ReflexState
from exo_gait.control.reflex_params import GH2010, InitialState, load_init_state
from exo_gait.physics.impairments import impaired_params
from exo_gait.physics.model import DOF_NAMES, EXO_TORQUE_LIMIT, MUSCLE_NAMES, leg_length
from exo_gait.physics.sim import NEXO, BatchSim, SimConfig
from exo_gait.rollout.kernel import StepScratch, step_context, walker_rows

PELVIS_TY = DOF_NAMES.index("pelvis_ty")
PELVIS_TX = DOF_NAMES.index("pelvis_tx")
INITIAL_LOAD = GH2010.index("initial_load")
OFFSETS = [(DOF_NAMES.index(d), GH2010.index(f"{d}.offset")) for d in DOF_NAMES if f"{d}.offset" in GH2010.names]


def control_every(config: SimConfig) -> int:
    """Physics steps per reflex-controller update: the physics' control step (s) in steps of dt."""
    step = config.physics.control_step
    if step <= 0.0:
        return 1
    k = int(round(step / config.dt))
    if k < 1 or abs(k * config.dt - step) > 1e-9:
        raise ValueError(f"control step {step} s must be a whole multiple of the physics step {config.dt} s")
    return k


def reflex_sensors(sim: BatchSim) -> ReflexSensors:
    """What the reflex controller senses, read from the simulator's current state."""
    m = sim.muscles
    return ReflexSensors(
        force=m.force_norm, length=m.lce_norm, velocity=m.vce_norm,
        dof_pos=sim.q, dof_vel=sim.qd, leg_load=sim.leg_load, foot_x=sim.foot_x,
    )


def state_noise(rng: np.random.Generator, n: int, std: float) -> np.ndarray:
    """Gaussian DoF-state noise (n, 2, 9): position and velocity offsets of std `std` rad and
    rad/s (m, m/s on the pelvis translations, which get none), in DOF_NAMES order."""
    noise = rng.normal(0.0, std, size=(n, 2, len(DOF_NAMES)))
    noise[:, :, [PELVIS_TX, PELVIS_TY]] = 0.0
    return noise


@dataclass(frozen=True)
class WalkConfig:
    """Episode settings of a reflex-controlled walk."""

    fall_fraction: float = 0.85  # a fall is the pelvis below this fraction of its initial height
    init_noise: float = 0.0  # rad (or rad/s): std of Gaussian noise on the initial DoF state
    sim: SimConfig = field(default_factory=SimConfig)
    delay_jitter: float = 0.0  # s: timing noise of a real-time loop, drawn anew every physics step (see Walker)
    jitter_seed: int = 0  # seed of the delay jitter
    fused: bool = True  # run the step kernel inside MuJoCo's step where it can (False: always the stepped path)


PUSH_DURATION = 0.1  # s: a push of J N·s is a horizontal force of J / PUSH_DURATION N on the pelvis


class Walker:
    """`nsim` reflex-controlled H0914 simulations, one condition and one gain row each.

    conditions: one condition or spec string per simulation (see impairments.py).
    reflex_params: (nsim, nparam) or (nparam,) in GH2010.names order, including `initial_load`
        and the `<dof>.offset` initial-state offsets.

    Perturbations (robustness tests and robust optimization):
    - delay jitter (`config.delay_jitter` = J s, j = J/dt steps): every physics step, each sensor
      delay of the controller changes by a uniform whole number of steps in [−j, j], and the
      excitations the muscles receive are those of 0..j steps before (uniform): the timing noise
      of a sensing → controller → muscle loop over a real-time graph. `set_jitter_groups(groups)`
      makes simulations of one group draw the same jitter (default: each its own).
    - pushes (`push()`): a horizontal force on the pelvis for PUSH_DURATION s.
    """

    def __init__(
        self,
        conditions: list[str],
        reflex_params: np.ndarray,
        config: WalkConfig = WalkConfig(),
        initial_state: InitialState | None = None,
    ):
        self.conditions = list(conditions)
        self.nsim = len(self.conditions)
        self.config = config
        self.sim = BatchSim(self.nsim, impaired_params(self.conditions), config.sim)
        params = np.atleast_2d(np.asarray(reflex_params, dtype=np.float64))
        self.params = np.array(np.broadcast_to(params, (self.nsim, params.shape[1])))  # its own, writable
        self.initial_state = initial_state if initial_state is not None else load_init_state()
        self.sim.reset(qpos=self.initial_state.positions)
        self.jitter_steps = int(round(config.delay_jitter / config.sim.dt))
        self.control_every = control_every(config.sim)
        """Physics steps per controller update (SCONE's fixed_control_step_size; 1: every step)."""
        if self.control_every > 1 and self.jitter_steps:
            raise ValueError("delay jitter with a fixed control step is not supported; use one or the other")
        self.controller = ReflexController(
            self.params, leg_length=leg_length(self.initial_state.positions, self.sim.model),
            dt=config.sim.dt * self.control_every, max_jitter=self.jitter_steps
        )
        self._jitter_rng = np.random.default_rng(config.jitter_seed)
        self.set_jitter_groups(np.arange(self.nsim))
        # excitations of the last jitter_steps + 1 updates, ring (j + 1, nsim, 14)
        self._recent = np.zeros((self.jitter_steps + 1, self.nsim, len(MUSCLE_NAMES)))
        self._push = np.full((self.nsim, 2), np.nan)  # start time s, force N
        self.initial_height = np.zeros(self.nsim)
        self.state: ReflexState | None = None
        self.fallen = np.zeros(self.nsim, dtype=bool)
        self.fall_time = np.full(self.nsim, np.nan)
        self._fused = None  # rollout.fused.FusedStep, made on the first advance(); False: not available
        self._scratch = StepScratch(self)

    def set_params(self, reflex_params: np.ndarray, ids=None) -> None:
        """New parameter rows for simulations `ids` (all when None): the reflex gains act from the
        next step, the initial-state offsets and initial load at their next reset."""
        ids = slice(None) if ids is None else ids
        self.params[ids] = reflex_params
        self.controller.set_params(self.params)

    def initial_qpos(
        self, ids: np.ndarray, rng: np.random.Generator | None = None, noise: np.ndarray | None = None
    ) -> tuple[np.ndarray, np.ndarray]:
        """Initial DoF positions and velocities (n, 9) of simulations `ids`: the initial state plus
        each row's offsets, optional noise, at the height where the feet carry `initial_load`.

        Noise: `noise` (2, 9) or (n, 2, 9) — position and velocity offsets, rad, rad/s — or, when
        None, Gaussian with std `config.init_noise` drawn from `rng` (none without an rng).
        pelvis_tx and pelvis_ty get no noise."""
        qpos = np.tile(self.initial_state.positions, (ids.size, 1))
        qvel = np.tile(self.initial_state.velocities, (ids.size, 1))
        for dof, col in OFFSETS:
            qpos[:, dof] += self.params[ids, col]
        if noise is None and self.config.init_noise > 0.0 and rng is not None:
            noise = state_noise(rng, ids.size, self.config.init_noise)
        if noise is not None:
            noise = np.array(np.broadcast_to(noise, (ids.size, 2, len(DOF_NAMES))))
            noise[:, :, [PELVIS_TX, PELVIS_TY]] = 0.0
            qpos += noise[:, 0]
            qvel += noise[:, 1]
        qpos[:, PELVIS_TY] = self.sim.height_for_load(qpos, self.params[ids, INITIAL_LOAD], ids)
        return qpos, qvel

    def reset(self, ids=None, rng: np.random.Generator | None = None, noise: np.ndarray | None = None) -> None:
        """Restart simulations `ids` (all when None) from their initial state (see initial_qpos
        for the noise)."""
        ids = np.arange(self.nsim) if ids is None else np.atleast_1d(np.asarray(ids, dtype=np.int64))
        qpos, qvel = self.initial_qpos(ids, rng, noise)
        self.sim.reset(ids, qpos=qpos, qvel=qvel)
        self.initial_height[ids] = qpos[:, PELVIS_TY]
        self.fallen[ids] = False
        self.fall_time[ids] = np.nan
        self._push[ids] = np.nan
        sensors = reflex_sensors(self.sim)
        if self.state is None:
            self.state = self.controller.init_state(self.nsim, sensors)
        else:
            self.controller.reset(self.state, ids, sensors)
        if self.config.sim.physics.activations_from_controller:
            # SCONE's start: the controller's first excitations become the activations, the muscles
            # are re-equilibrated with them, and the controller starts from that state
            self.sim.equilibrate_muscles(ids, self.state.excitation[ids])
            self.controller.reset(self.state, ids, reflex_sensors(self.sim))
        self._recent[:, ids] = self.state.excitation[ids]

    def set_jitter_groups(self, groups: np.ndarray) -> None:
        """(nsim,) int: simulations of one group draw the same delay jitter every step."""
        self._jitter_groups = np.asarray(groups, dtype=np.int64)
        self._ngroup = int(self._jitter_groups.max()) + 1

    def reseed_jitter(self, seed: int) -> None:
        """Restart the delay-jitter draws from `seed` (reproducible perturbations)."""
        self._jitter_rng = np.random.default_rng(seed)

    def push(self, ids, time: float | np.ndarray, impulse: float | np.ndarray) -> None:
        """Push simulations `ids` at `time` s (their simulation time) with `impulse` N·s, forward
        positive: a horizontal force of impulse / PUSH_DURATION N on the pelvis frame's origin
        for PUSH_DURATION s. A reset clears it."""
        ids = np.atleast_1d(np.asarray(ids, dtype=np.int64))
        self._push[ids, 0] = time
        self._push[ids, 1] = np.asarray(impulse, dtype=np.float64) / PUSH_DURATION

    @property
    def leg_state(self) -> np.ndarray:
        """Gait state per leg (r, l), (nsim, 2) int, STATE_NAMES index."""
        return self.state.leg_state

    def step(self, exo_torque: np.ndarray | None = None, active: np.ndarray | None = None) -> np.ndarray:
        """One physics step of every (or every `active`) simulation with the exoskeleton torques
        `exo_torque` (nsim, 4) N·m (None: none): `advance(exo_torque, 1, active)`."""
        return self.advance(exo_torque, 1, active)

    def advance(self, exo_torque: np.ndarray | None, nstep: int, active: np.ndarray | None = None,
                drive=None) -> np.ndarray:
        """`nstep` physics steps of every (or every `active`) simulation with the exoskeleton
        torques `exo_torque` (nsim, 4) N·m held: one control period. Each physics step is
        rollout.kernel.walker_row: sensing, the reflex update on its schedule (with the delay
        jitter), sanitized inputs, the push, the drive, muscles and limits, the fall test. It runs
        inside MuJoCo's step as one compiled call where it can (rollout.fused), else before each
        one-step batch call (a non-persistent batch, an unvalidated MuJoCo, another control callback
        installed): the same kernel, bit-identical. A simulation that falls mid-period goes on to
        the period's end; its fall time is still the exact physics step.

        drive: an exo_gait.control.actuator.ActuatorState between the held command and the joints
        (None or ideal: none): the kernel computes each physics step's torque through it
        (actuator.drive_row). Returns the indices of simulations that fell (or diverged)."""
        if drive is not None and drive.ideal:
            drive = None
        sim = self.sim
        if drive is None:
            sim.load_inputs(None, exo_torque)
        else:  # the drive's torque is the kernel's; the command is what it holds
            command = self._scratch.rows["drive_command"]
            command[:] = 0.0 if exo_torque is None else sim._input("exo_torque", exo_torque, NEXO)
            check_lags(drive)
            sim.load_inputs(None, None)
        sensing, late = self._draw_jitter(nstep)
        context = step_context(self, self._scratch, PUSH_DURATION, drive, sensing, late)
        fused = self._fused_step()
        diverged = fused(context, active, nstep) if fused else None
        if diverged is None:
            ids = sim._ids_all if active is None else np.ascontiguousarray(active, dtype=np.int64)
            b = sim
            for _ in range(nstep):
                walker_rows(context.array, ids, b._time, b._qpos, b._qvel, b._ctrl, b._qfrc, b._ten_length,
                            b._ten_velocity, b._xipos, b._sensordata, b._geom_xpos, b._cvel, b._subtree_com, b._xfrc)
                diverged = sim.run_batch(active, 1)
        if active is not None:  # the simulations that did not step hold their inputs
            idle = np.ones(self.nsim, dtype=bool)
            idle[active] = False
            idle = np.flatnonzero(idle)
            if idle.size:
                if drive is not None:
                    step_rows(drive, command, sim.qd[:, EXO_DOF], idle, nstep)
                    held = drive.last[idle]
                else:
                    held = sim._torque_in[idle]
                held = np.where(np.isfinite(held).all(axis=1, keepdims=True), held, 0.0)
                sim.exo_torque[idle] = np.clip(held, -EXO_TORQUE_LIMIT, EXO_TORQUE_LIMIT)
        fall_at = self._scratch.fall_at  # the first step below the fall height within the call
        below = np.isfinite(fall_at) | self.below_fall_height()
        return self._mark_falls(below, diverged, active, np.where(np.isfinite(fall_at), fall_at, sim.time))

    def _fused_step(self):
        """The FusedStep of this walker (made on first use), or False where it cannot run."""
        if self._fused is None:
            if not (self.sim.config.persistent and self.config.fused):
                self._fused = False
                return self._fused
            from exo_gait.rollout.fused import FusedStep

            try:
                self._fused = FusedStep(self)
            except RuntimeError as exc:  # another MuJoCo's mjData layout: the stepped path still works
                warnings.warn(f"{exc}; walking on the stepped path instead", stacklevel=3)
                self._fused = False
        return self._fused

    def _draw_jitter(self, nstep: int) -> tuple[np.ndarray | None, np.ndarray | None]:
        """The delay jitter of the next `nstep` physics steps, (nstep, nsim) int64 each: sensor-delay
        offsets in [−j, j] and excitation lateness in [0, j] steps, drawn per jitter group and step
        in that order (None without jitter)."""
        j = self.jitter_steps
        if j == 0:
            return None, None
        sensing = np.empty((nstep, self.nsim), dtype=np.int64)
        late = np.empty((nstep, self.nsim), dtype=np.int64)
        rng, groups = self._jitter_rng, self._jitter_groups
        for k in range(nstep):
            sensing[k] = rng.integers(-j, j + 1, size=self._ngroup)[groups]
            late[k] = rng.integers(0, j + 1, size=self._ngroup)[groups]
        return sensing, late

    def _mark_falls(self, below: np.ndarray, diverged: np.ndarray, active: np.ndarray | None,
                    time: np.ndarray) -> np.ndarray:
        """Mark as fallen the (active) simulations below the fall height (`below`, (nsim,) bool) or
        diverged (indices), at `time` (nsim,) s; returns the indices of the new falls."""
        fell = ~self.fallen & below
        fell[diverged] = True
        if active is not None:
            mask = np.zeros(self.nsim, dtype=bool)
            mask[active] = True
            fell &= mask
        new = np.flatnonzero(fell & ~self.fallen)
        self.fallen[new] = True
        self.fall_time[new] = time[new]
        return new

    def below_fall_height(self) -> np.ndarray:
        """(nsim,) bool: the pelvis is below `fall_fraction` of its initial height (a fall)."""
        return self.sim.pelvis_height < self.config.fall_fraction * self.initial_height


@dataclass
class WalkTrace:
    """What a walk recorded, every `period` s. Arrays are (nsim, T, ...) unless noted.

    t (T,) s; q, qd (nsim, T, 9) DOF_NAMES order; leg_load (nsim, T, 2) body weights;
    leg_state (nsim, T, 2) int8 STATE_NAMES index; excitation (nsim, T, 14);
    knee_limit_torque (nsim, T, 2) N·m, the soft-limit torques at the knees (r, l);
    exo_torque (nsim, T, 4) N·m, the exoskeleton torques applied (EXO_JOINTS order);
    activation (nsim, T, 14) muscle activation; fibre_length (nsim, T, 14) l_ce/l_opt;
    fibre_velocity (nsim, T, 14) v_ce/l_opt in 1/s (lengthening positive); muscle_force (nsim, T, 14)
    tendon force / F_max; grf (nsim, T, 2, 3) N per leg (r, l), world axes x forward, z up (zeros under
    MuJoCo's contact);
    fall_time (nsim,) s, NaN where the simulation did not fall; initial_height (nsim,) m.
    Samples after a fall repeat the state at the fall.
    """

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    leg_load: np.ndarray
    leg_state: np.ndarray
    excitation: np.ndarray
    knee_limit_torque: np.ndarray
    exo_torque: np.ndarray
    fall_time: np.ndarray
    initial_height: np.ndarray
    conditions: list[str]
    period: float
    activation: np.ndarray | None = None
    fibre_length: np.ndarray | None = None
    fibre_velocity: np.ndarray | None = None
    muscle_force: np.ndarray | None = None
    grf: np.ndarray | None = None
    muscle_model: str = "gh2010"  # the walk's muscle model (physics.muscle): the effort measures' fibre curves

    @property
    def fell(self) -> np.ndarray:
        return np.isfinite(self.fall_time)

    def walked_samples(self, i: int) -> int:
        """Samples of simulation i up to and including its fall (all when it did not fall), ≥ 1:
        the span every consumer (bags, evaluation, training) cuts a walk to."""
        if not self.fell[i]:
            return self.t.size
        return max(1, int(np.searchsorted(self.t, self.fall_time[i], side="right")))


def walk(
    walker: Walker,
    duration: float,
    period: float = 0.01,
    exo_policy=None,
    stop_fallen: bool = True,
    progress=None,
    control_period: float = 0.01,
    actuator=None,
    sensor_seed: int = 0,
) -> WalkTrace:
    """Run every simulation of `walker` (already reset) for `duration` s, recording every `period`.

    exo_policy: None (no exoskeleton) or a callable observation (nsim, 18) -> exo torques
        (nsim, 4) N·m, called every `control_period` s with the torques held in between.
    stop_fallen: fallen simulations stop stepping at the end of the advance() call in which they
        fell (at most one record or control period after the fall; their fall time is exact).
    progress: optional callable(seconds_simulated) for progress bars.
    actuator: the exoskeleton's drive and sensors (exo_gait.control.actuator.ActuatorConfig, None:
        ideal): the policy sees the observation with the sensors' noise (a stream seeded by
        `sensor_seed`) and its torques reach the joints through the drive, recomputed every
        physics step (inside the fused step, as the ideal one). With a drive and no policy, the
        worn device commands zero torque and its friction acts.
    """
    from exo_gait.control import actuator as drive

    sim = walker.sim
    dt = sim.config.dt
    nstep = int(round(duration / dt))
    every = max(1, int(round(period / dt)))
    control_every = max(1, int(round(control_period / dt)))
    nrec = nstep // every + 1
    knee = [DOF_NAMES.index(f"knee_angle_{s}") for s in "rl"]
    shape = (walker.nsim, nrec)
    trace = WalkTrace(
        t=np.arange(nrec) * every * dt,
        q=np.empty(shape + (9,)), qd=np.empty(shape + (9,)), leg_load=np.empty(shape + (2,)),
        leg_state=np.empty(shape + (2,), dtype=np.int8), excitation=np.empty(shape + (14,)),
        knee_limit_torque=np.empty(shape + (2,)), exo_torque=np.empty(shape + (4,)), fall_time=walker.fall_time,
        initial_height=walker.initial_height.copy(), conditions=walker.conditions, period=every * dt,
        activation=np.empty(shape + (14,)), fibre_length=np.empty(shape + (14,)), fibre_velocity=np.empty(shape + (14,)),
        muscle_force=np.empty(shape + (14,)), grf=np.empty(shape + (2, 3)), muscle_model=sim.config.physics.muscle,
    )

    def record(k: int) -> None:
        trace.q[:, k] = sim.q
        trace.qd[:, k] = sim.qd
        trace.leg_load[:, k] = sim.leg_load
        trace.leg_state[:, k] = walker.leg_state
        trace.excitation[:, k] = sim.excitation
        trace.knee_limit_torque[:, k] = sim.joint_limit_torque[:, knee]
        trace.exo_torque[:, k] = sim.exo_torque
        muscles = sim.muscles
        trace.activation[:, k] = muscles.state.act
        trace.fibre_length[:, k] = muscles.lce_norm
        trace.fibre_velocity[:, k] = muscles.vce_norm
        trace.muscle_force[:, k] = muscles.force_norm
        trace.grf[:, k] = sim.grf

    record(0)
    action = None
    active = None
    chunk = math.gcd(every, control_every)  # physics steps per Walker.advance call
    device = drive.load_actuator(actuator)
    state = None if device.ideal_drive else drive.init_state(device, walker.nsim, dt)
    sensor_rng = None if device.noiseless else np.random.default_rng(sensor_seed)
    step = 0
    while step < nstep:
        if exo_policy is not None and step % control_every == 0:
            action = exo_policy(drive.observe(device, sim.observation, sensor_rng))
        n = min(chunk, nstep - step)
        drive.advance(walker, state, action, n, active)
        step += n
        if stop_fallen and walker.fallen.any():
            if walker.fallen.all():
                for k in range(-(-step // every), nrec):  # the rest repeat the final state
                    record(k)
                break
            active = np.flatnonzero(~walker.fallen)
        if step % every == 0:
            record(step // every)
        if progress is not None and step // 1000 > (step - n) // 1000:
            progress(step * dt)
    trace.fall_time = walker.fall_time.copy()
    return trace
