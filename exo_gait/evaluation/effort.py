"""Effort and work of a walk: SCONE's Wang2012 metabolic power and cost of transport, SCONE's
ground-reaction-force measure, summed positive muscle work and the exoskeleton's mechanical work.

Everything is vectorized over `(nsim, T, ...)` arrays sampled every `period` s; time integrals are
trapezoidal, as SCONE's `Statistic` (LinearInterpolation) accumulates them.

Wang et al. 2012, as SCONE computes it (tgeijten/scone-core, commit 6a315db,
src/sconelib/scone/measures/EffortMeasure.cpp: constructor defaults l. 43–48, basal term l. 68,
`GetWang2012` l. 175–208, cost of transport `ComputeResult` l. 105–129; muscle mass
src/sconelib/scone/model/Muscle.cpp `GetMass` l. 69–73). Per muscle, with excitation u, activation
a, slow-twitch ratio r, fibre length l = l_ce/l_opt, fibre velocity v_ce (m/s, lengthening
positive, SCONE's `GetFiberVelocity`), MTU (tendon) force F (N, `GetForce`) and active fibre force
F_act = a·F_max·f_l·f_v (N, along the fibre, `GetActiveFiberForce`):

    m      = F_max / σ · ρ · l_opt            σ = 0.25e6 Pa (specific_tension), ρ = 1059.7 kg/m³
    f_a    = 40·r·sin(π/2·u) + 133·(1 − r)·(1 − cos(π/2·u))            W/kg, activation heat
    f_m    = 74·r·sin(π/2·a) + 111·(1 − r)·(1 − cos(π/2·a))            W/kg, maintenance heat
    g(l)   = 0.5 (l < 0.5), l (0.5 ≤ l < 1), 3 − 2l (1 ≤ l < 1.5), 0 (l ≥ 1.5)
    Ė      = m·f_a + m·g·f_m + max(0, 0.25·F·(−v_ce)) + max(0, F_act·(−v_ce))     W

— excitation in the activation heat, activation in the maintenance heat; shortening heat and
mechanical work only while the fibre shortens (v_ce < 0), none while it lengthens. The total
power adds a basal 1.51 W/kg × body mass to the muscles' sum. r defaults to
`default_muscle_slow_twitch_ratio` = 0.5 for every muscle: the H0914 scenarios give no
`MuscleProperties`, so all 14 muscles use 0.5. SCONE clamps the excitation to the muscle's
activation range before this (MuscleOpenSim4::GetExcitation, "important for metabolics"); here it
is clipped to [0, 1].

With `use_cost_of_transport = 1` the measure is the time integral of Ė (trapezoidal, every
integration step from the start, the scenarios give the EffortMeasure no start_time) divided by
body mass × distance, the distance being the x displacement of the whole-body centre of mass from
the initial state to the end, at least `min_distance` = 1 m: J/(kg·m).

SCONE's ReactionForceMeasure (ReactionForceMeasure.cpp l. 39–55, RangePenalty.h l. 43–84,
Range.h `GetRangeViolation`, Statistic.h l. 39–103, Controller.h l. 45 `IsActive`): every step
from `start_time` on, the load is Σ_legs |F_leg| / BW (the norm of each leg's contact-force vector,
summed over the legs; `use_force_per_leg = 1` takes the larger leg instead); the penalty is
abs_penalty·|load − max| above `max` (0 inside the range) and the result is its time average
(trapezoidal total / (last − first sample time); a single sample is its own average).

Positive muscle work follows SCONE's `total_muscle.power` (Model.cpp l. 343, F·(−v_mtu) of each
MTU, v_mtu the MTU lengthening speed): here Σ_muscles ∫ max(0, F·(−v_mtu)) dt, each muscle's
positive part summed, with v_mtu = J_tendon(q)·q̇ from the model's tendon Jacobians.
"""
from __future__ import annotations

import numpy as np

from exo_gait.physics import m2012
from exo_gait.physics.model import DOF_NAMES, EXO_JOINTS, GRAVITY, ModelInfo, load_model
from exo_gait.physics.muscles import MuscleParams, force_length, force_velocity

