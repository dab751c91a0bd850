"""SCONE's GH2010 gait controller as data: gait states, the reflex table, named parameters, files.

What is here (the controller code in `controller.py` interprets it; nothing here runs a reflex):
- Gait states and SCONE's state-mask names (`S00111` = EarlyStance + LateStance + Liftoff).
- `ControllerDescription`: the reflexes (type, target, source, states, delay, gains) and the flat,
  named parameter vector that an optimizer varies. `GH2010` is ControllerGH2010.scone (v8) written
  as data, with the `~value<lo,hi>` initial guesses as defaults and bounds.
- `read_par`: SCONE's `.par` result files.
- YAML in ROS-parameter form: `params/reflex/*.yaml`.
- Which set a condition walks with (`reflex_set_for`, `reflex_file_for`, `reflex_params_for`): the
  set of record (`--reflex`, else the physics' `reflex`) when it is one file; when it is a
  directory of per-condition sets, `<dir>/<condition>.yaml`, else `<dir>/healthy.yaml`.
- A severity `<family>@<s>` (exo_gait.physics.impairments) walks by one rule (`severity_sets`):
  with a shared file, that file at every s; with a directory, the set of its own where there is one
  (`<family>@<s>.yaml`, or a named condition that is the same body: `short_hamstring_0.9.yaml` for
  `short_hamstring@0.9`), else the gains linearly interpolated in s between the two nearest
  severities that have a set, the family's named condition's set (`<family>.yaml`, else
  healthy.yaml) at its end severity and healthy.yaml at s = 1. Training draws s per episode and sets
  each simulation's gains from the same `SeveritySets` (exo_gait.learning.randomization).

Parameter names are SCONE's, e.g. `stance_load_threshold`, `S11111.tib_ant.KL`,
`S11111.tib_ant-soleus.KF` (target-source), `S00011.vasti-knee_angle.pos_max` (the conditional
reflex's DoF), `S11000.iliopsoas-pelvis_tilt.P0`, plus the model's `initial_load` (body weights) and
`<dof>.offset` (rad, added to the initial state) that SCONE optimizes alongside the controller.

YAML form (ROS 2 turns nested keys into dotted names, so a flat mapping under `gains` yields the
ROS parameters `gains.<SCONE name>` and the SCONE names stay readable in the file)::

    reflex_controller:
      ros__parameters:
        controller: GH2010
        source: ResultH0914Gait10.par
        gains:
          stance_load_threshold: 0.10860387
          S11111.tib_ant.KL: 1.1884167
"""
from __future__ import annotations

import math
import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

import numpy as np
import yaml

from exo_gait import resources
from exo_gait.errors import MissingInput, UserError
from exo_gait.physics.impairments import CONDITIONS, HEALTHY, parse_condition, parse_severity, severity_range
from exo_gait.physics.model import DOF_NAMES, MUSCLE_GROUPS


def params_dir() -> Path:
    """`params/reflex/` of the package's data (exo_gait.resources: the checkout or the install)."""
    return resources.data_path("params", "reflex")


def __getattr__(name: str):
    # PARAMS_DIR and HEALTHY_REFLEX are looked up when first used, so importing this module needs no data
    if name == "PARAMS_DIR":
        return params_dir()
    if name == "HEALTHY_REFLEX":
        return params_dir() / "healthy.yaml"
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")

# --------------------------------------------------------------------------------------------
# Gait states and state masks
# --------------------------------------------------------------------------------------------
STATE_NAMES = ("EarlyStance", "LateStance", "Liftoff", "Swing", "Landing")
"""SCONE's gait states; the index is the state's number and its bit in a state mask."""
EARLY_STANCE, LATE_STANCE, LIFTOFF, SWING, LANDING = range(5)
UNKNOWN_STATE = -1
"""A leg's state before the controller's first update (SCONE's UnknownState)."""

_MASK_NAME = re.compile(r"^S([01]{5})$")


def _state_index(state: str | int) -> int:
    if isinstance(state, (int, np.integer)):
        if not 0 <= state < len(STATE_NAMES):
            raise ValueError(f"gait state number {state} is out of range 0..{len(STATE_NAMES) - 1}")
        return int(state)
    try:
        return STATE_NAMES.index(state)
    except ValueError:
        raise ValueError(f"unknown gait state {state!r}; expected one of {', '.join(STATE_NAMES)}") from None


