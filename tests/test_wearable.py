"""The wearable policy: domain randomization of device and patient, the torque
penalty beside the smoothness penalty, params/train/wearable.yaml trained on the smoke scale, the
(smooth_coef, torque_coef) matrix, and the Pareto figure of its records."""
from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest
import torch
import yaml

from exo_gait.control.actuator import load_actuator
from exo_gait.learning.randomization import GROUP_OF, RandomizeConfig
from exo_gait.learning.train import load_config, train_config
from exo_gait.learning.vec_env import EnvConfig, ExoEnv
from exo_gait.physics.impairments import impaired_params
from exo_gait.physics.model import DOF_NAMES, MUSCLE_NAMES

REPO = Path(__file__).resolve().parents[1]
HAMSTRINGS = [MUSCLE_NAMES.index("hamstrings_r"), MUSCLE_NAMES.index("hamstrings_l")]
TINY = ["env.nsim=4", "env.nthread=1", "rollout_steps=8", "ppo.hidden=[16, 16]", "disc.hidden=[8, 8]",
        "disc.batch_size=16", "eval_every=0", "eval_seconds=0.1", "checkpoint_every=1", "update_threads=1",
        "total_steps=64", "ppo.bf16=false"]
"""A wearable training of 2 updates of 4 simulations x 8 steps (as params/experiments/smoke.yaml)."""


# ------------------------------------------------------------------------------ configs --
def test_the_thesis_configs_keep_the_thesis_loss_and_device_and_wearable_turns_all_on():
    for path in sorted((REPO / "params/train").glob("*.yaml")):
        cfg = load_config(path)
        if path.stem == "wearable":
            continue
        assert cfg.ppo.smooth_coef == 0.0 and cfg.ppo.torque_coef == 0.0, path.name
        assert not cfg.env.randomize.enabled and load_actuator(cfg.env.actuator).ideal, path.name
        assert cfg.env.observation == "full", path.name
    w, gp = load_config(REPO / "params/train/wearable.yaml"), load_config(REPO / "params/train/gail_gp.yaml")
    assert w.ppo.smooth_coef > 0 and w.ppo.torque_coef > 0
    assert w.env.actuator == "realistic" and w.env.observation == "device" and w.env.disc_observation == "full"
    assert w.env.randomize.device and w.env.randomize.patient
    # GAIL+GP otherwise: the same algorithm, discriminator and patient
    assert (w.algo, w.lstm, w.disc, w.env.conditions) == (gp.algo, gp.lstm, gp.disc, gp.env.conditions)


@pytest.mark.parametrize("bad, message", [
    (dict(latency_s=(0.02, 0.05)), r"latency_s .* hi <= 0.03"),
    (dict(bandwidth_hz=(0.0, 10.0)), r"bandwidth_hz .* 0 < lo"),
    (dict(rate_limit_nm_per_s=(2000.0, 600.0)), r"lo <= hi"),
    (dict(lopt=1.5), r"lopt is 1.5; expected a relative half-width in \[0, 1\)"),
    (dict(muscle_draw="side"), r"muscle_draw is 'side'; expected one of \['muscle', 'group'\]"),
])
def test_a_bad_range_is_refused_saying_what_is_expected(bad, message):
    with pytest.raises(ValueError, match=message):
        RandomizeConfig(**bad)


def test_a_noise_or_friction_factor_on_an_ideal_device_is_refused():
    with pytest.raises(ValueError, match="noise_scale scales the actuator's sensor noise.*set env.actuator"):
        ExoEnv(EnvConfig(nsim=1, nthread=1, randomize=RandomizeConfig(noise_scale=(0.5, 2.0))))


# ---------------------------------------------------------------------- randomization --
def _rollout(config: EnvConfig, steps: int = 20) -> np.ndarray:
    env = ExoEnv(config, seed=4)
    obs = [env.reset()]
    action = np.tile([0.3, -0.2, -0.1, 0.25], (config.nsim, 1))
    for k in range(steps):
        obs.append(env.step(action * np.sin(0.3 * k)).obs)
    return np.stack(obs)


def test_no_randomization_is_the_environment_without_it_bit_for_bit():
    plain = EnvConfig(nsim=2, nthread=1)
    assert ExoEnv(plain).randomization is None
    assert np.array_equal(_rollout(plain), _rollout(dataclasses.replace(plain, randomize=RandomizeConfig())))


