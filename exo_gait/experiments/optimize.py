"""CMA-ES optimization of the reflex controller (and initial-state offsets) for one condition.

    exo-gait optimize-reflex --condition healthy --init params/reflex/gh2010_scone_hyfydy.yaml \
        --generations 300 --popsize 32 --seed 1 --out params/reflex/healthy.yaml

The whole population — each candidate under `variants` perturbed walks — is simulated as one
batch. Variant 0 starts from the exact initial state, the others from seeded initial-state noise
(std `init_noise`); with `push` > 0, variants 1, 4, 7, ... are pushed forward and 2, 5, 8, ...
backward by `push` N·s at `push_time` + 0.13·v s (so the pushes meet different phases of the
stride); with `delay_jitter` > 0 every walk has that timing noise on its sensor and excitation
delays (Walker). Every candidate meets the same perturbations within a generation (the jitter is
drawn anew each generation; with `resample`, the initial-state noise too, so that the search
cannot fit a fixed set of starts). A candidate's score aggregates `measure.objective` over its
variants: `aggregate` = worst (the default of a robust search), q75 / q90 (that quantile), or mean.
With `judge = "nominal"` only the fall term is aggregated over the variants, and every other term
(speed, ground force, stance, ranges, ...) is that of variant 0: the gait's shape is judged on the
unperturbed walk, its survival on all of them. A push or a noisy start makes the recovery steps land
hard and the stride irregular, so under the default (`judge = "aggregate"`, every term of the scoring
walk) the ground-force and stance targets are met only by gaits that also land softly after a push.
With `proximity` > 0 the score adds proximity × mean over the optimized parameters of
((p − p_ref) / max(|p_ref|, 0.05))², p_ref from `proximity_to` (default the start point): a
patient's gains stay close to the healthy ones, so its gait keeps the impairment's shape. Search runs in normalized coordinates
p = p0 + std·x with std = max(rel_std·|p0|, min_std), candidates clipped to SCONE's bounds.
With `models` (e.g. the training patients) every candidate also walks each of those bodies, under
the same variants, scored by the `model_objective` preset (patient: walk at all, no healthy-shape
terms) and added with weight `model_weight`: one shared set for the healthy model and its patients.
With `perturb_walks` = K > 0 every candidate also walks K bodies around `condition` with random
muscles, a generic robustness term: each of them F_max × U(1 − perturb_fmax, 1 + perturb_fmax) and
l_opt × U(1 − perturb_lopt, 1 + perturb_lopt) per muscle group (both sides alike; `perturb_draw`
"muscle": per muscle), drawn anew each generation, the same K bodies for every candidate of the
generation; scored like the `models` (model_objective, model_weight) and reported as `perturbed`
(their summed score) and `perturbed.fell` (how many of the K fell). With `perturb_around` "all" the
K bodies scatter around `condition` and each of `models` in turn (body k around the (k mod (1 +
len(models)))-th), each drawn factor multiplying that body's own muscles. With `perturb_severity` each
of them is, before those factors, a random severity of a family (`<family>@<s>`, s uniform over its
range from the training patient to healthy, stratified where a family has several; the families in
turn): the continuum between the healthy body and each training patient, drawn anew each generation. A set found on the nominal
bodies alone walks those bodies and rarely the ones between them.
A checkpoint is written atomically after every generation; rerunning the same command resumes it.
"""
from __future__ import annotations

import json
import os
import pickle
import shlex
import sys
import time
from dataclasses import MISSING, asdict, dataclass, fields, replace
from pathlib import Path

import cma
import numpy as np
from tqdm import tqdm

from exo_gait.control.reflex_params import GH2010, load_params, write_gains_yaml
from exo_gait.errors import UserError
from exo_gait.evaluation.gait_stats import OBJECTIVES, ObjectiveWeights, gait_stats, objective
from exo_gait.learning.randomization import MUSCLE_DRAWS, muscle_factors
from exo_gait.physics.impairments import SEVERITY_FAMILIES, parse_condition, severity_condition, severity_range
from exo_gait.physics.sim import SimConfig
from exo_gait.rollout.walker import WalkConfig, Walker, state_noise, walk


