"""Effort and work (exo_gait/evaluation/effort.py): SCONE's Wang2012 metabolic power and cost of
transport, its ReactionForceMeasure, positive muscle work, the exoskeleton's work, and the GaitStats
figures made from them."""
from __future__ import annotations

import dataclasses
import math
from types import SimpleNamespace

import numpy as np
import pytest

from exo_gait.evaluation import effort as E
from exo_gait.evaluation.gait_stats import double_support, gait_stats
from exo_gait.physics.model import DOF_NAMES, EXO_JOINTS, GRAVITY, MUSCLE_NAMES
from exo_gait.physics.muscles import MuscleParams

VASTI = MUSCLE_NAMES.index("vasti_r")
# Wang et al. 2012 as SCONE's EffortMeasure writes it (EffortMeasure.cpp GetWang2012), by hand:
SIGMA, RHO = 0.25e6, 1059.7  # Pa, kg/m³ (specific_tension, muscle_density defaults)
R = 0.5  # default slow-twitch ratio
A_SLOW, A_FAST, M_SLOW, M_FAST = 40.0, 133.0, 74.0, 111.0  # W/kg
BASAL = 1.51  # W/kg


def _one(x, n=14):
    """(1, 1, 14) filled with x."""
    return np.full((1, 1, n), float(x))


def _power(u=1.0, a=1.0, l=1.0, v=0.0, f=None, f_act=None, params=None):
    params = params or MuscleParams.h0914(1)
    f = params.fmax[:, None, :] if f is None else f
    f_act = params.fmax[:, None, :] if f_act is None else f_act
    return E.wang2012_muscle_power(_one(u), _one(a), _one(l), _one(v), f, f_act, params)[0, 0]


def test_fully_activated_isometric_muscle_matches_the_hand_computation():
    """u = a = 1 at l_opt, v = 0: activation heat + maintenance heat only, 179 W/kg of muscle."""
    fmax, lopt = 4530.0, 0.087  # vasti, H0914.hfd
    mass = fmax / SIGMA * RHO * lopt  # 1.6705 kg
    f_a = A_SLOW * R * math.sin(math.pi / 2) + A_FAST * (1 - R) * (1 - math.cos(math.pi / 2))  # 86.5
    f_m = M_SLOW * R * math.sin(math.pi / 2) + M_FAST * (1 - R) * (1 - math.cos(math.pi / 2))  # 92.5
    expected = mass * f_a + mass * 1.0 * f_m
    assert mass == pytest.approx(1.67054, rel=1e-4)
    assert expected == pytest.approx(299.03, rel=1e-3)
    assert _power()[VASTI] == pytest.approx(expected, rel=1e-12)
    # whole body: basal 1.51 W/kg plus the 14 muscles
    params = MuscleParams.h0914(1)
    masses = params.fmax[0] / SIGMA * RHO * params.lopt[0]
    total = E.wang2012_power(_one(1), _one(1), _one(1), _one(0), params.fmax[:, None, :], params, 74.5)
    assert total[0, 0] == pytest.approx(BASAL * 74.5 + (masses * (f_a + f_m)).sum(), rel=1e-12)


def test_half_excitation_and_length_factor_by_hand():
    """u = a = 0.5, l = 0.75 (g = 0.75): the sin/cos recruitment and the length factor."""
    fmax, lopt = 4530.0, 0.087
    mass = fmax / SIGMA * RHO * lopt
    s, c = math.sin(math.pi / 4), math.cos(math.pi / 4)
    expected = mass * (A_SLOW * R * s + A_FAST * (1 - R) * (1 - c)) + mass * 0.75 * (M_SLOW * R * s + M_FAST * (1 - R) * (1 - c))
    assert _power(u=0.5, a=0.5, l=0.75)[VASTI] == pytest.approx(expected, rel=1e-12)
    # g: 0.5 below half l_opt, 3 − 2l on [1, 1.5), none from 1.5
    base = _power(u=0.0, a=0.0)  # no activation: nothing
    assert np.all(base == 0.0)
    heat_only = lambda l: _power(u=0.0, a=0.5, l=l)[VASTI]  # noqa: E731
    assert heat_only(0.3) / heat_only(1.0) == pytest.approx(0.5)
    assert heat_only(1.25) / heat_only(1.0) == pytest.approx(0.5)
    assert heat_only(1.6) == 0.0