def state_mask(states: str | Iterable[str | int]) -> int:
    """Bit mask of gait states: bit i set for state i of STATE_NAMES. `states` is a list of names
    or numbers, or SCONE's space-separated string ("EarlyStance LateStance")."""
    if isinstance(states, str):
        states = states.split()
    mask = 0
    for s in states:
        mask |= 1 << _state_index(s)
    if mask == 0:
        raise ValueError("a state mask needs at least one gait state")
    return mask


def state_mask_name(states: str | Iterable[str | int]) -> str:
    """SCONE's parameter prefix of a set of states: "S" and the five bits, most significant first,
    i.e. Landing Swing Liftoff LateStance EarlyStance. `state_mask_name("EarlyStance LateStance
    Liftoff") == "S00111"`, `state_mask_name(["Swing", "Landing"]) == "S11000"`."""
    return "S" + format(state_mask(states), "05b")


def states_of_mask_name(name: str) -> tuple[str, ...]:
    """Inverse of `state_mask_name`: "S00011" -> ("EarlyStance", "LateStance"), in state order."""
    m = _MASK_NAME.match(name)
    if not m or m.group(1) == "00000":
        raise ValueError(f"{name!r} is not a state mask name; expected 'S' and five bits such as 'S00111'")
    bits = int(m.group(1), 2)
    return tuple(s for i, s in enumerate(STATE_NAMES) if bits >> i & 1)


# --------------------------------------------------------------------------------------------
# Parameters and reflexes
# --------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class ParamSpec:
    """One named parameter: its default (SCONE's initial guess), its bounds, and whether the
    .scone optimizes it (`~`)."""

    name: str
    default: float
    bounds: tuple[float, float] | None = None
    optimized: bool = True


@dataclass(frozen=True)
class Gain:
    """A reflex parameter by its short SCONE name (KL, L0, KV, V0, KF, F0, C0, KP, P0, pos_max,
    pos_min), with default and bounds; `optimized=False` is a fixed value written without `~`."""

    name: str
    default: float
    bounds: tuple[float, float] | None = (-10.0, 10.0)
    optimized: bool = True


ReflexKind = Literal["muscle", "dof", "conditional"]

MUSCLE_GAINS = ("KL", "L0", "KV", "V0", "KF", "F0", "C0")
DOF_GAINS = ("KP", "P0", "KV", "V0", "C0")
CONDITION_GAINS = ("pos_max", "pos_min")
GAIN_DEFAULTS = {"KL": 0.0, "L0": 1.0, "KV": 0.0, "V0": 0.0, "KF": 0.0, "F0": 0.0, "C0": 0.0,
                 "KP": 0.0, "P0": 0.0, "pos_max": 1e12, "pos_min": -1e12}
"""SCONE's values for reflex parameters a reflex does not name (not in the parameter vector)."""


