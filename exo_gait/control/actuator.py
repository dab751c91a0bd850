"""The exoskeleton's drive and sensors between the policy and the joints (ROS-free, batched).

A real hip–knee exoskeleton does not apply the torque a policy asks for at once, nor does the
policy see the joints exactly. `ActuatorConfig` describes a device, per joint (EXO_JOINTS order:
hip_r, knee_r, hip_l, knee_l), as arrays (nsim, 4):

- command latency `latency_s` (0–0.03 s): a command reaches the drive round(latency / dt) physics
  steps later (a ring buffer of commands);
- torque bandwidth `bandwidth_hz` (first-order lag of the drive's torque loop; 0 or None: ideal):
  τ ← τ + (1 − exp(−2π f dt))·(τ_cmd − τ), so a step reaches 63 % after 1/(2π f) s;
- torque-rate limit `rate_limit_nm_per_s` (None: none): |Δτ| ≤ rate·dt per physics step;
- drive friction (transparency): `viscous_nm_s_per_rad`·q̇ + `coulomb_nm`·tanh(q̇ / coulomb_velocity_rad_s),
  opposing the joint velocity, added to the drive torque (a worn, unpowered device resists too);
- sensor noise on what the policy sees (`observe`): Gaussian, std `angle_noise_rad` and
  `velocity_noise_rad_s` on the joint encoders (hips, knees, ankles), `imu_tilt_noise_rad` and
  `imu_rate_noise_rad_s` on the pelvis IMU (pelvis_tilt and its rate); the pelvis translations of
  the full observation, which no device measures, get none.

`ActuatorConfig()` is ideal: the identity, the thesis's setting. Every consumer keeps its ideal path
unchanged then (the training env's fused 10 ms step, `walk`, the simulator node), bit for bit.

State is explicit (`ActuatorState`): `init_state(config, nsim, dt)`, `reset(state, ids)`,
`step(state, command, joint_velocity, dt) -> applied torque`, called once per physics step so that
latency, bandwidth and rate limit act inside the policy's 10 ms hold; `advance(walker, state,
command, nstep)` runs a Walker through it. The state holds the drive's parameters per simulation
(rows), so one batch may hold many devices (domain randomization draws them:
exo_gait.learning.randomization.RandomizedDrive), and one compiled function, `drive_row`, is the
drive of one simulation for one physics step: `step` calls it for every row, and the walker's step
kernel (exo_gait.rollout.kernel) calls it in every physics step, so a control period through a
drive runs as one compiled call as the ideal one does. `observe(config, obs, rng)` adds the sensor noise
to the 18-d full observation (exo_gait.physics.sim.observation), before a device observation
selects its columns (exo_gait.control.observation).

Devices are YAML files of ActuatorConfig fields (params/actuator/*.yaml), loaded by
`load_actuator(spec)`: "" or "ideal" (ideal), a name of params/actuator/, a path, a mapping, or a config.
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from pathlib import Path

import numba as nb
import numpy as np

from exo_gait.physics.model import DOF_NAMES, EXO_JOINTS, EXO_TORQUE_LIMIT

N_EXO = len(EXO_JOINTS)
EXO_DOF = np.array([DOF_NAMES.index(j) for j in EXO_JOINTS])
"""DoF index (DOF_NAMES) of each exo joint: what `step` reads the joint velocity from (sim.qd[:, EXO_DOF])."""
MAX_LATENCY = 0.03  # s
NDOF = len(DOF_NAMES)
_ENCODER_DOF = [DOF_NAMES.index(d) for d in DOF_NAMES if d.startswith(("hip_", "knee_", "ankle_"))]
_IMU_DOF = DOF_NAMES.index("pelvis_tilt")
# the drive's parameters per simulation: columns of ActuatorState.params
P_GAIN, P_CAP, P_VISCOUS, P_COULOMB, P_COULOMB_VELOCITY, P_TORQUE_LIMIT = range(6)
N_DRIVE_PARAMS = 6


@dataclass(frozen=True)
class ActuatorConfig:
    """A device's drive and sensors (module docstring); the defaults are ideal."""

    latency_s: float = 0.0  # s, 0–0.03: command → drive delay
    bandwidth_hz: float | None = None  # Hz: first-order torque lag; 0 or None = ideal
    rate_limit_nm_per_s: float | None = None  # N·m/s: torque-rate limit; None = none
    angle_noise_rad: float = 0.0  # rad: std of the joint-encoder angle noise the policy sees
    velocity_noise_rad_s: float = 0.0  # rad/s: std of the joint-velocity noise the policy sees
    imu_tilt_noise_rad: float = 0.0  # rad: std of the pelvis IMU's tilt noise
    imu_rate_noise_rad_s: float = 0.0  # rad/s: std of the pelvis IMU's rate noise
    viscous_nm_s_per_rad: float = 0.0  # N·m·s/rad: drive friction opposing q̇
    coulomb_nm: float = 0.0  # N·m: drive Coulomb friction opposing q̇
    coulomb_velocity_rad_s: float = 0.05  # rad/s: the Coulomb term is coulomb_nm·tanh(q̇ / this)
    torque_limit: float = EXO_TORQUE_LIMIT  # N·m: the motors' ±clamp of the applied torque

    def __post_init__(self):
        def check(name, value, lo=0.0, hi=math.inf, none_ok=False):
            if value is None and none_ok:
                return
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not (lo <= value <= hi):
                raise ValueError(f"actuator {name} is {value!r}; expected a number in [{lo}, {hi}]"
                                 + (" or null" if none_ok else ""))
        check("latency_s", self.latency_s, 0.0, MAX_LATENCY)
        check("bandwidth_hz", self.bandwidth_hz, none_ok=True)
        check("rate_limit_nm_per_s", self.rate_limit_nm_per_s, none_ok=True)
        if self.rate_limit_nm_per_s is not None and self.rate_limit_nm_per_s <= 0:
            raise ValueError(f"actuator rate_limit_nm_per_s is {self.rate_limit_nm_per_s}; expected > 0 or null (none)")
        for name in ("angle_noise_rad", "velocity_noise_rad_s", "imu_tilt_noise_rad", "imu_rate_noise_rad_s",
                     "viscous_nm_s_per_rad", "coulomb_nm"):
            check(name, getattr(self, name))
        if not self.coulomb_velocity_rad_s > 0:
            raise ValueError(f"actuator coulomb_velocity_rad_s is {self.coulomb_velocity_rad_s!r}; expected > 0")
        if not self.torque_limit > 0:
            raise ValueError(f"actuator torque_limit is {self.torque_limit!r}; expected > 0 N·m")

    @property
    def ideal_drive(self) -> bool:
        """The drive is the identity: no latency, lag, rate limit or friction (the clamp is the physics')."""
        return (self.latency_s == 0.0 and not self.bandwidth_hz and self.rate_limit_nm_per_s is None
                and self.viscous_nm_s_per_rad == 0.0 and self.coulomb_nm == 0.0
                and self.torque_limit == EXO_TORQUE_LIMIT)

    @property
    def noiseless(self) -> bool:
        return (self.angle_noise_rad == 0.0 and self.velocity_noise_rad_s == 0.0
                and self.imu_tilt_noise_rad == 0.0 and self.imu_rate_noise_rad_s == 0.0)

    @property
    def ideal(self) -> bool:
        """Drive and sensors ideal: ActuatorConfig() — the thesis's setting."""
        return self.ideal_drive and self.noiseless

    def latency_steps(self, dt: float) -> int:
        """Physics steps of command latency at step dt (s)."""
        return int(round(self.latency_s / dt))

    def noise_std(self) -> np.ndarray:
        """(18,) std of the noise `observe` adds to each column of the full observation."""
        std = np.zeros(2 * NDOF)
        std[_ENCODER_DOF] = self.angle_noise_rad
        std[NDOF + np.array(_ENCODER_DOF)] = self.velocity_noise_rad_s
        std[_IMU_DOF] = self.imu_tilt_noise_rad
        std[NDOF + _IMU_DOF] = self.imu_rate_noise_rad_s
        return std