def test_no_shortening_heat_or_work_at_rest_or_while_lengthening():
    rest = _power(v=0.0)
    assert np.array_equal(_power(v=0.3), rest)  # lengthening: neither heat nor work


def test_shortening_adds_quarter_force_heat_and_active_work():
    """v_ce = −0.2 m/s with F = 1000 N, F_act = 800 N: + 0.25·1000·0.2 + 800·0.2 W per muscle."""
    f, f_act = _one(1000.0), _one(800.0)
    rest = _power(v=0.0, f=f, f_act=f_act)
    short = _power(v=-0.2, f=f, f_act=f_act)
    assert short - rest == pytest.approx(np.full(14, 0.25 * 1000 * 0.2 + 800 * 0.2))
    # the work term is the active fibre's, only when positive: a zero active force does no work
    assert _power(v=-0.2, f=f, f_act=_one(0.0)) - rest == pytest.approx(np.full(14, 0.25 * 1000 * 0.2))


def test_power_grows_with_activation_and_excitation():
    levels = np.linspace(0.0, 1.0, 11)
    for l in (0.6, 1.0, 1.2):
        by_a = [_power(u=0.3, a=a, l=l)[VASTI] for a in levels]
        by_u = [_power(u=u, a=0.3, l=l)[VASTI] for u in levels]
        assert np.all(np.diff(by_a) > 0) and np.all(np.diff(by_u) > 0)
    # excitation feeds the activation heat, activation the maintenance heat
    assert _power(u=1.0, a=0.0)[VASTI] > 0 and _power(u=0.0, a=1.0)[VASTI] > 0
    assert _power(u=1.0, a=0.0)[VASTI] != _power(u=0.0, a=1.0)[VASTI]


def test_active_fibre_force_is_fmax_at_optimum_and_falls_with_shortening():
    p = MuscleParams.h0914(1)
    for model in ("gh2010", "m2012"):
        iso = E.active_fibre_force(_one(1), _one(1), _one(0), p, model)[0, 0]
        assert iso == pytest.approx(p.fmax[0])
        short = E.active_fibre_force(_one(1), _one(1), _one(-2.0), p, model)[0, 0]
        assert np.all(short < iso)
    with pytest.raises(ValueError):
        E.active_fibre_force(_one(1), _one(1), _one(0), p, "hill")


def test_cost_of_transport_divides_energy_by_mass_and_distance_at_least_one_metre():
    power = np.full((2, 101), 300.0)  # W for 1 s at 10 ms
    cot = E.cost_of_transport(power, 0.01, [1.5, 0.2], 75.0)
    assert cot == pytest.approx([300.0 / (75 * 1.5), 300.0 / 75.0])  # 0.2 m counts as SCONE's min_distance 1 m
    assert E.integrate(np.array([0.0, 1.0, 1.0]), 0.5) == pytest.approx(0.75)  # trapezoid


def test_positive_muscle_work_sums_each_muscles_positive_part():
    """Muscle 0 shortens (F·(−v) = +100 W), muscle 1 lengthens (−100 W) for 1 s: 100 J, not 0."""
    force = np.zeros((1, 101, 14))
    force[..., :2] = 1000.0
    v = np.zeros((1, 101, 14))
    v[..., 0], v[..., 1] = -0.1, 0.1
    assert E.positive_muscle_work(force, v, 0.01) == pytest.approx([100.0])


def test_exo_work_splits_by_sign_of_power_on_its_joints():
    t = np.arange(201) * 0.01
    qd = np.zeros((1, 201, 9))
    hip = DOF_NAMES.index("hip_flexion_r")
    qd[0, :, hip] = np.where(t < 1.0, 2.0, -2.0)  # rad/s
    qd[0, :, DOF_NAMES.index("ankle_angle_r")] = 100.0  # not an exo joint
    tau = np.zeros((1, 201, 4))
    tau[0, :, EXO_JOINTS.index("hip_flexion_r")] = 10.0  # N·m
    pos, neg = E.exo_work(tau, qd, 0.01)
    assert pos[0] == pytest.approx(20.0, abs=0.25) and neg[0] == pytest.approx(-20.0, abs=0.25)
    assert pos[0] + neg[0] == pytest.approx(E.integrate(tau[0, :, 0] * qd[0, :, hip], 0.01))