@dataclass(frozen=True)
class Reflex:
    """One reflex of a conditional controller, for one leg side (instantiated for both legs).

    kind: "muscle" (MuscleReflex): u = C0 + KL·[l̃ − L0] + KV·[ṽ − V0]₊ + KF·[F̃ − F0], sensors of
        `source` (a muscle group, same side). "dof" (DofReflex): u = C0 + KP·(P0 − θ) + KV·(V0 − θ̇),
        θ of DoF `source`. "conditional" (ConditionalMuscleReflex): a muscle reflex whose sensory
        terms are dropped (u = C0) while the delayed `dof` is outside [pos_min, pos_max] and moving
        further out.
    target: muscle group, e.g. "vasti". source: muscle group or DoF name without side; defaults to
    target. states: active gait states. delay: sensor delay, s. gains: the named parameters.
    allow_neg_*: SCONE's clipping flags ([x]₊ where False); SCONE clips the sensory deviation
    (e.g. ṽ − V0) before the gain for muscle reflexes and the product for DoF reflexes.
    liftoff_fade: a stance reflex (states EarlyStance and/or LateStance, not Liftoff) that goes on in
        Liftoff, fading with the other leg's load, when `liftoff_fade_load` > 0 (not SCONE's).
    """

    kind: ReflexKind
    target: str
    states: tuple[str, ...]
    delay: float
    gains: tuple[Gain, ...]
    source: str | None = None
    dof: str | None = None
    allow_neg_L: bool = True
    allow_neg_V: bool = False
    allow_neg_F: bool = True
    allow_neg_P: bool = True
    allow_neg_dof_V: bool = True
    liftoff_fade: bool = False

    def __post_init__(self):
        allowed = {"muscle": MUSCLE_GAINS, "dof": DOF_GAINS, "conditional": MUSCLE_GAINS + CONDITION_GAINS}[self.kind]
        bad = [g.name for g in self.gains if g.name not in allowed]
        if bad:
            raise ValueError(f"{self.kind} reflex on {self.target} has gains {bad}; allowed: {allowed}")
        if self.target not in MUSCLE_GROUPS:
            raise ValueError(f"reflex target {self.target!r} is not a muscle group {MUSCLE_GROUPS}")
        if self.kind == "dof" and self.source_name not in _DOF_BASES:
            raise ValueError(f"DoF reflex source {self.source_name!r} is not a DoF {_DOF_BASES}")
        if self.kind != "dof" and self.source_name not in MUSCLE_GROUPS:
            raise ValueError(f"muscle reflex source {self.source_name!r} is not a muscle group")
        if self.kind == "conditional" and self.dof not in _DOF_BASES:
            raise ValueError(f"conditional reflex needs a DoF in {_DOF_BASES}, got {self.dof!r}")
        mask = state_mask(self.states)
        if self.liftoff_fade and (mask >> LIFTOFF & 1 or not mask & (1 << EARLY_STANCE | 1 << LATE_STANCE)):
            raise ValueError(f"liftoff_fade on {self.target}: only a stance reflex active outside Liftoff fades "
                             f"through it, states are {self.states}")

    @property
    def source_name(self) -> str:
        return self.source or self.target

    @property
    def mask_name(self) -> str:
        return state_mask_name(self.states)

    @property
    def par_prefix(self) -> str:
        """e.g. "S11111.tib_ant-soleus" (SCONE: target, then "-source" where it differs)."""
        name = self.target if self.source_name == self.target else f"{self.target}-{self.source_name}"
        return f"{self.mask_name}.{name}"

    def param_name(self, gain: str) -> str:
        """Full SCONE name of one of this reflex's gains; condition bounds sit under
        "<prefix>-<dof>." as in SCONE's ConditionalMuscleReflex."""
        if gain in CONDITION_GAINS:
            return f"{self.par_prefix}-{self.dof}.{gain}"
        return f"{self.par_prefix}.{gain}"


_DOF_BASES = tuple(sorted({re.sub(r"_[rl]$", "", d) for d in DOF_NAMES}))

THRESHOLD_PARAMS = (
    ParamSpec("stance_load_threshold", 0.1, (0.001, 1.0)),
    ParamSpec("swing_load_threshold", math.nan, None, optimized=False),
    ParamSpec("late_stance_threshold", 0.0, None, optimized=False),
    ParamSpec("liftoff_threshold", -1.0, None, optimized=False),
    ParamSpec("landing_threshold", 0.0, None, optimized=False),
    ParamSpec("liftoff_fade_load", 0.0, (0.0, 2.0), optimized=False),
)
"""GaitStateController parameters. Loads in body weights; positions in leg lengths.
swing_load_threshold NaN means "equal to stance_load_threshold" (SCONE's default).
liftoff_fade_load (not SCONE's; 0 = off, SCONE's switch): in Liftoff the reflexes marked
`liftoff_fade` (GH2010's vasti) go on at the fraction max(0, 1 − load / liftoff_fade_load) of their
output, load being the other leg's, so the trailing leg hands the body weight over gradually (Geyer &
Herr 2010 inhibit the trailing leg's vasti in proportion to the leading leg's load)."""

OFFSET_DOFS = tuple(d for d in DOF_NAMES if not d.endswith(("_tx", "_ty")))
MODEL_PARAMS = (ParamSpec("initial_load", 0.2, None, optimized=False),) + tuple(
    ParamSpec(f"{d}.offset", 0.0, (-0.5, 0.5)) for d in OFFSET_DOFS
)
"""Model parameters SCONE optimizes with the controller (`initial_state_offset = 0~0.01<-0.5,0.5>`,
excluding *_tx, *_ty and velocities): initial_load in body weights, offsets in rad. The
controller ignores them; the simulator uses them for the initial state."""