@dataclass
class OptimizeConfig:
    """Settings of one reflex optimization."""

    condition: str = "healthy"  # named condition or spec string: the body whose gait `objective` shapes
    models: tuple[str, ...] = ()  # further bodies every candidate walks (e.g. the training patients), scored by `model_objective`
    model_objective: str = "patient"  # weights preset of the `models`' walks (patient: walk at all)
    model_weight: float = 1.0  # × each model's aggregated score, added to the condition's
    perturb_walks: int = 0  # bodies around `condition` with random muscles every candidate walks (0: none)
    perturb_fmax: float = 0.0  # relative half-width of their F_max factors, in [0, 1)
    perturb_lopt: float = 0.0  # relative half-width of their l_opt factors, in [0, 1)
    perturb_draw: str = "group"  # "group": a factor per muscle group, both sides alike | "muscle": per muscle
    perturb_around: str = "condition"  # the perturbed bodies scatter around `condition` | "all": condition and models in turn
    perturb_severity: bool = False  # the perturbed bodies are `<family>@<s>` with s ~ U(family's range), families in turn
    init: str = "params/reflex/gh2010_scone_hyfydy.yaml"  # start point (.yaml or .par)
    out: str = "params/reflex/healthy.yaml"  # best parameters, written every generation
    generations: int = 100
    popsize: int = 32
    seed: int = 1
    duration: float = 10.0  # s simulated per evaluation
    t_start: float = 2.0  # s, start of the analysis window
    variants: int = 2  # perturbed walks per candidate (1 = nominal only)
    init_noise: float = 0.01  # rad, rad/s: std of the initial-state perturbation of variants > 0
    delay_jitter: float = 0.0  # s: per-step jitter of the sensor and excitation delays (Walker)
    push: float = 0.0  # N·s: horizontal push on the pelvis of variants 1, 2, 4, 5, ... (0: none)
    push_time: float = 4.0  # s: time of the first push
    aggregate: str = "mean"  # over a candidate's variants: worst, q90, q75 or mean
    judge: str = "aggregate"  # terms of the aggregated walk ("aggregate") or the shape from variant 0 ("nominal")
    resample: bool = False  # draw the initial-state noise anew each generation (same for all candidates)
    proximity: float = 0.0  # × mean squared relative change of the gains from `proximity_to` (a patient adapts little)
    proximity_to: str = ""  # reference parameters of the proximity term ("" = init)
    rel_std: float = 0.05  # initial search std relative to |p0|
    min_std: float = 0.01  # floor of the initial search std
    nthread: int = 2  # MuJoCo threads
    objective: str = "healthy"  # weights preset of measure.OBJECTIVES: healthy or patient
    weights: ObjectiveWeights | None = None  # explicit weights (default: the preset's)
    optimize_also: tuple[str, ...] = ()  # parameters SCONE keeps fixed to optimize too (e.g. liftoff_fade_load)
    physics: str | None = None  # a name of params/physics.yaml or a .scone/.zml file (None: the default)

    def __post_init__(self):
        self.optimize_also = tuple(self.optimize_also)
        self.models = tuple(self.models)
        if self.model_objective not in OBJECTIVES:
            raise UserError(f"model_objective must be one of {sorted(OBJECTIVES)}, got {self.model_objective!r}")
        unknown = [n for n in self.optimize_also if n not in GH2010.names]
        if unknown:
            raise UserError(f"optimize_also: unknown parameter(s) {unknown}; valid names are: {', '.join(GH2010.names)}")
        fixed = {s.name for s in GH2010.params if s.bounds is None}
        if fixed & set(self.optimize_also):
            raise UserError(f"optimize_also: {sorted(fixed & set(self.optimize_also))} have no bounds to search in")
        if self.objective not in OBJECTIVES:
            raise UserError(f"objective must be one of {sorted(OBJECTIVES)}, got {self.objective!r}")
        if self.weights is None:
            self.weights = OBJECTIVES[self.objective]
        if self.aggregate not in AGGREGATES:
            raise UserError(f"aggregate must be one of {sorted(AGGREGATES)}, got {self.aggregate!r}")
        if self.judge not in JUDGES:
            raise UserError(f"judge must be one of {JUDGES}, got {self.judge!r}")
        if self.perturb_walks < 0:
            raise UserError(f"perturb_walks must be >= 0, got {self.perturb_walks}")
        for name in ("perturb_fmax", "perturb_lopt"):
            if not 0.0 <= getattr(self, name) < 1.0:
                raise UserError(f"{name} must be a relative half-width in [0, 1), got {getattr(self, name)}")
        if self.perturb_walks and not (self.perturb_fmax or self.perturb_lopt or self.perturb_severity):
            raise UserError("perturb_walks needs perturb_fmax, perturb_lopt > 0 or perturb_severity (else they are the nominal walk)")
        if self.perturb_around not in PERTURB_AROUND:
            raise UserError(f"perturb_around must be one of {list(PERTURB_AROUND)}, got {self.perturb_around!r}")
        if self.perturb_draw not in MUSCLE_DRAWS:
            raise UserError(f"perturb_draw must be one of {list(MUSCLE_DRAWS)}, got {self.perturb_draw!r}")


