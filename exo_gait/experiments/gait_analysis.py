"""The analyses behind docs/notebook/gaits.md: how the weight passes between the legs at heel strike, noise
added on the gait's cycle, the trade-off figure of the healthy sets and the table of the committed
gaits. Run from the repository root as

    python -m exo_gait.experiments.gait_analysis weight-transfer [--reflex FILE] [--vary NAME=V1,V2] [--seeds N] [--profile]
    python -m exo_gait.experiments.gait_analysis cycle-noise [--reflex FILE] [--seeds N]
    python -m exo_gait.experiments.gait_analysis tradeoff [--doc docs/notebook/gaits.md] [--out docs/figures/gait_tradeoff.png]
    python -m exo_gait.experiments.gait_analysis table [bags]

They analyse the previous physics' gaits (PHYSICS = "mujoco", params/reflex/mujoco/), on which
docs/notebook/gaits.md's tables were made.

**weight-transfer** (docs/notebook/gaits.md's "Why the ground force is high"). Per set, one 10 s walk from the
exact start sampled every 1 ms (a physics step): the peak vertical ground force (body weights) after
2 s, the stance fraction, and per heel strike of either leg in 2–10 s (its load rising over
CONTACT_LOAD for at least 100 ms), means over the strikes: the trailing leg's load at the strike,
the leading leg's load 30 ms later, and the double support (ms until the trailing leg carries less
than CONTACT_LOAD); a walk that falls has only its fall time. With --seeds N, the falls of N 15 s
walks from starts with 0.03 rad initial-state noise (seeds 1..N, `exo-gait robustness`). With
--profile, instead, the legs' mean course around a heel strike (loads, the leading knee and ankle,
the pelvis's vertical velocity, the excitations of the muscles that take and give the weight), every
10 ms from -40 to +160 ms.

**cycle-noise** (docs/notebook/gaits.md's "Noise on the cycle"). Is the start the narrow part? Most noisy
starts that fall do so in the first 3 s, which suggests that the start from SCONE's initial state
(InitStateGait10 plus the set's optimized offsets, muscles at rest) is the narrow part rather than
the limit cycle. This walks the set from the exact start and, at --phases times spread over one
stride from --at s, adds to --seeds copies of the walk the same Gaussian noise the robustness
command adds to the initial state (std --noise, rad and rad/s, on every DoF but pelvis_tx/ty; numpy
seed S, as there), each copy's pelvis moved to the height at which its noisy pose carries the
unperturbed pose's load at rest, so that the noise neither sinks a foot into the ground nor lifts it
(SCONE's start does the same with initial_load). Muscles and controller go on undisturbed. First
row: the noise at SCONE's start, the same seeds (`exo-gait robustness`).

**tradeoff**: peak ground force against falls. Every row of the weight-transfer tables in
docs/notebook/gaits.md (set, speed, peak GRF, ..., "N of M" falls at 0.03 rad) that walks and has a fall
count becomes one point of docs/figures/gait_tradeoff.png.

**table**: the Markdown table of the committed gaits from the `bags/<condition>.json` files that
`make bags` writes (the `exo-gait walk --json` output of each 30 s walk).
"""
from __future__ import annotations

import argparse
import json
import re
import tempfile
from pathlib import Path

import numpy as np

from exo_gait.control.reflex_params import GH2010, STATE_NAMES, load_gains_yaml, load_params, write_gains_yaml
from exo_gait.evaluation.gait_stats import CONTACT_LOAD, gait_stats
from exo_gait.evaluation.walks import walk_conditions
from exo_gait.experiments.robustness import robustness_command
from exo_gait.physics.model import DOF_NAMES, MUSCLE_NAMES
from exo_gait.physics.sim import BatchSim, SimConfig
from exo_gait.rollout.walker import PELVIS_TY, WalkConfig, Walker, state_noise, walk

HEALTHY = "params/reflex/mujoco/healthy.yaml"
PHYSICS = "mujoco"  # docs/notebook/gaits.md's gaits were made on the previous physics
STRIDE = 1.1  # s: about one stride of the healthy sets (1.05–1.15 s)