@dataclass(frozen=True)
class ControllerDescription:
    """A gait-state reflex controller as data: reflexes plus the named parameter vector."""

    name: str
    reflexes: tuple[Reflex, ...]
    params: tuple[ParamSpec, ...] = field(init=False)

    def __post_init__(self):
        specs = list(MODEL_PARAMS + THRESHOLD_PARAMS)
        for r in self.reflexes:
            for g in r.gains:
                specs.append(ParamSpec(r.param_name(g.name), g.default, g.bounds, g.optimized))
        names = [s.name for s in specs]
        dup = sorted({n for n in names if names.count(n) > 1})
        if dup:
            raise ValueError(f"controller {self.name} defines parameters twice: {dup}")
        object.__setattr__(self, "params", tuple(specs))

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(s.name for s in self.params)

    @property
    def optimized_names(self) -> tuple[str, ...]:
        """Names the .scone marks for optimization (`~`)."""
        return tuple(s.name for s in self.params if s.optimized)

    def index(self, name: str) -> int:
        try:
            return self.names.index(name)
        except ValueError:
            raise KeyError(self._unknown_message([name])) from None

    def defaults(self) -> np.ndarray:
        """The default parameter vector, (nparam,)."""
        return np.array([s.default for s in self.params], dtype=np.float64)

    def vector(self, values: Mapping[str, float] | None = None) -> np.ndarray:
        """Parameter vector (nparam,) from named values; unnamed parameters keep their defaults.
        Raises KeyError listing the valid names when a name is unknown."""
        values = dict(values or {})
        unknown = [n for n in values if n not in self.names]
        if unknown:
            raise KeyError(self._unknown_message(unknown))
        return np.array([float(values.get(s.name, s.default)) for s in self.params], dtype=np.float64)

    def matrix(self, values: np.ndarray, names: Sequence[str] | None = None) -> np.ndarray:
        """Parameter matrix (nsim, nparam) in this description's order from columns `values`
        (nsim, len(names)) or (len(names),) named by `names` (default: this order); missing
        columns take defaults."""
        values = np.atleast_2d(np.asarray(values, dtype=np.float64))
        if names is None:
            if values.shape[1] != len(self.params):
                raise ValueError(f"{values.shape[1]} parameter columns given, {self.name} has "
                                 f"{len(self.params)}; pass names= for a subset")
            return np.ascontiguousarray(values)
        names = list(names)
        if values.shape[1] != len(names):
            raise ValueError(f"{values.shape[1]} parameter columns but {len(names)} names")
        unknown = [n for n in names if n not in self.names]
        if unknown:
            raise KeyError(self._unknown_message(unknown))
        out = np.repeat(self.defaults()[None, :], values.shape[0], axis=0)
        for j, n in enumerate(names):
            out[:, self.names.index(n)] = values[:, j]
        return out

    def as_dict(self, vector: np.ndarray) -> dict[str, float]:
        """Named values of a parameter vector (nparam,)."""
        vector = np.asarray(vector, dtype=np.float64)
        if vector.shape != (len(self.params),):
            raise ValueError(f"expected a vector of {len(self.params)} parameters, got shape {vector.shape}")
        return {n: float(v) for n, v in zip(self.names, vector)}

    def _unknown_message(self, unknown: Iterable[str]) -> str:
        return (f"unknown {self.name} parameter(s) {list(unknown)}; valid names are: "
                + ", ".join(self.names))


def _g(name: str, default: float, lo: float = -10.0, hi: float = 10.0) -> Gain:
    return Gain(name, default, (lo, hi))


def _fixed(name: str, value: float) -> Gain:
    return Gain(name, value, None, optimized=False)


_PLACEMENT = (Gain("KV", 0.0, (-5.0, 5.0), optimized=False), Gain("V0", 1.2, (0.5, 2.0), optimized=False))
"""Gains of the swing-placement extension: KV per m/s (0 = off), V0 m/s; not in SCONE's search."""

_ALL = ("EarlyStance", "LateStance", "Liftoff", "Swing", "Landing")
_STANCE_PUSH = ("EarlyStance", "LateStance", "Liftoff")
_STANCE = ("EarlyStance", "LateStance")
_LIFTOFF = ("Liftoff",)
_SWING = ("Swing", "Landing")