def test_mtu_velocity_is_the_time_derivative_of_the_tendon_length():
    import mujoco

    kin = E.Kinematics()
    rng = np.random.default_rng(0)
    q = np.array([0.05, 0.0, 0.95, 0.3, -0.4, 0.1, -0.2, -0.1, -0.05])
    qd = rng.normal(0.0, 1.0, 9)
    h = 1e-6

    def lengths(x):
        kin._pose(x)
        mujoco.mj_tendon(kin.model, kin.data)
        return kin.data.ten_length[kin.info.muscle_tendons].copy()

    numeric = (lengths(q + h * qd) - lengths(q - h * qd)) / (2 * h)
    assert kin.mtu_velocity(q[None], qd[None])[0] == pytest.approx(numeric, abs=1e-6)


def test_reaction_force_measure_on_synthetic_loads():
    """SCONE's ReactionForceMeasure: mean from start_time of max(0, Σ_legs load − max)."""
    t = np.arange(301) * 0.01  # 0..3 s
    load = np.zeros((301, 2))
    load[:, 0], load[:, 1] = 1.2, 0.8  # sum 2.0 BW, per leg ≤ 1.5
    assert E.reaction_force_measure(load, t)[0] == pytest.approx(0.5)
    assert E.reaction_force_measure(load, t, per_leg=True)[0] == pytest.approx(0.0)
    assert E.reaction_force_measure(load, t, max_bw=2.5)[0] == 0.0
    # an excess before start_time does not count
    early = np.zeros((301, 2))
    early[:100, 0] = 5.0
    assert E.reaction_force_measure(early, t)[0] == 0.0
    # a ramp of the excess from 0 to 1 over [1, 3] s averages 0.5 (trapezoidal time average)
    ramp = np.zeros((301, 2))
    ramp[100:, 0] = 1.5 + np.linspace(0.0, 1.0, 201)
    assert E.reaction_force_measure(ramp, t)[0] == pytest.approx(0.5)


def _trace(n=301, period=0.01, **fields):
    t = np.arange(n) * period
    base = dict(
        t=t, q=np.zeros((1, n, 9)), qd=np.zeros((1, n, 9)), leg_load=np.zeros((1, n, 2)),
        leg_state=np.zeros((1, n, 2), dtype=np.int8), excitation=np.full((1, n, 14), 0.01),
        knee_limit_torque=np.zeros((1, n, 2)), exo_torque=np.zeros((1, n, 4)), fall_time=np.array([np.nan]),
        initial_height=np.ones(1), conditions=["healthy"], period=period,
        activation=None, fibre_length=None, fibre_velocity=None, muscle_force=None, grf=None,
    )
    base.update(fields)
    tr = SimpleNamespace(**base)
    tr.fell = np.isfinite(tr.fall_time)
    tr.walked_samples = lambda i: n if not tr.fell[i] else max(1, int(np.searchsorted(t, tr.fall_time[i], side="right")))
    return tr


def test_reaction_force_measure_of_a_trace_uses_the_norm_of_each_legs_grf():
    """A GRF of (x, z) = (0.6, 0.8)·1.5 BW on each leg: norm 1.5 BW per leg, 3 BW summed → 1.5 over
    max 1.5; the vertical alone (2.4 BW) would give 0.9."""
    bw = E.Kinematics().mass * GRAVITY
    grf = np.zeros((1, 301, 2, 3))
    grf[..., 0], grf[..., 2] = 0.6 * 1.5 * bw, 0.8 * 1.5 * bw
    tr = _trace(grf=grf, leg_load=np.full((1, 301, 2), 1.5))
    assert E.reaction_force_measure(tr, body_weight_n=bw)[0] == pytest.approx(1.5)
    # a fall at 2 s ends the measure there
    late = grf.copy()
    late[:, 201:] *= 3  # after the fall sample (t = 2.0 s, the last one walked)
    tr = _trace(grf=late, fall_time=np.array([2.0]))
    assert E.reaction_force_measure(tr, body_weight_n=bw)[0] == pytest.approx(1.5)
    # without GRF vectors (MuJoCo's contact) leg_load is |GRF|/BW per leg
    tr = _trace(leg_load=np.full((1, 301, 2), 1.0))
    assert E.reaction_force_measure(tr)[0] == pytest.approx(0.5)