def test_device_ranges_of_one_point_each_reproduce_the_actuator_they_centre_on():
    """The per-simulation drive (randomization.RandomizedDrive) with every range a single point is the
    realistic actuator's own drive and sensors: the same walk."""
    real = load_actuator("realistic")
    device = EnvConfig(nsim=2, nthread=1, actuator="realistic", observation="device")
    point = RandomizeConfig(latency_s=(real.latency_s,) * 2, bandwidth_hz=(real.bandwidth_hz,) * 2,
                            rate_limit_nm_per_s=(real.rate_limit_nm_per_s,) * 2, noise_scale=(1.0, 1.0),
                            friction_scale=(1.0, 1.0))
    a, b = _rollout(device), _rollout(dataclasses.replace(device, randomize=point))
    np.testing.assert_allclose(a, b, rtol=0, atol=1e-9)
    assert not np.array_equal(a, _rollout(dataclasses.replace(device, randomize=dataclasses.replace(
        point, latency_s=(0.0, 0.0)))))  # and the latency it draws does act


def test_the_wearable_env_walks_the_same_through_the_fused_drive_as_stepping_it(monkeypatch):
    """params/train/wearable.yaml's env (the realistic device, randomized per simulation, re-drawn at
    each of the short episodes' auto-resets): its 10 ms steps through the drive inside the fused step
    give the observations of stepping the drive one physics step at a time."""
    from exo_gait.control import actuator

    env = dataclasses.replace(load_config(REPO / "params/train/wearable.yaml").env, nsim=3, nthread=1,
                              episode_seconds=0.05)
    fused = _rollout(env, steps=12)
    monkeypatch.setattr(actuator, "advance", actuator.advance_by_steps)
    stepped = _rollout(env, steps=12)
    assert np.array_equal(fused, stepped)


def test_randomized_episodes_draw_muscles_per_simulation_and_redraw_them_at_each_reset():
    rand = RandomizeConfig(fmax=0.1, lopt=0.1, latency_s=(0.0, 0.03))
    env = ExoEnv(EnvConfig(nsim=6, nthread=1, episode_seconds=0.02, randomize=rand), seed=1)
    params = env.walker.sim.muscles.params
    centre = impaired_params(["short_hamstring"] * 6)
    env.reset()
    fmax, lopt = params.fmax / centre.fmax, params.lopt / centre.lopt
    assert np.all((0.9 <= fmax) & (fmax <= 1.1)) and np.all((0.9 <= lopt) & (lopt <= 1.1))
    assert len({tuple(row) for row in fmax.round(12)}) == 6  # each simulation its own patient
    np.testing.assert_allclose(fmax[:, :7], fmax[:, 7:])  # one factor per group: both sides alike
    np.testing.assert_allclose(fmax, fmax[:, GROUP_OF[:7]][:, GROUP_OF])
    # short_hamstring's hamstrings vary around its 0.8 l_opt
    healthy = impaired_params(["healthy"])
    ham = params.lopt[:, HAMSTRINGS] / healthy.lopt[0, HAMSTRINGS]
    assert np.all((0.72 <= ham) & (ham <= 0.88))
    # the muscles start equilibrated at the drawn l_opt (the reset came after the draw)
    assert np.allclose(env.walker.sim.muscles.lce_norm, env.walker.sim.muscles.state.lce / params.lopt)
    lags = env.randomization.drive.lag.copy()
    assert lags.min() >= 0 and lags.max() <= round(0.03 / env.walker.sim.config.dt) and len(set(lags)) > 1
    before = params.fmax.copy()
    env.step(np.zeros((6, 4)))
    assert np.array_equal(params.fmax, before)  # nothing drawn within an episode
    out = env.step(np.zeros((6, 4)))
    assert out.truncated.all()  # every episode ended and restarted: every simulation drew again
    assert np.all(np.abs(params.fmax - before).max(axis=1) > 0)
    for _ in range(6):  # every draw around the condition's own parameters, not around the last draw
        env.step(np.zeros((6, 4)))
    assert np.all(np.abs(params.fmax / centre.fmax - 1) <= 0.1) and np.all(np.abs(params.lopt / centre.lopt - 1) <= 0.1)
    assert not np.array_equal(env.randomization.drive.lag, lags)