GH2010 = ControllerDescription(
    name="GH2010",
    reflexes=(
        # TA stretch reflexes, all states
        Reflex("muscle", "tib_ant", _ALL, 0.020, (_g("KL", 1.1), _g("L0", 0.71, 0.0, 2.0))),
        Reflex("muscle", "tib_ant", _ALL, 0.020, (_g("KF", -0.3),), source="soleus"),
        # GAS and SOL F+ reflexes
        Reflex("muscle", "soleus", _STANCE_PUSH, 0.020, (_g("KF", 1.2),)),
        Reflex("muscle", "gastroc", _STANCE_PUSH, 0.020, (_g("KF", 1.1),)),
        # stance: F+ VAS, suppressed when the knee is beyond pos_max and extending
        Reflex("conditional", "vasti", _STANCE, 0.010,
               (_g("KF", 1.15), _g("C0", 0.09, -1.0, 1.0), _g("pos_max", -0.175, -1.0, 0.0)), dof="knee_angle",
               liftoff_fade=True),
        # stance: root (trunk) stability on pelvis tilt
        Reflex("dof", "hamstrings", _STANCE, 0.005,
               (_g("KP", 1.91), _g("KV", 0.25), _fixed("P0", -0.105), _g("C0", 0.05, -1.0, 1.0)), source="pelvis_tilt"),
        Reflex("dof", "glut_max", _STANCE, 0.005,
               (_g("KP", 1.91), _g("KV", 0.25), _fixed("P0", -0.105), _g("C0", 0.05, -1.0, 1.0)), source="pelvis_tilt"),
        Reflex("dof", "iliopsoas", _STANCE, 0.005,
               (_g("KP", -1.91), _g("KV", -0.25), _fixed("P0", -0.105), _g("C0", 0.05, -1.0, 1.0)), source="pelvis_tilt"),
        # double support (liftoff)
        Reflex("muscle", "iliopsoas", _LIFTOFF, 0.005, (_g("C0", 0.25, -1.0, 1.0),)),
        Reflex("muscle", "glut_max", _LIFTOFF, 0.005, (_g("C0", -0.25, -1.0, 1.0),)),
        # swing: HFL length reflex, trunk lean, late-swing HFL inhibition, HAM and GLU F+
        Reflex("muscle", "iliopsoas", _SWING, 0.005, (_g("KL", 0.35), _g("L0", 0.6, 0.0, 2.0))),
        Reflex("dof", "iliopsoas", _SWING, 0.005,
               (_g("KP", 1.15), _g("KV", 0.25), _g("P0", -0.105, -1.0, 1.0)), source="pelvis_tilt"),
        Reflex("muscle", "iliopsoas", _SWING, 0.005, (_g("KL", -4.0), _g("L0", 0.85, 0.0, 2.0)), source="hamstrings"),
        Reflex("muscle", "hamstrings", _SWING, 0.005, (_g("KF", 0.65),)),
        Reflex("muscle", "glut_max", _SWING, 0.005, (_g("KF", 0.4),)),
        # not SCONE's, off by default (KV = 0): swing-leg placement by forward speed (Song & Geyer 2015
        # place the swing foot by the body's speed); KV < 0 flexes the swing hip more when faster than V0
        Reflex("dof", "iliopsoas", _SWING, 0.005, _PLACEMENT, source="pelvis_tx"),
        Reflex("dof", "glut_max", _SWING, 0.005, _PLACEMENT, source="pelvis_tx"),
    ),
)
"""ControllerGH2010.scone (GH2010v8, symmetric, leg_load_sensor_delay = 0) as data, plus two
extensions that are off by default, so that a SCONE parameter set walks as in SCONE: the vasti's
`liftoff_fade` (with `liftoff_fade_load` 0) and the swing hip's speed reflexes `S11000.*-pelvis_tx`
(KV 0). `exo-gait optimize-reflex --optimize-also NAME` searches their parameters."""


# --------------------------------------------------------------------------------------------
# Files
# --------------------------------------------------------------------------------------------
def read_par(path: str | Path) -> dict[str, float]:
    """Read a SCONE `.par` file: one parameter a line, `name best [mean std]` separated by white
    space; the first number (the best individual's value) is returned. Blank lines and lines
    starting with `#` or `;` are skipped. Raises ValueError naming the file and line on a line
    that is not a name followed by one to three numbers, or on a repeated name."""
    path = Path(path)
    out: dict[str, float] = {}
    for lineno, raw in enumerate(path.read_text().splitlines(), start=1):
        line = raw.strip()
        if not line or line.startswith(("#", ";")):
            continue
        parts = line.split()
        where = f"{path}:{lineno}"
        if not 2 <= len(parts) <= 4:
            raise UserError(f"{where}: expected 'name best [mean std]', got {raw!r}")
        name = parts[0]
        try:
            nums = [float(p) for p in parts[1:]]
        except ValueError:
            raise UserError(f"{where}: values of {name!r} are not numbers: {parts[1:]}") from None
        if not all(math.isfinite(v) for v in nums):
            raise UserError(f"{where}: {name!r} has a non-finite value {parts[1:]}")
        if name in out:
            raise UserError(f"{where}: parameter {name!r} appears twice")
        out[name] = nums[0]
    return out