SPECIFIC_TENSION = 0.25e6  # Pa: SCONE's EffortMeasure default `specific_tension`
MUSCLE_DENSITY = 1059.7  # kg/m³: `muscle_density`
SLOW_TWITCH_RATIO = 0.5  # `default_muscle_slow_twitch_ratio` (H0914 scenarios set none per muscle)
BASAL_W_PER_KG = 1.51  # W/kg: m_Wang2012BasalEnergy = 1.51 · model mass
MIN_DISTANCE = 1.0  # m: `min_distance` of the cost of transport
M2012_VMAX = 10.0  # l_opt/s: muscle_force_m2012fast's default v_max
EXO_DOFS = [DOF_NAMES.index(j) for j in EXO_JOINTS]


def _rows(x: np.ndarray) -> np.ndarray:
    """(nsim, 14) muscle parameters as (nsim, 1, 14), to broadcast over time."""
    return np.asarray(x, dtype=np.float64)[:, None, :]


def muscle_mass(params: MuscleParams, specific_tension: float = SPECIFIC_TENSION,
                density: float = MUSCLE_DENSITY) -> np.ndarray:
    """Muscle mass (nsim, 14) kg as SCONE's Muscle::GetMass: F_max / σ · ρ · l_opt."""
    return params.fmax / specific_tension * density * params.lopt


def active_fibre_force(activation: np.ndarray, fibre_length: np.ndarray, fibre_velocity: np.ndarray,
                       params: MuscleParams, muscle_model: str = "gh2010", m2012_vmax: float = M2012_VMAX) -> np.ndarray:
    """Active fibre force a·F_max·f_l(l)·f_v(v) (nsim, T, 14) N along the fibre, from activation,
    fibre length l_ce/l_opt and fibre velocity v_ce/l_opt (1/s, lengthening positive), with the
    curves of `muscle_model`: "gh2010" (v_max = params.vmax) or "m2012" (v_max = `m2012_vmax`)."""
    a = np.asarray(activation, dtype=np.float64)
    l = np.asarray(fibre_length, dtype=np.float64)
    v = np.asarray(fibre_velocity, dtype=np.float64)
    fmax = _rows(params.fmax)
    if muscle_model == "gh2010":
        return a * fmax * force_length(l) * force_velocity(v / _rows(params.vmax))
    if muscle_model == "m2012":
        x = l - 1.0
        fl = np.where((l > m2012.L_MIN) & (l < m2012.L_MAX), (m2012.C_L1 * x + m2012.C_L2) * x * x + 1.0, 0.0)
        vn = v / m2012_vmax
        with np.errstate(divide="ignore", invalid="ignore"):
            fv = np.where(vn <= -1.0, 0.0, np.where(vn < 0.0, m2012.C_V1 * (vn + 1.0) / (m2012.C_V1 - vn),
                                                    (m2012.FV_MAX * vn + m2012.C_V2) / (m2012.C_V2 + vn)))
        return a * fmax * fl * fv
    raise ValueError(f"muscle model {muscle_model!r} unknown; expected 'gh2010' or 'm2012'")


def wang2012_muscle_power(
    excitation: np.ndarray, activation: np.ndarray, fibre_length: np.ndarray, fibre_velocity_mps: np.ndarray,
    force_n: np.ndarray, active_force_n: np.ndarray, params: MuscleParams,
    slow_twitch_ratio: float | np.ndarray = SLOW_TWITCH_RATIO,
    specific_tension: float = SPECIFIC_TENSION, density: float = MUSCLE_DENSITY,
) -> np.ndarray:
    """Wang2012 metabolic power of each muscle (nsim, T, 14) W, SCONE's `GetWang2012` per muscle.

    excitation, activation: 0–1; fibre_length: l_ce/l_opt; fibre_velocity_mps: v_ce m/s,
    lengthening positive; force_n: MTU (tendon) force N; active_force_n: active fibre force N
    (`active_fibre_force`); params: (nsim, 14) rows (one row broadcasts); slow_twitch_ratio: a
    number or (14,) per muscle."""
    u = np.clip(np.asarray(excitation, dtype=np.float64), 0.0, 1.0)
    a = np.asarray(activation, dtype=np.float64)
    l = np.asarray(fibre_length, dtype=np.float64)
    v = np.asarray(fibre_velocity_mps, dtype=np.float64)
    r = np.asarray(slow_twitch_ratio, dtype=np.float64)
    mass = _rows(muscle_mass(params, specific_tension, density))
    half_pi = 0.5 * np.pi
    f_a = 40.0 * r * np.sin(half_pi * u) + 133.0 * (1.0 - r) * (1.0 - np.cos(half_pi * u))
    f_m = 74.0 * r * np.sin(half_pi * a) + 111.0 * (1.0 - r) * (1.0 - np.cos(half_pi * a))
    g = np.where(l < 0.5, 0.5, np.where(l < 1.0, l, np.where(l < 1.5, 3.0 - 2.0 * l, 0.0)))
    shortening = np.maximum(0.0, 0.25 * np.asarray(force_n) * -v)
    work = np.maximum(0.0, np.asarray(active_force_n) * -v)
    return mass * f_a + mass * g * f_m + shortening + work


