"""Reflex-controlled walking: initial state, falls, traces, gait statistics, objective, CMA-ES."""
from __future__ import annotations

import json

import numpy as np
import pytest

from exo_gait.bags import read_gait_bag
from exo_gait.control.reflex_params import GH2010, load_init_state, load_params
from exo_gait.evaluation.gait_stats import ObjectiveWeights, gait_stats, objective
from exo_gait.evaluation.walks import Push, record_bag, walk_command, walk_conditions
from exo_gait.experiments.optimize import Evaluator, OptimizeConfig, run_optimization
from exo_gait.physics.model import DOF_NAMES
from exo_gait.rollout.walker import INITIAL_LOAD, PELVIS_TY, Walker, WalkTrace, walk

HEALTHY = "params/reflex/healthy.yaml"


@pytest.fixture(scope="module")
def healthy_params():
    from exo_gait.control.reflex_params import HEALTHY_REFLEX

    return load_params(HEALTHY_REFLEX)


def _carried(walker, qpos, height):
    """Load (BW) the feet carry at rest with the pelvis at `height` (m), simulation 0."""
    sim = walker.sim
    q = qpos.copy()
    q[PELVIS_TY] = height
    sim.set_dof_state([0], q[None], np.zeros((1, len(DOF_NAMES))))
    return float(sim.leg_load[0].sum())


@pytest.mark.parametrize("load", [0.2, 0.5])
def test_initial_height_is_where_the_feet_take_the_initial_load(healthy_params, load):
    """The load at rest rises as the pelvis lowers (with a jump when the second sphere of a foot
    touches); the start height brackets the requested load within a millimetre."""
    params = healthy_params.copy()
    params[INITIAL_LOAD] = load
    walker = Walker(["healthy"], params)
    walker.reset()
    h = walker.initial_height[0]
    qpos = walker.sim.q[0].copy()
    assert _carried(walker, qpos, h - 0.001) >= load >= _carried(walker, qpos, h + 0.001)


def test_more_initial_load_starts_lower(healthy_params):
    params = np.tile(healthy_params, (2, 1))
    params[:, INITIAL_LOAD] = [0.2, 0.5]
    walker = Walker(["healthy", "healthy"], params)
    walker.reset()
    assert walker.initial_height[0] > walker.initial_height[1]


def test_initial_state_adds_the_optimized_offsets(healthy_params):
    params = healthy_params.copy()
    params[GH2010.index("knee_angle_l.offset")] = 0.1
    params[GH2010.index("hip_flexion_r.offset")] = -0.05
    walker = Walker(["healthy"], params)
    walker.reset()
    init = load_init_state()
    q = walker.sim.q[0]
    knee, hip = DOF_NAMES.index("knee_angle_l"), DOF_NAMES.index("hip_flexion_r")
    assert q[knee] == pytest.approx(init.positions[knee] + 0.1)
    assert q[hip] == pytest.approx(init.positions[hip] - 0.05)


def test_a_limp_model_falls_and_stops_while_the_walker_goes_on(healthy_params):
    limp = GH2010.defaults()
    for name in GH2010.names:  # no reflex gains, no constant drive: excitation stays minimal
        if name.split(".")[-1] in ("KL", "KF", "KP", "KV", "C0"):
            limp[GH2010.index(name)] = 0.0
    walker = Walker(["healthy", "healthy"], np.stack([healthy_params, limp]))
    walker.reset()
    trace = walk(walker, 2.0, period=0.01)
    assert not trace.fell[0] and trace.fell[1]
    assert 0.05 < trace.fall_time[1] < 1.5
    after = trace.t > trace.fall_time[1] + 0.02
    # a fallen simulation is frozen at its fall
    np.testing.assert_array_equal(trace.q[1, after], np.broadcast_to(trace.q[1, after][0], trace.q[1, after].shape))
    assert trace.q[1, -1, PELVIS_TY] < 0.85 * trace.initial_height[1] + 0.02
    assert trace.q[0, -1, DOF_NAMES.index("pelvis_tx")] > 1.0  # the other one walked on