def write_gains_yaml(path: str | Path, values: Mapping[str, float], *, source: str = "",
                     controller: str = GH2010.name, node: str = "reflex_controller",
                     comment: str = "") -> None:
    """Write named parameters as `node: ros__parameters: {controller, source, gains: {...}}`;
    `comment` lines go on top as YAML comments."""
    body = {"controller": controller, "source": source, "gains": {k: float(v) for k, v in values.items()}}
    text = yaml.safe_dump({node: {"ros__parameters": body}}, sort_keys=False, width=120)
    header = "".join(f"# {line}\n" for line in comment.splitlines())
    Path(path).write_text(header + text)


def _ros_parameters(path: Path) -> dict:
    data = yaml.safe_load(Path(path).read_text())
    if not isinstance(data, dict) or len(data) != 1:
        raise UserError(f"{path}: expected one node key holding 'ros__parameters'")
    (node, body), = data.items()
    if not isinstance(body, dict) or "ros__parameters" not in body:
        raise UserError(f"{path}: node {node!r} has no 'ros__parameters'")
    return body["ros__parameters"]


def load_gains_yaml(path: str | Path, description: ControllerDescription = GH2010) -> dict[str, float]:
    """Named parameters from a YAML written by `write_gains_yaml`; names are checked against
    `description` (KeyError listing valid names)."""
    params = _ros_parameters(Path(path))
    gains = params.get("gains")
    if not isinstance(gains, dict):
        raise UserError(f"{path}: 'ros__parameters' has no 'gains' mapping")
    description.vector(gains)  # validates names
    return {str(k): float(v) for k, v in gains.items()}


def load_params(path: str | Path, description: ControllerDescription = GH2010) -> np.ndarray:
    """Parameter vector (nparam,) from a `.par` or `.yaml` file; missing names take defaults."""
    path = Path(path)
    if not path.is_file():
        raise MissingInput(f"{path}: no such reflex parameter file; give a .yaml or .par file, e.g. "
                           "params/reflex/healthy.yaml")
    values = read_par(path) if path.suffix == ".par" else load_gains_yaml(path, description)
    return description.vector(values)


@dataclass(frozen=True)
class InitialState:
    """Initial joint state in DOF_NAMES order: positions (9,) rad or m, velocities (9,) rad/s or m/s."""

    positions: np.ndarray
    velocities: np.ndarray

    def with_offsets(self, values: Mapping[str, float]) -> InitialState:
        """Positions plus SCONE's `<dof>.offset` entries found in `values` (other names ignored)."""
        pos = self.positions.copy()
        for i, d in enumerate(DOF_NAMES):
            pos[i] += float(values.get(f"{d}.offset", 0.0))
        return InitialState(pos, self.velocities.copy())


def load_init_state(path: str | Path | None = None) -> InitialState:
    """Read `node: ros__parameters: initial_state: {positions: {dof: value}, velocities: {dof:
    value}}` (default: the package's params/reflex/init_state_gait10.yaml); every DoF of DOF_NAMES
    must be present."""
    path = params_dir() / "init_state_gait10.yaml" if path is None else path
    params = _ros_parameters(Path(path)).get("initial_state")
    if not isinstance(params, dict):
        raise UserError(f"{path}: 'ros__parameters' has no 'initial_state' mapping")
    arrays = []
    for key in ("positions", "velocities"):
        table = params.get(key)
        if not isinstance(table, dict):
            raise UserError(f"{path}: missing '{key}' mapping")
        missing = [d for d in DOF_NAMES if d not in table]
        extra = [d for d in table if d not in DOF_NAMES]
        if missing or extra:
            raise UserError(f"{path}: {key} lacks {missing} / has unknown {extra}; expected {DOF_NAMES}")
        arrays.append(np.array([float(table[d]) for d in DOF_NAMES]))
    return InitialState(*arrays)


