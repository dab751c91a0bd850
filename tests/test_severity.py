"""Severity as a continuum: `<family>@<s>` bodies, the reflex set a severity walks with, and the
per-episode severity draw of training (real MuJoCo, a few simulations, short walks)."""
from __future__ import annotations

import dataclasses
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch

from exo_gait.control.reflex_params import (
    GH2010,
    load_params,
    reflex_file_for,
    reflex_params_for,
    reflex_set_for,
    severity_sets,
    write_gains_yaml,
)
from exo_gait.errors import UserError
from exo_gait.learning.randomization import RandomizeConfig
from exo_gait.learning.train import load_config, train_config
from exo_gait.learning.vec_env import EnvConfig, ExoEnv
from exo_gait.physics.impairments import ConditionError, impaired_params, parse_condition
from exo_gait.physics.model import MUSCLE_NAMES
from exo_gait.physics.muscles import MuscleParams

REPO = Path(__file__).resolve().parents[1]
HEALTHY_SET = REPO / "params" / "reflex" / "healthy.yaml"
HAM = [MUSCLE_NAMES.index("hamstrings_r"), MUSCLE_NAMES.index("hamstrings_l")]
ILIO = [MUSCLE_NAMES.index("iliopsoas_r"), MUSCLE_NAMES.index("iliopsoas_l")]
RANGES = {"short_hamstring": (0.8, 1.0), "weak_hamstring": (0.2, 1.0), "weak_iliopsoas": (0.5, 1.0)}
FAMILY_CONDITIONS = ("short_hamstring", "weak_hamstring", "weak_iliopsoas", "healthy")


# ------------------------------------------------------------------------------ spelling --
@pytest.mark.parametrize("family, field, idx, s", [
    ("short_hamstring", "lopt", HAM, 0.9), ("weak_hamstring", "fmax", HAM, 0.35), ("weak_iliopsoas", "fmax", ILIO, 0.75),
])
def test_a_severity_scales_its_familys_muscles_by_s(family, field, idx, s):
    imp = parse_condition(f"{family}@{s}")
    expected = np.ones(14)
    expected[idx] = s
    assert np.array_equal(getattr(imp, f"{field}_scale"), expected)
    other = "fmax" if field == "lopt" else "lopt"
    assert np.array_equal(getattr(imp, f"{other}_scale"), np.ones(14))
    # the family's end is the named condition, s = 1 the healthy wearer, both bit for bit
    end = parse_condition(f"{family}@{RANGES[family][0]}")
    named = parse_condition(family)
    assert np.array_equal(end.fmax_scale, named.fmax_scale) and np.array_equal(end.lopt_scale, named.lopt_scale)
    assert parse_condition(f"{family}@1").is_healthy and parse_condition(f"{family}@1.0").is_healthy
    h = MuscleParams.h0914(1)
    assert np.array_equal(getattr(impaired_params(f"{family}@{s}"), field)[0, idx], getattr(h, field)[0, idx] * s)


def test_a_severity_is_a_term_like_any_other():
    imp = parse_condition("weak_iliopsoas@0.6+short_hamstring@0.85")
    assert np.allclose(imp.fmax_scale[ILIO], 0.6) and np.allclose(imp.lopt_scale[HAM], 0.85)
    assert np.array_equal(parse_condition("short_hamstring@0.9").lopt_scale, parse_condition("hamstrings.lopt=0.9").lopt_scale)


@pytest.mark.parametrize("spec, says", [
    ("short_hamstring@0.7", "outside [0.8, 1]"),
    ("weak_hamstring@1.2", "outside [0.2, 1]"),
    ("weak_iliopsoas@0", "outside [0.5, 1]"),
    ("short_hamstring@nan", "outside [0.8, 1]"),
    ("weak_hamstring@strong", "'strong'"),
    ("soleus@0.5", "unknown severity family 'soleus'"),
    ("short_hamstring_0.9@0.9", "unknown severity family"),
    ("healthy+short_hamstring@2", "outside [0.8, 1]"),
])
def test_a_bad_severity_or_family_is_one_line_naming_the_valid_ones(spec, says):
    with pytest.raises(ConditionError) as err:
        parse_condition(spec)
    message = str(err.value)
    assert says in message and "\n" not in message
    for family, (lo, _) in RANGES.items():
        assert f"{family}@<s> with s in [{lo:g}, 1]" in message


