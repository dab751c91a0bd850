"""SCONE's own H0914 results as the test of the port (`exo-gait scone-results`).

SCONE ships three optimized H0914 results (third_party/scone-h0914/*.par), each optimized in SCONE
with Hyfydy to walk 10 or 30 s at ≥ 1.0 m/s. Each walks here from SCONE's start (InitStateGait10 with
the result's offsets and initial load) under the physics of a shipped SCONE config, and under the
same protocol as SCONE's: survive with the pelvis above 0.85 of its initial height (GaitMeasure's
termination_height), at ≥ 1.0 m/s. What is reported per result: seconds walked, mean speed, gait
statistics (GaitStats), and falls over seeds of SCONE's own initial-state noise (the configs'
`initial_state_offset = 0~0.01`: Gaussian offsets of std 0.01 on the positions, none on the
velocities or pelvis translations, `initial_state_offset_exclude = *_tx;*_ty;*_u`).

`component_table` isolates what each law does: from a config's physics, one law at a time is put
back to the previous MuJoCo physics, and each result's seconds walked are recorded.

`home_rows` walks D30 and Gait10 under the physics SCONE optimized them in: the D30 config
with the model file that sits beside it in SCONE's `scenarios/Benchmarks/230119.H0914.GH2010.D30/`,
whose one difference from the shipped H0914.hfd (SCONE's `scenarios/Examples/data/`) is the
material's `dynamic_friction = 0.6` (0.9 here). That file is also `scenarios/Examples2/data/H0914.hfd`,
the model of the Examples2 scenarios of December 2021 (ModelHyfydy, HfdConfigPlanarV2 = the D30
config's forces and integrator, `fixed_control_step_size = 0.005`, `initial_load = ~0.5<0.1,1>`)
with which ResultH0914Gait10.par was made (scone-core 913c7590, its `initial_load` entry). Only
`contact_force_hunt_crossley_sb` reads μ_d (Simbody's Stribeck friction); the plain
`contact_force_hunt_crossley` of the Gait10 scenario reads μ_s alone.
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np
from tqdm import tqdm

from exo_gait.control.reflex_params import load_params
from exo_gait.evaluation.gait_stats import gait_stats
from exo_gait.physics.activation import ActivationParams
from exo_gait.physics.contact import ContactParams
from exo_gait.physics.hyfydy import PhysicsConfig, read_scone_physics
from exo_gait.physics.model import DOF_NAMES
from exo_gait.physics.sim import SimConfig
from exo_gait.resources import data_path
from exo_gait.rollout.walker import PELVIS_TX, PELVIS_TY, WalkConfig, Walker, walk

SCONE_DIR = ("third_party", "scone-h0914")
D30 = "Benchmark_230119.H0914.GH2010.D30.par"
GAIT10 = "ResultH0914Gait10.par"
S10W = "Result.H0914.GH2010v8.S10W-572.par"
D30_CONFIG = "Benchmark_230119.H0914.GH2010.D30.config.scone"
GAIT10_CONFIG = "Gait_-_H0914_-_Hyfydy.scone"
GH2010_CONFIG = "HfdConfigGH2010Planar.zml"
M2012_CONFIG = "HfdConfigM2012Planar.zml"
CONFIGS = (D30_CONFIG, GAIT10_CONFIG, GH2010_CONFIG, M2012_CONFIG)
TARGETS = (  # result, the config it is judged under, seconds it must walk
    (D30, D30_CONFIG, 30.0),
    (GAIT10, GAIT10_CONFIG, 10.0),
    (S10W, D30_CONFIG, 10.0),
)
MIN_SPEED = 1.0  # m/s (GaitMeasure min_velocity)
SCONE_NOISE = 0.01  # rad: std of SCONE's initial_state_offset
SPEED_FROM = 2.0  # s: speed and statistics from here (after the start's transient)
# SCONE's Benchmarks/230119.H0914.GH2010.D30/H0914.hfd default_material (params/physics.yaml `benchmark`)
BENCHMARK_DYNAMIC_FRICTION = PhysicsConfig.named("benchmark").contact.dynamic_friction
HOME = ((D30, 30.0), (GAIT10, 10.0))  # results walked under their home physics (home_rows), seconds


def scone_file(name: str):
    return data_path(*SCONE_DIR, name)


def config_physics(config: str, dt: float = 0.0005) -> PhysicsConfig:
    """The physics of a shipped SCONE config at our step (0.5 ms; M2012 muscles in one sub-step,
    Geyer-Herr's in two, as params/physics.yaml)."""
    physics = read_scone_physics(scone_file(config))
    return replace(physics, dt=dt, muscle_substeps=1 if physics.muscle == "m2012" else 2, name=config)


def home_physics() -> PhysicsConfig:
    """The D30 config with its benchmark's own model file, params/physics.yaml's `benchmark`:
    dynamic friction 0.6 on both sides of each contact (√(0.6·0.6) = 0.6), the rest as
    config_physics(D30_CONFIG)."""
    return PhysicsConfig.named("benchmark")


def position_noise(rng: np.random.Generator, n: int, std: float) -> np.ndarray:
    """SCONE's initial-state offsets (n, 2, 9): Gaussian on the positions, none on the velocities
    and the pelvis translations."""
    noise = np.zeros((n, 2, len(DOF_NAMES)))
    noise[:, 0] = rng.normal(0.0, std, size=(n, len(DOF_NAMES)))
    noise[:, 0, [PELVIS_TX, PELVIS_TY]] = 0.0
    return noise


def walk_results(results: list[str], physics: PhysicsConfig, duration: float, seeds: list[int | None]):
    """Walk each (result, seed) pair in one batch: the exact start for seed None, else SCONE's noise."""
    params = np.stack([load_params(scone_file(r)) for r in results])
    walker = Walker(["healthy"] * len(results), params, WalkConfig(sim=SimConfig(physics=physics)))
    for i, seed in enumerate(seeds):
        noise = None if seed is None else position_noise(np.random.default_rng(seed), 1, SCONE_NOISE)
        walker.reset([i], noise=noise)
    return walk(walker, duration)


def _walked(trace, i: int) -> float:
    return float(trace.fall_time[i]) if trace.fell[i] else float(trace.t[-1])


def result_row(result: str, config: str, duration: float, seeds: int = 20,
               physics: PhysicsConfig | None = None) -> dict:
    """One result under one config (or `physics`, recorded under `config`): the exact start's walk
    and statistics, and falls over `seeds` noisy starts of the same duration."""
    physics = config_physics(config) if physics is None else physics
    plan = [None] + list(range(1, seeds + 1))
    trace = walk_results([result] * len(plan), physics, duration, plan)
    stats = gait_stats(trace, t_start=SPEED_FROM)[0].as_dict()
    walked = _walked(trace, 0)
    noisy = trace.fell[1:]
    return {
        "result": result, "config": config, "duration": duration,
        "walked_s": round(walked, 3), "fell": bool(trace.fell[0]),
        "mean_speed": stats["mean_speed"],
        "pelvis_min_fraction": round(float(trace.q[0, :trace.walked_samples(0), PELVIS_TY].min() / trace.initial_height[0]), 4),
        "meets_target": bool(not trace.fell[0] and stats["mean_speed"] >= MIN_SPEED),
        "stats": stats,
        "noise": {"std": SCONE_NOISE, "seeds": f"1-{seeds}", "falls": int(noisy.sum()),
                  "fall_times": {str(s): round(float(t), 3) for s, t, f in zip(plan[1:], trace.fall_time[1:], noisy) if f}},
    }


def swaps(base: PhysicsConfig) -> list[tuple[str, PhysicsConfig]]:
    """The config's physics, then one law at a time put back to the previous MuJoCo physics."""
    old = PhysicsConfig.mujoco()
    return [
        ("as configured", base),
        ("contact: MuJoCo's", replace(base, contact=ContactParams(law="mujoco"))),
        ("friction: Hyfydy's viscous (not Simbody's Stribeck)" if base.contact.law == "hunt_crossley_sb"
         else "friction: Simbody's Stribeck (not Hyfydy's viscous)",
         replace(base, contact=replace(base.contact, law="hunt_crossley" if base.contact.law == "hunt_crossley_sb"
                                       else "hunt_crossley_sb"))),
        ("activation: first-order 10 ms", replace(base, activation=ActivationParams(law="first_order"))),
        ("joint limits: linear", replace(base, joint_limits="linear")),
        ("muscles: Geyer-Herr" if base.muscle == "m2012" else "muscles: M2012",
         replace(base, muscle="gh2010" if base.muscle == "m2012" else "m2012")),
        ("start: equilibrated at 0.01, no controller pass",
         replace(base, equilibration_activation=old.equilibration_activation, activations_from_controller=False)),
        ("control step: every physics step" if base.control_step else "control step: 5 ms",
         replace(base, control_step=0.0 if base.control_step else 0.005)),
        ("step: 1 ms, 4 muscle sub-steps", replace(base, dt=0.001, muscle_substeps=4)),
        ("all: the previous MuJoCo physics", old),
    ]


def component_table(config: str, duration: float = 10.0, progress: bool = True) -> list[dict]:
    """Seconds walked by each of the three results under each swap of `config`'s physics."""
    results = [r for r, _, _ in TARGETS]
    rows = []
    for label, physics in tqdm(swaps(config_physics(config)), desc=f"swaps of {config}", disable=not progress):
        trace = walk_results(results, physics, duration, [None] * len(results))
        rows.append({"swap": label, **{r: round(_walked(trace, i), 3) for i, r in enumerate(results)}})
    return rows


def home_rows(seeds: int = 20, progress: bool = True) -> dict:
    """D30 and Gait10 under home_physics(), as the targets' rows, and the three results 10 s."""
    physics = home_physics()
    rows = [result_row(result, D30_CONFIG, duration, seeds, physics)
            for result, duration in tqdm(HOME, desc="home physics", disable=not progress)]
    results = [r for r, _, _ in TARGETS]
    trace = walk_results(results, physics, 10.0, [None] * len(results))
    stats = gait_stats(trace, t_start=SPEED_FROM)
    return {"config": D30_CONFIG, "dynamic_friction": BENCHMARK_DYNAMIC_FRICTION, "rows": rows,
            "all_10s": {r: {"walked_s": round(_walked(trace, i), 3), "mean_speed": stats[i].as_dict()["mean_speed"]}
                        for i, r in enumerate(results)}}


def scone_results(seeds: int = 20, components: bool = True, progress: bool = True) -> dict:
    """`exo-gait scone-results`: the targets, every result under every shipped config (10 s), the
    results under the physics they were optimized in (home_rows), and the component tables of the
    configs the targets use."""
    out = {"targets": [], "configs": [], "components": {}, "speed_from_s": SPEED_FROM,
           "min_speed": MIN_SPEED, "step_s": 0.0005}
    for result, config, duration in tqdm(TARGETS, desc="targets", disable=not progress):
        out["targets"].append(result_row(result, config, duration, seeds))
    out["home"] = home_rows(seeds, progress)
    results = [r for r, _, _ in TARGETS]
    for config in CONFIGS:
        trace = walk_results(results, config_physics(config), 10.0, [None] * len(results))
        stats = gait_stats(trace, t_start=SPEED_FROM)
        out["configs"].append({"config": config, **{r: {"walked_s": round(_walked(trace, i), 3),
                                                         "mean_speed": stats[i].as_dict()["mean_speed"]}
                                                     for i, r in enumerate(results)}})
    if components:
        for config in (D30_CONFIG, GAIT10_CONFIG):
            out["components"][config] = component_table(config, progress=progress)
    return out


def _short(name: str) -> str:
    return {D30: "D30", GAIT10: "Gait10", S10W: "S10W", D30_CONFIG: "D30 config", GAIT10_CONFIG: "Gait10 scenario",
            GH2010_CONFIG: "HfdConfigGH2010Planar", M2012_CONFIG: "HfdConfigM2012Planar"}.get(name, name)


def render_markdown(record: dict) -> str:
    """The tables of docs/physics.md from a scone_results record (what `--doc` writes between the
    markers; tests/test_scone_results.py checks the committed doc against the committed JSON)."""
    header = ["| result | config | walks (s) | of | speed (m/s) | stance | double support (ms) | peak vertical GRF (BW) "
              "| peak \\|GRF\\| (BW) | SCONE's GRF measure | Wang2012 CoT (J/(kg·m)) | falls of 20, SCONE's 0.01 noise | meets |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]

    def row(t: dict, config: str) -> str:
        s = t["stats"]
        return (f"| {_short(t['result'])} | {config} | {t['walked_s']:g} | {t['duration']:g} | "
                f"{t['mean_speed']:.3f} | {s['stance_fraction']:.3f} | {1000 * s['double_support_s']:.0f} | "
                f"{s['peak_vertical_grf_bw']:.2f} | {s['peak_grf_bw']:.2f} | {s['grf_measure']:.3f} | "
                f"{s['cost_of_transport']:.2f} | {t['noise']['falls']} | {'yes' if t['meets_target'] else 'no'} |")

    lines = header + [row(t, _short(t["config"])) for t in record["targets"]]
    results = [r for r, _, _ in TARGETS]
    home = record.get("home")
    if home:
        config = f"{_short(home['config'])}, μ_d {home['dynamic_friction']:g}"
        lines += ["", "Under the physics SCONE optimized D30 and Gait10 in: the D30 config with its benchmark's own "
                  f"H0914.hfd (`dynamic_friction = {home['dynamic_friction']:g}`; the shipped H0914.hfd has 0.9):", ""]
        lines += header + [row(t, config) for t in home["rows"]]
        lines += ["", "| 10 s (seconds walked / mean speed m/s) | " + " | ".join(_short(r) for r in results) + " |",
                  "|---|" + "---|" * len(results),
                  f"| {config} | " + " | ".join(
                      f"{home['all_10s'][r]['walked_s']:g} / {home['all_10s'][r]['mean_speed']:.2f}" for r in results) + " |"]
    lines += ["", "Every result under every shipped config, 10 s (seconds walked / mean speed m/s):", "",
              "| config | " + " | ".join(_short(r) for r in results) + " |", "|---|" + "---|" * len(results)]
    for c in record["configs"]:
        lines.append(f"| {_short(c['config'])} | " + " | ".join(
            f"{c[r]['walked_s']:g} / {c[r]['mean_speed']:.2f}" for r in results) + " |")
    for config, rows in record["components"].items():
        lines += ["", f"One law swapped at a time from the {_short(config)} (seconds walked of 10):", "",
                  "| physics | " + " | ".join(_short(r) for r in results) + " |", "|---|" + "---|" * len(results)]
        lines += [f"| {row['swap']} | " + " | ".join(f"{row[r]:g}" for r in results) + " |" for row in rows]
    return "\n".join(lines) + "\n"


DOC_TAG = "scone-results"  # docs/physics.md's section (experiments/doc_tables.py)