AGGREGATES = {
    "worst": lambda x: x.max(axis=1),
    "q90": lambda x: np.quantile(x, 0.9, axis=1),
    "q75": lambda x: np.quantile(x, 0.75, axis=1),
    "mean": lambda x: x.mean(axis=1),
}


JUDGES = ("aggregate", "nominal")
PERTURB_AROUND = ("condition", "all")


def optimized_names(also: tuple[str, ...] = ()) -> list[str]:
    """Every optimized GH2010 parameter except the initial load, which SCONE keeps fixed, then `also`."""
    names = [n for n in GH2010.optimized_names if n != "initial_load"]
    return names + [n for n in also if n not in names]


PERTURBED = "perturbed"  # the parts key of the perturb_walks bodies


class Evaluator:
    """Scores a population (P, nparam) as one batch of P × bodies × variants simulations: every
    candidate walks `condition`, each of `models` and the `perturb_walks` bodies around `condition`,
    each under the same `variants`."""

    def __init__(self, cfg: OptimizeConfig):
        self.cfg = cfg
        self.perturbed = [f"{PERTURBED}{k}" for k in range(cfg.perturb_walks)]
        centres = (cfg.condition, *cfg.models) if cfg.perturb_around == "all" else (cfg.condition,)
        self.bodies = (cfg.condition, *cfg.models, *(centres[k % len(centres)] for k in range(cfg.perturb_walks)))
        self.names = (cfg.condition, *cfg.models, *self.perturbed)
        self.weights = [cfg.weights] + [OBJECTIVES[cfg.model_objective]] * (len(self.bodies) - 1)
        self.walks = len(self.bodies) * cfg.variants  # walks per candidate, body-major
        self.nsim = cfg.popsize * self.walks
        walk_cfg = WalkConfig(init_noise=cfg.init_noise, delay_jitter=cfg.delay_jitter, sim=SimConfig(nthread=cfg.nthread, physics=cfg.physics))
        conditions = [b for b in self.bodies for _ in range(cfg.variants)] * cfg.popsize
        self.walker = Walker(conditions, GH2010.defaults(), walk_cfg)
        self.variant = np.tile(np.arange(cfg.variants), cfg.popsize * len(self.bodies))
        self.walker.set_jitter_groups(self.variant)
        body = np.tile(np.repeat(np.arange(len(self.bodies)), cfg.variants), cfg.popsize)
        self.perturbed_body = np.where(body > len(cfg.models), body - len(cfg.models) - 1, -1)  # k, or -1
        params = self.walker.sim.muscles.params
        self.nominal = params.select(np.arange(self.nsim))  # a copy: the bodies' own muscles

    def perturb(self, generation: int) -> None:
        """Give the perturb_walks bodies this generation's random muscles (the same K bodies for
        every candidate), drawn from (seed, generation); the walker's reset then equilibrates them."""
        cfg = self.cfg
        if not cfg.perturb_walks:
            return
        rng = np.random.default_rng((cfg.seed, generation, 7))
        fmax = muscle_factors(rng, cfg.perturb_walks, cfg.perturb_fmax, cfg.perturb_draw)
        lopt = muscle_factors(rng, cfg.perturb_walks, cfg.perturb_lopt, cfg.perturb_draw)
        ids = np.flatnonzero(self.perturbed_body >= 0)
        k = self.perturbed_body[ids]
        if cfg.perturb_severity:
            severe = [parse_condition(c) for c in self.severities(generation)]
            fmax = fmax * np.stack([c.fmax_scale for c in severe])
            lopt = lopt * np.stack([c.lopt_scale for c in severe])
        rows = self.nominal.select(ids)
        rows = replace(rows, fmax=rows.fmax * fmax[k], lopt=rows.lopt * lopt[k])
        self.walker.sim.muscles.set_params(rows, ids)

    def severities(self, generation: int) -> list[str]:
        """The `perturb_severity` bodies of a generation: body k is `<family>@<s>` of the k mod 3-th
        severity family (short_hamstring, weak_hamstring, weak_iliopsoas), drawn from (seed,
        generation) and stratified: a family's j-th of n bodies has s uniform in the j-th of n equal
        parts of its range (n = 1: the whole range), so every part of the range is walked every
        generation."""
        rng = np.random.default_rng((self.cfg.seed, generation, 8))
        nfam = len(SEVERITY_FAMILIES)
        out = []
        for k in range(self.cfg.perturb_walks):
            family, j = SEVERITY_FAMILIES[k % nfam], k // nfam
            n = len(range(k % nfam, self.cfg.perturb_walks, nfam))
            lo, hi = severity_range(family)
            out.append(severity_condition(family, rng.uniform(lo + (hi - lo) * j / n, lo + (hi - lo) * (j + 1) / n)))
        return out

    def __call__(self, population: np.ndarray, generation: int = 0) -> tuple[np.ndarray, list[dict]]:
        """Scores (P,) and, per candidate, the objective components of its scoring walk of
        `condition` (the worst or the one at the quantile; the mean of the components for `mean`),
        with `<model>` (its aggregated score) and `<model>.fell` for each of `models`."""
        cfg = self.cfg
        pop = population.shape[0]
        rows = np.repeat(population, self.walks, axis=0)  # candidate-major: c0 b0 v0, c0 b0 v1, ..., c0 b1 v0, ...
        nsim = rows.shape[0]
        w = self.walker
        w.set_params(rows[:nsim], np.arange(nsim))
        variant = self.variant[:nsim]
        w.reseed_jitter(cfg.seed * 100_000 + generation)
        self.perturb(generation)
        w.reset(np.flatnonzero(variant == 0))
        for v in range(1, cfg.variants):  # every candidate meets the same perturbation in variant v
            ids = np.flatnonzero(variant == v)
            seed = (1000 + v) if not cfg.resample else (cfg.seed, generation, v)
            noise = state_noise(np.random.default_rng(seed), 1, cfg.init_noise)
            w.reset(ids, noise=noise)
            if cfg.push > 0 and v % 3 != 0:
                w.push(ids, cfg.push_time + 0.13 * v, cfg.push if v % 3 == 1 else -cfg.push)
        trace = walk(w, cfg.duration, period=0.002)
        stats = gait_stats(trace, cfg.t_start, w.sim.muscles.params.select([0]), cfg.weights.grf_max, effort_measures=False)
        walks = np.arange(nsim).reshape(pop, len(self.bodies), cfg.variants)
        totals, per_candidate = self._score([objective(stats[i], self.weights[0]) for i in walks[:, 0].ravel()], pop)
        if self.perturbed:
            for part in per_candidate:
                part[PERTURBED], part[f"{PERTURBED}.fell"] = 0.0, 0.0
        for b, (name, weights) in enumerate(zip(self.names[1:], self.weights[1:]), start=1):
            body_totals, body_parts = self._score([objective(stats[i], weights) for i in walks[:, b].ravel()], pop)
            totals = totals + cfg.model_weight * body_totals
            for part, body_total, body_part in zip(per_candidate, body_totals, body_parts):
                if name in self.perturbed:  # the K perturbed bodies report as one
                    part[PERTURBED] += float(body_total)
                    part[f"{PERTURBED}.fell"] += float(body_part["fell"])
                else:
                    part[name] = float(body_total)
                    part[f"{name}.fell"] = float(body_part["fell"])
                part["total"] += cfg.model_weight * float(body_total)
        return totals, per_candidate

    def _score(self, parts: list[dict], pop: int) -> tuple[np.ndarray, list[dict]]:
        """Aggregated scores (P,) of one body's walks `parts` (candidate-major, `variants` each) and
        the components of each candidate's scoring walk, with `fell` (how many of its walks fell)."""
        cfg = self.cfg
        per_walk = np.array([p["total"] for p in parts]).reshape(pop, cfg.variants)
        fall = np.array([p["fall"] for p in parts]).reshape(pop, cfg.variants)
        fell = (fall > 0).sum(axis=1).astype(float)
        if cfg.judge == "nominal":
            falls = AGGREGATES[cfg.aggregate](fall)
            totals = per_walk[:, 0] - fall[:, 0] + falls
        else:
            totals = AGGREGATES[cfg.aggregate](per_walk)
        per_candidate = []
        for c in range(pop):
            group = parts[c * cfg.variants : (c + 1) * cfg.variants]
            if cfg.judge == "nominal":  # the nominal walk's terms with the aggregated fall term
                per_candidate.append(dict(group[0], fall=float(falls[c]), total=float(totals[c]), fell=fell[c]))
            elif cfg.aggregate == "mean":
                per_candidate.append({**{k: float(np.mean([g[k] for g in group])) for k in group[0]}, "fell": fell[c]})
            else:  # the walk whose score is nearest the aggregate, and how many of the walks fell
                nearest = group[int(np.argmin(np.abs(per_walk[c] - totals[c])))]
                per_candidate.append(dict(nearest, fell=fell[c]))
        return totals, per_candidate