# ---------------------------------------------------------------------------------------------
# weight-transfer: the legs around a heel strike
# ---------------------------------------------------------------------------------------------


def heel_strikes(leg_load: np.ndarray, dt: float, t_start: float = 2.0, after: float = 0.3) -> list[tuple[int, int]]:
    """(sample, leading leg) of each heel strike in `leg_load` (T, 2) body weights from `t_start` s:
    a leg's load rising over CONTACT_LOAD and staying over it for 100 ms while the other leg is
    loaded, with `after` s of walk left after it."""
    on = leg_load > CONTACT_LOAD
    out = []
    for lead in range(2):
        strikes = np.flatnonzero(on[1:, lead] & ~on[:-1, lead]) + 1
        for k in strikes[strikes * dt >= t_start]:
            if k + int(after / dt) > len(leg_load) or not on[k, 1 - lead] or not on[k : k + int(0.1 / dt), lead].all():
                continue  # the walk's end, or a toe touching the ground again for a moment at lift-off
            out.append((int(k), lead))
    return sorted(out)


def transfer(leg_load: np.ndarray, dt: float, t_start: float = 2.0) -> dict:
    """Mean weight-transfer figures over the heel strikes in `leg_load` (T, 2) body weights."""
    on = leg_load > CONTACT_LOAD
    rows = []
    for k, lead in heel_strikes(leg_load, dt, t_start):
        trail = 1 - lead
        off = int(np.argmax(~on[k:, trail]))
        rows.append((leg_load[k, trail], leg_load[k + int(0.03 / dt), lead], off * dt * 1e3))
    trailing, leading, double = np.mean(rows, axis=0) if rows else (np.nan,) * 3
    return {"strikes": len(rows), "trailing_at_strike_bw": trailing, "leading_at_30ms_bw": leading,
            "double_support_ms": double}


PROFILE_MS = tuple(range(-40, 161, 10))
PROFILE_COLUMNS = ("leading load (BW)", "trailing load (BW)", "leading knee (deg)", "leading ankle (deg)",
                   "pelvis vertical velocity (m/s)", "leading VAS", "trailing SOL", "trailing GAS",
                   "trailing VAS", "trailing HFL")


def profile(trace, dt: float, t_start: float = 2.0) -> np.ndarray:
    """Means over the heel strikes of simulation 0 of `trace` (sampled every `dt` s) at PROFILE_MS
    ms from the strike: (len(PROFILE_MS), len(PROFILE_COLUMNS)), angles in degrees (knee
    negative in flexion, ankle positive in dorsiflexion), excitations 0–1."""
    load, q, qd, u = trace.leg_load[0], trace.q[0], trace.qd[0], trace.excitation[0]
    side = ("r", "l")
    rows = []
    for k, lead in heel_strikes(load, dt, t_start, after=PROFILE_MS[-1] / 1e3):
        lead_s, trail_s = side[lead], side[1 - lead]
        at = k + np.array(PROFILE_MS) * int(round(1e-3 / dt))
        rows.append(np.stack([
            load[at, lead], load[at, 1 - lead],
            np.degrees(q[at, DOF_NAMES.index(f"knee_angle_{lead_s}")]),
            np.degrees(q[at, DOF_NAMES.index(f"ankle_angle_{lead_s}")]),
            qd[at, DOF_NAMES.index("pelvis_ty")],
            u[at, MUSCLE_NAMES.index(f"vasti_{lead_s}")],
            u[at, MUSCLE_NAMES.index(f"soleus_{trail_s}")],
            u[at, MUSCLE_NAMES.index(f"gastroc_{trail_s}")],
            u[at, MUSCLE_NAMES.index(f"vasti_{trail_s}")],
            u[at, MUSCLE_NAMES.index(f"iliopsoas_{trail_s}")],
        ], axis=1))
    if not rows:
        raise ValueError(f"no heel strike after {t_start} s with {PROFILE_MS[-1]} ms of walk after it (does the walk fall?)")
    return np.mean(rows, axis=0)