def test_per_muscle_draws_set_the_two_sides_apart():
    env = ExoEnv(EnvConfig(nsim=2, nthread=1, randomize=RandomizeConfig(fmax=0.1, muscle_draw="muscle")), seed=2)
    env.reset()
    fmax = env.walker.sim.muscles.params.fmax / impaired_params(["short_hamstring"] * 2).fmax
    assert not np.allclose(fmax[:, :7], fmax[:, 7:])
    assert np.array_equal(env.walker.sim.muscles.params.lopt, impaired_params(["short_hamstring"] * 2).lopt)


def test_the_noise_scale_scales_each_simulations_sensor_noise():
    env = ExoEnv(EnvConfig(nsim=3, nthread=1, actuator="realistic", randomize=RandomizeConfig(noise_scale=(0.5, 2.0))))
    env.randomization.noise_scale[:] = [0.5, 1.0, 2.0]
    hip = DOF_NAMES.index("hip_flexion_r")
    noise = np.stack([env.sensed(np.zeros((3, 18)))[:, hip] for _ in range(4000)])
    np.testing.assert_allclose(noise.std(axis=0) / env.actuator.angle_noise_rad, [0.5, 1.0, 2.0], rtol=0.05)


# ---------------------------------------------------------------------- the whole path --
def test_the_wearable_config_trains_on_the_smoke_scale_with_randomization_and_both_penalties(tmp_path):
    """Two updates of params/train/wearable.yaml (randomized device and muscles, smoothness and torque
    penalties): both penalties are logged and enter the gradient (torque_coef 0 trains other weights
    from the same rollouts), the policy file is a device policy with its actuator, a resumed run is
    the straight one (the randomization's stream is in the checkpoint), and the sweep's record of it
    evaluated through the device carries what the Pareto figure reads."""
    from exo_gait.experiments.pareto import pareto_points
    from exo_gait.experiments.sweep.orchestration import evaluate_run
    from exo_gait.experiments.sweep.schema import Run
    from exo_gait.learning.policy_file import load_policy_file

    cfg = load_config(REPO / "params/train/wearable.yaml", TINY)
    assert cfg.env.randomize.enabled and cfg.ppo.torque_coef > 0 and cfg.ppo.smooth_coef > 0
    straight = train_config(cfg, run_dir=tmp_path / "straight", progress=False)
    assert straight["updates"] == 2
    last = straight["last"]
    assert last["loss/torque"] > 0 and last["loss/smooth"] > 0
    runner = load_policy_file(straight["policy_file"])
    assert runner.observation == "device" and runner.payload["obs_dim"] == 10
    assert runner.payload["actuator"]["latency_s"] == load_actuator("realistic").latency_s
    saved = yaml.safe_load((tmp_path / "straight" / "config.yaml").read_text())
    assert saved["env"]["randomize"]["lopt"] == 0.1 and saved["ppo"]["torque_coef"] == cfg.ppo.torque_coef

    no_torque = dataclasses.replace(cfg, ppo=dataclasses.replace(cfg.ppo, torque_coef=0.0))
    other = train_config(no_torque, run_dir=tmp_path / "no_torque", progress=False, max_updates=1)
    assert "loss/torque" not in other["last"]
    first = train_config(cfg, run_dir=tmp_path / "split", progress=False, max_updates=1)
    a = torch.load(tmp_path / "split" / "checkpoint.pt", weights_only=False)["agent"]
    b = torch.load(tmp_path / "no_torque" / "checkpoint.pt", weights_only=False)["agent"]
    assert first["last"]["reward/mean"] == other["last"]["reward/mean"]  # the same rollout and discriminator
    assert any(not torch.equal(a[k], b[k]) for k in a if k.startswith("actor."))  # but another gradient

    resumed = train_config(cfg, resume=True, run_dir=tmp_path / "split", progress=False)
    assert resumed["steps"] == straight["steps"]
    s = torch.load(tmp_path / "straight" / "checkpoint.pt", weights_only=False)
    r = torch.load(tmp_path / "split" / "checkpoint.pt", weights_only=False)
    assert set(s["env_streams"]) == {"sensor", "randomize"}
    for k in s["agent"]:
        assert torch.equal(s["agent"][k], r["agent"][k]), f"agent.{k} differs after resume"

    run = Run("single", "wearable_smooth1_torque0.01", str(REPO / "params/train/wearable.yaml"), ("short_hamstring",), 64)
    evaluation = {"rollouts": 1, "duration": 0.3, "seed": 0, "actuator": "realistic",
                  "reflex": "params/reflex/healthy.yaml"}
    records = evaluate_run(run, Path(straight["policy_file"]), evaluation, {"steps": 64, "wall_s": 1.0})
    assert records[0]["actuator"]["bandwidth_hz"] == load_actuator("realistic").bandwidth_hz
    [point] = pareto_points(records)
    assert point["hip_rms_nm"] > 0 and point["hip_dtorque_nm"] > 0 and point["dtw_ratio"] > 0