def wang2012_power(
    excitation: np.ndarray, activation: np.ndarray, fibre_length: np.ndarray, fibre_velocity_mps: np.ndarray,
    force_n: np.ndarray, params: MuscleParams, body_mass_kg: float, active_force_n: np.ndarray | None = None,
    muscle_model: str = "gh2010", slow_twitch_ratio: float | np.ndarray = SLOW_TWITCH_RATIO,
) -> np.ndarray:
    """Whole-body Wang2012 metabolic power (nsim, T) W: basal 1.51 W/kg × `body_mass_kg` plus the
    sum of `wang2012_muscle_power` over the 14 muscles (arguments as there). active_force_n: when
    None, computed from activation, length and velocity with `muscle_model`'s curves."""
    if active_force_n is None:
        vel_norm = np.asarray(fibre_velocity_mps) / _rows(params.lopt)
        active_force_n = active_fibre_force(activation, fibre_length, vel_norm, params, muscle_model)
    muscles = wang2012_muscle_power(excitation, activation, fibre_length, fibre_velocity_mps, force_n,
                                    active_force_n, params, slow_twitch_ratio)
    return BASAL_W_PER_KG * body_mass_kg + muscles.sum(axis=-1)


def integrate(power: np.ndarray, period: float) -> np.ndarray:
    """Trapezoidal time integral over the last axis (samples every `period` s): W -> J. Fewer than
    two samples integrate to 0."""
    p = np.asarray(power, dtype=np.float64)
    if p.shape[-1] < 2:
        return np.zeros(p.shape[:-1])
    return period * (p[..., 1:] + p[..., :-1]).sum(axis=-1) / 2.0


def cost_of_transport(power: np.ndarray, period: float, distance_m, mass_kg: float,
                      min_distance: float = MIN_DISTANCE) -> np.ndarray:
    """SCONE's cost of transport J/(kg·m): ∫ power dt (W over the last axis, trapezoidal) /
    (mass_kg · max(min_distance, |distance_m|)); distance_m: the centre of mass's forward
    displacement (m), one per row of `power`."""
    distance = np.maximum(min_distance, np.abs(np.asarray(distance_m, dtype=np.float64)))
    return integrate(power, period) / (mass_kg * distance)


def positive_work(power: np.ndarray, period: float) -> np.ndarray:
    """Σ_k ∫ max(0, power_k) dt (nsim,) J of powers (nsim, T, k) W: each of the k columns clipped
    on its own, integrated over time (axis 1), then summed."""
    p = np.maximum(np.asarray(power, dtype=np.float64), 0.0)
    return integrate(np.moveaxis(p, 1, -1), period).sum(axis=-1)


def positive_muscle_work(force_n: np.ndarray, mtu_velocity_mps: np.ndarray, period: float) -> np.ndarray:
    """Summed positive muscle work (nsim,) J: Σ_muscles ∫ max(0, F·(−v_mtu)) dt, F the MTU force
    (N) and v_mtu the MTU lengthening speed (m/s), (nsim, T, 14) each."""
    return positive_work(np.asarray(force_n) * -np.asarray(mtu_velocity_mps), period)


