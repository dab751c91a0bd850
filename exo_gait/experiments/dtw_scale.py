"""Where our DTW stands against the thesis's scale, and which local cost would explain the gap.

The thesis (§5.1) states a squared-error local cost, symmetric weighting, open end. On its
pathological gaits that gives DTW ≈ 0.53 (short hamstring) and ≈ 0.35 (the two weaknesses) beside
MSE ≈ 0.9: about half the time-locked MSE. Ours, by the same definition, is 3.6–6.9× smaller.
This walks the three training patients' pathological gaits (10 rollouts × 10 s, seeds 0–9, noise
0.01, as `exo-gait evaluate`) and prints, beside the thesis's pathological rows (mean over its four
algorithms' rows), our MSE/MAE and the open-end symmetric2 DTW on joint positions with three local
costs: squared Euclidean (ours, the thesis's text), Euclidean (dtw-python's default) and city block.

Usage: python -m exo_gait.experiments.dtw_scale [--physics NAME] [--reflex FILE --reference BAG] [--out FILE.md] [--doc FILE.md]
(docs/results/dtw_scale.md: the previous physics, `--physics mujoco`; docs/results/dtw_scale_thesis.md: the
body of record, on which the patients walk).
"""
from __future__ import annotations

import argparse
from pathlib import Path

import dtw as dtw_python
import numpy as np

from exo_gait.evaluation.evaluate import FEATURES, compare, load_reference, walk_rollouts
from exo_gait.experiments.doc_tables import write_section
from exo_gait.experiments.matrix_tables import load_thesis_numbers

CONDITIONS = ("short_hamstring", "weak_hamstring", "weak_iliopsoas")
DOC_TAG = "dtw-scale"  # the table's section in a --doc file (experiments/doc_tables.py)
COSTS = {"euclidean": "euclidean", "city block": "cityblock"}


def thesis_pathological(condition: str) -> dict:
    """Mean over the thesis's single-environment rows of `condition`: metric -> pathological mean."""
    rows = [r for t in load_thesis_numbers() if t["experiment"] == "single" for r in t["rows"]
            if r["condition"] == condition]
    return {m: float(np.mean([r["pathological"][m]["mean"] for r in rows])) for m in ("mse", "mae", "dtw")}


def ours(condition: str, reflex: str | None = None, reference: str | None = None, physics: str | None = None) -> dict:
    """Our pathological gait of `condition` on `physics` (default the default; on `reflex`, default
    the physics' set for it) against the healthy `reference` bag (default the physics' own):
    metric -> (mean, std) over 10 rollouts."""
    ref = load_reference(reference, physics=physics)
    cols = FEATURES["positions"]
    values: dict[str, list[float]] = {}
    for gait in walk_rollouts(condition, None, rollouts=10, seed=0, duration=10.0, reflex=reflex, physics=physics):
        ours_ = compare(gait, ref, "positions")
        for m in ("mse", "mae", "dtw"):
            values.setdefault(m, []).append(ours_[m])
        for name, method in COSTS.items():
            a = dtw_python.dtw(gait.observations[:, cols], ref.observations[:, cols], dist_method=method,
                               open_end=True, step_pattern="symmetric2")
            values.setdefault(name, []).append(a.normalizedDistance)
    return {k: (float(np.mean(v)), float(np.std(v))) for k, v in values.items()}


def table(reflex: str | None = None, reference: str | None = None, physics: str | None = None) -> str:
    lines = ["| condition | thesis MSE | ours MSE | thesis MAE | ours MAE | thesis DTW | ours DTW, squared (thesis text) "
             "| ours DTW, euclidean | ours DTW, city block |", "|---|---|---|---|---|---|---|---|---|"]
    for c in CONDITIONS:
        t, o = thesis_pathological(c), ours(c, reflex, reference, physics)
        f = lambda k: f"{o[k][0]:.3f} ± {o[k][1]:.3f}"  # noqa: E731
        lines.append(f"| {c} | {t['mse']:.3f} | {f('mse')} | {t['mae']:.3f} | {f('mae')} | {t['dtw']:.3f} | "
                     f"{f('dtw')} ({t['dtw'] / o['dtw'][0]:.1f}× smaller) | {f('euclidean')} | {f('city block')} |")
    return "\n".join(lines)


HEADER = """# Our DTW against the thesis's scale

Pathological gaits of the three training patients against the healthy reference bag, joint
positions (pelvis_tx zeroed), 10 rollouts × 10 s, seeds 0–9, initial noise 0.01 (as `exo-gait
evaluate`); the thesis's column is the mean of its four pathological rows per patient (Tables 5.2,
A.1, A.2). DTW is open end, symmetric2, normalized by the path weight; the three columns differ only
in the local cost. Made by `python -m exo_gait.experiments.dtw_scale --physics mujoco --out docs/results/dtw_scale.md`.

"""

FOOTER = """
MSE and MAE, which need no alignment, agree with the thesis's within 10 %, so the gaits differ from
the healthy one by as much as the thesis's do. The DTW by the thesis's stated definition (squared
error) comes out several times smaller, and the factor differs per patient, so no constant rescaling
puts it on the thesis's scale. A Euclidean local cost, dtw-python's default, comes within a factor of
1.3–1.9 (three patients); we keep the squared cost that the thesis's text states and compare with the thesis through the
corrected/pathological ratio, which does not depend on the scale.
"""


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--out", help="also write the table, with its explanation (the previous physics'), to this Markdown file")
    p.add_argument("--doc", help=f"also rewrite this Markdown file's `{DOC_TAG}` section with the table")
    p.add_argument("--reflex", default=None, help="the patients' reflex set (default: the committed one for each)")
    p.add_argument("--physics", default=None, help="a name of params/physics.yaml (default: its default)")
    p.add_argument("--reference", default=None, help="the healthy reference bag (default: the committed one); "
                                                       "with --reflex, that set's healthy walk (exo-gait walk --record)")
    args = p.parse_args()
    text = table(args.reflex, args.reference, args.physics)
    print(text)
    if args.out:
        Path(args.out).write_text(HEADER + text + "\n" + FOOTER)
    if args.doc:
        write_section(args.doc, DOC_TAG, text)


if __name__ == "__main__":
    main()