# ----------------------------------------------------------------------------- matrix --
def test_the_wearable_matrix_is_a_three_by_three_grid_of_the_two_penalties_through_the_device():
    """Nine cells of the two penalties on the device observation, 6e6 steps each, each evaluated on
    the healthy model too; the default cell again on the full observation (what losing the states a
    device does not measure costs) and with the healthy model trained beside the patient, as it is,
    with an LSTM, with a short observation history and with its torque penalised more on the healthy
    model; and cells trained longer."""
    from exo_gait.experiments.sweep.schema import load_matrix

    m = load_matrix(REPO / "params/experiments/wearable.yaml")
    cells, full, with_healthy, longer = {}, [], [], []
    for run in m.runs:
        cfg = load_config(run.config, list(run.set))
        assert run.seed == 0 and run.name.endswith("_short_hamstring_s0")
        assert Path(run.config).name == "wearable.yaml" and cfg.env.randomize.enabled
        if run.steps != 6_000_000:
            longer.append((cfg.ppo.smooth_coef, cfg.ppo.torque_coef, cfg.env.observation, run.steps,
                           run.trained_on, cfg.ppo.healthy_torque_coef, run.continues))
            continue
        if run.trained_on == ("short_hamstring", "healthy"):  # the comparison: the healthy model trained beside
            with_healthy.append((cfg.ppo.smooth_coef, cfg.ppo.torque_coef, cfg.lstm, cfg.history, cfg.ppo.healthy_torque_coef))
            continue
        assert not cfg.lstm and not cfg.history and not cfg.ppo.healthy_torque_coef
        assert run.trained_on == ("short_hamstring",) and run.zero_shot == ("healthy",)
        if cfg.env.observation == "full":
            full.append((cfg.ppo.smooth_coef, cfg.ppo.torque_coef))
            continue
        assert cfg.env.observation == "device"
        cells[(cfg.ppo.smooth_coef, cfg.ppo.torque_coef)] = run.name
    smooth, torque = sorted({s for s, _ in cells}), sorted({t for _, t in cells})
    assert len(cells) == 9 == len(smooth) * len(torque) and len(smooth) == len(torque) == 3
    assert smooth[0] == 0.0 and torque[0] == 0.0  # each penalty's grid starts at none
    wearable = load_config(REPO / "params/train/wearable.yaml")
    assert (wearable.ppo.smooth_coef, wearable.ppo.torque_coef) in cells  # the default is a cell
    assert full == [(wearable.ppo.smooth_coef, wearable.ppo.torque_coef)]  # and once more on the full observation
    # and with the healthy model trained beside the patient: memoryless, recurrent, with a short history,
    # and with more torque penalty on the healthy model
    assert with_healthy == [(*full[0], False, 0, 0.0), (*full[0], True, 0, 0.0), (*full[0], False, 3, 0.0),
                            (*full[0], False, 0, 1.0), (*full[0], False, 0, 0.3)]
    # and cells trained longer: of the grid, and the healthy-penalty cell on from its own checkpoint
    assert all((s, t) in cells and obs == "device" and steps > 6_000_000 for s, t, obs, steps, *_ in longer)
    assert [cell[4:] for cell in longer if cell[4] != ("short_hamstring",)] == [
        (("short_hamstring", "healthy"), 1.0, "wearable_smooth1_torque0.01_healthy1_with_healthy_short_hamstring_s0")]
    assert m.evaluation["actuator"] == "realistic"
    for key in ("out_dir", "policies_dir", "park_dir", "results"):
        assert "wearable" in str(getattr(m, key)), key