def exo_work(exo_torque: np.ndarray, qd: np.ndarray, period: float) -> tuple[np.ndarray, np.ndarray]:
    """The exoskeleton's positive and negative mechanical work (nsim,) J each: ∫ max(0, τ·ω) dt and
    ∫ min(0, τ·ω) dt (≤ 0) summed over EXO_JOINTS, τ (nsim, T, 4) N·m in EXO_JOINTS order, ω the
    joint velocities (rad/s) of those DoFs in `qd` (nsim, T, 9)."""
    p = np.asarray(exo_torque, dtype=np.float64) * np.asarray(qd, dtype=np.float64)[..., EXO_DOFS]
    return positive_work(p, period), 0.0 - positive_work(-p, period)


class Kinematics:
    """MTU velocities and the centre of mass from DoF states, by the H0914 model's kinematics."""

    def __init__(self, model=None):
        import mujoco

        self._mj = mujoco
        self.model = model if model is not None else load_model()
        self.data = mujoco.MjData(self.model)
        self.info = ModelInfo(self.model)
        self.mass = self.info.total_mass
        self._J = np.zeros((self.model.ntendon, self.model.nv))

    def _pose(self, q: np.ndarray) -> None:
        self.data.qpos[:] = self.model.qpos0
        self.data.qpos[self.info.dof_qpos] = q
        self._mj.mj_kinematics(self.model, self.data)
        self._mj.mj_comPos(self.model, self.data)

    def com_x(self, q: np.ndarray) -> float:
        """Forward position (m) of the whole-body centre of mass at pose q (9,)."""
        self._pose(q)
        return float(self.data.subtree_com[0, 0])

    def mtu_velocity(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """MTU lengthening speeds (T, 14) m/s in MUSCLE_NAMES order for states q, qd (T, 9)."""
        return self.mtu_kinematics(q, qd)[1]

    def mtu_kinematics(self, q: np.ndarray, qd: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """For states q, qd (T, 9): the MTU lengths (T, 14) m, lengthening speeds (T, 14) m/s and
        moment arms (T, 14, 9) m/rad (d l_mtu / d q of each DOF_NAMES DoF), MUSCLE_NAMES order."""
        mj, m, d = self._mj, self.model, self.data
        tendons, dofs = self.info.muscle_tendons, self.info.dof_qvel
        length, velocity = np.empty((q.shape[0], len(tendons))), np.empty((q.shape[0], len(tendons)))
        arm = np.empty((q.shape[0], len(tendons), len(dofs)))
        qvel = np.zeros(m.nv)
        for k in range(q.shape[0]):
            self._pose(q[k])
            mj.mj_tendon(m, d)
            mj.mju_sparse2dense(self._J, d.ten_J, m.ten_J_rownnz, m.ten_J_rowadr, m.ten_J_colind)
            qvel[dofs] = qd[k]
            length[k], velocity[k] = d.ten_length[tendons], self._J[tendons] @ qvel
            arm[k] = self._J[np.ix_(tendons, dofs)]
        return length, velocity, arm


def _body_weight(trace_mass: float | None) -> float:
    return (trace_mass if trace_mass is not None else Kinematics().mass) * GRAVITY


def leg_force_bw(trace, body_weight_n: float | None = None) -> np.ndarray:
    """|F_leg| / BW (nsim, T, 2) of a trace: from its GRF vectors when it has any non-zero (the
    Hunt–Crossley physics), else its leg_load (|GRF|/BW per leg, MuJoCo's contact)."""
    grf = getattr(trace, "grf", None)
    if grf is None or not np.any(grf):
        return np.asarray(trace.leg_load, dtype=np.float64)
    bw = body_weight_n if body_weight_n is not None else _body_weight(None)
    return np.linalg.norm(grf, axis=-1) / bw


def reaction_force_measure(
    trace_or_load, t: np.ndarray | None = None, max_bw: float = 1.5, start_time: float = 1.0,
    abs_penalty: float = 1.0, per_leg: bool = False, body_weight_n: float | None = None,
) -> np.ndarray:
    """SCONE's ReactionForceMeasure (nsim,) body weights: the time average from `start_time` s of
    abs_penalty·max(0, load − max_bw), load = Σ_legs |F_leg|/BW (the larger leg with per_leg).

    trace_or_load: a WalkTrace (each simulation up to its fall, `walked_samples`), or per-leg loads
    |F_leg|/BW (nsim, T, 2) or (T, 2) sampled at times `t` (T,) s."""
    if t is None:  # a trace
        trace = trace_or_load
        load, t = leg_force_bw(trace, body_weight_n), trace.t
        ends = [trace.walked_samples(i) for i in range(load.shape[0])]
    else:
        load = np.asarray(trace_or_load, dtype=np.float64)
        load = load[None] if load.ndim == 2 else load
        ends = [load.shape[1]] * load.shape[0]
    t = np.asarray(t, dtype=np.float64)
    total = load.max(axis=-1) if per_leg else load.sum(axis=-1)
    penalty = abs_penalty * np.maximum(total - max_bw, 0.0)
    lo = int(np.searchsorted(t, start_time - 1e-12))  # SCONE: active when time >= start_time
    out = np.zeros(load.shape[0])
    for i, hi in enumerate(ends):
        p, ts = penalty[i, lo:hi], t[lo:hi]
        if p.size == 0:
            continue
        if p.size == 1 or ts[-1] == ts[0]:
            out[i] = p[0]
        else:
            out[i] = np.sum(np.diff(ts) * (p[1:] + p[:-1]) / 2.0) / (ts[-1] - ts[0])
    return out


MUSCLE_FIELDS = ("excitation", "activation", "fibre_length", "fibre_velocity", "muscle_force")


def walk_effort(
    trace, params: MuscleParams | None = None, muscle_model: str = "gh2010", start_time: float = 0.0,
    kinematics: Kinematics | None = None,
) -> list[dict[str, float]]:
    """Per simulation of a WalkTrace, from `start_time` s (SCONE's EffortMeasure: 0) to its end or
    fall: `metabolic_energy_j` (Wang2012, J), `distance_m` (centre of mass forward), `cost_of_transport`
    (J/(kg·m), SCONE's, distance at least 1 m), `muscle_positive_work_j` (J, MTU), and
    `exo_positive_work_j` / `exo_negative_work_j` (J, the latter ≤ 0).

    params: muscle parameters, one row per simulation or one for all (default: each simulation's
    condition, `impaired_params`). A trace without muscle states (recorded before they were) gives
    NaN for the muscle figures; the exoskeleton's work needs only torques and velocities."""
    kin = kinematics if kinematics is not None else Kinematics()
    nsim = trace.q.shape[0]
    has_muscles = all(getattr(trace, f, None) is not None for f in MUSCLE_FIELDS)
    if has_muscles and params is None:
        from exo_gait.physics.impairments import impaired_params

        params = impaired_params(list(trace.conditions))
    lo = int(np.searchsorted(trace.t, start_time - 1e-12))
    out = []
    for i in range(nsim):
        hi = max(trace.walked_samples(i), lo + 1)
        span = slice(lo, hi)
        row = {"metabolic_energy_j": np.nan, "distance_m": np.nan, "cost_of_transport": np.nan,
               "muscle_positive_work_j": np.nan}
        q, qd = trace.q[i, span], trace.qd[i, span]
        pos, neg = exo_work(trace.exo_torque[i : i + 1, span], qd[None], trace.period)
        row["exo_positive_work_j"], row["exo_negative_work_j"] = float(pos[0]), float(neg[0])
        if q.shape[0] >= 1:
            row["distance_m"] = kin.com_x(q[-1]) - kin.com_x(q[0])
        if has_muscles and q.shape[0] >= 1:
            p = params.select([i if params.nsim == nsim else 0])
            force = trace.muscle_force[i : i + 1, span] * _rows(p.fmax)
            vel = trace.fibre_velocity[i : i + 1, span] * _rows(p.lopt)
            power = wang2012_power(trace.excitation[i : i + 1, span], trace.activation[i : i + 1, span],
                                   trace.fibre_length[i : i + 1, span], vel, force, p, kin.mass,
                                   muscle_model=muscle_model)
            row["metabolic_energy_j"] = float(integrate(power, trace.period)[0])
            row["cost_of_transport"] = float(cost_of_transport(power, trace.period, [row["distance_m"]], kin.mass)[0])
            v_mtu = kin.mtu_velocity(q, qd)[None]
            row["muscle_positive_work_j"] = float(positive_muscle_work(force, v_mtu, trace.period)[0])
        out.append(row)
    return out