def profile_table(table: np.ndarray) -> list[str]:
    """`profile`'s output as markdown rows: angles in whole degrees, the rest to 0.01."""
    lines = ["| ms from strike | " + " | ".join(PROFILE_COLUMNS) + " |", "|---" * (len(PROFILE_COLUMNS) + 1) + "|"]
    for ms, values in zip(PROFILE_MS, table):
        cells = [f"{v:.0f}" if "deg" in name else f"{v:.2f}" for name, v in zip(PROFILE_COLUMNS, values)]
        lines.append(f"| {ms} | " + " | ".join(cells) + " |")
    return lines


def with_gain(reflex: str, name: str, value: float, folder: Path) -> Path:
    """A copy of the reflex set `reflex` with gain `name` set to `value`, written into `folder`."""
    if name not in GH2010.names:
        raise ValueError(f"no gain {name!r} in {GH2010.name}")
    path = folder / f"{name}={value}.yaml"
    write_gains_yaml(path, {**load_gains_yaml(reflex), name: value}, source=f"{reflex} with {name} = {value}")
    return path


def fine_walk(reflex: str | Path):
    """weight-transfer's walk of a reflex set: 10 s from the exact start, sampled every physics step."""
    return walk_conditions(["healthy"], reflex, duration=10.0, period=SimConfig(physics=PHYSICS).dt,
                           physics=PHYSICS).trace


def row(reflex: Path, label: str, seeds: int) -> str:
    """One row of weight-transfer's table: `label`, the walk's figures and, with `seeds`, its falls."""
    dt = SimConfig(physics=PHYSICS).dt
    trace = fine_walk(reflex)
    stats = gait_stats(trace)[0]  # from 2 s, as the optimizer's window (walk_conditions' stats start at 5 s)
    fig = transfer(trace.leg_load[0], dt)
    falls = "–"
    if seeds:
        falls = f"{robustness_command('healthy', str(reflex), f'1-{seeds}', 0.03, 15.0, physics=PHYSICS)['falls']} of {seeds}"
    if stats.fell:
        return f"| {label} | falls at {stats.fall_time:.2f} s | – | – | – | – | – | {falls} |"
    return (f"| {label} | {stats.mean_speed:.2f} | {stats.peak_grf_bw:.2f} | {stats.stance_fraction:.3f} | "
            f"{fig['trailing_at_strike_bw']:.2f} | {fig['leading_at_30ms_bw']:.2f} | {fig['double_support_ms']:.0f} | {falls} |")


def weight_transfer_lines(reflex: str, vary: str | None = None, seeds: int = 0) -> list[str]:
    """weight-transfer's table: the set's row, then one row per value of `vary` ("NAME=V1,V2,...")."""
    lines = ["| set | speed (m/s) | peak GRF (BW) | stance | trailing leg at strike (BW) | leading leg +30 ms (BW) "
             "| double support (ms) | falls, 0.03 rad, 15 s |", "|---|---|---|---|---|---|---|---|",
             row(Path(reflex), Path(reflex).name, seeds)]
    if vary:
        name, values = vary.split("=", 1)
        with tempfile.TemporaryDirectory() as folder:
            for value in (float(v) for v in values.split(",")):
                lines.append(row(with_gain(reflex, name, value, Path(folder)), f"{name} = {value:g}", seeds))
    return lines


# ---------------------------------------------------------------------------------------------
# cycle-noise: the robustness command's initial-state noise, added in mid-walk
# ---------------------------------------------------------------------------------------------
def noise_at(params: np.ndarray, at: float, seeds: list[int], noise: float, duration: float) -> tuple[np.ndarray, tuple]:
    """Walk `params` from the exact start for `at` s, add each seed's state noise, walk `duration`
    s more. Returns the fall times (n,) s after the noise (NaN: walked on) and the leg states (r, l)
    at the noise; raises ValueError if the unperturbed walk falls first."""
    walker = Walker(["healthy"] * len(seeds), params, WalkConfig(sim=SimConfig(physics=PHYSICS)))
    walker.reset()
    walk(walker, at)
    if walker.fallen.any():
        raise ValueError(f"the set falls at {np.nanmin(walker.fall_time):.2f} s from the exact start, before {at} s")
    sim, ids = walker.sim, np.arange(len(seeds))
    q, qd = sim.q.copy(), sim.qd.copy()
    draws = np.concatenate([state_noise(np.random.default_rng(s), 1, noise) for s in seeds])
    scratch = BatchSim(len(seeds), config=SimConfig(physics=PHYSICS))  # height_for_load resets the simulations it uses
    scratch.reset(ids, qpos=q, qvel=np.zeros_like(qd))
    q_noisy = q + draws[:, 0]
    q_noisy[:, PELVIS_TY] = scratch.height_for_load(q_noisy, scratch.leg_load.sum(axis=1))
    sim.set_dof_state(ids, q_noisy, qd + draws[:, 1])
    legs = tuple(int(s) for s in walker.leg_state[0])
    walk(walker, duration)
    return walker.fall_time - at, legs


