"""Domain randomization of the device and the patient: per simulation, re-drawn at each reset.

A policy trained on one drive and one patient learns that drive's delay and that patient's
muscles. `RandomizeConfig` (`EnvConfig.randomize`) gives ranges instead; the environment draws a
value per simulation, uniformly within each range, every time that simulation's episode starts
(`ExoEnv.reset` and every auto-reset), from a stream of its own (seed [env seed, 32]), so the
initial-state noise and the sensor noise draw what they draw without it.

Device (around `EnvConfig.actuator`, exo_gait.control.actuator; a range left out keeps the
actuator's own value):

- `latency_s` [lo, hi] s (within 0–0.03): the command latency, rounded to physics steps;
- `bandwidth_hz` [lo, hi] Hz: the drive's first-order torque bandwidth;
- `rate_limit_nm_per_s` [lo, hi] N·m/s: the torque-rate limit;
- `noise_scale` [lo, hi]: a factor on every sensor-noise std of the actuator (encoders and IMU);
- `friction_scale` [lo, hi]: a factor on the drive's viscous and Coulomb friction.

Patient (around the condition's muscle parameters, exo_gait.physics.impairments): `fmax` and `lopt`
are relative half-widths, F_max × U(1 − fmax, 1 + fmax) and l_opt × U(1 − lopt, 1 + lopt) of the
condition's values (short_hamstring's hamstrings vary around 0.8 l_opt). `muscle_draw` "group"
(the default) draws one factor per muscle group, the same on both sides (7 per field), as a
condition names its muscles (exo_gait.physics.impairments: a group, both sides); "muscle" one per
muscle, the two sides apart (14 per field). Per muscle is the harsher: the left-right asymmetry
it adds topples the reflex gait more (docs/learning.md, "Wearable").

Severity (exo_gait.physics.impairments, `<family>@<s>`): `severity` maps a family to a range,
`{short_hamstring: [0.8, 1.0], weak_hamstring: [0.2, 1.0], weak_iliopsoas: [0.5, 1.0]}` (within the
family's severities); a simulation whose condition (`EnvConfig.conditions` entry) is a family named
there draws s ~ U(lo, hi) at each episode start, from a stream of its own (seed [env seed, 34], so
the other draws draw what they draw without it), and walks that episode as `<family>@<s>`: its
muscles' centre is the family's body at s (the `fmax`/`lopt` factors then act around it) and its
reflex gains are the set of that severity (exo_gait.control.reflex_params.severity_sets: the shared
file, or a directory's sets interpolated in s). `severity` (nsim,) holds each simulation's current
s (NaN where none is drawn). Other simulations keep their condition.

`RandomizeConfig()` randomizes nothing: the environment then is the one without it, bit for bit.

The drive with per-simulation parameters is `RandomizedDrive`: an exo_gait.control.actuator
ActuatorState whose per-simulation parameters it draws; the drive itself is the actuator's
(`drive_row`, on the fused path as every drive), so with every range a single point it applies what
the actuator applies.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from exo_gait.control.actuator import MAX_LATENCY, ActuatorConfig, ActuatorState, init_state, lag_gain
from exo_gait.errors import UserError
from exo_gait.physics.impairments import SEVERITY_FAMILIES, parse_condition, severity_range
from exo_gait.physics.model import MUSCLE_GROUPS, MUSCLE_NAMES
from exo_gait.physics.muscles import MuscleParams

DEVICE_RANGES = ("latency_s", "bandwidth_hz", "rate_limit_nm_per_s", "noise_scale", "friction_scale")
MUSCLE_DRAWS = ("muscle", "group")
GROUP_OF = np.array([MUSCLE_GROUPS.index(n.rsplit("_", 1)[0]) for n in MUSCLE_NAMES])
"""(14,) the MUSCLE_GROUPS index of each muscle (MUSCLE_NAMES order)."""


def muscle_factors(rng: np.random.Generator, n: int, half_width: float, draw: str = "group") -> np.ndarray:
    """(n, 14) factors U(1 − half_width, 1 + half_width) in MUSCLE_NAMES order: one per muscle group,
    both sides alike (`draw` "group"), or one per muscle ("muscle")."""
    if draw == "group":
        return rng.uniform(1.0 - half_width, 1.0 + half_width, (n, len(MUSCLE_GROUPS)))[:, GROUP_OF]
    return rng.uniform(1.0 - half_width, 1.0 + half_width, (n, len(MUSCLE_NAMES)))


@dataclass(frozen=True)
class RandomizeConfig:
    """Ranges of the per-simulation draws (module docstring); the defaults randomize nothing."""

    latency_s: tuple[float, float] | None = None  # s, [lo, hi] within 0–0.03: command latency (None: the actuator's)
    bandwidth_hz: tuple[float, float] | None = None  # Hz, [lo, hi] > 0: torque bandwidth (None: the actuator's)
    rate_limit_nm_per_s: tuple[float, float] | None = None  # N·m/s, [lo, hi] > 0: torque-rate limit (None: the actuator's)
    noise_scale: tuple[float, float] | None = None  # [lo, hi] ≥ 0: factor on the actuator's sensor-noise stds
    friction_scale: tuple[float, float] | None = None  # [lo, hi] ≥ 0: factor on the actuator's viscous and Coulomb friction
    fmax: float = 0.0  # relative half-width in [0, 1): F_max × U(1 − fmax, 1 + fmax) around the condition's
    lopt: float = 0.0  # relative half-width in [0, 1): l_opt × U(1 − lopt, 1 + lopt) around the condition's
    muscle_draw: str = "group"  # "group": a factor per muscle group, both sides alike | "muscle": per muscle, sides apart
    severity: dict[str, tuple[float, float]] | None = None  # family -> [lo, hi]: s ~ U(lo, hi) per episode (None: fixed)

    def __post_init__(self):
        bounds = {"latency_s": (0.0, MAX_LATENCY), "bandwidth_hz": (0.0, math.inf),
                  "rate_limit_nm_per_s": (0.0, math.inf), "noise_scale": (0.0, math.inf),
                  "friction_scale": (0.0, math.inf)}
        for name in DEVICE_RANGES:
            value = getattr(self, name)
            if value is None:
                continue
            lo, hi = bounds[name]
            positive = name in ("bandwidth_hz", "rate_limit_nm_per_s")
            ok = (isinstance(value, (tuple, list)) and len(value) == 2
                  and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value)
                  and lo <= value[0] <= value[1] <= hi and (value[0] > 0 or not positive))
            if not ok:
                raise UserError(f"randomize.{name} is {value!r}; expected [lo, hi] with {lo:g} "
                                f"{'<' if positive else '<='} lo <= hi <= {hi:g}, or null (the actuator's own)")
        for name in ("fmax", "lopt"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0.0 <= value < 1.0:
                raise UserError(f"randomize.{name} is {value!r}; expected a relative half-width in [0, 1), "
                                "e.g. 0.1 for ±10 %")
        if self.muscle_draw not in MUSCLE_DRAWS:
            raise UserError(f"randomize.muscle_draw is {self.muscle_draw!r}; expected one of {list(MUSCLE_DRAWS)}")
        if self.severity is not None:
            valid = ", ".join(f"{f}: [lo, hi] within [{severity_range(f)[0]:g}, 1]" for f in SEVERITY_FAMILIES)
            if not isinstance(self.severity, dict):
                raise UserError(f"randomize.severity is {self.severity!r}; expected a mapping {{{valid}}}")
            for family, value in self.severity.items():
                if family not in SEVERITY_FAMILIES:
                    raise UserError(f"randomize.severity names {family!r}, not a severity family; valid: {valid}")
                lo, hi = severity_range(family)
                ok = (isinstance(value, (tuple, list)) and len(value) == 2
                      and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value)
                      and lo <= value[0] <= value[1] <= hi)
                if not ok:
                    raise UserError(f"randomize.severity.{family} is {value!r}; expected [lo, hi] with "
                                    f"{lo:g} <= lo <= hi <= {hi:g}")

    @property
    def device(self) -> bool:
        """Whether any device parameter is drawn."""
        return any(getattr(self, name) is not None for name in DEVICE_RANGES)

    @property
    def drive(self) -> bool:
        """Whether a parameter of the drive (not the sensors) is drawn."""
        return any(getattr(self, n) is not None for n in ("latency_s", "bandwidth_hz", "rate_limit_nm_per_s",
                                                          "friction_scale"))

    @property
    def patient(self) -> bool:
        """Whether muscle parameters are drawn."""
        return self.fmax > 0.0 or self.lopt > 0.0

    @property
    def severities(self) -> bool:
        """Whether a severity is drawn."""
        return bool(self.severity)

    @property
    def enabled(self) -> bool:
        return self.device or self.patient or self.severities


def check_against(config: RandomizeConfig, actuator: ActuatorConfig) -> None:
    """A factor on something the actuator has none of draws nothing: refused, saying what to do."""
    if config.noise_scale is not None and actuator.noiseless:
        raise UserError("randomize.noise_scale scales the actuator's sensor noise, and env.actuator has none; "
                        "set env.actuator (e.g. realistic) or drop randomize.noise_scale")
    if config.friction_scale is not None and not (actuator.viscous_nm_s_per_rad or actuator.coulomb_nm):
        raise UserError("randomize.friction_scale scales the actuator's drive friction, and env.actuator has none; "
                        "set env.actuator (e.g. realistic) or drop randomize.friction_scale")


class RandomizedDrive:
    """The drive of `nsim` simulations with parameters of their own: `state`, an ActuatorState
    (exo_gait.control.actuator) whose rows `draw` sets (`lag`, `gain`, `cap`, `viscous`, `coulomb`);
    its rings hold the config's longest latency. Until the first draw every simulation has the
    actuator's own parameters."""

    def __init__(self, actuator: ActuatorConfig, config: RandomizeConfig, nsim: int, dt: float):
        self.actuator, self.config, self.dt, self.nsim = actuator, config, float(dt), int(nsim)
        most = config.latency_s[1] if config.latency_s is not None else actuator.latency_s
        self.state: ActuatorState = init_state(actuator, nsim, dt, max_latency_s=most)
        self.state.ideal = False  # its rows may be drawn away from an ideal actuator's

    @property
    def lag(self) -> np.ndarray:
        """(nsim,) physics steps of command latency of each simulation."""
        return self.state.lag

    def draw(self, ids: np.ndarray, rng: np.random.Generator) -> None:
        """New parameters for simulations `ids`, uniform within the config's ranges (those it gives)."""
        c, n, dt, s = self.config, len(ids), self.dt, self.state
        if c.latency_s is not None:
            s.lag[ids] = np.rint(rng.uniform(*c.latency_s, n) / dt).astype(np.int64)
        if c.bandwidth_hz is not None:
            s.gain[ids] = lag_gain(rng.uniform(*c.bandwidth_hz, n), dt)
        if c.rate_limit_nm_per_s is not None:
            s.cap[ids] = rng.uniform(*c.rate_limit_nm_per_s, n) * dt
        if c.friction_scale is not None:
            scale = rng.uniform(*c.friction_scale, n)
            s.viscous[ids] = self.actuator.viscous_nm_s_per_rad * scale
            s.coulomb[ids] = self.actuator.coulomb_nm * scale