def test_double_support_per_transfer_skips_a_lift_off_touch():
    """A right heel strike at 2.5 s with the left foot off 40 ms later, and a 3 ms touch of the
    left toe right after (no strike) — gait_analysis weight-transfer's case at 1 ms."""
    t = np.arange(4000) * 0.001
    load = np.zeros((4000, 2))
    load[:2540, 1] = 0.8
    load[2543:2546, 1] = 0.1
    load[2500:, 0] = np.linspace(0.05, 1.2, 1500)
    ds = double_support(load, t, lo=2000)
    assert ds == pytest.approx([0.040])
    assert double_support(load, t, lo=2600).size == 0


def test_gait_stats_of_an_old_trace_without_muscle_states_gives_nan_effort():
    load = np.full((1, 301, 2), 0.6)
    tr = _trace(leg_load=load)
    s = gait_stats(tr, t_start=1.0)[0]
    assert math.isnan(s.cost_of_transport) and math.isnan(s.muscle_positive_work_j)
    assert s.peak_vertical_grf_bw == pytest.approx(0.6)  # leg_load without GRF vectors
    assert s.exo_positive_work_j == 0.0 and s.exo_negative_work_j == 0.0
    assert s.grf_measure == 0.0
    # the leg_load statistics keep their meaning
    assert s.peak_grf_bw == pytest.approx(0.6)
    fields = {f.name for f in dataclasses.fields(s)}
    assert {"cost_of_transport", "grf_measure", "double_support_s", "exo_negative_work_j"} <= fields


@pytest.fixture(scope="module")
def healthy_walk():
    from exo_gait.control.reflex_params import load_params, reflex_file_for
    from exo_gait.rollout.walker import Walker, walk

    walker = Walker(["healthy"], load_params(reflex_file_for("healthy")))
    walker.reset()
    return walker, walk(walker, 3.0, period=0.01)


def test_cost_of_transport_of_the_healthy_walk_is_plausible(healthy_walk):
    """SCONE's Wang2012 cost of transport of a 3 s healthy walk. Measured: 7.1 J/(kg·m) at 1.1 m/s
    (basal 1.5, activation 2.4, maintenance 2.2, shortening 0.4, fibre work 1.5 W/kg); SCONE's own
    Benchmark_230119 D30 result walks at 5.8 under the hyfydy physics. Human walking costs ≈ 3.3
    gross; planar reflex gaits with co-contraction sit above. Below basal/speed or above 10 the
    formula or its units are wrong."""
    walker, tr = healthy_walk
    assert not tr.fell[0]
    [row] = E.walk_effort(tr, muscle_model=walker.config.sim.physics.muscle)
    mass = E.Kinematics().mass
    speed = row["distance_m"] / tr.t[-1]
    assert 0.8 < speed < 1.5
    assert BASAL / speed < row["cost_of_transport"]
    assert 3.0 < row["cost_of_transport"] < 10.0
    assert row["metabolic_energy_j"] == pytest.approx(row["cost_of_transport"] * mass * max(1.0, row["distance_m"]))
    # positive MTU work: a fraction of the metabolic energy (muscle efficiency ≈ 0.25 or less)
    assert 0.05 < row["muscle_positive_work_j"] / row["metabolic_energy_j"] < 0.5
    s = gait_stats(tr, t_start=1.0, muscle_model=walker.config.sim.physics.muscle)[0]
    assert s.cost_of_transport == pytest.approx(row["cost_of_transport"])
    assert 0.0 <= s.grf_measure < 0.5 and s.peak_vertical_grf_bw > 1.0
    assert 0.0 < s.double_support_s < 0.2
    assert s.exo_positive_work_j == 0.0 and s.exo_negative_work_j == 0.0  # no exoskeleton
