"""Print the Markdown table of the committed gaits from the `bags/<condition>.json` files that
`make bags` writes (the `exo-gait walk --json` output of each 30 s walk)."""
from __future__ import annotations

import json
import sys
from pathlib import Path

COLUMNS = [
    ("condition", "condition", "{}"),
    ("reflex", "reflex set", "{}"),
    ("fell", "fell", "{}"),
    ("mean_speed", "speed (m/s)", "{:.3f}"),
    ("steps", "steps", "{}"),
    ("peak_grf_bw", "peak GRF (BW)", "{:.2f}"),
    ("step_time_asymmetry", "step-time asym.", "{:.3f}"),
    ("stance_fraction", "stance", "{:.3f}"),
    ("hip_range_deg", "hip range (°)", "{:.1f}"),
    ("knee_swing_flexion_deg", "knee swing flex. (°)", "{:.1f}"),
    ("ankle_range_deg", "ankle range (°)", "{:.1f}"),
]


def main(folder: str = "bags") -> None:
    rows = [json.loads(p.read_text()) for p in sorted(Path(folder).glob("*.json"))]
    rows.sort(key=lambda r: (r["condition"] != "healthy", r["condition"]))
    print("| " + " | ".join(h for _, h, _ in COLUMNS) + " |")
    print("|" + "---|" * len(COLUMNS))
    for r in rows:
        r = {**r, "reflex": Path(r["reflex"]).name, "fell": f"at {r['fall_time']:.2f} s" if r["fell"] else "no"}
        print("| " + " | ".join(fmt.format(r[k]) if r.get(k) is not None else "–" for k, _, fmt in COLUMNS) + " |")


if __name__ == "__main__":
    main(*sys.argv[1:])