def test_the_cli_refuses_a_bad_severity_in_one_line():
    run = subprocess.run([str(Path(sys.executable).parent / "exo-gait"), "walk", "--condition", "short_hamstring@0.5",
                          "--duration", "0.1"], capture_output=True, text=True, cwd=REPO, timeout=300)
    assert run.returncode == 2
    [line] = run.stderr.strip().splitlines()
    assert line.startswith("exo-gait walk: error:") and "short_hamstring@<s> with s in [0.8, 1]" in line


# ------------------------------------------------------------------------- reflex sets --
def _set(path: Path, shift: float) -> Path:
    """The healthy set with every optimized gain moved by `shift`, as a file."""
    values = GH2010.as_dict(load_params(HEALTHY_SET))
    for name in GH2010.optimized_names:
        values[name] += shift
    write_gains_yaml(path, values)
    return path


@pytest.fixture()
def sets_dir(tmp_path) -> Path:
    """A directory of per-condition sets: healthy (s = 1), short_hamstring (its end, 0.8) and
    short_hamstring@0.9; weak_hamstring and weak_iliopsoas have none of their own."""
    _set(tmp_path / "healthy.yaml", 0.0)
    _set(tmp_path / "short_hamstring.yaml", 0.2)
    _set(tmp_path / "short_hamstring@0.90.yaml", 0.1)  # s read as a number
    (tmp_path / "short_hamstring@strong.yaml").write_text("not a set")  # not a severity: ignored
    return tmp_path


def test_with_one_shared_file_every_severity_walks_with_it():
    for spec in ("short_hamstring@0.8", "short_hamstring@0.93", "weak_hamstring@0.5", "weak_iliopsoas@1"):
        # SCONE's D30 body names one file (the default physics, a directory: test_thesis_sets)
        assert reflex_file_for(spec, physics="hyfydy") == reflex_file_for("healthy", physics="hyfydy") == HEALTHY_SET
        assert reflex_file_for(spec, HEALTHY_SET) == HEALTHY_SET
    sets = severity_sets("weak_hamstring", HEALTHY_SET)
    assert np.array_equal(sets.gains(np.array([0.2, 0.51, 1.0])), np.tile(load_params(HEALTHY_SET), (3, 1)), equal_nan=True)


def test_a_directory_gives_a_severitys_own_set_else_its_neighbours_interpolated(sets_dir):
    healthy, end, own = (load_params(sets_dir / n) for n in ("healthy.yaml", "short_hamstring.yaml",
                                                              "short_hamstring@0.90.yaml"))
    # a set of its own, the family's named condition at its end, healthy at 1
    assert reflex_file_for("short_hamstring@0.9", sets_dir) == sets_dir / "short_hamstring@0.90.yaml"
    assert reflex_file_for("short_hamstring@0.8", sets_dir) == sets_dir / "short_hamstring.yaml"
    assert reflex_file_for("short_hamstring@1", sets_dir) == sets_dir / "healthy.yaml"
    assert reflex_file_for("short_hamstring", sets_dir) == sets_dir / "short_hamstring.yaml"  # unchanged
    # between two sets: linear in s, between the neighbours
    rs = reflex_set_for("short_hamstring@0.85", sets_dir)
    assert rs.interpolated and [f.name for f, _ in rs.sources] == ["short_hamstring.yaml", "short_hamstring@0.90.yaml"]
    gains = reflex_params_for("short_hamstring@0.85", sets_dir)
    moved = np.array([GH2010.index(n) for n in GH2010.optimized_names])
    np.testing.assert_allclose(gains[moved], (end[moved] + own[moved]) / 2, rtol=0, atol=1e-12)
    upper = reflex_params_for("short_hamstring@0.97", sets_dir)
    lo, hi = np.minimum(own, healthy), np.maximum(own, healthy)
    assert np.all((lo[moved] - 1e-12 <= upper[moved]) & (upper[moved] <= hi[moved] + 1e-12))
    assert np.all(upper[moved] != own[moved]) and np.all(upper[moved] != healthy[moved])
    with pytest.raises(UserError, match="interpolated between .* no file of its own"):
        reflex_file_for("short_hamstring@0.85", sets_dir)
    # the one rule for a single severity and for training's draws: the same numbers
    sets = severity_sets("short_hamstring", sets_dir)
    assert list(sets.severities) == [0.8, 0.9, 1.0]
    drawn = sets.gains(np.array([0.8, 0.85, 0.9, 0.97, 1.0]))
    for row, want in zip(drawn, (end, gains, own, upper, healthy)):
        assert np.array_equal(row, want, equal_nan=True)  # a neighbour's own gains at its severity, exactly
    # a family without a set of its own: its end walks as healthy, and so does every severity
    assert reflex_file_for("weak_hamstring@0.4", sets_dir) == sets_dir / "healthy.yaml"