IDEAL = ActuatorConfig()


@dataclass
class ActuatorState:
    """The drive of a batch, each simulation (row) with parameters of its own.

    Parameters: `lag` (nsim,) int, physics steps of command latency; `params` (nsim, N_DRIVE_PARAMS),
    by column (also by name, views of the columns: `gain`, `cap`, `viscous`, `coulomb`,
    `coulomb_velocity`, `torque_limit`): the first-order lag's gain per physics step
    1 − exp(−2π f dt) (0: no lag), the rate limit in N·m per physics step (inf: none), viscous
    friction N·m·s/rad, Coulomb friction N·m, its velocity scale rad/s, the ±clamp N·m.
    State: `ring` (nsim, M, 4) the last M commands of each simulation (M > every lag), `head` (nsim,)
    the slot of its next one, `filtered` (nsim, 4) the drive's torque after lag and rate limit,
    `last` (nsim, 4) the torque last applied (with friction, clamped), N·m.
    `ideal`: the drive is the identity (ActuatorConfig.ideal_drive): `step` returns the command and
    `advance` is the Walker's own."""

    config: ActuatorConfig
    dt: float
    ring: np.ndarray
    head: np.ndarray
    lag: np.ndarray
    params: np.ndarray
    filtered: np.ndarray
    last: np.ndarray
    ideal: bool

    @property
    def nsim(self) -> int:
        return self.filtered.shape[0]

    gain = property(lambda self: self.params[:, P_GAIN], doc="(nsim,) the lag's gain per physics step (0: no lag).")
    cap = property(lambda self: self.params[:, P_CAP], doc="(nsim,) N·m per physics step: the rate limit (inf: none).")
    viscous = property(lambda self: self.params[:, P_VISCOUS], doc="(nsim,) N·m·s/rad: viscous friction.")
    coulomb = property(lambda self: self.params[:, P_COULOMB], doc="(nsim,) N·m: Coulomb friction.")
    coulomb_velocity = property(lambda self: self.params[:, P_COULOMB_VELOCITY],
                                doc="(nsim,) rad/s: the Coulomb term's tanh velocity scale.")
    torque_limit = property(lambda self: self.params[:, P_TORQUE_LIMIT], doc="(nsim,) N·m: the ±clamp.")