def cycle_noise_table(reflex: str, at: float = 10.0, phases: int = 10, nseeds: int = 30, noise: float = 0.03,
                      duration: float = 20.0) -> list[str]:
    """cycle-noise's Markdown table: SCONE's start, then one row per time of the noise."""
    params = load_params(reflex)
    seeds = list(range(1, nseeds + 1))
    lines = [f"| noise at | legs (r, l) | falls of {nseeds}, {noise:g} rad, {duration:g} s "
             "| fall times after the noise (s) |", "|---|---|---|---|"]
    scone = robustness_command("healthy", reflex, f"1-{nseeds}", noise, duration, physics=PHYSICS)
    lines.append(f"| SCONE's initial state | – | {scone['falls']} | {_span(list(scone['fall_times'].values()))} |")
    for i in range(phases):
        t = at + STRIDE * i / phases
        fall, legs = noise_at(params, t, seeds, noise, duration)
        fell = sorted(fall[np.isfinite(fall)])
        lines.append(f"| {t:.2f} s | {', '.join(STATE_NAMES[s] for s in legs)} | {len(fell)} | {_span(fell)} |")
    return lines


def _span(times) -> str:
    if not len(times):
        return "–"
    low, high = f"{min(times):.1f}", f"{max(times):.1f}"
    return low if low == high else f"{low}–{high}"


# ---------------------------------------------------------------------------------------------
# tradeoff: peak ground force against falls, from docs/notebook/gaits.md's weight-transfer tables
# ---------------------------------------------------------------------------------------------
TRADEOFF_HEADER = "| set | speed (m/s) | peak GRF (BW) |"
_FALLS = re.compile(r"^(\d+) of (\d+)$")


def table_sets(markdown: str) -> list[tuple[str, float, float, int, int]]:
    """(label, speed m/s, peak GRF BW, falls, starts) of every walking row with a fall count in the
    weight-transfer tables of `markdown`; a set measured twice (the same figures under another label, e.g.
    the committed set in several tables) is kept once, under its first label."""
    sets, seen, in_table = [], set(), False
    for line in markdown.splitlines():
        if line.startswith(TRADEOFF_HEADER):
            in_table = True
            continue
        if not line.startswith("|"):
            in_table = False
            continue
        cells = [c.strip() for c in line.strip("|").split("|")]
        if not in_table or cells[0].startswith("---"):
            continue
        falls = _FALLS.match(cells[-1])
        try:
            speed, grf = float(cells[1]), float(cells[2])
        except ValueError:  # a row that fell from the exact start
            continue
        if falls and (figures := (speed, grf, int(falls.group(1)), int(falls.group(2)))) not in seen:
            seen.add(figures)
            sets.append((cells[0], *figures))
    return sets


def tradeoff_figure(doc: str | Path, out: str | Path) -> str:
    """Draw the sets of `doc`'s weight-transfer tables into the PNG `out`; returns a one-line summary."""
    from exo_gait.evaluation.plots import plot_gait_tradeoff

    sets = table_sets(Path(doc).read_text())
    if not sets:
        raise ValueError(f"{doc}: no weight-transfer rows with a fall count")
    committed = next((s[0] for s in sets if s[0].startswith("healthy.yaml")), "")
    return f"{len(sets)} sets -> {plot_gait_tradeoff(sets, out, highlight=committed)}"