def _synthetic_trace(stride=1.0, shift_l=0.5, stance=0.6, seconds=10.0, speed=1.2, period=0.01):
    """Two legs striking every `stride` s (left `shift_l` s after right), each loaded for
    `stance` of the stride, with sinusoidal joint angles of known ranges."""
    t = np.arange(0, seconds + 1e-9, period)
    T = t.size
    q = np.zeros((1, T, 9))
    q[0, :, DOF_NAMES.index("pelvis_tx")] = speed * t
    q[0, :, DOF_NAMES.index("pelvis_ty")] = 0.95
    leg_state = np.full((1, T, 2), 3, dtype=np.int8)
    load = np.zeros((1, T, 2))
    for leg, offset in enumerate((0.0, shift_l)):
        phase = ((t - offset) % stride) / stride
        on = phase < stance
        leg_state[0, :, leg] = np.where(on, 0, 3)
        load[0, :, leg] = np.where(on, 1.0, 0.0)
        side = "rl"[leg]
        angle = 2 * np.pi * (t - offset) / stride
        q[0, :, DOF_NAMES.index(f"hip_flexion_{side}")] = np.radians(20) * np.sin(angle)  # 40° range
        q[0, :, DOF_NAMES.index(f"knee_angle_{side}")] = -np.radians(30) * (1 - np.cos(angle))  # 60° peak
        q[0, :, DOF_NAMES.index(f"ankle_angle_{side}")] = np.radians(15) * np.sin(angle)  # 30° range
    load[0, int(3.0 / period), 0] = 1.7  # one peak at 3 s
    return WalkTrace(
        t=t, q=q, qd=np.zeros_like(q), leg_load=load, leg_state=leg_state, excitation=np.full((1, T, 14), 0.1),
        knee_limit_torque=np.zeros((1, T, 2)), exo_torque=np.zeros((1, T, 4)), fall_time=np.array([np.nan]),
        initial_height=np.array([0.95]),
        conditions=["healthy"], period=period,
    )


def test_gait_statistics_of_a_known_gait():
    s = gait_stats(_synthetic_trace(), t_start=2.0)[0]
    assert s.mean_speed == pytest.approx(1.2, abs=1e-6)
    assert s.steps == 16  # 8 strikes per leg in (2, 10]
    assert s.step_time_r == pytest.approx(0.5, abs=0.011) and s.step_time_l == pytest.approx(0.5, abs=0.011)
    assert s.step_time_asymmetry < 0.03
    assert s.stance_fraction == pytest.approx(0.6, abs=0.02)
    assert s.peak_grf_bw == pytest.approx(1.7)
    assert s.hip_range_deg == pytest.approx(40, abs=0.5)
    assert s.knee_swing_flexion_deg == pytest.approx(60, abs=0.5)
    assert s.ankle_range_deg == pytest.approx(30, abs=0.5)
    assert not s.fell


def test_step_time_asymmetry_sees_a_limp():
    s = gait_stats(_synthetic_trace(shift_l=0.6), t_start=2.0)[0]
    # right steps take 0.4 s (from left strike), left steps 0.6 s: |0.4 − 0.6| / 0.5
    assert s.step_time_asymmetry == pytest.approx(0.4, abs=0.05)


def test_objective_rewards_walking_longer_and_at_the_target_speed():
    good = gait_stats(_synthetic_trace(), t_start=2.0)[0]
    slow = gait_stats(_synthetic_trace(speed=0.8), t_start=2.0)[0]
    fell = gait_stats(_synthetic_trace(), t_start=2.0)[0]
    fell.fell, fell.fall_time = True, 5.0
    w = ObjectiveWeights()
    assert objective(good, w)["fall"] == 0.0 and objective(good, w)["speed"] == 0.0
    assert objective(slow, w)["speed"] == pytest.approx(w.speed * (0.4 - w.speed_tolerance))
    assert objective(fell, w)["fall"] == pytest.approx(w.fall * 0.5)
    # surviving pays most: falling halfway costs more than walking 0.4 m/s too slowly
    assert objective(good, w)["total"] < objective(slow, w)["total"] < objective(fell, w)["total"]


