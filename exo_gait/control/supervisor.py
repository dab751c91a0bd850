"""The safety supervisor beside the assist policy (ROS-free): a factor in [0, 1] on its torque.

The policy was trained on walking: on the healthy and impaired gaits of bags/. When the wearer's
state leaves that (a fall under way, a joint angle or the pelvis IMU rate out of its envelope,
sensing that is stale, non-finite or malformed), `Supervisor.step` ramps the factor linearly to
zero within `ramp_time` (0.1 s) and says why; the caller multiplies the policy's torque by it.

Recovery, chosen per fault kind:
- a fall (pelvis height below a fraction of its start, or pelvis tilt beyond a bound) latches: the
  factor stays 0 until `rearm()` (the node re-arms on lifecycle *activate*, i.e. an operator, and
  when a new walk starts). A fall ends on the ground, the policy never learned getting up, and
  torque coming back by itself while the wearer is helped up is the hazard to avoid.
- every other fault is transient (one lost or corrupt sample, a joint briefly beyond its range):
  the wearer is still walking and the policy is valid again once the state is. A trip always
  ramps to zero; once the state has been in the envelope for `clear_time` since the last fault,
  the factor ramps back up at the same rate (1/ramp_time), never jumps. A fault during the ramp
  up ramps it down again from where it is.

Times are seconds on the caller's clock (the joint states' stamps; sim time in the simulator).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from exo_gait.physics.model import DOF_NAMES, LIMITED_JOINTS

# Envelope of the six leg joints (rad), LIMITED_JOINTS order: the range of every gait in bags/
# (healthy, 30 s; each impaired one up to 0.3 s before its fall), over both sides, widened by
# 0.2 rad and rounded out to 0.05 rad. The observed ranges: hip -1.128..1.199, knee -1.371..0.124,
# ankle -0.321..0.487 rad. DESIGN §2's joint limits are not usable as they stand: the knee
# exceeds its -5° (-0.087 rad) soft limit in every gait (up to +0.124 rad).
ENVELOPE_MIN = (-1.35, -1.60, -0.55, -1.35, -1.60, -0.55)
ENVELOPE_MAX = (1.40, 0.35, 0.70, 1.40, 0.35, 0.70)

ARMED, TRIPPED, RECOVERING, LATCHED = "armed", "tripped", "recovering", "latched"
_TILT = DOF_NAMES.index("pelvis_tilt")
_HEIGHT = DOF_NAMES.index("pelvis_ty")
_EPS = 1e-9  # s and factor: a ramp that ends within this is done (float sums of periods)


@dataclass(frozen=True)
class SupervisorConfig:
    """Limits of the state the policy was trained on; the defaults come from the gaits of bags/."""

    envelope_joints: tuple[str, ...] = LIMITED_JOINTS
    """DoFs whose angle is checked (names of DOF_NAMES)."""
    envelope_min: tuple[float, ...] = ENVELOPE_MIN
    """rad, lowest angle of each envelope joint (-inf: unchecked)."""
    envelope_max: tuple[float, ...] = ENVELOPE_MAX
    """rad, highest angle of each envelope joint (inf: unchecked)."""
    tilt_rate_limit: float = 2.5
    """rad/s, largest |pelvis_tilt rate| (the pelvis IMU's pitch rate). Gaits reach 1.07 (healthy)
    and 1.97 (impaired, 0.3 s before a fall); the falls of weak_hamstring and weak_iliopsoas pass
    2.5 20-70 ms before the walker's fall test."""
    fall_height_fraction: float = 0.87
    """A fall is under way when pelvis_ty drops below this fraction of its height at the first
    sample after arming. Healthy walking stays above 0.917; every impaired gait of bags/ crosses
    0.87 20-210 ms before the walker's own fall test (0.85)."""
    fall_tilt: float = 1.0
    """rad, largest |pelvis_tilt| before a fall is declared. Gaits reach 0.17 (healthy) and 0.87
    (impaired, 0.3 s before a fall: weak_iliopsoas leans back, weak_hamstring forward)."""
    stale_timeout: float = 0.025
    """s, sensing older than this is stale: 2.5 joint-state periods (10 ms), so one lost sample
    passes and a second trips."""
    ramp_time: float = 0.1
    """s, from full torque to zero (and back) at a constant rate."""
    clear_time: float = 0.2
    """s in the envelope after the last transient fault before the factor ramps back up
    (at least ramp_time, so a trip always reaches zero first)."""

    def __post_init__(self):
        n = len(self.envelope_joints)
        if len(self.envelope_min) != n or len(self.envelope_max) != n:
            raise ValueError(f"envelope has {n} joints, {len(self.envelope_min)} minima and {len(self.envelope_max)} "
                             "maxima; give one minimum and one maximum (rad) per joint")
        unknown = [j for j in self.envelope_joints if j not in DOF_NAMES]
        if unknown:
            raise ValueError(f"envelope joints {unknown} are not DoFs; expected names of {list(DOF_NAMES)}")
        if any(not lo < hi for lo, hi in zip(self.envelope_min, self.envelope_max)):
            raise ValueError(f"envelope minima {list(self.envelope_min)} must each be below the maxima "
                             f"{list(self.envelope_max)} (rad)")
        for name in ("tilt_rate_limit", "fall_tilt", "stale_timeout", "ramp_time"):
            value = getattr(self, name)
            if not (value > 0 and math.isfinite(value)):
                raise ValueError(f"supervisor {name} must be a positive finite number, got {value!r}")
        if not 0 < self.fall_height_fraction < 1:
            raise ValueError(f"fall_height_fraction must lie in (0, 1), got {self.fall_height_fraction!r}")
        if not (self.clear_time >= self.ramp_time and math.isfinite(self.clear_time)):
            raise ValueError(f"clear_time {self.clear_time!r} s must be finite and at least ramp_time "
                             f"{self.ramp_time} s, so that a trip reaches zero torque before it recovers")


class Supervision(NamedTuple):
    """One step's outcome: `scale` in [0, 1] on the policy's torque, and `reasons`, the faults seen
    at this step (text: what was out, by how much, and the limit); empty when none."""

    scale: float
    reasons: list[str]


class Supervisor:
    """The factor on the policy's torque, stepped with every joint state and, between them, with
    None (the staleness test). Attributes read by the caller: `state` (armed, tripped, recovering,
    latched), `reasons` (the latest step's faults), `trip_reasons` (the faults of the current or
    latest trip, the first text of each kind), `sensing_ok` (whether the
    latest sample was readable and finite: the policy may run on it), `trips`, `min_scale`,
    `revision` (counts changes of state or of the kinds of fault seen: a report is due)."""

    def __init__(self, config: SupervisorConfig | None = None):
        self.config = config or SupervisorConfig()
        self._index = np.array([DOF_NAMES.index(j) for j in self.config.envelope_joints], dtype=np.int64)
        self._lo = np.asarray(self.config.envelope_min, dtype=np.float64)
        self._hi = np.asarray(self.config.envelope_max, dtype=np.float64)
        self.trips = 0
        self.min_scale = 1.0
        self.revision = 0
        self.rearm()

    def rearm(self) -> None:
        """Back to full torque with no history: a new wearer state (the next sample gives the
        pelvis start height). The caller's decision (an operator's, a new walk's)."""
        self.state = ARMED
        self.scale = 1.0
        self.trip_reasons: list[str] = []
        self._trip_faults: dict[str, str] = {}
        self.reasons: list[str] = []
        self.sensing_ok = False
        self._time: float | None = None  # time the scale was last advanced to
        self._last_sample: float | None = None
        self._last_fault = -math.inf
        self._start_height: float | None = None
        self._kinds: tuple[str, ...] = ()
        self.revision += 1

    # -- what is checked -------------------------------------------------------------------
    def stale(self, now: float) -> bool:
        """Whether sensing is stale at `now` (s): a sample came once, and none for stale_timeout."""
        return self._last_sample is not None and now - self._last_sample > self.config.stale_timeout + _EPS

    def _stale_fault(self, now: float) -> tuple[str, str]:
        return ("stale", f"stale sensing: no joint state for {now - self._last_sample:.3f} s (timeout "
                         f"{self.config.stale_timeout} s)")

    def _check(self, joint_state) -> tuple[list[tuple[str, str]], bool]:
        """Faults ((kind, text), ...) of one joint state (q, qd) (9,) each, DOF_NAMES order, and
        whether it was readable and finite."""
        n = len(DOF_NAMES)
        try:
            q, qd = (np.asarray(x, dtype=np.float64).reshape(-1) for x in joint_state)
        except (TypeError, ValueError) as exc:
            return [("sensing", f"unreadable joint state ({exc}); expected positions and velocities, "
                                f"{n} numbers each")], False
        if q.shape != (n,) or qd.shape != (n,):
            return [("sensing", f"joint state has {q.size} positions and {qd.size} velocities; expected {n} "
                                f"of each ({', '.join(DOF_NAMES)})")], False
        bad = [f"{what} of {DOF_NAMES[i]} = {x[i]}" for what, x in (("position", q), ("velocity", qd))
               for i in np.flatnonzero(~np.isfinite(x))]
        if bad:
            return [("sensing", f"non-finite sensing: {', '.join(bad)}; expected finite numbers")], False
        c = self.config
        faults = []
        if self._start_height is None:
            self._start_height = float(q[_HEIGHT])
        floor = c.fall_height_fraction * self._start_height
        if q[_HEIGHT] < floor:
            faults.append(("fall", f"fall under way: pelvis_ty {q[_HEIGHT]:.4f} m is {floor - q[_HEIGHT]:.4f} m below "
                                   f"{c.fall_height_fraction} of its start {self._start_height:.4f} m ({floor:.4f} m)"))
        if abs(q[_TILT]) > c.fall_tilt:
            faults.append(("fall", f"fall under way: pelvis_tilt {q[_TILT]:+.3f} rad is beyond ±{c.fall_tilt} rad "
                                   f"by {abs(q[_TILT]) - c.fall_tilt:.3f} rad"))
        angles = q[self._index]
        for j, x, lo, hi in zip(self.config.envelope_joints, angles, self._lo, self._hi):
            if x < lo or x > hi:
                side, by = ("below", lo - x) if x < lo else ("above", x - hi)
                faults.append(("angle", f"{j} {x:+.3f} rad is {by:.3f} rad {side} its envelope "
                                        f"[{lo:+.2f}, {hi:+.2f}] rad"))
        rate = qd[_TILT]
        if abs(rate) > c.tilt_rate_limit:
            faults.append(("imu_rate", f"pelvis_tilt rate (IMU) {rate:+.2f} rad/s is beyond ±{c.tilt_rate_limit} "
                                       f"rad/s by {abs(rate) - c.tilt_rate_limit:.2f} rad/s"))
        return faults, True

    # -- the factor ------------------------------------------------------------------------
    def _target(self) -> float:
        return 1.0 if self.state in (ARMED, RECOVERING) else 0.0

    def _advance(self, t: float) -> None:
        """Move the scale toward its state's target at 1/ramp_time per s, from the last time to t;
        a time earlier than the last (a late sample) moves nothing."""
        if self._time is not None and t > self._time:
            rate = 1.0 / self.config.ramp_time
            step = (t - self._time) * rate
            target = self._target()
            self.scale = min(target, self.scale + step) if target > self.scale else max(target, self.scale - step)
            if abs(self.scale - target) < _EPS:
                self.scale = target
        if self._time is None or t > self._time:
            self._time = t

    def _trip(self, onset: float, faults: list[tuple[str, str]]) -> None:
        """Faults seen at `onset` (s): advance to it, then ramp down (a fall latches)."""
        self._advance(onset)
        if self.state not in (TRIPPED, LATCHED):
            self.trips += 1
            self._trip_faults = {}
        for kind, text in faults:  # the first of each kind in this trip: its onset
            self._trip_faults.setdefault(kind, text)
        self.trip_reasons = list(self._trip_faults.values())
        if any(kind == "fall" for kind, _ in faults):
            self.state = LATCHED
        elif self.state != LATCHED:
            self.state = TRIPPED

    def step(self, now: float, joint_state=None, error: str | None = None) -> Supervision:
        """Advance to `now` (s) and return the factor and this step's faults.

        joint_state: a new sample (q, qd) (9,) each, rad or m and rad/s or m/s, DOF_NAMES order, or
        None when there is none (the staleness test). error: the sample arrived but could not be
        read (the message conversion's error text): a fault. Never raises on bad sensing.
        """
        now = float(now)
        faults: list[tuple[str, str]] = []
        onset = now
        if error is not None or joint_state is not None:
            if self.stale(now):
                # a gap nobody stepped through (no clock between samples): stale from its timeout to now
                faults.append(self._stale_fault(now))
                onset = self._last_sample + self.config.stale_timeout
            if self._last_sample is None or now > self._last_sample:
                self._last_sample = now
            if error is not None:
                faults.append(("sensing", f"unreadable joint state: {error}"))
                self.sensing_ok = False
            else:
                found, self.sensing_ok = self._check(joint_state)
                faults += found
        elif self.stale(now):
            faults.append(self._stale_fault(now))
            onset = max(self._time if self._time is not None else now, self._last_sample + self.config.stale_timeout)
        kinds_before, state_before = self._kinds, self.state
        if faults:
            self._trip(min(onset, now), faults)
            self._last_fault = max(self._last_fault, now)
        self._advance(now)
        if self.state == TRIPPED and not faults and now - self._last_fault >= self.config.clear_time - _EPS:
            self.state = RECOVERING
            # the ramp up starts when the clear time is over, not at this sample
            self._time = self._last_fault + self.config.clear_time
            self._advance(now)
        if self.state == RECOVERING and self.scale >= 1.0:
            self.state = ARMED
        self._kinds = tuple(sorted({kind for kind, _ in faults}))
        if self._kinds != kinds_before or self.state != state_before:
            self.revision += 1
        self.min_scale = min(self.min_scale, self.scale)
        self.reasons = [text for _, text in faults]
        return Supervision(self.scale, list(self.reasons))

    # -- the report ------------------------------------------------------------------------
    def report(self, reasons: list[str] | None = None) -> tuple[str, str, dict[str, str]]:
        """(level, message, values) of a diagnostic status for the latest step (`reasons`: its
        faults, by default those the latest step returned): OK while armed; ERROR while a fault is
        seen or a fall latched; WARN while clearing or ramping back up. Values: scale, state,
        trips, and each reason (this step's, else the trip's)."""
        reasons = self.reasons if reasons is None else reasons
        if self.state == ARMED:
            level, message = "OK", "in the trained envelope: full assistance"
        elif reasons or self.state == LATCHED:
            level = "ERROR"
            what = "; ".join(reasons or self.trip_reasons)
            message = (f"assistance off until re-armed (lifecycle deactivate/activate): {what}" if self.state == LATCHED
                       else f"assistance ramping to zero: {what}")
        elif self.state == TRIPPED:
            level = "WARN"
            message = (f"state back in the envelope; assistance off for {self.config.clear_time} s after the last "
                       f"fault: {'; '.join(self.trip_reasons)}")
        else:
            level, message = "WARN", f"assistance ramping back up after: {'; '.join(self.trip_reasons)}"
        values = {"scale": repr(float(self.scale)), "state": self.state, "trips": str(self.trips)}
        shown = [] if self.state == ARMED else (reasons or self.trip_reasons)
        for i, text in enumerate(shown):
            values[f"reason_{i}"] = text
        return level, message, values