# ----------------------------------------------------------------------------- Pareto --
def _record(algorithm: str, ratio: float, hip_rms: float, hip_dtau: float, falls: int = 0,
            condition: str = "short_hamstring", observation: str = "device") -> dict:
    """A sweep record of one cell with a pathological DTW of 1 (so the ratio is the corrected DTW),
    both hips alike; the knees carry ten times the torque (the figure reads only the hips)."""
    joint = {"rms_torque_nm": hip_rms, "mean_abs_power_w": 1.0, "mean_abs_dtorque_nm": hip_dtau}
    knee = {k: 10 * v for k, v in joint.items()}
    gait = lambda dtw, f: {"mse": dtw, "mae": dtw, "dtw": {"mean": dtw, "std": 0.0}, "falls": f}  # noqa: E731
    return {"experiment": "single", "algorithm": algorithm, "condition": condition, "seed": 0,
            "rollouts": 10, "run": f"{algorithm}_short_hamstring_s0", "observation": observation,
            "pathological": gait(1.0, 10), "corrected": gait(ratio, falls),
            "exo": {"hip_flexion_r": joint, "hip_flexion_l": joint, "knee_angle_r": knee, "knee_angle_l": knee}}


FAKE = [
    _record("strong", 0.30, 20.0, 2.0),   # the best ratio that walks: on both fronts
    _record("gentle", 0.45, 10.0, 1.0),   # less torque, less change, worse ratio: on both fronts
    _record("worse", 0.50, 25.0, 3.0),    # beaten by strong on every axis: on no front
    _record("jerky", 0.30, 20.0, 4.0),    # strong's ratio and RMS, more change: on the RMS front only
    _record("falls", 0.10, 5.0, 0.5, falls=2),  # the best numbers, but its corrected gait falls: no candidate
]


def test_the_front_holds_the_cells_no_walking_cell_beats_on_both_axes():
    from exo_gait.experiments.pareto import mark_fronts, non_dominated, pareto_points

    points = {p["label"]: p for p in mark_fronts(pareto_points(FAKE))}
    rms = {k for k, p in points.items() if p["front"]["hip_rms_nm"]}
    dtau = {k for k, p in points.items() if p["front"]["hip_dtorque_nm"]}
    assert rms == {"strong", "gentle", "jerky"} and dtau == {"strong", "gentle"}
    assert {k for k, p in points.items() if p["front_all"]} == {"strong", "gentle"}
    assert points["strong"]["dtw_ratio"] == pytest.approx(0.30) and points["strong"]["hip_rms_nm"] == pytest.approx(20.0)
    # both hips pooled: RMS of the samples of the two, mean of their changes
    asym = _record("asym", 0.3, 0.0, 0.0)
    asym["exo"]["hip_flexion_r"] = {"rms_torque_nm": 3.0, "mean_abs_power_w": 0.0, "mean_abs_dtorque_nm": 1.0}
    asym["exo"]["hip_flexion_l"] = {"rms_torque_nm": 4.0, "mean_abs_power_w": 0.0, "mean_abs_dtorque_nm": 3.0}
    [p] = pareto_points([asym])
    assert p["hip_rms_nm"] == pytest.approx(np.sqrt(12.5)) and p["hip_dtorque_nm"] == pytest.approx(2.0)
    labels = [p["label"] for p in pareto_points([_record("wearable_smooth1_torque0", 0.3, 1, 1),
                                                 _record("wearable_smooth4_torque0", 0.4, 1, 1)])]
    assert labels == ["smooth1_torque0", "smooth4_torque0"]  # the prefix every cell shares goes
    # without the fallen cell's exclusion it would dominate every other
    assert non_dominated(np.array([[0.3, 20.0], [0.1, 5.0]])).tolist() == [False, True]


def test_the_healthy_models_torque_is_a_third_cost_beside_each_patients_point():
    """The wearable matrix's cells are evaluated on the healthy model too: the points stay the
    patient's, each with its healthy-model hip torque and falls, a third axis of the front."""
    from exo_gait.experiments.pareto import cost_axes, mark_fronts, pareto_points

    records = [_record("strong", 0.30, 20.0, 2.0), _record("gentle", 0.45, 10.0, 1.0),
               _record("strong", 0.9, 18.0, 2.0, falls=4, condition="healthy"),
               _record("gentle", 1.1, 2.0, 0.3, condition="healthy")]
    points = {p["label"]: p for p in mark_fronts(pareto_points(records))}
    assert set(points) == {"strong", "gentle"} and {p["condition"] for p in points.values()} == {"short_hamstring"}
    assert points["strong"]["healthy_hip_rms_nm"] == pytest.approx(18.0) and points["strong"]["healthy_falls"] == 4
    assert points["gentle"]["healthy_hip_rms_nm"] == pytest.approx(2.0) and points["gentle"]["healthy_falls"] == 0
    assert points["strong"]["dtw_ratio"] == pytest.approx(0.30)  # the patient's, not pooled with the healthy record
    assert "healthy_hip_rms_nm" in cost_axes(points.values())
    assert all(p["front"]["healthy_hip_rms_nm"] for p in points.values())  # one is better on each axis
    # a cell with no healthy record is on no front of that cost; without any, the axis is not drawn
    [lone] = mark_fronts(pareto_points([_record("strong", 0.3, 20.0, 2.0)]))
    assert lone["healthy_hip_rms_nm"] is None and "healthy_hip_rms_nm" not in lone["front"]
    # asked for the healthy model itself, it is one condition among the records like any other
    assert [p["healthy_hip_rms_nm"] for p in pareto_points(records, "healthy")] == [None, None]