def test_optimization_resumes_where_it_stopped_on_any_thread_count(tmp_path):
    common = dict(popsize=4, duration=0.6, t_start=0.2, variants=2, init=HEALTHY)
    straight = run_optimization(OptimizeConfig(out=str(tmp_path / "a.yaml"), generations=3, nthread=1, **common), quiet=True)
    run_optimization(OptimizeConfig(out=str(tmp_path / "b.yaml"), generations=2, nthread=1, **common), quiet=True)
    with pytest.raises(ValueError, match="another configuration"):
        run_optimization(OptimizeConfig(out=str(tmp_path / "b.yaml"), generations=3, seed=9, nthread=1, **common), quiet=True)
    # freed cores can join a stopped search: the walks, so the search, do not depend on the threads
    resumed = run_optimization(OptimizeConfig(out=str(tmp_path / "b.yaml"), generations=3, nthread=2, **common), quiet=True)
    assert resumed["generations"] == 3
    assert resumed["best_score"] == straight["best_score"]
    a = [json.loads(line)["best"] for line in (tmp_path / "a.history.jsonl").read_text().splitlines()]
    b = [json.loads(line)["best"] for line in (tmp_path / "b.history.jsonl").read_text().splitlines()]
    assert a == b
    assert load_params(tmp_path / "b.yaml").shape == (len(GH2010.names),)


def test_judging_the_nominal_walk_scores_the_shape_unperturbed_and_the_falls_over_all(healthy_params):
    """--judge nominal: a candidate's score is its unperturbed walk's terms with the fall term of the
    worst walk; hard pushes change the score only through falls, where the default's scoring walk
    brings its own (recovery-step) ground force and speed."""
    # the optimizer's logic on the physics its push and timing were chosen for
    adapted = load_params("params/reflex/mujoco/healthy.yaml")
    pop = np.stack([adapted, adapted * 1.02])
    common = dict(out="unused.yaml", popsize=2, duration=1.5, t_start=0.2, nthread=2,
                  init="params/reflex/mujoco/healthy.yaml", push=30.0, push_time=0.4, aggregate="worst",
                  init_noise=0.03, physics="mujoco")
    alone, alone_parts = Evaluator(OptimizeConfig(variants=1, **common))(pop)
    nominal, nominal_parts = Evaluator(OptimizeConfig(variants=3, judge="nominal", **common))(pop)
    aggregate, aggregate_parts = Evaluator(OptimizeConfig(variants=3, **common))(pop)
    assert all(p["fall"] == 0 for p in alone_parts)
    assert all(p["fell"] >= 1 for p in nominal_parts)  # a 30 N·s push fells one variant of each
    falls = np.array([p["fall"] for p in nominal_parts])
    np.testing.assert_allclose(nominal, alone + falls)
    assert [p["grf"] for p in nominal_parts] == [p["grf"] for p in alone_parts]
    assert [p["grf"] for p in aggregate_parts] != [p["grf"] for p in alone_parts]
    with pytest.raises(ValueError, match="judge"):
        OptimizeConfig(out="unused.yaml", judge="median")


def test_walk_command_reports_the_gait_and_records_a_bag(tmp_path):
    result = walk_command("healthy", duration=3.0, record=str(tmp_path / "bag"))
    for key in ("condition", "duration", "fell", "fall_time", "distance", "mean_speed", "steps",
                "peak_grf_bw", "step_time_asymmetry", "stance_fraction"):
        assert key in result
    rec = read_gait_bag(tmp_path / "bag")
    end = result["fall_time"] if result["fell"] else 3.0
    assert rec.q.shape[1] == 9 and rec.t[-1] == pytest.approx(end, abs=0.011)
    assert rec.q[-1, DOF_NAMES.index("pelvis_tx")] == pytest.approx(result["distance"] + rec.q[0, 1], abs=1e-4)