def _reflex_location(given: str | Path | None, physics) -> Path:
    """The reflex set of record: `given` when set, else the physics' (an existing file or directory)."""
    if given:
        path = resources.input_path(given)
    else:
        from exo_gait.physics.hyfydy import physics_products

        path = resources.input_path(physics_products(physics).reflex)
    if not path.exists():
        raise MissingInput(f"{given or path}: no such reflex parameter file; give an existing .yaml or .par file "
                           "(--reflex) or optimize one (exo-gait optimize-reflex --condition healthy --out FILE)")
    return path


def _own_set(path: Path, condition: str) -> Path:
    """In a directory of sets: `<condition>.yaml` when it exists, else healthy.yaml."""
    own = path / f"{condition}.yaml"
    if own.exists():
        return own
    healthy = path / "healthy.yaml"
    if not healthy.exists():
        raise MissingInput(f"{healthy} is missing: a directory of reflex sets needs a healthy.yaml")
    return healthy


def interpolate_params(a: np.ndarray, b: np.ndarray, w: float | np.ndarray,
                       description: ControllerDescription = GH2010) -> np.ndarray:
    """Parameter rows a + w·(b − a), rows (n, nparam) or vectors; w in [0, 1] per row. A NaN
    `swing_load_threshold` ("equal to stance_load_threshold") takes its row's stance value where
    the other side has a number, so that both mean what they say."""
    a, b = np.array(a, dtype=np.float64), np.array(b, dtype=np.float64)
    swing, stance = description.index("swing_load_threshold"), description.index("stance_load_threshold")
    for x, y in ((a, b), (b, a)):
        own = np.isnan(x[..., swing]) & ~np.isnan(y[..., swing])
        x[..., swing] = np.where(own, x[..., stance], x[..., swing])
    w = np.asarray(w, dtype=np.float64)
    return a + (w[..., None] if w.ndim else w) * (b - a)


