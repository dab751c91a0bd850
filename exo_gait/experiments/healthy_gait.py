"""The healthy gait of each physics, side by side (`exo-gait healthy-gait`): a 30 s walk's statistics
and the robustness protocol of docs/notebook/gaits.md — falls of 50 noisy starts at 0.03 and 0.05 rad, of 50
walks under ±2 ms delay jitter, and the pelvis pushes survived at 10 phases of a stride."""
from __future__ import annotations

from exo_gait.evaluation.walks import walk_command
from exo_gait.experiments.robustness import robustness_command

PHYSICS = ("hyfydy", "mujoco")  # the default, then the previous one
ROWS = (  # key, label, format
    ("mean_speed", "speed (m/s)", "{:.3f}"),
    ("stance_fraction", "stance", "{:.3f}"),
    ("double_support_s", "double support per transfer (ms)", "{:.0f}", 1000.0),
    ("peak_vertical_grf_bw", "peak vertical GRF (BW)", "{:.2f}"),
    ("peak_grf_bw", "peak \\|GRF\\| of a leg (BW)", "{:.2f}"),
    ("grf_measure", "SCONE's GRF measure (max 1.5 BW)", "{:.3f}"),
    ("cost_of_transport", "Wang2012 cost of transport (J/(kg·m))", "{:.2f}"),
    ("strike_sink_speed", "pelvis sink speed at heel strike (m/s)", "{:.2f}"),
)


def healthy_gait(physics=PHYSICS, seeds: str = "1-50") -> dict:
    """JSON-ready: per physics, the walk's statistics and the robustness counts."""
    out = {}
    for name in physics:
        walk = walk_command("healthy", duration=30.0, physics=name)
        noise3 = robustness_command("healthy", seeds=seeds, noise=0.03, duration=30.0, physics=name)
        noise5 = robustness_command("healthy", seeds=seeds, noise=0.05, duration=30.0, physics=name)
        jitter = robustness_command("healthy", seeds=seeds, noise=0.0, duration=30.0, delay_jitter=0.002, physics=name)
        pushes = robustness_command("healthy", seeds="1", noise=0.0, duration=15.0, pushes=[5.0, 10.0], physics=name)
        out[name] = {"reflex": walk["reflex"], "walk": walk,
                     "falls": {"noise_0.03": noise3["falls"], "noise_0.05": noise5["falls"], "jitter_0.002": jitter["falls"],
                               "walks": noise3["walks"]},
                     "largest_push_survived_ns": pushes["largest_push_survived_ns"]}
    return out


DOC_TAG = "healthy-gait"  # docs/physics.md's section (experiments/doc_tables.py)


def render_markdown(record: dict) -> str:
    """The table of docs/physics.md from a `healthy_gait` record."""
    names = list(record)
    lines = ["| healthy gait, 30 s | " + " | ".join(f"`{n}` ({record[n]['reflex']})" for n in names) + " |",
             "|---|" + "---|" * len(names)]
    for key, label, fmt, *scale in ROWS:
        lines.append(f"| {label} | " + " | ".join(fmt.format(record[n]["walk"][key] * (scale[0] if scale else 1.0))
                                                  for n in names) + " |")
    for key, label in (("noise_0.03", "falls of 50, 0.03 rad initial noise"), ("noise_0.05", "falls of 50, 0.05 rad"),
                       ("jitter_0.002", "falls of 50, ±2 ms delay jitter")):
        lines.append(f"| {label} | " + " | ".join(str(record[n]["falls"][key]) for n in names) + " |")
    lines.append("| largest push survived at all 10 phases, both ways (N·s) | "
                 + " | ".join(f"{record[n]['largest_push_survived_ns']:g}" for n in names) + " |")
    return "\n".join(lines) + "\n"