def test_a_recorded_bag_holds_the_walk_exactly(tmp_path):
    walked = walk_conditions(["healthy"], duration=1.0)
    record_bag(walked, 0, tmp_path / "bag")
    rec = read_gait_bag(tmp_path / "bag")
    np.testing.assert_array_equal(rec.q, walked.trace.q[0])
    np.testing.assert_array_equal(rec.qd, walked.trace.qd[0])
    np.testing.assert_array_equal(rec.excitation, walked.trace.excitation[0])
    np.testing.assert_array_equal(rec.leg_state, walked.trace.leg_state[0])


def test_a_push_acts_for_its_duration_from_its_time_and_a_reset_clears_it(healthy_params):
    from exo_gait.rollout.walker import PUSH_DURATION

    w = Walker(["healthy"] * 2, healthy_params)
    w.reset()
    w.push([0], 0.05, 12.0)  # N·s at 50 ms
    forces = []
    for _ in range(round(0.2 / w.sim.config.dt)):  # 200 ms
        w.step()
        forces.append(w.sim.pelvis_push.copy())
    forces = np.asarray(forces)
    on = np.flatnonzero(forces[:, 0] != 0.0)
    assert on.size == round(PUSH_DURATION / w.sim.config.dt)
    assert forces[on, 0] == pytest.approx(12.0 / PUSH_DURATION)
    assert np.all(forces[:, 1] == 0.0)
    w.push([1], 0.3, 5.0)
    w.reset([1])
    for _ in range(round(0.3 / w.sim.config.dt)):
        w.step()
        assert w.sim.pelvis_push[1] == 0.0


def test_push_option_parses_impulse_at_time_and_rejects_nonsense():
    assert Push.parse("20@5") == Push(20.0, 5.0)
    assert Push.parse("-15N·s@4.5") == Push(-15.0, 4.5)
    for bad in ("20", "@5", "abc@1", "5@-1", "nan@2"):
        with pytest.raises(ValueError, match="IMPULSE@TIME"):
            Push.parse(bad)


def test_delay_jitter_changes_the_walk_and_zero_jitter_is_the_nominal_walk():
    nominal = walk_conditions(["healthy"], duration=1.5).trace
    zero = walk_conditions(["healthy"], duration=1.5, delay_jitter=0.0).trace
    jittered = walk_conditions(["healthy"], duration=1.5, delay_jitter=0.002).trace
    np.testing.assert_array_equal(zero.q, nominal.q)
    assert np.abs(jittered.q - nominal.q).max() > 1e-4


def test_a_hard_push_backward_makes_the_gait_fall_and_a_gentle_one_does_not():
    hard = walk_conditions(["healthy"], duration=4.0, pushes=[Push(-150.0, 1.5)]).trace
    gentle = walk_conditions(["healthy"], duration=4.0, pushes=[Push(-2.0, 1.5)]).trace
    assert hard.fell[0] and hard.fall_time[0] > 1.5
    assert not gentle.fell[0]


def test_robustness_counts_falls_per_seed():
    from exo_gait.evaluation.walks import parse_seeds
    from exo_gait.experiments.robustness import robustness_command

    assert parse_seeds("1-3,7") == [1, 2, 3, 7]
    with pytest.raises(ValueError, match="A-B"):
        parse_seeds("one")
    r = robustness_command("healthy", seeds="1-3", noise=0.02, duration=3.0)
    assert r["walks"] == 3 and r["falls"] == len(r["fall_times"])
    limp = robustness_command("healthy", reflex=None, seeds="1-2", noise=0.6, duration=3.0)
    assert limp["falls"] == 2  # 0.6 rad of initial noise topples any gait