def lag_gain(bandwidth_hz, dt: float) -> np.ndarray:
    """The first-order lag's gain per physics step of dt (s), 1 − exp(−2π f dt), for a bandwidth f
    (Hz; a number or an array; 0 or None: no lag, gain 0)."""
    f = np.atleast_1d(np.asarray(0.0 if bandwidth_hz is None else bandwidth_hz, dtype=np.float64))
    return np.array([1.0 - math.exp(-2.0 * math.pi * x * dt) if x > 0 else 0.0 for x in f])


def init_state(config: ActuatorConfig, nsim: int, dt: float, max_latency_s: float | None = None) -> ActuatorState:
    """A drive at rest (no command in flight, zero torque) for `nsim` simulations at physics step dt
    (s), every one with `config`'s parameters; its rings hold the commands of `max_latency_s`
    (s; None: the config's latency), so the rows' latencies may be set up to that later."""
    steps = config.latency_steps(dt)
    most = steps if max_latency_s is None else max(steps, int(round(max_latency_s / dt)))
    params = np.empty((nsim, N_DRIVE_PARAMS))
    params[:, P_GAIN] = lag_gain(config.bandwidth_hz, dt)[0]
    rate = config.rate_limit_nm_per_s
    params[:, P_CAP] = math.inf if rate is None else rate * dt
    params[:, P_VISCOUS] = config.viscous_nm_s_per_rad
    params[:, P_COULOMB] = config.coulomb_nm
    params[:, P_COULOMB_VELOCITY] = config.coulomb_velocity_rad_s
    params[:, P_TORQUE_LIMIT] = config.torque_limit
    return ActuatorState(config, float(dt), np.zeros((nsim, most + 1, N_EXO)), np.zeros(nsim, dtype=np.int64),
                         np.full(nsim, steps, dtype=np.int64), params, np.zeros((nsim, N_EXO)),
                         np.zeros((nsim, N_EXO)), config.ideal_drive)


def reset(state: ActuatorState, ids=None) -> None:
    """Restart the drive of simulations `ids` (all when None): nothing in flight, zero torque."""
    ids = slice(None) if ids is None else np.atleast_1d(np.asarray(ids, dtype=np.int64))
    state.ring[ids] = 0.0
    state.filtered[ids] = 0.0
    state.last[ids] = 0.0


@nb.njit(cache=True)
def _clip(x, lo, hi):
    """np.clip of one float: NaN in x or in a bound comes out NaN, as numpy's."""
    if x != x:
        return x
    x = x if x > lo else lo
    if x != x:
        return x
    return x if x < hi else hi