class DomainRandomization:
    """The draws of one environment (module docstring): `draw(ids)` at each reset of `ids`.

    walker: the environment's Walker; its muscle parameters at construction (the conditions') are
    the centre of the muscle draws, but where a severity is drawn. drive: the RandomizedDrive the
    device draws go to (None when no drive parameter is drawn). `noise_scale` (nsim,): the
    sensor-noise factor of each simulation. reflex: family -> its
    exo_gait.control.reflex_params.SeveritySets, for each family of `config.severity`.
    `severity` (nsim,): each simulation's current s, NaN where none is drawn."""

    def __init__(self, config: RandomizeConfig, actuator: ActuatorConfig, walker, dt: float, seed: int,
                 reflex: dict | None = None):
        check_against(config, actuator)
        self.config = config
        self.walker = walker
        self.rng = np.random.default_rng([seed, 32])
        self.nsim = walker.nsim
        self.drive = RandomizedDrive(actuator, config, self.nsim, dt) if config.drive else None
        self.noise_scale = np.ones(self.nsim)
        params = walker.sim.muscles.params
        # a copy (select of a slice would be a view of the live parameters): the conditions' own
        self.centre = dataclasses.replace(params, **{f.name: getattr(params, f.name).copy()
                                                     for f in dataclasses.fields(params)})
        self.severity = np.full(self.nsim, np.nan)
        self.severity_rng = None
        if config.severities:
            self._init_severity(walker.conditions, reflex or {}, seed)

    def _init_severity(self, conditions: list[str], reflex: dict, seed: int) -> None:
        families = self.config.severity
        unused = [f for f in families if f not in conditions]
        if unused:
            raise UserError(f"randomize.severity draws {unused}, which no simulation is: a simulation draws the "
                            f"severity of the family its env.conditions entry names; conditions are "
                            f"{sorted(set(conditions))}")
        missing = [f for f in families if f not in reflex]
        if missing:
            raise ValueError(f"no reflex SeveritySets given for {missing}")
        self.severity_rng = np.random.default_rng([seed, 34])
        self.severity_family = np.array([c if c in families else None for c in conditions], dtype=object)
        self.severity_lo = np.array([families[c][0] if c in families else np.nan for c in conditions])
        self.severity_hi = np.array([families[c][1] if c in families else np.nan for c in conditions])
        self.reflex = reflex
        # the muscles of a severity are the healthy ones scaled as impaired_params scales them
        self.healthy = MuscleParams.h0914(self.nsim)
        self.severity_scaled = {}  # family -> (field, (14,) mask of the muscles s scales)
        for f in families:
            named = parse_condition(f)
            field = "fmax" if np.any(named.fmax_scale != 1.0) else "lopt"
            self.severity_scaled[f] = (field, getattr(named, f"{field}_scale") != 1.0)

    def _draw_severity(self, ids: np.ndarray) -> None:
        """New severities for the simulations of `ids` that draw one: their muscles' centre and reflex gains."""
        ids = ids[~np.isnan(self.severity_lo[ids])]
        if not ids.size:
            return
        s = self.severity_rng.uniform(self.severity_lo[ids], self.severity_hi[ids])
        self.severity[ids] = s
        for family in self.config.severity:
            mine = self.severity_family[ids] == family
            if not mine.any():
                continue
            rows, sf = ids[mine], s[mine]
            field, scaled = self.severity_scaled[family]
            scale = np.ones((len(rows), len(MUSCLE_NAMES)))
            scale[:, scaled] = sf[:, None]
            getattr(self.centre, field)[rows] = getattr(self.healthy, field)[rows] * scale
            self.walker.set_params(self.reflex[family].gains(sf), rows)

    def _factors(self, n: int, half_width: float) -> np.ndarray:
        """(n, 14) factors U(1 − w, 1 + w), one per muscle or one per group (config.muscle_draw)."""
        return muscle_factors(self.rng, n, half_width, self.config.muscle_draw)

    def draw(self, ids=None) -> None:
        """New device and muscle parameters for simulations `ids` (all when None); call before the
        Walker's reset of them, which equilibrates the muscles with the new parameters."""
        ids = np.arange(self.nsim) if ids is None else np.atleast_1d(np.asarray(ids, dtype=np.int64))
        c = self.config
        if self.drive is not None:
            self.drive.draw(ids, self.rng)
        if c.noise_scale is not None:
            self.noise_scale[ids] = self.rng.uniform(*c.noise_scale, len(ids))
        if self.severity_rng is not None:
            self._draw_severity(ids)  # the centre the muscle factors act around
        if c.patient:
            fmax = self._factors(len(ids), c.fmax) if c.fmax else 1.0  # drawn in this order: fmax, then lopt
            lopt = self._factors(len(ids), c.lopt) if c.lopt else 1.0
            rows = self.centre.select(ids)
            rows = dataclasses.replace(rows, fmax=rows.fmax * fmax, lopt=rows.lopt * lopt)
            self.walker.sim.muscles.set_params(rows, ids)
        elif self.severity_rng is not None:
            self.walker.sim.muscles.set_params(self.centre.select(ids), ids)