def test_proximity_term_picks_the_candidate_nearest_the_reference(tmp_path):
    common = dict(popsize=6, duration=0.3, t_start=0.1, variants=1, nthread=1, init=HEALTHY, generations=1,
                  rel_std=0.3, seed=1)
    free = run_optimization(OptimizeConfig(out=str(tmp_path / "free.yaml"), **common), quiet=True)
    near = run_optimization(OptimizeConfig(out=str(tmp_path / "near.yaml"), proximity=1e6, **common), quiet=True)
    from exo_gait.experiments.optimize import optimized_names

    idx = [GH2010.index(n) for n in optimized_names()]
    ref = load_params(HEALTHY)[idx]

    def relative_change(path):
        p = load_params(path)[idx]
        return float(np.mean(((p - ref) / np.maximum(np.abs(ref), 0.05)) ** 2))

    # the same population (same seed); the proximity term chose the candidate nearest the healthy gains
    assert relative_change(tmp_path / "near.yaml") < relative_change(tmp_path / "free.yaml")
    assert near["components"]["proximity"] > 0 and "proximity" not in free["components"]


def test_optimize_also_searches_a_parameter_scone_keeps_fixed(tmp_path):
    from exo_gait.control.reflex_params import write_gains_yaml

    start = dict(zip(GH2010.names, load_params(HEALTHY).tolist()), liftoff_fade_load=0.4)
    write_gains_yaml(tmp_path / "start.yaml", start)
    common = dict(popsize=4, duration=0.3, t_start=0.1, variants=1, nthread=1, init=str(tmp_path / "start.yaml"),
                  generations=1, rel_std=0.3, seed=1)
    fade = GH2010.index("liftoff_fade_load")
    fixed = run_optimization(OptimizeConfig(out=str(tmp_path / "fixed.yaml"), **common), quiet=True)
    free = run_optimization(OptimizeConfig(out=str(tmp_path / "free.yaml"), optimize_also=("liftoff_fade_load",),
                                           **common), quiet=True)
    assert load_params(fixed["out"])[fade] == 0.4
    assert load_params(free["out"])[fade] != 0.4 and 0.0 <= load_params(free["out"])[fade] <= 2.0
    with pytest.raises(ValueError, match="no bounds"):
        OptimizeConfig(optimize_also=("swing_load_threshold",))


def test_strike_terms_score_the_sink_speed_and_knee_flexion_at_heel_strike_only_when_weighted():
    trace = _synthetic_trace()
    trace.qd[0, :, DOF_NAMES.index("pelvis_ty")] = -0.3  # sinking at 0.3 m/s throughout
    knee = DOF_NAMES.index("knee_angle_r")
    trace.q[0, :, knee] -= np.radians(20)  # the right knee 20° more flexed everywhere, at its strikes too
    s = gait_stats(trace, t_start=2.0)[0]
    assert s.strike_sink_speed == pytest.approx(0.3)
    # mean over both legs' strikes: right ≈ 20°, left ≈ 0° (its synthetic knee is straight at the strike)
    assert s.strike_knee_flexion_deg == pytest.approx(10.0, abs=0.5)
    assert objective(s, ObjectiveWeights())["strike"] == 0.0  # off by default: old scores are unchanged
    w = ObjectiveWeights(strike_sink=100.0, strike_knee=2.0, strike_knee_max_deg=5.0)
    assert objective(s, w)["strike"] == pytest.approx(100.0 * (0.3 - 0.25) + 2.0 * (s.strike_knee_flexion_deg - 5.0))