def test_a_named_condition_that_is_a_severitys_body_is_its_set():
    mujoco = REPO / "params" / "reflex" / "mujoco"
    assert reflex_file_for("short_hamstring@0.9", mujoco) == mujoco / "short_hamstring_0.9.yaml"
    assert reflex_file_for("weak_hamstring@0.4", mujoco) == mujoco / "weak_hamstring_0.4.yaml"
    sources = reflex_set_for("weak_hamstring@0.3", mujoco).sources
    assert [(f.name, w) for f, w in sources] == [("weak_hamstring.yaml", pytest.approx(0.5)),
                                                 ("weak_hamstring_0.4.yaml", pytest.approx(0.5))]


# ---------------------------------------------------------------------- per-episode draws --
def _env(severity=None, seed=0, nsim=8, reflex="", **randomize) -> ExoEnv:
    rand = RandomizeConfig(severity=severity, **randomize)
    return ExoEnv(EnvConfig(conditions=FAMILY_CONDITIONS, nsim=nsim, nthread=1, episode_seconds=0.02,
                            reflex=reflex, randomize=rand), seed=seed)


def _episodes(env: ExoEnv, n: int = 3) -> np.ndarray:
    """The severities of n episodes (each 2 steps long), (n, nsim)."""
    env.reset()
    out = [env.randomization.severity.copy()]
    for _ in range(n - 1):
        env.step(np.zeros((env.nsim, 4)))
        assert env.step(np.zeros((env.nsim, 4))).truncated.all()
        out.append(env.randomization.severity.copy())
    return np.stack(out)


def test_each_simulation_draws_its_familys_severity_at_every_reset_into_its_body_and_gains(tmp_path):
    _set(tmp_path / "healthy.yaml", 0.0)
    _set(tmp_path / "weak_hamstring.yaml", 0.3)
    env = _env(RANGES, seed=5, reflex=str(tmp_path))
    drawn = _episodes(env)
    families = [FAMILY_CONDITIONS[i % 4] for i in range(8)]
    for i, family in enumerate(families):
        if family == "healthy":
            assert np.isnan(drawn[:, i]).all()  # a condition no range names keeps its body
            continue
        lo, hi = RANGES[family]
        assert np.all((lo <= drawn[:, i]) & (drawn[:, i] <= hi)) and len(set(drawn[:, i])) == 3  # new at each reset
    assert len({tuple(row) for row in drawn[:, [0, 4]].T}) == 2  # two simulations of one family draw apart
    # the last episode's body is the family's at its s, bit for bit; its gains the set of that severity
    s = drawn[-1]
    params, reflex = env.walker.sim.muscles.params, env.walker.params
    for i, family in enumerate(families):
        spec = family if family == "healthy" else f"{family}@{float(s[i])!r}"
        body = impaired_params(spec)
        assert np.array_equal(params.fmax[i], body.fmax[0]) and np.array_equal(params.lopt[i], body.lopt[0])
        assert np.array_equal(reflex[i], reflex_params_for(spec, tmp_path), equal_nan=True)
    assert not np.array_equal(reflex[1], reflex[5])  # weak_hamstring's gains move with s


def test_the_draws_are_the_seeds_and_their_own_stream():
    a, b, c = (_episodes(_env(RANGES, seed=seed)) for seed in (3, 3, 4))
    assert np.array_equal(a, b, equal_nan=True) and not np.array_equal(a, c, equal_nan=True)
    # a stream of its own: adding the severity draw leaves the muscle factors' draws as they were
    plain, both = _env(seed=3, fmax=0.1), _env(RANGES, seed=3, fmax=0.1)
    plain.reset()
    both.reset()
    ratio = lambda env: env.walker.sim.muscles.params.fmax / env.randomization.centre.fmax  # noqa: E731
    np.testing.assert_allclose(ratio(plain), ratio(both), rtol=1e-12)


