"""An experiment matrix as data: its YAML (params/experiments/*.yaml) read into Runs on the driver
(load_matrix), the runs a `--runs` pattern picks (select_runs), and where each trains and resumes
(train_dir, with_storage)."""
from __future__ import annotations

import dataclasses
import fnmatch
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from exo_gait import resources
from exo_gait.errors import MissingInput, UserError


@dataclass(frozen=True)
class Run:
    """One training run of a matrix and the conditions its policy is evaluated on."""

    experiment: str  # single, unified (zero_shot records come from a unified run)
    algorithm: str  # the label in tables and file names (gail, gail_sn, gail_gp, vail_gp, ...)
    config: str  # training config (params/train/*.yaml)
    trained_on: tuple[str, ...]
    steps: int  # policy steps to train, at least
    seed: int = 0
    max_steps: int = 0  # until the eval curve plateaus, at most this many (0: exactly `steps`)
    set: tuple[str, ...] = ()  # extra `--set` overrides of the config
    zero_shot: tuple[str, ...] = ()
    continues: str = ""  # the name of the matrix's run whose training this one carries on (continue_run)

    @property
    def name(self) -> str:
        """<algorithm>_<patient>_s<seed>: the one patient trained on (the healthy model trained beside
        it, as the wearable policy's, does not count), else "unified"."""
        patients = [c for c in self.trained_on if c != "healthy"] or list(self.trained_on)
        target = patients[0] if len(patients) == 1 else "unified"
        return f"{self.algorithm}_{target}_s{self.seed}"


@dataclass(frozen=True)
class Matrix:
    runs: tuple[Run, ...]
    evaluation: dict = field(default_factory=dict)  # rollouts, duration, seed, features, physics, reflex, reference, actuator
    out_dir: Path = Path("runs") / "sweep"  # load_matrix makes these absolute (the working directory's)
    policies_dir: Path = Path("params") / "policies"
    park_dir: Path | None = None  # where `--park` packs runs trained part-way (park_run), to commit
    results: Path | None = None  # the records' JSON when the command line names none (`--results`)
    storage: Path | None = None  # `--storage`: where runs train and resume (train_dir); None: out_dir


def train_dir(run: Run, matrix: Matrix) -> Path:
    """Where a run trains and resumes: `<storage>/<name>/` (checkpoint.pt, tb/, config.yaml,
    policy.pt), a directory every node of the cluster sees at this path; storage defaults to out_dir,
    where it is also the run directory of the driver's products."""
    return (matrix.storage or matrix.out_dir) / run.name