def test_a_perturbed_walk_is_the_body_its_drawn_muscles_name_and_each_generation_draws_anew():
    """--perturb-walks: each of the K bodies around the condition walks exactly as the spec string
    of its drawn factors does as a --model (same score, same falls), and the next generation draws
    other muscles; the condition's own walks keep theirs."""
    from exo_gait.learning.randomization import GROUP_OF, muscle_factors
    from exo_gait.physics.model import MUSCLE_GROUPS

    common = dict(out="unused.yaml", popsize=2, duration=1.0, t_start=0.2, nthread=1, variants=1,
                  init="params/reflex/healthy.yaml", seed=4)
    pop = np.stack([load_params("params/reflex/healthy.yaml")] * 2) * np.array([[1.0], [1.01]])
    perturbed = Evaluator(OptimizeConfig(perturb_walks=1, perturb_fmax=0.4, perturb_lopt=0.1, **common))
    totals, parts = perturbed(pop, generation=0)
    rng = np.random.default_rng((4, 0, 7))
    fmax, lopt = muscle_factors(rng, 1, 0.4)[0], muscle_factors(rng, 1, 0.1)[0]
    spec = "+".join(f"{g}.{field}={float(factors[list(GROUP_OF).index(k)])!r}" for k, g in enumerate(MUSCLE_GROUPS)
                    for field, factors in (("fmax", fmax), ("lopt", lopt)))
    explicit_totals, explicit_parts = Evaluator(OptimizeConfig(models=(spec,), **common))(pop, generation=0)
    np.testing.assert_array_equal(totals, explicit_totals)
    assert [p["perturbed"] for p in parts] == [p[spec] for p in explicit_parts]
    assert [p["perturbed.fell"] for p in parts] == [p[f"{spec}.fell"] for p in explicit_parts]
    muscles = perturbed.walker.sim.muscles.params
    ids = np.flatnonzero(perturbed.perturbed_body >= 0)
    first = muscles.fmax[ids].copy()
    np.testing.assert_array_equal(muscles.fmax[ids], perturbed.nominal.fmax[ids] * fmax)  # every candidate alike
    perturbed(pop, generation=1)
    assert not np.array_equal(muscles.fmax[ids], first)
    own = np.flatnonzero(perturbed.perturbed_body < 0)
    np.testing.assert_array_equal(muscles.fmax[own], perturbed.nominal.fmax[own])
    with pytest.raises(ValueError, match="perturb_lopt > 0 or perturb_severity"):
        OptimizeConfig(out="unused.yaml", perturb_walks=2)


def test_perturbed_bodies_around_all_scatter_around_the_condition_and_each_model_in_turn():
    """--perturb-around all: with one model and two perturbed walks, the first scatters around the
    condition (healthy) and the second around the model (short_hamstring: its own hamstring l_opt
    × 0.8, times its drawn factors)."""
    from exo_gait.learning.randomization import muscle_factors
    from exo_gait.physics.impairments import impaired_params

    common = dict(out="unused.yaml", popsize=1, duration=0.2, t_start=0.0, nthread=1, variants=1,
                  init="params/reflex/healthy.yaml", seed=4, perturb_walks=2, perturb_lopt=0.1)
    ev = Evaluator(OptimizeConfig(models=("short_hamstring",), perturb_around="all", **common))
    assert ev.bodies == ("healthy", "short_hamstring", "healthy", "short_hamstring")
    ev(load_params("params/reflex/healthy.yaml")[None], generation=0)
    lopt = ev.walker.sim.muscles.params.lopt
    healthy, short = impaired_params(["healthy", "short_hamstring"]).lopt
    np.testing.assert_allclose(ev.nominal.lopt[[2, 3]], [healthy, short])
    rng = np.random.default_rng((4, 0, 7))
    muscle_factors(rng, 2, 0.0)  # the F_max factors, drawn first
    factors = muscle_factors(rng, 2, 0.1)
    np.testing.assert_allclose(lopt[2:], [healthy * factors[0], short * factors[1]])
    assert not np.allclose(factors[1], 1.0)
    assert Evaluator(OptimizeConfig(models=("short_hamstring",), **common)).bodies[2:] == ("healthy", "healthy")
    with pytest.raises(ValueError, match="perturb_around"):
        OptimizeConfig(out="unused.yaml", perturb_around="patients")