def _resumable(config: dict) -> dict:
    """The settings a checkpoint must share with the run that resumes it: more generations is fine,
    and so is another thread count (the batch's walks do not depend on it); a setting added since the
    checkpoint was written counts as its default."""
    defaults = {f.name: f.default for f in fields(OptimizeConfig) if f.default is not MISSING}
    out = {k: v for k, v in {**defaults, **config}.items() if k not in ("generations", "nthread")}
    if isinstance(out.get("weights"), dict):  # a weight added since: its default (0 where it is a new term)
        out["weights"] = {**{f.name: f.default for f in fields(ObjectiveWeights)}, **out["weights"]}
    return out


def _atomic_write(path: Path, data: bytes) -> None:
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_bytes(data)
    os.replace(tmp, path)


def run_optimization(cfg: OptimizeConfig, command: str | None = None, quiet: bool = False) -> dict:
    """Run (or resume) the optimization; returns the best score, components and wall-clock."""
    out = Path(cfg.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    ckpt_path = out.with_suffix(".ckpt.pkl")
    history_path = out.with_suffix(".history.jsonl")
    names = optimized_names(cfg.optimize_also)
    p0_full = load_params(cfg.init)
    idx = np.array([GH2010.index(n) for n in names])
    p0 = p0_full[idx]
    std = np.maximum(cfg.rel_std * np.abs(p0), cfg.min_std)
    specs = {s.name: s for s in GH2010.params}
    lo = np.array([specs[n].bounds[0] if specs[n].bounds else -np.inf for n in names])
    hi = np.array([specs[n].bounds[1] if specs[n].bounds else np.inf for n in names])

    def to_params(x: np.ndarray) -> np.ndarray:
        full = np.tile(p0_full, (x.shape[0], 1))
        full[:, idx] = np.clip(p0 + std * x, lo, hi)
        return full

    ref = load_params(cfg.proximity_to or cfg.init)[idx]

    def proximity(params: np.ndarray) -> np.ndarray:
        rel = (params[:, idx] - ref) / np.maximum(np.abs(ref), 0.05)
        return cfg.proximity * np.mean(rel**2, axis=1)

    state = None
    if ckpt_path.exists():
        state = pickle.loads(ckpt_path.read_bytes())
        if _resumable(state["config"]) != _resumable(asdict(cfg)):
            raise ValueError(
                f"{ckpt_path} belongs to another configuration; delete it or rerun with the same options"
            )
    if state is None:
        es = cma.CMAEvolutionStrategy(
            np.zeros(len(names)), 1.0, {"popsize": cfg.popsize, "seed": cfg.seed, "verbose": -9}
        )
        state = {"config": asdict(cfg), "es": es, "generation": 0, "best": (np.inf, None, None), "wall": 0.0}
    state["config"] = asdict(cfg)
    es = state["es"]
    evaluator = Evaluator(cfg)
    start_gen = state["generation"]
    bar = tqdm(total=cfg.generations, initial=start_gen, desc=f"CMA-ES {cfg.condition}", unit="gen", disable=quiet)
    for gen in range(start_gen, cfg.generations):
        t0 = time.perf_counter()
        xs = np.asarray(es.ask())
        params = to_params(xs)
        scores, parts = evaluator(params, gen)
        if cfg.proximity > 0:
            near = proximity(params)
            scores = scores + near
            for part, value in zip(parts, near):
                part["proximity"] = float(value)
        es.tell(list(xs), scores.tolist())
        best = int(np.argmin(scores))
        if scores[best] < state["best"][0]:
            state["best"] = (float(scores[best]), to_params(xs[best : best + 1])[0], parts[best])
            values = dict(zip(GH2010.names, state["best"][1].tolist()))
            comment = (
                f"exo_gait reflex parameters for condition {cfg.condition!r}, CMA-ES generation {gen + 1}, "
                f"score {scores[best]:.4f}\n{json.dumps({k: round(v, 4) for k, v in parts[best].items()})}\n"
                f"made by: {command or 'run_optimization()'}"
            )
            write_gains_yaml(out, values, source=f"CMA-ES from {cfg.init}", comment=comment)
        mean_values = dict(zip(GH2010.names, to_params(np.asarray(es.mean)[None])[0].tolist()))
        write_gains_yaml(out.with_suffix(".mean.yaml"), mean_values, source=f"CMA-ES from {cfg.init}",
                         comment=f"CMA-ES distribution mean after generation {gen + 1}\nmade by: {command or 'run_optimization()'}")
        wall = time.perf_counter() - t0
        state["generation"] = gen + 1
        state["wall"] += wall
        _atomic_write(ckpt_path, pickle.dumps(state))
        with history_path.open("a") as f:
            f.write(json.dumps({"generation": gen + 1, "best": float(scores[best]), "median": float(np.median(scores)),
                                "best_so_far": state["best"][0], "wall_s": round(wall, 2),
                                "parts": {k: round(v, 3) for k, v in parts[best].items()}}) + "\n")
        bar.set_postfix(best=f"{state['best'][0]:.2f}", gen_s=f"{wall:.1f}")
        bar.update(1)
    bar.close()
    score, _, components = state["best"]
    return {
        "condition": cfg.condition,
        "generations": state["generation"],
        "best_score": score,
        "components": components,
        "wall_s": round(state["wall"], 1),
        "s_per_generation": round(state["wall"] / max(state["generation"], 1), 2),
        "out": str(out),
    }


def command_line() -> str:
    return " ".join(shlex.quote(a) for a in ["exo-gait", *sys.argv[1:]])