def test_severity_composes_with_the_muscle_factors_around_the_drawn_body():
    env = _env(RANGES, seed=2, fmax=0.1, lopt=0.1)
    drawn = _episodes(env, 2)[-1]
    params = env.walker.sim.muscles.params
    for i in range(8):
        family = FAMILY_CONDITIONS[i % 4]
        body = impaired_params(family if family == "healthy" else f"{family}@{float(drawn[i])!r}")
        for field in ("fmax", "lopt"):
            factor = getattr(params, field)[i] / getattr(body, field)[0]
            assert np.all((0.9 - 1e-12 <= factor) & (factor <= 1.1 + 1e-12))


def test_no_severity_is_the_environment_without_it_and_a_one_point_range_is_the_condition_itself():
    plain = EnvConfig(conditions=("short_hamstring", "weak_iliopsoas"), nsim=2, nthread=1)
    assert ExoEnv(plain).randomization is None
    assert ExoEnv(dataclasses.replace(plain, randomize=RandomizeConfig(severity={}))).randomization is None
    point = dataclasses.replace(plain, randomize=RandomizeConfig(
        severity={"short_hamstring": (0.8, 0.8), "weak_iliopsoas": (0.5, 0.5)}))

    def rollout(config):
        env = ExoEnv(config, seed=4)
        obs = [env.reset()]
        for k in range(15):
            obs.append(env.step(np.tile([0.3, -0.2, -0.1, 0.25], (2, 1)) * np.sin(0.3 * k)).obs)
        return np.stack(obs), env

    (a, _), (b, env) = rollout(plain), rollout(point)
    assert np.array_equal(env.randomization.severity, [0.8, 0.5])
    assert np.array_equal(a, b)


@pytest.mark.parametrize("severity, says", [
    ({"short_hamstring": (0.7, 1.0)}, "0.8 <= lo <= hi <= 1"),
    ({"weak_hamstring": (0.9, 0.5)}, "0.2 <= lo <= hi <= 1"),
    ({"weak_hamstring": 0.5}, "expected [lo, hi]"),
    ({"soleus": (0.5, 1.0)}, "not a severity family"),
])
def test_a_bad_severity_range_is_refused_saying_what_is_expected(severity, says):
    with pytest.raises(UserError, match=re.escape(says)):
        RandomizeConfig(severity=severity)


def test_a_range_for_a_family_no_simulation_is_refused():
    with pytest.raises(UserError, match="weak_iliopsoas.*no simulation is"):
        ExoEnv(EnvConfig(conditions=("short_hamstring",), nsim=1, nthread=1,
                         randomize=RandomizeConfig(severity={"weak_iliopsoas": (0.5, 1.0)})))


# ----------------------------------------------------------------------------- training --
TINY = ["env.nsim=4", "env.nthread=1", "rollout_steps=8", "ppo.hidden=[16, 16]", "disc.hidden=[8, 8]",
        "disc.batch_size=16", "eval_every=0", "eval_seconds=0.1", "checkpoint_every=1", "update_threads=1",
        "total_steps=64", "ppo.bf16=false", "env.episode_seconds=0.05",
        "env.conditions=[short_hamstring, weak_hamstring]",
        "env.randomize.severity={short_hamstring: [0.8, 1.0], weak_hamstring: [0.2, 1.0]}"]
"""Two updates of 4 simulations x 8 steps, episodes of 5 steps: severities re-drawn within an update."""


def test_a_config_draws_severities_and_a_resumed_run_is_the_straight_one(tmp_path):
    cfg = load_config(REPO / "params/train/gail_gp.yaml", TINY)
    assert cfg.env.randomize.severity == {"short_hamstring": (0.8, 1.0), "weak_hamstring": (0.2, 1.0)}
    straight = train_config(cfg, run_dir=tmp_path / "straight", progress=False)
    assert straight["updates"] == 2
    train_config(cfg, run_dir=tmp_path / "split", progress=False, max_updates=1)
    resumed = train_config(cfg, resume=True, run_dir=tmp_path / "split", progress=False)
    assert resumed["steps"] == straight["steps"]
    s = torch.load(tmp_path / "straight" / "checkpoint.pt", weights_only=False)
    r = torch.load(tmp_path / "split" / "checkpoint.pt", weights_only=False)
    assert "severity" in s["env_streams"] and s["env_streams"]["severity"] == r["env_streams"]["severity"]
    for k in s["agent"]:
        assert torch.equal(s["agent"][k], r["agent"][k]), f"agent.{k} differs after resume"