def test_severity_perturbations_walk_the_drawn_severities_of_each_family_in_turn():
    """--perturb-severity: the K bodies are `<family>@<s>` of short_hamstring, weak_hamstring,
    weak_iliopsoas in turn, s within each family's range, scored as those conditions are as
    --models; the next generation draws other severities."""
    from exo_gait.physics.impairments import impaired_params, parse_severity, severity_range

    common = dict(out="unused.yaml", popsize=1, duration=1.0, t_start=0.2, nthread=1, variants=1,
                  init="params/reflex/healthy.yaml", seed=3)
    ev = Evaluator(OptimizeConfig(perturb_walks=3, perturb_severity=True, **common))
    pop = load_params("params/reflex/healthy.yaml")[None]
    totals, parts = ev(pop, generation=0)
    drawn = ev.severities(0)
    assert [parse_severity(c)[0] for c in drawn] == ["short_hamstring", "weak_hamstring", "weak_iliopsoas"]
    for c in drawn:
        family, s = parse_severity(c)
        lo, hi = severity_range(family)
        assert lo < s < hi
    ids = np.flatnonzero(ev.perturbed_body >= 0)
    np.testing.assert_allclose(ev.walker.sim.muscles.params.fmax[ids], impaired_params(drawn).fmax)
    np.testing.assert_allclose(ev.walker.sim.muscles.params.lopt[ids], impaired_params(drawn).lopt)
    explicit_totals, explicit_parts = Evaluator(OptimizeConfig(models=tuple(drawn), **common))(pop, generation=0)
    np.testing.assert_allclose(totals, explicit_totals)
    assert parts[0]["perturbed"] == pytest.approx(sum(explicit_parts[0][c] for c in drawn))
    assert ev.severities(1) != drawn
    rng = np.random.default_rng((3, 0, 8))  # one body per family: uniform over the whole range
    assert [parse_severity(c)[1] for c in drawn] == [rng.uniform(*severity_range(parse_severity(c)[0])) for c in drawn]
    six = Evaluator(OptimizeConfig(perturb_walks=6, perturb_severity=True, **common)).severities(0)
    assert [parse_severity(c)[0] for c in six] == 2 * [parse_severity(c)[0] for c in drawn]
    for family_draws in (six[0::3], six[1::3], six[2::3]):  # stratified: one in each half of the range
        (family, first), (_, second) = (parse_severity(c) for c in family_draws)
        lo, hi = severity_range(family)
        assert lo <= first <= (lo + hi) / 2 <= second <= hi


def test_the_stride_term_scores_the_stride_time_outside_its_band_only_when_weighted():
    s = gait_stats(_synthetic_trace(stride=1.36, shift_l=0.68), t_start=2.0)[0]
    assert s.step_time_r + s.step_time_l == pytest.approx(1.36, abs=0.02)
    assert objective(s, ObjectiveWeights())["stride"] == 0.0  # off by default: old scores are unchanged
    assert objective(s, ObjectiveWeights(stride=100.0))["stride"] == pytest.approx(100 * (s.step_time_r + s.step_time_l - 1.2))
    inside = gait_stats(_synthetic_trace(stride=1.1, shift_l=0.55), t_start=2.0)[0]
    assert objective(inside, ObjectiveWeights(stride=100.0))["stride"] == 0.0


def test_a_checkpoint_written_before_a_weight_existed_still_resumes():
    from dataclasses import asdict

    from exo_gait.experiments.optimize import _resumable

    cfg = asdict(OptimizeConfig(out="unused.yaml"))
    older = dict(cfg, weights={k: v for k, v in cfg["weights"].items() if k not in ("stride", "stride_time_s")})
    assert _resumable(older) == _resumable(cfg)
    assert _resumable(dict(cfg, weights=dict(cfg["weights"], stride=5.0))) != _resumable(cfg)