# ---------------------------------------------------------------------------------------------
# table: the committed gaits, from `make bags`' bags/<condition>.json
# ---------------------------------------------------------------------------------------------
GAIT_COLUMNS = [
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


def gait_table(folder: str | Path = "bags") -> list[str]:
    """The Markdown table of the `exo-gait walk --json` records `<folder>/*.json`, healthy first."""
    rows = [json.loads(p.read_text()) for p in sorted(Path(folder).glob("*.json"))]
    rows.sort(key=lambda r: (r["condition"] != "healthy", r["condition"]))
    lines = ["| " + " | ".join(h for _, h, _ in GAIT_COLUMNS) + " |", "|" + "---|" * len(GAIT_COLUMNS)]
    for r in rows:
        r = {**r, "reflex": Path(r["reflex"]).name, "fell": f"at {r['fall_time']:.2f} s" if r["fell"] else "no"}
        lines.append("| " + " | ".join(fmt.format(r[k]) if r.get(k) is not None else "–"
                                       for k, _, fmt in GAIT_COLUMNS) + " |")
    return lines


# ---------------------------------------------------------------------------------------------
# python -m exo_gait.experiments.gait_analysis
# ---------------------------------------------------------------------------------------------
def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m exo_gait.experiments.gait_analysis",
                                 description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="command", required=True)
    p = sub.add_parser("weight-transfer", help="the legs around a heel strike (docs/notebook/gaits.md, 'Why the ground force is high')")
    p.add_argument("--reflex", default=HEALTHY, help=f"reflex set (default {HEALTHY})")
    p.add_argument("--vary", metavar="NAME=V1,V2,...", help="one gain, each value in its own row")
    p.add_argument("--seeds", type=int, default=0, help="also count falls over this many noisy starts (default 0)")
    p.add_argument("--profile", action="store_true",
                   help="instead, the mean course of the leading and trailing legs from 40 ms before to 160 ms after a heel strike")
    p = sub.add_parser("cycle-noise", help="initial-state noise added on the gait's cycle (docs/notebook/gaits.md, 'Noise on the cycle')")
    p.add_argument("--reflex", default=HEALTHY, help=f"reflex set (default {HEALTHY})")
    p.add_argument("--at", type=float, default=10.0, help="first time of the noise, s (default 10)")
    p.add_argument("--phases", type=int, default=10, help="times of the noise over one stride (default 10)")
    p.add_argument("--seeds", type=int, default=30, help="noisy walks per time, seeds 1..N (default 30)")
    p.add_argument("--noise", type=float, default=0.03, help="state noise std, rad and rad/s (default 0.03)")
    p.add_argument("--duration", type=float, default=20.0, help="simulated seconds after the noise (default 20)")
    p = sub.add_parser("tradeoff", help="peak ground force against falls of docs/notebook/gaits.md's sets, as a PNG")
    p.add_argument("--doc", default="docs/notebook/gaits.md", help="markdown with the tables (default docs/notebook/gaits.md)")
    p.add_argument("--out", default="docs/figures/gait_tradeoff.png", help="PNG to write")
    p = sub.add_parser("table", help="the table of the committed gaits from bags/<condition>.json")
    p.add_argument("folder", nargs="?", default="bags", help="folder of the walk JSONs (default bags)")
    args = ap.parse_args(argv)
    try:
        if args.command == "weight-transfer" and args.profile:
            lines = profile_table(profile(fine_walk(args.reflex), SimConfig(physics=PHYSICS).dt))
        elif args.command == "weight-transfer":
            lines = weight_transfer_lines(args.reflex, args.vary, args.seeds)
        elif args.command == "cycle-noise":
            lines = cycle_noise_table(args.reflex, args.at, args.phases, args.seeds, args.noise, args.duration)
        elif args.command == "tradeoff":
            lines = [tradeoff_figure(args.doc, args.out)]
        else:
            lines = gait_table(args.folder)
    except ValueError as exc:
        ap.exit(2, f"{ap.prog} {args.command}: {exc}\n")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
