"""A trained policy on the thesis's patients as the thesis builds them: on the healthy reflex set.

The thesis's patients keep the healthy low-level controller (its Fig. 5.1). Ours mostly cannot walk
that way (docs/notebook/gaits.md: six of seven fall within 0.7-1.9 s), so each walks the matrix on a reflex set
re-optimized for it. This evaluates one policy (default: the unified VAIL+GP policy of seed 0) on
every condition with the healthy set instead, as

    exo-gait evaluate --condition C --reflex params/reflex/mujoco/healthy.yaml --policy P --rollouts 10 \
        --seed 0 --features positions --out OUT/C.json

and writes those JSONs and OUT.md: per condition, the falls of the patient alone and with the policy
on the healthy set, beside the matrix's record of the same policy on the condition's own set.

Usage: python -m exo_gait.experiments.healthy_controller [--policy P] [--out docs/results/healthy_controller]
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path

from exo_gait.evaluation.evaluate import evaluate
from exo_gait.learning.policy_file import load_policy_file
from exo_gait.resources import input_path, output_path

HEALTHY_REFLEX = "params/reflex/mujoco/healthy.yaml"  # the previous physics' healthy set
PHYSICS = "mujoco"  # the matrix's policies trained there

POLICY = "params/policies/vail_gp_unified_s0.pt"
CONDITIONS = ("healthy", "short_hamstring", "weak_hamstring", "weak_iliopsoas", "short_hamstring_0.9",
              "weak_hamstring_0.4", "weak_hamstring_0.8+short_hamstring_0.9", "short_iliopsoas_0.7")
MATRIX = "docs/results/matrix.json"
SETTINGS = dict(rollouts=10, seed=0, duration=10.0, features="positions")


def evaluate_all(policy: str, out: Path) -> dict[str, dict]:
    """condition -> evaluation JSON on the healthy set (written to OUT/<condition>.json)."""
    out.mkdir(parents=True, exist_ok=True)
    torque = load_policy_file(input_path(policy)).torque
    results = {}
    for c in CONDITIONS:
        results[c] = evaluate(c, exo_policy=torque, reflex=HEALTHY_REFLEX, physics=PHYSICS, **SETTINGS)
        (out / f"{c}.json").write_text(json.dumps(results[c], indent=2))
    return results


def matrix_records(policy: str) -> dict[str, dict]:
    """condition -> the matrix's record of `policy` on it (on the condition's own reflex set)."""
    return {r["condition"]: r for r in json.loads(input_path(MATRIX).read_text())
            if r["policy"] == policy}


def table(policy: str, results: dict[str, dict]) -> str:
    lines = ["| condition | alone on the healthy set: falls of 10 (mean walked s) | with the policy on the healthy set: "
             "falls (walked s), DTW | the matrix, own set: DTW alone → with the policy, falls |",
             "|---|---|---|---|"]
    records = matrix_records(policy)
    for c, r in results.items():
        p, k = r["pathological"], r["corrected"]
        rec = records.get(c)
        own = "—" if rec is None else (
            f"{rec['pathological']['dtw']['mean']:.3f} → {rec['corrected']['dtw']['mean']:.3f}, "
            f"{rec['pathological']['falls']} → {rec['corrected']['falls']}")
        lines.append(f"| {c} | {p['falls']} ({p['mean_walked_time']:.1f}) | {k['falls']} ({k['mean_walked_time']:.1f}), "
                     f"{k['dtw']['mean']:.3f} ± {k['dtw']['std']:.3f} | {own} |")
    return "\n".join(lines)


def load_results(out: Path) -> dict[str, dict]:
    """condition -> the committed evaluation JSON of OUT/<condition>.json."""
    return {c: json.loads((out / f"{c}.json").read_text()) for c in CONDITIONS}


def render(policy: str, out_arg: str, results: dict[str, dict]) -> str:
    """OUT.md: what was evaluated, by which command, and the table."""
    return (f"`{policy}` on every condition with the healthy reflex set "
            f"(`python -m exo_gait.experiments.healthy_controller --policy {policy} --out {out_arg}`; {SETTINGS['rollouts']} "
            f"rollouts × {SETTINGS['duration']:g} s, seeds {SETTINGS['seed']}–{SETTINGS['seed'] + SETTINGS['rollouts'] - 1}, "
            f"{SETTINGS['features']}; the JSONs beside this file).\n\n" + table(policy, results) + "\n")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--policy", default=POLICY, help=f"policy file (default {POLICY}, the package's)")
    ap.add_argument("--out", default="docs/results/healthy_controller",
                    help="directory of the evaluation JSONs; the table goes to OUT.md")
    args = ap.parse_args()
    out = output_path(args.out)
    text = render(args.policy, args.out, evaluate_all(args.policy, out))
    out.with_suffix(".md").write_text(text)
    print(text)


if __name__ == "__main__":
    main()