def load_matrix(path: str | Path) -> Matrix:
    """A matrix YAML: `runs` (each with `seeds: [...]` expanded into one Run per seed),
    `evaluation`, `out_dir`, `policies_dir`, `park_dir` and `results` (optional). Errors name the run and
    the key. Paths are made absolute here, on the driver: the matrix file and each run's training
    config against the working directory, else the package's data (resources.input_path: e.g.
    params/experiments/smoke.yaml, params/train/gail_gp.yaml); out_dir, policies_dir, park_dir and
    results against the working directory (resources.output_path)."""
    path = resources.input_path(path)
    if not path.is_file():
        raise MissingInput(f"{path}: no such matrix file; give a matrix YAML, e.g. params/experiments/smoke.yaml")
    data = yaml.safe_load(path.read_text()) or {}
    runs = []
    common_set = tuple(data.get("set") or ())  # config overrides of every run (e.g. its physics)
    known = {"experiment", "algorithm", "config", "trained_on", "steps", "max_steps", "seeds", "seed", "set",
             "zero_shot", "continues"}
    for k, item in enumerate(data.get("runs") or []):
        unknown = set(item) - known
        missing = {"experiment", "algorithm", "config", "trained_on", "steps"} - set(item)
        if unknown or missing:
            raise UserError(f"{path}: runs[{k}] has unknown keys {sorted(unknown)} / lacks {sorted(missing)}; "
                            f"expected {sorted(known)}")
        for seed in item.get("seeds", [item.get("seed", 0)]):
            runs.append(Run(item["experiment"], item["algorithm"], str(resources.input_path(item["config"])),
                            tuple(item["trained_on"]),
                            int(item["steps"]), int(seed), int(item.get("max_steps", 0)),
                            common_set + tuple(item.get("set", ())),
                            tuple(item.get("zero_shot", ())), str(item.get("continues", ""))))
    if not runs:
        raise UserError(f"{path}: no runs; list them under `runs:`")
    names = [r.name for r in runs]
    if len(set(names)) != len(names):
        raise UserError(f"{path}: runs repeat {sorted({n for n in names if names.count(n) > 1})}")
    runs = [continuing(run, runs, path) if run.continues else run for run in runs]
    unknown = set(data) - {"runs", "evaluation", "out_dir", "policies_dir", "park_dir", "results", "set"}
    if unknown:
        raise UserError(f"{path}: unknown keys {sorted(unknown)}; expected runs, evaluation, out_dir, policies_dir, "
                        f"park_dir, results, set")
    bad = set(data.get("evaluation") or {}) - {"rollouts", "duration", "seed", "features", "physics", "reflex", "reference",
                                               "actuator"}
    if bad:
        raise UserError(f"{path}: evaluation has unknown keys {sorted(bad)}; expected rollouts, duration, seed, "
                        "features, physics, reflex, reference, actuator")
    park_dir, results = data.get("park_dir"), data.get("results")
    out = resources.output_path
    return Matrix(tuple(runs), dict(data.get("evaluation") or {}), out(data.get("out_dir", "runs/sweep")),
                  out(data.get("policies_dir", "params/policies")), out(park_dir) if park_dir else None,
                  out(results) if results else None)


def continuing(run: Run, runs: list[Run], path: Path) -> Run:
    """`run` with `continues` (the algorithm of another run of the matrix, as written) made that
    run's name: the run of the same patients and seed, with the same config and overrides and fewer
    steps, so that training on from its checkpoint is training this run straight (continue_run). Its
    checkpoint is a head start only; without it the run trains from scratch to the same weights
    on the same kind of CPU (another one's last bits differ, and training amplifies them)."""
    from exo_gait.learning.train import load_config

    source = [r for r in runs if (r.algorithm, r.trained_on, r.seed) == (run.continues, run.trained_on, run.seed)]
    if not source:
        raise UserError(f"{path}: {run.name} continues {run.continues!r}, which is no run of the matrix with its "
                        f"patients {list(run.trained_on)} and seed {run.seed}")
    [source] = source
    if (source.config, source.set) != (run.config, run.set) or max(source.steps, source.max_steps) >= run.steps:
        raise UserError(f"{path}: {run.name} continues {source.name}, so it needs its config and set, and more steps "
                        f"than its {max(source.steps, source.max_steps)} at most")
    if load_config(run.config, list(run.set)).ppo.anneal_lr:
        raise UserError(f"{path}: {run.name} continues {source.name}, but its learning rate anneals over total_steps, "
                        "so no shorter run is a part of it")
    return dataclasses.replace(run, continues=source.name)


def with_storage(matrix: Matrix, storage: str | Path | None) -> Matrix:
    """The matrix with its runs training in `storage` (`--storage`, against the working directory);
    None keeps the matrix's out_dir."""
    return dataclasses.replace(matrix, storage=resources.output_path(storage)) if storage else matrix


def select_runs(runs: list, only: tuple[str, ...] | list[str] = ()) -> list:
    """The runs whose name matches one of the glob patterns `only` (all runs when empty), in
    matrix order. Raises ValueError when a pattern matches no run (the message lists the names)."""
    if not only:
        return list(runs)
    unmatched = [p for p in only if not any(fnmatch.fnmatchcase(r.name, p) for r in runs)]
    if unmatched:
        raise UserError(f"--runs {unmatched}: no run of the matrix matches; its runs: {[r.name for r in runs]}")
    return [r for r in runs if any(fnmatch.fnmatchcase(r.name, p) for p in only)]