@dataclass(frozen=True)
class SeveritySets:
    """The reflex sets of a severity family along its severities (the rule in `severity_sets`):
    `severities` (k,) ascending, the `files` at them and their parameter rows `params` (k, nparam).
    Between two severities the gains are linear in s; at one, its file's."""

    family: str
    severities: np.ndarray
    files: tuple[Path, ...]
    params: np.ndarray

    def _bracket(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Index j of the lower neighbour of each s (s in [severities[j], severities[j + 1]]) and the
        weight w in [0, 1] of the upper one."""
        lo, hi = severity_range(self.family)
        if np.any(~((lo <= s) & (s <= hi))):
            raise UserError(f"severity {s} of {self.family} is outside [{lo:g}, {hi:g}]")
        k = len(self.severities)
        if k == 1:
            return np.zeros(s.shape, dtype=np.int64), np.zeros(s.shape)
        j = np.clip(np.searchsorted(self.severities, s, side="right") - 1, 0, k - 2)
        a, b = self.severities[j], self.severities[j + 1]
        return j, (s - a) / (b - a)

    def gains(self, s: float | np.ndarray) -> np.ndarray:
        """Parameter rows (n, nparam) at severities s (n,), or (nparam,) for one s."""
        s_arr = np.atleast_1d(np.asarray(s, dtype=np.float64))
        j, w = self._bracket(s_arr)
        p = self.params
        if len(self.severities) == 1:
            out = p[j].copy()
        else:
            out = interpolate_params(p[j], p[j + 1], w)
            out[w == 0.0] = p[j[w == 0.0]]
            at_upper = w == 1.0
            out[at_upper] = p[j[at_upper] + 1]  # a neighbour's own gains, exactly
        return out if np.ndim(s) else out[0]

    def sources(self, s: float) -> tuple[tuple[Path, float], ...]:
        """The files the gains at s come from and their weights: one file (weight 1), or the two
        neighbours' (1 − w, w)."""
        [j], [w] = self._bracket(np.array([float(s)]))
        if w == 0.0 or self.files[j] == self.files[min(j + 1, len(self.files) - 1)]:
            return ((self.files[j], 1.0),)
        if w == 1.0:
            return ((self.files[j + 1], 1.0),)
        return ((self.files[j], float(1.0 - w)), (self.files[j + 1], float(w)))


def severity_sets(family: str, given: str | Path | None = None, physics=None) -> SeveritySets:
    """The sets a severity family walks with (module exo_gait.physics.impairments, `<family>@<s>`).

    The rule: when the set of record (`given`, else the physics') is one file, every severity walks
    with it. When it is a directory of per-condition sets, a severity walks with a set of its own
    where there is one: `<family>@<s>.yaml` (s read as a number: `@0.9` and `@0.90` are one), or
    the set of a named condition that is the same body (`short_hamstring_0.9.yaml` for
    `short_hamstring@0.9`); else with the gains linearly interpolated in s between the two nearest
    severities that have a set, the family's end severity having the named condition's
    (`reflex_file_for(family)`: `<family>.yaml`, else healthy.yaml) and s = 1 healthy.yaml."""
    lo, hi = severity_range(family)
    path = _reflex_location(given, physics)
    if not path.is_dir():
        return SeveritySets(family, np.array([lo]), (path,), load_params(path)[None, :])
    found: dict[float, Path] = {lo: _own_set(path, family), hi: _own_set(path, HEALTHY)}
    term = CONDITIONS[family].split("=")[0]
    for name, spec in CONDITIONS.items():  # named conditions that are a severity of the family
        file = path / f"{name}.yaml"
        if name not in (family, HEALTHY) and "+" not in spec and spec.split("=")[0] == term and file.exists():
            s = float(spec.split("=")[1])
            if lo < s < hi:
                found[s] = file
    for file in sorted(path.glob(f"{family}@*.yaml")):
        try:
            s = parse_severity(file.stem)[1]
        except UserError:
            continue  # not a severity of the family (a name parse_severity refuses)
        found[s] = file
    severities = np.array(sorted(found))
    files = tuple(found[s] for s in severities)
    return SeveritySets(family, severities, files, np.stack([load_params(f) for f in files]))


@dataclass(frozen=True)
class ReflexSet:
    """The reflex parameters a condition walks with (`reflex_set_for`): one file, or the weighted
    sum of two (an interpolated severity)."""

    condition: str
    sources: tuple[tuple[Path, float], ...]

    @property
    def interpolated(self) -> bool:
        return len(self.sources) > 1

    @property
    def file(self) -> Path:
        """The one file; a UserError for an interpolated set, which has none."""
        if self.interpolated:
            raise UserError(f"{self.condition} walks with reflex gains interpolated between {self.describe()} and "
                            f"has no file of its own; write one (e.g. {self.sources[0][0].parent}/"
                            f"{self.condition}.yaml) or give --reflex FILE")
        return self.sources[0][0]

    def params(self, description: ControllerDescription = GH2010) -> np.ndarray:
        """Parameter vector (nparam,)."""
        if not self.interpolated:
            return load_params(self.sources[0][0], description)
        (a, wa), (b, wb) = self.sources
        return interpolate_params(load_params(a, description), load_params(b, description), wb, description)

    def describe(self, name=str) -> str:
        """The file (`name(path)`), or `0.5 × A + 0.5 × B`."""
        if not self.interpolated:
            return name(self.sources[0][0])
        return " + ".join(f"{w:.4g} × {name(f)}" for f, w in self.sources)


def reflex_set_for(condition: str, given: str | Path | None = None, physics=None) -> ReflexSet:
    """The reflex set a condition walks with: `given` when set (a `--reflex` or `reflex_file`
    override), else the set of the physics (params/physics.yaml's `reflex`: the healthy set for
    every condition, as the thesis keeps it). Either may be a directory of per-condition sets:
    `<dir>/<condition>.yaml` when it exists (a patient re-optimized on that physics), else
    `<dir>/healthy.yaml` (the previous physics' adapted controllers, params/reflex/mujoco/); a
    severity `<family>@<s>` follows `severity_sets`. physics: a name, a PhysicsConfig or None (the
    default)."""
    severity = parse_severity(condition)
    parse_condition(condition)  # a clear error for a bad condition
    if severity is not None:
        return ReflexSet(condition, severity_sets(severity[0], given, physics).sources(severity[1]))
    path = _reflex_location(given, physics)
    return ReflexSet(condition, ((_own_set(path, condition) if path.is_dir() else path, 1.0),))


def reflex_params_for(condition: str, given: str | Path | None = None, physics=None) -> np.ndarray:
    """The parameter vector (nparam,) a condition walks with (`reflex_set_for`)."""
    return reflex_set_for(condition, given, physics).params()


def reflex_file_for(condition: str, given: str | Path | None = None, physics=None) -> Path:
    """The reflex parameter file a condition walks with (`reflex_set_for`); a UserError for a
    severity whose gains are interpolated, which has no file."""
    return reflex_set_for(condition, given, physics).file