@nb.njit(cache=True)
def drive_row(command, velocity, ring, head, lag, params, filtered, applied):
    """One physics step of one simulation's drive: `command` (4,) N·m as the policy sent it,
    `velocity` (4,) rad/s of the exo joints now; its state `ring` (M, 4) with next slot `head`,
    `filtered` (4,), its latency `lag` (physics steps, < M) and parameters `params`
    (N_DRIVE_PARAMS,). Order: latency (the command of `lag` steps ago), first-order lag and rate
    limit of the drive's torque, friction, the ±torque_limit clamp. Writes the torque applied over
    this step into `applied` (4,) and the drive's into `filtered`; returns the ring's next slot.
    Allocates nothing (the fused step calls it inside MuJoCo's step)."""
    m = ring.shape[0]
    for j in range(command.shape[0]):
        ring[head, j] = command[j]
    source = (head - lag) % m
    gain, cap = params[P_GAIN], params[P_CAP]
    viscous, coulomb = params[P_VISCOUS], params[P_COULOMB]
    scale, limit = params[P_COULOMB_VELOCITY], params[P_TORQUE_LIMIT]
    friction = viscous != 0.0 or coulomb != 0.0
    for j in range(command.shape[0]):
        target = ring[source, j]
        previous = filtered[j]
        desired = previous + gain * (target - previous) if gain > 0.0 else target
        if cap < math.inf:
            desired = _clip(desired, previous - cap, previous + cap)
        filtered[j] = desired
        torque = desired
        if friction:
            v = velocity[j]
            torque = torque - viscous * v - coulomb * math.tanh(v / scale)
        applied[j] = _clip(torque, -limit, limit)
    return (head + 1) % m


@nb.njit(cache=True)
def _drive_rows(ids, nstep, command, velocity, ring, head, lag, params, filtered, last):
    """`nstep` physics steps of drive_row for each simulation of `ids`, the command and velocity
    (nsim, 4) held."""
    for i in ids:
        for _ in range(nstep):
            head[i] = drive_row(command[i], velocity[i], ring[i], head[i], lag[i], params[i], filtered[i], last[i])


def check_lags(state: ActuatorState) -> None:
    """Every row's latency fits its ring (ValueError otherwise, saying how to make one that holds it)."""
    if state.lag.min() < 0 or state.lag.max() >= state.ring.shape[1]:
        raise ValueError(f"actuator latencies of {state.lag.min()}..{state.lag.max()} physics steps; its rings hold "
                         f"0..{state.ring.shape[1] - 1}: make the state with init_state(..., max_latency_s)")


def step_rows(state: ActuatorState, command: np.ndarray | None, joint_velocity: np.ndarray, ids: np.ndarray,
              nstep: int = 1) -> None:
    """`nstep` physics steps of the drive of simulations `ids` with `command` and `joint_velocity`
    (nsim, 4) held (the applied torque into `state.last`): the drive of simulations that do not
    move (a fused step's inactive ones)."""
    check_lags(state)
    n = state.nsim
    command = np.zeros((n, N_EXO)) if command is None else np.ascontiguousarray(command, dtype=np.float64)
    _drive_rows(np.asarray(ids, dtype=np.int64), int(nstep), command,
                np.ascontiguousarray(joint_velocity, dtype=np.float64), state.ring, state.head, state.lag,
                state.params, state.filtered, state.last)


def step(state: ActuatorState, command: np.ndarray | None, joint_velocity: np.ndarray, dt: float) -> np.ndarray:
    """One physics step of the drive: `command` (nsim, 4) N·m (None: zero) as the policy sent it,
    `joint_velocity` (nsim, 4) rad/s of the exo joints now; returns the torque applied over this
    step (nsim, 4) N·m (a copy of `state.last`), drive_row of every simulation. An ideal drive
    returns `command` itself."""
    if abs(dt - state.dt) > 1e-12:
        raise ValueError(f"actuator step dt {dt} s differs from the state's {state.dt} s; make the state with init_state")
    n = state.nsim
    command = np.zeros((n, N_EXO)) if command is None else np.asarray(command, dtype=np.float64)
    if state.ideal:  # the identity (the physics clamps to the motors' range)
        state.filtered[:] = command
        state.last[:] = command
        return command
    step_rows(state, command, joint_velocity, np.arange(n))
    return state.last.copy()


def friction_torque(config: ActuatorConfig, joint_velocity: np.ndarray) -> np.ndarray:
    """The drive's friction torque (N·m) at `joint_velocity` (rad/s): opposes it."""
    v = np.asarray(joint_velocity, dtype=np.float64)
    return -config.viscous_nm_s_per_rad * v - config.coulomb_nm * np.tanh(v / config.coulomb_velocity_rad_s)


