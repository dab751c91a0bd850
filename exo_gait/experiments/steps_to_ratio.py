"""Sample efficiency of training runs: when the training evaluation's corrected/pathological DTW
ratio (eval/dtw_ratio, one deterministic 5 s rollout per evaluation, positions) first holds at or
below a threshold, and its mean over a window of steps.

    python -m exo_gait.experiments.steps_to_ratio params/policies/gail_gp_short_hamstring_s0.eval_curve.csv \
        runs/levers/lever_norm_reward [--thresholds 0.5 0.33] [--window 2e6 3e6] [--steps-per-s 2000]

Each run is a TensorBoard run folder (its tb/ is read) or an exported `<run>.eval_curve.csv`.
"Holds" means two consecutive evaluations at or below the threshold (one rollout is noisy); the
first of the two is reported. Wall-to-ratio is steps / `--steps-per-s` (the run's speed alone on the
machine, given, since runs that shared the cores ran slower).
"""
from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

TAG = "eval/dtw_ratio"


def curve(run: str) -> tuple[np.ndarray, np.ndarray]:
    """(steps, ratios) of a run folder or an eval_curve.csv."""
    path = Path(run)
    if path.suffix == ".csv":
        from exo_gait.experiments.matrix_tables import load_eval_curve

        columns = load_eval_curve(path)
        return columns["step"], columns[TAG]
    from exo_gait.evaluation.condition_report import read_scalars

    return read_scalars(path / "tb" if (path / "tb").is_dir() else path, TAG)


def first_hold(steps: np.ndarray, ratios: np.ndarray, threshold: float) -> int | None:
    """The step of the first of two consecutive evaluations at or below threshold, else None."""
    ok = ratios <= threshold
    for i in range(len(ok) - 1):
        if ok[i] and ok[i + 1]:
            return int(steps[i])
    return None


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", nargs="+", help="run folders (with tb/) or .eval_curve.csv files")
    ap.add_argument("--thresholds", type=float, nargs="+", default=[0.5, 0.33])
    ap.add_argument("--window", type=float, nargs=2, default=[2e6, 3e6], metavar=("FROM", "TO"),
                    help="steps over which the mean ratio is given (default 2e6 3e6)")
    ap.add_argument("--steps-per-s", type=float, default=0.0,
                    help="speed alone, policy steps/s, for wall-to-ratio (0: not given)")
    args = ap.parse_args(argv)
    lo, hi = args.window
    head = ["run", "steps"] + [f"holds ≤ {t}" for t in args.thresholds] + [f"mean ratio {lo / 1e6:.3g}–{hi / 1e6:.3g}·10⁶", "min"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for run in args.runs:
        steps, ratios = curve(run)
        cells = [Path(run).name.removesuffix(".eval_curve.csv"), f"{steps[-1] / 1e6:.2f}·10⁶"]
        for t in args.thresholds:
            s = first_hold(steps, ratios, t)
            wall = f" ({s / args.steps_per_s / 60:.0f} min)" if s is not None and args.steps_per_s else ""
            cells.append("—" if s is None else f"{s / 1e6:.2f}·10⁶{wall}")
        w = (steps >= lo) & (steps <= hi)
        cells.append(f"{ratios[w].mean():.2f}" if w.any() else "—")
        cells.append(f"{ratios.min():.2f} at {steps[ratios.argmin()] / 1e6:.2f}·10⁶")
        print("| " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