def test_the_pick_is_the_walking_cell_within_ten_percent_of_the_best_ratio_nearest_the_torque_targets():
    from exo_gait.experiments.pareto import mark_fronts, pareto_points, pick, torque_cost

    points = mark_fronts(pareto_points(FAKE))
    labels = [p["label"] for p in points]
    assert labels[pick(points)] == "strong"  # gentle (0.45) is 50 % worse than strong (0.30); falls fell
    near = mark_fronts(pareto_points(FAKE + [_record("light", 0.32, 12.0, 0.8), _record("lighter", 0.34, 8.0, 0.5)]))
    assert near[pick(near)]["label"] == "light"  # 0.34 is 13 % above 0.30: out; 0.32 within 10 %, 12 < 20 N·m
    # both targets weigh: less RMS bought with much more change per 10 ms is not nearer them
    jerky = mark_fronts(pareto_points([_record("smooth", 0.30, 23.6, 1.16), _record("jerky", 0.29, 20.9, 1.74)]))
    assert [round(torque_cost(p), 2) for p in jerky] == [3.52, 3.83] and jerky[pick(jerky)]["label"] == "smooth"
    assert pick(mark_fronts(pareto_points([_record("falls", 0.1, 5.0, 0.5, falls=1)]))) is None
    # a policy that needs states no device measures is a reference: on no front, never shipped
    full = mark_fronts(pareto_points(FAKE + [_record("full", 0.29, 6.0, 0.4, observation="full")]))
    assert [p["label"] for p in full if p["front_all"]] == ["strong", "gentle"] and full[pick(full)]["label"] == "strong"
    assert not any(full[-1]["front"].values())
    old = dict(_record("old", 0.29, 6.0, 0.4))
    del old["observation"]  # a record that does not say: its policy saw the full observation
    assert pareto_points([old])[0]["observation"] == "full" and pick(mark_fronts(pareto_points([old]))) is None


def test_exo_gait_report_pareto_writes_the_figure_and_its_points(tmp_path):
    from exo_gait.cli import main

    records = tmp_path / "wearable.json"
    records.write_text(json.dumps(FAKE))
    figure = tmp_path / "wearable_pareto.png"
    assert main(["report", "--matrix", str(records), "--pareto", str(figure)]) == 0
    assert figure.stat().st_size > 10_000
    points = json.loads(figure.with_suffix(".json").read_text())
    assert [p["label"] for p in points if p["front_all"]] == ["strong", "gentle"]
    # with the healthy model's records beside them: a third panel, and the cells without one off its fronts
    records.write_text(json.dumps(FAKE + [_record("gentle", 1.0, 2.0, 0.2, condition="healthy")]))
    assert main(["report", "--matrix", str(records), "--pareto", str(figure)]) == 0
    points = json.loads(figure.with_suffix(".json").read_text())
    assert [p["label"] for p in points if p["front_all"]] == ["gentle"]
    assert [p["healthy_hip_rms_nm"] for p in points if p["label"] == "gentle"] == [2.0]
    table = figure.with_suffix(".md").read_text().splitlines()
    assert len(table) == 2 + len(FAKE) and "healthy model" in table[0]
    assert table[3] == "| gentle | 0.450 | 0.45 | 0/10 | 10.0 | 1.00 | 2.0, 0 | yes |"
    assert [p["label"] for p in points if p["picked"]] == ["strong"] and "**picked**" in table[2]
    assert table[2].endswith("| 20.0 | 2.00 | — | **picked** |")  # strong: no healthy record, so on no front of all
    assert main(["report", "--pareto", str(figure)]) == 2  # --pareto needs --matrix: refused, saying so