def observe(config: ActuatorConfig, obs: np.ndarray, rng: np.random.Generator | None) -> np.ndarray:
    """The full observation (n, 18) as the device's sensors report it: plus Gaussian noise of
    `config.noise_std()` per column, drawn from `rng` (all 18 columns drawn, so the stream does not
    depend on which are noisy). Noiseless config (or no rng): `obs` itself, unchanged."""
    if config.noiseless or rng is None:
        return obs
    obs = np.asarray(obs, dtype=np.float64)
    return obs + rng.normal(size=obs.shape) * config.noise_std()


def advance(walker, state: ActuatorState | None, command: np.ndarray | None, nstep: int,
            active: np.ndarray | None = None) -> np.ndarray:
    """`nstep` physics steps of `walker` (exo_gait.rollout.walker.Walker) with the policy's
    `command` (nsim, 4) N·m held and the drive in between: `walker.advance(command, nstep, active,
    drive=state)`, one compiled call (the fused path) wherever the walker has it, with the drive's
    torque of every physics step; with an ideal drive (or no state) `walker.advance(command, nstep,
    active)` itself. Bit-identical to `advance_by_steps`. Returns the indices of simulations that fell."""
    if state is None or state.ideal:
        return walker.advance(command, nstep, active)
    return walker.advance(command, nstep, active, drive=state)


def advance_by_steps(walker, state: ActuatorState, command: np.ndarray | None, nstep: int,
                     active: np.ndarray | None = None) -> np.ndarray:
    """`advance` one physics step at a time: `step` of the drive, then one `walker.advance` with its
    torque: the drive outside the walker's step kernel, the reference the kernel's drive is
    checked against (tests/test_fused.py)."""
    sim = walker.sim
    dt = sim.config.dt
    fell = []
    for _ in range(nstep):
        torque = step(state, command, sim.qd[:, EXO_DOF], dt)
        fell.append(walker.advance(torque, 1, active))
    return np.concatenate(fell) if fell else np.zeros(0, dtype=np.int64)


def actuator_dir() -> Path:
    """params/actuator/ of the package's data (the checkout, else the installed share)."""
    from exo_gait import resources

    return resources.data_path("params", "actuator", must_exist=False)


def load_actuator(spec=None) -> ActuatorConfig:
    """The ActuatorConfig of `spec`: None, "" or "ideal" (ideal); a config; a mapping of its fields;
    a name of params/actuator/ ("realistic"); or a YAML file of its fields (the working
    directory's, else the package's). Unknown fields are errors naming them."""
    if spec is None or isinstance(spec, ActuatorConfig):
        return spec or IDEAL
    if isinstance(spec, dict):
        return _from_mapping(spec, "actuator")
    text = str(spec).strip()
    if text in ("", "ideal"):
        return IDEAL
    import yaml

    from exo_gait import resources
    from exo_gait.errors import MissingInput

    named = actuator_dir() / f"{text}.yaml"
    path = named if "/" not in text and not text.endswith((".yaml", ".yml")) and named.is_file() \
        else resources.input_path(text)
    if not path.is_file():
        known = sorted(p.stem for p in actuator_dir().glob("*.yaml"))
        raise MissingInput(f"actuator {text!r}: no such file or name; give a YAML of ActuatorConfig fields "
                           f"or one of params/actuator/ {known} ('' = ideal)")
    data = yaml.safe_load(path.read_text()) or {}
    return _from_mapping(data, str(path))


def _from_mapping(data, where: str) -> ActuatorConfig:
    from exo_gait.errors import UserError

    if not isinstance(data, dict):
        raise UserError(f"{where}: expected a mapping of ActuatorConfig fields")
    known = set(ActuatorConfig.__dataclass_fields__)
    unknown = sorted(set(data) - known)
    if unknown:
        raise UserError(f"{where}: unknown actuator field(s) {unknown}; known: {sorted(known)}")
    try:
        return ActuatorConfig(**data)
    except (TypeError, ValueError) as exc:
        raise UserError(f"{where}: {exc}") from None


def describe(config: ActuatorConfig) -> dict | str:
    """How records name a device: "ideal", else its fields."""
    return "ideal" if config.ideal else asdict(config)
