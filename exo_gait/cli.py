"""`exo-gait`: the command line of exo_gait. Every subcommand has `--help`."""
from __future__ import annotations

import argparse
import json
import logging
import os
import sys
from pathlib import Path

from exo_gait.errors import UserError


def _print(result: dict, as_json: bool) -> None:
    if as_json:
        print(json.dumps(result, indent=2))
        return
    for key, value in result.items():
        if isinstance(value, list) and value and isinstance(value[0], dict):
            print(f"{key}:")
            cols = list(value[0])
            print("  " + "  ".join(f"{c:>20}" for c in cols))
            for row in value:
                print("  " + "  ".join(f"{row[c]!s:>20}" for c in cols))
        else:
            print(f"{key}: {value}")


def cmd_info(args: argparse.Namespace) -> int:
    from exo_gait.physics.model import DOF_NAMES, EXO_JOINTS, MUSCLE_NAMES, ModelInfo, load_model

    model = load_model()
    info = ModelInfo(model)
    result = {
        "dof": list(DOF_NAMES),
        "muscles": list(MUSCLE_NAMES),
        "exo_actuators": [f"exo_{j}" for j in EXO_JOINTS],
        "total_mass": round(info.total_mass, 4),
        "timestep": model.opt.timestep,
    }
    _print(result, args.json)
    return 0


def cmd_bench(args: argparse.Namespace) -> int:
    if args.what == "sim":
        from exo_gait.experiments.bench.sim import run

        result = run(nsims=tuple(args.nsim), sim_seconds=args.seconds, physics=args.physics)
    elif args.what == "dtw":
        from exo_gait.experiments.bench.dtw import run

        result = run()
    elif args.what == "reflex":
        from exo_gait.experiments.bench.reflex import run

        result = run()
    elif args.what == "graph" and args.mode == "realtime":
        from exo_gait.ros.bench_graph import realtime

        result = realtime(args.runs, args.duration, args.condition, None if args.policy == "none" else args.policy,
                          args.record)
    elif args.what == "graph":
        from exo_gait.ros.bench_graph import run

        result = run()
    elif args.what == "train":
        from exo_gait.experiments.bench.train import run, summary

        result = run(args.config, args.updates, tuple(args.set), as_run=args.as_run)
        if not args.json:
            print(summary(result))
            return 0
    else:  # pragma: no cover - argparse restricts choices
        raise AssertionError(args.what)
    _print(result, args.json)
    return 0


def cmd_train(args: argparse.Namespace) -> int:
    from exo_gait.learning.train import train

    result = train(args.config, resume=args.resume, overrides=args.set)
    if args.json:
        _print(result, True)
        return 0
    from exo_gait.learning.timing import format_report

    _print({k: v for k, v in result.items() if k not in ("timing", "timing_s")}, False)
    print(format_report(result["timing"], title="time budget (every sitting; timing.json in the run directory):"))
    return 0


def _exo_policy(spec: str | None):
    """A policy file (or None) as the callable observation (n, 18) -> exo torques (n, 4) N·m."""
    if spec is None:
        return None
    from exo_gait import resources
    from exo_gait.learning.policy_file import load_policy_file

    return load_policy_file(resources.input_path(spec)).torque  # the working directory's, else the package's


def _policy_path(spec: str | None) -> str | None:
    """A --policy as a path (the working directory's file, else the package's), where it names a
    policy file; "zero", "pd" and None as they are."""
    from exo_gait import resources

    return resources.policy_input_path(spec)  # the graph's resolution (ros.graph.resolve_graph_paths) too


def cmd_evaluate(args: argparse.Namespace) -> int:
    from exo_gait.evaluation.evaluate import evaluate

    if args.recording:  # a recorded run, as the dtw_evaluator node evaluates it
        from exo_gait.evaluation.live import evaluate_recording

        result = evaluate_recording(args.recording, Path(args.reference) if args.reference else None, args.features, args.start, args.end)
        _print(result, args.json)
        return 0
    if args.condition is None:
        raise UserError("--condition is missing: name the condition to walk (e.g. --condition short_hamstring), "
                        "or give --recording BAG to evaluate a recorded run")
    from exo_gait.learning.policy_file import policy_settings

    settings = policy_settings(_policy_path(args.policy), args.physics, args.reflex, args.actuator)
    result = evaluate(
        args.condition, exo_policy=_exo_policy(args.policy), rollouts=args.rollouts, seed=args.seed,
        duration=args.duration, reference=Path(args.reference) if args.reference else None, noise=args.noise,
        reflex=settings.reflex, features=args.features, physics=settings.physics, actuator=settings.actuator,
    )
    if args.out:
        Path(args.out).parent.mkdir(parents=True, exist_ok=True)
        Path(args.out).write_text(json.dumps(result, indent=2))
    _print(result if args.json else _evaluation_summary(result), args.json)
    return 0


def _evaluation_summary(result: dict) -> dict:
    out = {"condition": result["condition"], "reflex": result["reflex"]}
    for gait in ("pathological", "corrected"):
        if gait in result:
            r = result[gait]
            out[gait] = ", ".join(f"{m} {r[m]['mean']:.4f} ± {r[m]['std']:.4f}" for m in ("mse", "mae", "dtw")) + f", falls {r['falls']}"
    if "exo" in result.get("corrected", {}):  # RMS torque and mean |Δτ| per 10 ms, per joint
        out["exo (RMS N·m, |Δτ| N·m/10 ms)"] = ", ".join(
            f"{joint} {c['rms_torque_nm']:.1f}, {c['mean_abs_dtorque_nm']:.2f}" for joint, c in result["corrected"]["exo"].items())
    return out


def cmd_report(args: argparse.Namespace) -> int:
    if args.pareto:  # the wearable trade-off: DTW ratio against the hips' torque, one point per cell
        if not args.matrix:
            raise UserError("--pareto needs --matrix FILE (e.g. docs/results/wearable.json)")
        from exo_gait.experiments.doc_tables import write_section
        from exo_gait.experiments.matrix_tables import load_matrix_records
        from exo_gait.experiments.pareto import DOC_TAG, write_pareto

        figure = write_pareto(load_matrix_records(args.matrix), args.pareto)
        print(f"wrote {figure}")
        for doc in args.docs:  # the figure's table into the doc's <!-- wearable-pareto --> section
            write_section(doc, DOC_TAG, figure.with_suffix(".md").read_text(encoding="utf-8"))
            print(f"wrote {DOC_TAG} in {doc}")
        return 0
    if args.matrix and args.docs:  # only the tagged tables of README.md / docs/results.md
        from exo_gait.experiments.matrix_tables import write_doc_tables

        for doc in args.docs:
            print(f"wrote {', '.join(write_doc_tables(doc, args.matrix))} in {doc}")
        return 0
    if args.docs:
        raise UserError("--doc/--readme needs --matrix FILE")
    if args.matrix:  # the sweep's records beside the thesis's tables; evaluated again only with --gaits
        from exo_gait.experiments.matrix_report import matrix_report_command

        print(f"wrote {matrix_report_command(args.matrix, args.out, gaits=args.gaits, compare=args.compare)}")
        return 0
    if args.compare:
        raise UserError("--compare needs --matrix FILE")
    from exo_gait.evaluation.condition_report import report_command

    path = report_command(
        args.out, args.conditions, policy=_exo_policy(args.policy), rollouts=args.rollouts, seed=args.seed,
        runs=args.runs, duration=args.duration, reference=Path(args.reference) if args.reference else None, noise=args.noise,
        algorithm=args.algorithm, reflex=args.reflex, features=args.features,
    )
    print(f"wrote {path}")
    return 0


def cmd_up(args: argparse.Namespace) -> int:
    from exo_gait.ros.graph import run_from_args

    return run_from_args(args)


def cmd_sweep(args: argparse.Namespace) -> int:
    from exo_gait.experiments.sweep.orchestration import park, sweep
    from exo_gait.experiments.sweep.status import matrix_status, status_table, table

    if args.park:
        rows = park(args.matrix, tuple(args.runs), args.storage)
        lines = [f"parked {row['run']} at {row['steps']} steps: {row['archive']}" for row in rows]
        nothing = "no run is trained part-way: nothing to park"
        print(json.dumps(rows, indent=2) if args.json else "\n".join(lines) or nothing)
        return 0
    if args.status:
        rows = matrix_status(args.matrix, tuple(args.runs), args.results, args.storage)
        print(json.dumps(rows, indent=2) if args.json else status_table(rows))
        return 0
    records = sweep(args.matrix, args.address, args.results, args.cpus_per_run, only=tuple(args.runs),
                    storage=args.storage)
    if args.json:
        print(json.dumps(records, indent=2))
    else:
        print(table(records))
    return 0


def cmd_strip_policy(args: argparse.Namespace) -> int:
    from exo_gait.learning.policy_file import strip_policy_file

    rows = [strip_policy_file(path) for path in args.files]
    if args.json:
        print(json.dumps(rows, indent=2))
    else:
        for row in rows:
            print(f"{row['path']}: {row['bytes_before']} -> {row['bytes_after']} bytes")
        print(f"total: {sum(r['bytes_before'] for r in rows)} -> {sum(r['bytes_after'] for r in rows)} bytes")
    return 0


def cmd_replay(args: argparse.Namespace) -> int:
    from exo_gait.ros.graph import replay

    result = replay(args.bag, args.rate, args.topics, args.loop, args.domain_id, args.wait_for_subscribers,
                    announce=lambda domain: print(f"[exo-gait replay] {args.bag} on ROS_DOMAIN_ID {domain}",
                                                  file=sys.stderr, flush=True))
    _print(result, args.json)
    return 0


def cmd_animate(args: argparse.Namespace) -> int:
    from exo_gait.experiments.animate import animate

    result = animate(args.condition, args.out, _policy_path(args.policy), args.duration, args.fps, args.renderer,
                     layout=args.layout)
    _print(result, args.json)
    return 0


def cmd_demo(args: argparse.Namespace) -> int:
    from exo_gait.demo import run

    return run(duration=args.duration, out=args.out)


def _weights(preset: str, overrides: list[str]):
    """Objective weights: the preset with KEY=VALUE overrides (None when there are none)."""
    if not overrides:
        return None
    import dataclasses

    from exo_gait.evaluation.gait_stats import OBJECTIVES

    base = OBJECTIVES[preset]
    names = {f.name for f in dataclasses.fields(base)}
    changes = {}
    for item in overrides:
        key, sep, value = item.partition("=")
        if not sep or key not in names:
            raise UserError(f"--weight {item!r}: expected KEY=VALUE with KEY one of {sorted(names)}")
        try:
            changes[key] = float(value)
        except ValueError:
            raise UserError(f"--weight {item!r}: {value!r} is not a number") from None
    return dataclasses.replace(base, **changes)


def cmd_optimize_reflex(args: argparse.Namespace) -> int:
    from exo_gait.experiments.optimize import OptimizeConfig, command_line, run_optimization

    cfg = OptimizeConfig(
        weights=_weights(args.objective, args.weight),
        condition=args.condition, init=args.init, out=args.out, generations=args.generations,
        popsize=args.popsize, seed=args.seed, duration=args.duration, variants=args.variants,
        nthread=args.nthread, objective=args.objective, rel_std=args.rel_std, init_noise=args.init_noise,
        delay_jitter=args.delay_jitter, push=args.push, push_time=args.push_time, aggregate=args.aggregate,
        judge=args.judge,
        resample=args.resample, proximity=args.proximity, proximity_to=args.proximity_to,
        optimize_also=tuple(args.optimize_also), physics=args.physics,
        models=tuple(args.model), model_objective=args.model_objective, model_weight=args.model_weight,
        perturb_walks=args.perturb_walks, perturb_fmax=args.perturb_fmax, perturb_lopt=args.perturb_lopt,
        perturb_draw=args.perturb_draw, perturb_around=args.perturb_around,
        perturb_severity=args.perturb_severity,
    )
    result = run_optimization(cfg, command=command_line())
    _print(result, args.json)
    return 0


def cmd_walk(args: argparse.Namespace) -> int:
    from exo_gait.evaluation.walks import walk_command

    result = walk_command(
        condition=args.condition, reflex=args.reflex, duration=args.duration, seed=args.seed,
        record=args.record, noise=args.noise, push=args.push, delay_jitter=args.delay_jitter,
        physics=args.physics, actuator=args.actuator,
    )
    _print(result, args.json)
    return 0


def cmd_robustness(args: argparse.Namespace) -> int:
    from exo_gait.experiments import robustness
    from exo_gait.learning.policy_file import policy_settings

    settings = policy_settings(_policy_path(args.policy), args.physics, args.reflex, args.actuator)
    args.physics, args.reflex, args.actuator = settings.physics, settings.reflex, settings.actuator

    if args.suite:  # every perturbation of the suite, unassisted | assisted
        if args.push or args.delay_jitter or args.latency is not None:
            raise UserError("--suite walks its own pushes, delay jitter and latencies (--suite-push, --suite-jitter, "
                            "--suite-latency); drop --push, --delay-jitter and --latency")
        result = _record(args, lambda: robustness.robustness_suite(
            args.condition, args.policy, args.reflex, args.duration, args.seeds or "1-20",
            0.02 if args.noise is None else args.noise, args.suite_jitter, args.suite_push, args.push_time,
            tuple(args.suite_latency), 1.0 if args.sensor_noise is None else args.sensor_noise, args.actuator,
            args.physics), robustness)
        print(json.dumps(result, indent=2) if args.json else robustness.render_markdown(result))
        return 0
    if args.out or args.doc or args.from_json:
        raise UserError("--out, --doc and --from-json record the --suite's table; add --suite")
    result = robustness.robustness_command(
        args.condition, args.reflex, args.seeds or "1-50", 0.03 if args.noise is None else args.noise, args.duration,
        args.delay_jitter, args.push, args.push_time, args.physics, policy=args.policy, actuator=args.actuator,
        latency=args.latency, sensor_noise=args.sensor_noise,
    )
    _print(result, args.json)
    return 0


def actuator_arg(p: argparse.ArgumentParser, what: str) -> None:
    """--actuator NAME|FILE: the exoskeleton's drive and sensors (exo_gait.control.actuator)."""
    p.add_argument("--actuator", default=None, metavar="NAME|FILE",
                   help=f"{what}: a name of params/actuator/ (realistic) or a YAML of ActuatorConfig fields "
                        "(latency, torque bandwidth, rate limit, friction, sensor noise; default: ideal)")


def physics_arg(p: argparse.ArgumentParser) -> None:
    """--physics NAME (and its alias --scone FILE): the body's force laws (params/physics.yaml)."""
    import yaml

    from exo_gait.resources import data_path

    table = yaml.safe_load(data_path("params", "physics.yaml").read_text())  # not physics_table: no numba at --help
    p.add_argument("--physics", "--scone", dest="physics", default=None, metavar="NAME|FILE",
                   help=f"physics: a name of params/physics.yaml ({', '.join(table['physics'])}) or a SCONE "
                        f".scone/.zml file whose ModelHyfydy block sets it (default: {table['default']})")


def _record(args: argparse.Namespace, compute, module) -> dict:
    """A record command's result: walked by `compute()`, or read from --from-json; written to --out
    as JSON and rendered into --doc's section (module.DOC_TAG, module.render_markdown): where the doc
    holds several, the one whose begin marker names the record's file (--from-json, else --out)."""
    from exo_gait import resources
    from exo_gait.experiments.doc_tables import begin_markers, write_section

    result = json.loads(resources.input_path(args.from_json).read_text()) if args.from_json else compute()
    if args.out:
        out = resources.output_path(args.out)
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(json.dumps(result, indent=1) + "\n")
    if args.doc:
        doc = resources.output_path(args.doc)
        several = doc.is_file() and len(begin_markers(doc.read_text(), module.DOC_TAG)) > 1
        write_section(doc, module.DOC_TAG, module.render_markdown(result), (args.from_json or args.out) if several else None)
    return result


def record_args(p: argparse.ArgumentParser, out: str, doc: str = "docs/physics.md") -> None:
    """--out, --doc, --from-json of a record command."""
    p.add_argument("--out", default=None, help=f"write the JSON here (e.g. {out})")
    p.add_argument("--doc", default=None, help=f"rewrite this Markdown file's section from the result ({doc})")
    p.add_argument("--from-json", default=None, metavar="FILE", help="take the result from this JSON instead of walking")


def cmd_patients(args: argparse.Namespace) -> int:
    from exo_gait.experiments import patients

    result = _record(args, lambda: patients.patients_on_healthy_set(
        args.physics, args.reflex, args.ramp_start, args.ramp, args.duration), patients)
    _print(result, args.json)
    return 0


def cmd_dose_response(args: argparse.Namespace) -> int:
    from exo_gait.evaluation.walks import repo_relative
    from exo_gait.experiments import dose_response
    from exo_gait.learning.policy_file import policy_settings

    path = _policy_path(args.policy)
    settings = policy_settings(path, args.physics, args.reflex, args.actuator)
    result = _record(args, lambda: dose_response.dose_response(
        _exo_policy(path), repo_relative(path), tuple(args.families), args.severities, args.rollouts, args.duration,
        args.noise, settings.physics, settings.reflex, settings.actuator), dose_response)
    if args.figure:
        print(f"figure: {dose_response.plot_dose_response(result, args.figure)}")
    print(dose_response.render_markdown(result))
    return 0


def cmd_check_reflex(args: argparse.Namespace) -> int:
    from exo_gait import resources
    from exo_gait.experiments import reflex_check

    if args.summary:  # the committed checks as one table, walking nothing
        from exo_gait.experiments.doc_tables import write_section

        records = [json.loads(resources.input_path(f).read_text()) for f in args.summary]
        table = reflex_check.render_summary(records)
        if args.figure:
            labels = [Path(f).name.removesuffix(".check.json") for f in args.summary]
            print(f"figure: {reflex_check.plot_summary(records, labels, resources.output_path(args.figure))}")
        if args.doc:
            write_section(resources.output_path(args.doc), reflex_check.SUMMARY_TAG, table)
        print(table)
        return 0
    if not args.reflex:
        raise UserError("--reflex is missing: the reflex set to check (or --summary CHECK.json ... to tabulate checks)")

    result = _record(args, lambda: reflex_check.check_reflex(
        str(resources.input_path(args.reflex)), args.seeds, args.noise, args.duration, args.healthy_seeds,
        args.healthy_duration, tuple(args.patients) if args.patients else reflex_check.PATIENT_CONDITIONS,
        args.physics), reflex_check)
    if args.json:
        _print(result, True)
    else:
        print(reflex_check.render_markdown(result))
    return 0


def cmd_healthy_gait(args: argparse.Namespace) -> int:
    from exo_gait.experiments import healthy_gait

    result = _record(args, lambda: healthy_gait.healthy_gait(tuple(args.physics), args.seeds), healthy_gait)
    print(healthy_gait.render_markdown(result))
    return 0


def cmd_scone_results(args: argparse.Namespace) -> int:
    from exo_gait.experiments import scone_results

    result = _record(args, lambda: scone_results.scone_results(seeds=args.seeds, components=not args.no_components),
                     scone_results)
    _print(result if args.json else {"targets": [{k: t[k] for k in ("result", "config", "walked_s", "mean_speed", "meets_target")}
                                                 for t in result["targets"]]}, args.json)
    return 0


def cmd_impairment_moments(args: argparse.Namespace) -> int:
    from exo_gait import resources
    from exo_gait.evaluation import impairment_moments
    from exo_gait.evaluation.evaluate import default_reference

    bag = args.bag or str(default_reference(args.physics))
    result = _record(args, lambda: impairment_moments.impairment_moments(
        resources.input_path(bag), args.conditions, args.physics, args.skip, bag), impairment_moments)
    print(impairment_moments.render_markdown(result))
    return 0


def cmd_wearer_probe(args: argparse.Namespace) -> int:
    from exo_gait import resources
    from exo_gait.experiments import wearer_probe

    result = _record(args, lambda: wearer_probe.wearer_probe(
        resources.input_path(args.policy), args.condition, args.rollouts, args.duration, tuple(args.history)),
        wearer_probe)
    print(wearer_probe.render_markdown(result))
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="exo-gait",
        description="Exoskeleton assistance for pathological gait, learned by inverse RL on the "
        "H0914 musculoskeletal model in MuJoCo.",
    )
    parser.add_argument("--debug", action="store_true", help="show the full traceback of an error (and debug logs)")
    parser.add_argument("--verbose", action="store_true", help="log what the library does (quiet by default)")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    p = sub.add_parser("info", help="model summary: DoF, muscles, exo actuators, mass, timestep")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_info)

    p = sub.add_parser("bench", help="benchmarks that print figures")
    p.add_argument("what", choices=["sim", "dtw", "reflex", "train", "graph"], help="what to measure")
    p.add_argument("--nsim", type=int, nargs="+", default=[1, 64, 256], help="batch sizes (sim)")
    p.add_argument("--seconds", type=float, default=0.3, help="simulated seconds per timing run (sim)")
    p.add_argument("--mode", choices=["lockstep", "realtime"], default="lockstep",
                   help="graph: lock-step figures (default) or repeated real-time runs")
    p.add_argument("--runs", type=int, default=10, help="graph --mode realtime: runs (default 10)")
    p.add_argument("--duration", type=float, default=15.0, help="graph --mode realtime: s per run (default 15)")
    p.add_argument("--condition", default="healthy", help="graph --mode realtime: condition (default healthy)")
    p.add_argument("--policy", default="none", help="graph --mode realtime: policy, 'zero' or a file (default none)")
    p.add_argument("--record", action="store_true", help="graph --mode realtime: record every run and count losses")
    p.add_argument("--config", default="params/train/gail_gp.yaml", help="train: training config (default gail_gp)")
    p.add_argument("--updates", type=int, default=20, help="train: timed updates after one warm-up (default 20)")
    p.add_argument("--as-run", action="store_true",
                   help="train: time a real run's loop (evaluation, checkpoint, logging at the config's cadence; "
                        "--updates 50 is the shipped config's cadence exactly)")
    p.add_argument("--physics", default=None, metavar="NAME|FILE", help="sim: the physics (default: params/physics.yaml's)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="train: config override as for `exo-gait train`, e.g. ppo.bf16=true; repeatable")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_bench)

    p = sub.add_parser("optimize-reflex", help="CMA-ES optimization of the reflex gains for one condition")
    p.add_argument("--condition", default="healthy", help="named condition or spec string (default: healthy)")
    p.add_argument("--init", default="params/reflex/gh2010_scone_hyfydy.yaml", help="start parameters (.yaml or .par)")
    p.add_argument("--model", action="append", default=[], metavar="CONDITION",
                   help="a further body every candidate walks, scored by --model-objective and added to the score "
                        "(e.g. --model short_hamstring --model weak_hamstring); repeatable")
    p.add_argument("--model-objective", choices=["healthy", "patient"], default="patient",
                   help="objective of the --model walks (default patient: walk at all)")
    p.add_argument("--model-weight", type=float, default=1.0, metavar="W",
                   help="weight of each --model's score (default 1)")
    p.add_argument("--perturb-walks", type=int, default=0, metavar="K",
                   help="K further walks of --condition with random muscles, drawn anew each generation and scored "
                        "like a --model: a generic robustness term (default 0)")
    p.add_argument("--perturb-fmax", type=float, default=0.0, metavar="W",
                   help="their F_max x U(1 - W, 1 + W) per muscle group (default 0)")
    p.add_argument("--perturb-lopt", type=float, default=0.0, metavar="W",
                   help="their l_opt x U(1 - W, 1 + W) per muscle group (default 0)")
    p.add_argument("--perturb-draw", choices=["group", "muscle"], default="group",
                   help="one factor per muscle group, both sides alike (default), or per muscle")
    p.add_argument("--perturb-around", choices=["condition", "all"], default="condition",
                   help="the --perturb-walks bodies scatter around --condition (default), or around it and each "
                        "--model in turn")
    p.add_argument("--perturb-severity", action="store_true",
                   help="the --perturb-walks bodies are random severities <family>@<s> of the three training patients' "
                        "families in turn (s uniform from the patient to healthy), drawn anew each generation, before "
                        "any --perturb-fmax/--perturb-lopt factors")
    p.add_argument("--generations", type=int, default=100, help="CMA-ES generations (default 100)")
    p.add_argument("--popsize", type=int, default=32, help="population size (default 32)")
    p.add_argument("--seed", type=int, default=1, help="CMA-ES seed")
    p.add_argument("--duration", type=float, default=10.0, help="simulated seconds per evaluation (default 10)")
    p.add_argument("--variants", type=int, default=2, help="numerical variants per candidate (default 2)")
    p.add_argument("--nthread", type=int, default=2, help="MuJoCo threads (default 2)")
    p.add_argument("--init-noise", type=float, default=0.01,
                   help="std of the initial-state perturbation of each variant after the first, rad (default 0.01)")
    p.add_argument("--delay-jitter", type=float, default=0.0, metavar="S",
                   help="per-step jitter of the sensor and excitation delays in every walk, s (e.g. 0.002; default 0)")
    p.add_argument("--push", type=float, default=0.0, metavar="NS",
                   help="horizontal pelvis push of variants 1,2,4,5,...: +NS / -NS N·s (default 0: none)")
    p.add_argument("--push-time", type=float, default=4.0, metavar="S", help="time of the first push, s (default 4)")
    p.add_argument("--aggregate", choices=["worst", "q90", "q75", "mean"], default="mean",
                   help="score of a candidate over its variants (default mean; worst for a robust search)")
    p.add_argument("--judge", choices=["aggregate", "nominal"], default="aggregate",
                   help="aggregate: every term from the aggregated walk (default); nominal: the fall term "
                        "aggregated over the variants, the gait's shape (speed, ground force, stance, ranges) "
                        "from the unperturbed walk")
    p.add_argument("--resample", action="store_true",
                   help="draw the variants' initial-state noise anew every generation (default: fixed seeds)")
    p.add_argument("--proximity", type=float, default=0.0, metavar="W",
                   help="add W × mean squared relative gain change from --proximity-to (default 0)")
    p.add_argument("--proximity-to", default="", metavar="FILE",
                   help="reference gains of --proximity (default: --init), e.g. params/reflex/healthy.yaml")
    p.add_argument("--objective", choices=["healthy", "patient"], default="healthy",
                   help="healthy: SCONE's measure + healthy-gait targets at 1.2 m/s; patient: walk at all (default healthy)")
    p.add_argument("--rel-std", type=float, default=0.05, help="initial CMA-ES std relative to each parameter (default 0.05)")
    p.add_argument("--weight", action="append", default=[], metavar="KEY=VALUE",
                   help="override one objective weight or target (measure.ObjectiveWeights), e.g. grf=40; repeatable")
    p.add_argument("--optimize-also", action="append", default=[], metavar="NAME",
                   help="also optimize this parameter that SCONE keeps fixed, from its --init value, e.g. "
                        "liftoff_fade_load; repeatable")
    physics_arg(p)
    p.add_argument("--out", required=True, help="YAML file for the best parameters; a .ckpt.pkl beside it resumes")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_optimize_reflex)

    p = sub.add_parser("walk", help="walk one condition under the reflex controller alone")
    p.add_argument("--condition", default="healthy", help="named condition or spec string (default: healthy)")
    p.add_argument("--reflex", default=None, help="reflex parameter file (default: the set committed for the condition)")
    p.add_argument("--duration", type=float, default=30.0, help="simulated seconds (default 30)")
    p.add_argument("--seed", type=int, default=None, help="seed of small initial-state noise (default: none)")
    p.add_argument("--noise", type=float, default=0.01, help="initial-state noise std with --seed, rad (default 0.01)")
    p.add_argument("--push", default=None, metavar="NS@T",
                   help="horizontal push on the pelvis: impulse N·s (forward positive) at time s, e.g. 20@5")
    p.add_argument("--delay-jitter", type=float, default=0.0, metavar="S",
                   help="per-step jitter of the reflex sensor and excitation delays, s (e.g. 0.002; default 0)")
    physics_arg(p)
    p.add_argument("--record", default=None, metavar="DIR", help="write the walk as a rosbag2 MCAP bag")
    p.add_argument("--json", action="store_true", help="print JSON")
    actuator_arg(p, "an exoskeleton worn at zero command (its drive's friction acts)")
    p.set_defaults(func=cmd_walk)

    p = sub.add_parser("healthy-gait", help="the healthy gait of each physics side by side: walk statistics, "
                                            "falls under noise and jitter, pushes survived")
    p.add_argument("--physics", nargs="+", default=["hyfydy", "mujoco"], help="physics names (default hyfydy mujoco)")
    p.add_argument("--seeds", default="1-50", help="seeds of the noise and jitter walks (default 1-50)")
    record_args(p, "docs/results/healthy_gait.json")
    p.set_defaults(func=cmd_healthy_gait)

    p = sub.add_parser("patients", help="each patient on the healthy reflex set: falls from SCONE's start vs with "
                                        "the impairment ramped into a walking gait")
    p.add_argument("--reflex", default=None, help="reflex set (default: the physics' healthy set)")
    p.add_argument("--ramp-start", type=float, default=4.0, help="s of healthy walking before the ramp (default 4)")
    p.add_argument("--ramp", type=float, default=1.0, help="s over which the impairment is blended in (default 1)")
    p.add_argument("--duration", type=float, default=15.0, help="simulated seconds (default 15)")
    physics_arg(p)
    record_args(p, "docs/results/patients.json")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_patients)

    p = sub.add_parser("dose-response", help="a policy's torque, correction and falls against the wearer's severity, "
                                             "beside each impairment's moment deficit: a table and a figure")
    p.add_argument("--policy", required=True, help="policy file (.pt); walked on its own physics, reflex sets and device")
    p.add_argument("--families", nargs="+", default=["short_hamstring", "weak_hamstring", "weak_iliopsoas"],
                   help="severity families (default: all three)")
    p.add_argument("--severities", type=int, default=5,
                   help="severities per family, evenly from the training patient to the healthy wearer (default 5)")
    p.add_argument("--rollouts", type=int, default=10, help="rollouts per severity (default 10)")
    p.add_argument("--duration", type=float, default=10.0, help="simulated seconds per rollout (default 10)")
    p.add_argument("--noise", type=float, default=0.01, help="initial-state noise std, rad (default 0.01)")
    p.add_argument("--reflex", default=None, help="reflex set (default: the policy file's, else each condition's)")
    p.add_argument("--actuator", default=None, help="device (default: the one the policy file was trained with)")
    p.add_argument("--figure", default=None, metavar="PNG", help="write the figure here (e.g. docs/results/assist_as_needed.png)")
    physics_arg(p)
    record_args(p, "docs/results/assist_as_needed.json", "docs/results.md")
    p.set_defaults(func=cmd_dose_response)

    p = sub.add_parser("check-reflex", help="one reflex set against the thesis setting's targets: the healthy model's "
                                            "noisy walks and gait-lab figures, every patient's falls, one batch")
    p.add_argument("--reflex", default=None, help="the reflex set (.yaml or .par)")
    p.add_argument("--summary", nargs="+", default=None, metavar="CHECK_JSON",
                   help="instead of walking: one table of these check records (--out files), into --doc's "
                        "'reflex-sets' section")
    p.add_argument("--figure", default=None, metavar="PNG", help="with --summary: the sets' trade-off figure")
    p.add_argument("--seeds", default="1-10", help="each patient's seeds of initial-state noise (default 1-10)")
    p.add_argument("--noise", type=float, default=0.01, help="initial-state noise std, rad (default 0.01, SCONE's)")
    p.add_argument("--duration", type=float, default=10.0, help="s a patient must walk (default 10)")
    p.add_argument("--healthy-seeds", default="1-20", help="the healthy model's seeds (default 1-20)")
    p.add_argument("--healthy-duration", type=float, default=30.0, help="s the healthy model must walk (default 30)")
    p.add_argument("--patients", nargs="*", default=None, metavar="CONDITION",
                   help="the patients (default: the three training patients, then the four zero-shot ones)")
    physics_arg(p)
    record_args(p, "params/reflex/thesis/<set>.check.json", "params/reflex/thesis/README.md")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_check_reflex)

    p = sub.add_parser("scone-results", help="SCONE's three H0914 results under SCONE's configs: the test of the port")
    p.add_argument("--seeds", type=int, default=20, help="noisy starts per target (SCONE's 0.01 offsets; default 20)")
    p.add_argument("--no-components", action="store_true", help="skip the table of one law swapped at a time")
    record_args(p, "docs/results/scone_results.json")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_scone_results)

    p = sub.add_parser("impairment-moments", help="what each impairment's muscles miss of the healthy joint moments "
                                                  "along the healthy gait: a reference for the assistance's torque")
    p.add_argument("--conditions", nargs="+", default=["short_hamstring", "weak_hamstring", "weak_iliopsoas"],
                   help="patients (default: the training conditions)")
    p.add_argument("--bag", default=None, help="the healthy gait's bag (default: the physics' bags/healthy)")
    p.add_argument("--skip", type=float, default=2.0, help="s of the recording left out at its start (default 2)")
    physics_arg(p)
    record_args(p, "docs/results/impairment_moments.json", "docs/results.md")
    p.set_defaults(func=cmd_impairment_moments)

    p = sub.add_parser("wearer-probe", help="can the policy's observation tell the assisted patient from a healthy "
                                            "wearer? held-out accuracy of a classifier, with and without history")
    p.add_argument("--policy", required=True, help="policy file: its observation, device and physics are probed")
    p.add_argument("--condition", default="short_hamstring", help="the patient (default short_hamstring)")
    p.add_argument("--rollouts", type=int, default=8, help="rollouts per gait (default 8; the last quarter is held out)")
    p.add_argument("--duration", type=float, default=8.0, help="s per rollout (default 8)")
    p.add_argument("--history", type=int, nargs="+", default=[0, 1, 3],
                   help="past control periods the classifier also sees (default 0 1 3)")
    record_args(p, "docs/results/wearer_probe.json", "docs/notebook/policies.md")
    p.set_defaults(func=cmd_wearer_probe)

    p = sub.add_parser("robustness", help="fall count of a gait over many noise seeds (one batch), and pushes survived; "
                                          "with --policy assisted, with --suite the wearable suite's table beside the patient alone")
    p.add_argument("--condition", default=None,
                   help="named condition or spec string (default: the policy file's patient, else healthy)")
    p.add_argument("--reflex", default=None, help="reflex parameter file (default: the set committed for the condition)")
    p.add_argument("--seeds", default=None, help="seeds of initial-state noise, A-B or a comma list (default 1-50; --suite 1-20)")
    p.add_argument("--noise", type=float, default=None, help="initial-state noise std, rad (default 0.03; --suite 0.02)")
    p.add_argument("--duration", type=float, default=30.0, help="simulated seconds per walk (default 30)")
    p.add_argument("--delay-jitter", type=float, default=0.0, metavar="S", help="reflex delay jitter, s (default 0)")
    p.add_argument("--push", type=float, nargs="*", default=None, metavar="NS",
                   help="impulses to try, N·s, each forward and backward at 10 phases of a stride")
    p.add_argument("--push-time", type=float, default=5.0, help="time of the first push phase, s (default 5)")
    physics_arg(p)
    p.add_argument("--policy", default=None, metavar="P",
                   help="walk assisted: a policy file (.pt), 'zero' or 'pd', acting every 10 ms through the device "
                        "(--actuator; default: the device the policy file was trained with, else ideal)")
    p.add_argument("--actuator", default=None, metavar="NAME|FILE",
                   help="with --policy: the device it acts through, a name of params/actuator/ (realistic), 'ideal' or "
                        "a YAML of ActuatorConfig fields (default: the device the policy file was trained with, else ideal)")
    p.add_argument("--latency", type=float, default=None, metavar="S",
                   help="with --policy: the device's command latency, s, 0 to 0.03 (round(S/dt) physics steps)")
    p.add_argument("--sensor-noise", type=float, default=None, metavar="R",
                   help="with --policy: the device's encoder and IMU noise stds set to R x params/actuator/realistic.yaml's "
                        "(R=1: 1 mrad, 0.02 rad/s on the joints, 0.017 rad, 0.02 rad/s on the pelvis IMU; 0: none; "
                        "--suite's sensor row, default 1)")
    p.add_argument("--suite", action="store_true",
                   help="with --policy: the wearable suite's perturbations (noise 0.02 rad x 20 seeds, ±2 ms jitter, ±10 N·s "
                        "pushes at 10 phases, latency 10/20/30 ms, sensor noise), falls unassisted | assisted, one "
                        "batch each; a Markdown table (--json: JSON)")
    p.add_argument("--suite-jitter", type=float, default=0.002, metavar="S", help="--suite's delay jitter, s (default 0.002)")
    p.add_argument("--suite-push", type=float, default=10.0, metavar="NS", help="--suite's push impulse, N·s (default 10)")
    p.add_argument("--suite-latency", type=float, nargs="+", default=[0.01, 0.02, 0.03], metavar="S",
                   help="--suite's latencies, s (default 0.01 0.02 0.03)")
    record_args(p, "docs/results/robustness_<condition>.json", "a doc with <!-- robustness:begin --> ... <!-- robustness:end -->")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_robustness)

    p = sub.add_parser("train", help="train an exoskeleton policy by inverse RL (GAIL/VAIL on PPO)")
    p.add_argument("--config", required=True, help="training config, e.g. params/train/gail_gp.yaml")
    p.add_argument("--resume", action="store_true", help="continue the run from its checkpoint")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override a config value, nested with dots (env.nsim=64, ppo.lr=1e-4); repeatable")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_train)

    def evaluation_args(p: argparse.ArgumentParser) -> None:
        p.add_argument("--policy", default=None, help="policy file (.pt from exo-gait train); omit for reflexes alone")
        p.add_argument("--rollouts", type=int, default=10, help="rollouts per gait (default 10)")
        p.add_argument("--seed", type=int, default=0, help="first seed of the initial-state noise (default 0)")
        p.add_argument("--duration", type=float, default=10.0, help="seconds per rollout (default 10)")
        p.add_argument("--noise", type=float, default=0.01, help="initial-state noise std, rad (default 0.01)")
        p.add_argument("--reference", default=None,
                       help="healthy reference bag (default: the physics' own, bags/healthy for hyfydy)")
        p.add_argument("--reflex", default=None, help="reflex parameter file (default: the condition's committed set)")
        physics_arg(p)
        p.add_argument("--features", choices=["positions", "observation"], default="positions",
                       help="compared features: the 9 positions in rad (the thesis's tables, default) or the "
                            "18-d observation with velocities")

    p = sub.add_parser("evaluate", help="MSE, MAE and DTW of pathological and corrected gait against the healthy one")
    p.add_argument("--condition", default=None, help="named condition or spec string (required unless --recording)")
    evaluation_args(p)
    p.add_argument("--recording", default=None, metavar="BAG",
                   help="instead of walking: compare the /joint_states of this recorded gait bag with the reference, "
                        "as the dtw_evaluator node does (same features, same DTW)")
    p.add_argument("--start", type=float, default=None, metavar="S",
                   help="with --recording: first stamp compared, s (default: the first; the reference from here on)")
    p.add_argument("--end", type=float, default=None, metavar="S", help="with --recording: last stamp compared, s")
    p.add_argument("--out", default=None, help="also write the JSON result to this file")
    p.add_argument("--json", action="store_true", help="print the full JSON")
    actuator_arg(p, "the corrected rollouts' exoskeleton drive and sensors")
    p.set_defaults(func=cmd_evaluate)

    p = sub.add_parser("report", help="Markdown report with thesis-style tables and figures")
    p.add_argument("--out", default="out/report", help="output folder (default out/report)")
    p.add_argument("--conditions", nargs="+", default=["short_hamstring", "weak_hamstring", "weak_iliopsoas"],
                   help="conditions to evaluate (default: the three training conditions)")
    p.add_argument("--algorithm", default="policy", help="label of the policy in the tables")
    p.add_argument("--runs", nargs="*", default=[], help="training run folders whose eval/dtw_positions curves (the thesis's metric) to plot")
    p.add_argument("--matrix", default=None, metavar="FILE",
                   help="instead: the sweep's records (e.g. docs/results/matrix.json) beside the thesis's numbers, "
                        "written to OUT/matrix.md")
    p.add_argument("--compare", default=None, metavar="FILE",
                   help="with --matrix: another matrix's records (e.g. docs/results/matrix.json, the adapted "
                        "controllers) beside the thesis and --matrix's, cell by cell, with the counts and where they "
                        "differ (OUT/matrix.md, OUT/three_way.json)")
    p.add_argument("--gaits", action="store_true",
                   help="with --matrix: also evaluate each condition's best cell again as recorded and draw its "
                        "gaits (OUT/gaits/report.md; a few minutes)")
    p.add_argument("--doc", "--readme", dest="docs", nargs="+", default=[], metavar="FILE",
                   help="with --matrix: instead, rewrite the matrix tables these Markdown files hold between "
                        "<!-- matrix-headline:begin/end --> (README.md) or matrix-records (docs/results.md) markers")
    p.add_argument("--pareto", default=None, metavar="PNG",
                   help="with --matrix: instead, the Pareto figure of its cells (corrected/pathological DTW ratio "
                        "against hip RMS torque and mean |Δτ| per 10 ms, the non-dominated front marked), and its "
                        "points beside it as .json (e.g. docs/results/wearable_pareto.png)")
    evaluation_args(p)
    p.set_defaults(func=cmd_report)

    from exo_gait.ros.graph import build_parser as graph_arguments

    p = sub.add_parser("up", help="start the ROS 2 node graph, one process per node, and summarize the run")
    graph_arguments(p)
    p.set_defaults(func=cmd_up)

    p = sub.add_parser("sweep", help="run an experiment matrix (train + evaluate each run) as Ray tasks, resumably")
    p.add_argument("--matrix", required=True, help="matrix YAML, e.g. params/experiments/thesis.yaml")
    p.add_argument("--address", default=None,
                   help="an existing Ray cluster, e.g. ray://head:10001 or HOST:PORT (default: start a local instance, "
                        "no dashboard); the tasks get the package and the bags from this driver and send their "
                        "products back to its out_dir, policies_dir and results")
    p.add_argument("--storage", default=None, metavar="DIR",
                   help="where each run trains and resumes from: DIR/<run>/checkpoint.pt (and its TensorBoard log); "
                        "on a cluster a directory every node sees at this path (default: the matrix's out_dir)")
    p.add_argument("--results", default=None, metavar="FILE", help="merge the records into this JSON (default: the matrix's `results:`, e.g. docs/results/matrix.json)")
    p.add_argument("--cpus-per-run", type=int, default=2, help="CPUs a run reserves (default 2)")
    p.add_argument("--runs", nargs="+", default=[], metavar="PATTERN",
                   help="only the runs whose names match these glob patterns, e.g. 'gail_gp_*_s0' (default: all)")
    p.add_argument("--status", action="store_true",
                   help="train nothing: print where each run stands (state, steps, wall-clock, steps and time left)")
    p.add_argument("--park", action="store_true",
                   help="train nothing: pack each run trained part-way into the matrix's park_dir, to commit; a "
                        "sweep on a clone unpacks and resumes it")
    p.add_argument("--json", action="store_true", help="print the records (or --status, --park) as JSON (default: a table)")
    p.set_defaults(func=cmd_sweep)

    p = sub.add_parser("strip-policy", help="rewrite policy files for shipping: the actor and its normalizer only "
                                            "(no critic), checked to act identically")
    p.add_argument("files", nargs="+", metavar="FILE", help="policy files (.pt), rewritten in place, e.g. params/policies/*.pt")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_strip_policy)

    p = sub.add_parser("replay", help="play a recorded bag onto the ROS 2 graph, /clock included")
    p.add_argument("bag", help="rosbag2 bag directory (metadata.yaml + .mcap)")
    p.add_argument("--rate", type=float, default=1.0, help="timing scale: 1 as recorded, 2 twice as fast, 0 as fast as possible")
    p.add_argument("--topics", nargs="+", default=None, metavar="T", help="topics to play (default: all)")
    p.add_argument("--loop", action="store_true", help="play the bag again and again until Ctrl-C")
    p.add_argument("--domain-id", type=int, default=None, help="ROS_DOMAIN_ID (default: $ROS_DOMAIN_ID, else 0)")
    p.add_argument("--wait-for-subscribers", type=int, default=0, metavar="N",
                   help="wait (up to 10 s) until every topic has N subscribers before playing (default 0)")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_replay)

    p = sub.add_parser("animate", help="video of the healthy, pathological and corrected gaits side by side")
    p.add_argument("--condition", required=True, help="named condition or spec string")
    p.add_argument("--policy", default=None, help="policy file for the corrected gait (omit: healthy and pathological only)")
    p.add_argument("--duration", type=float, default=6.0, help="simulated seconds (default 6)")
    p.add_argument("--fps", type=int, default=25, help="frames per second (default 25)")
    p.add_argument("--renderer", choices=["auto", "mujoco", "sticks"], default="auto",
                   help="MuJoCo's renderer where OpenGL opens (auto: EGL, else OSMesa), or stick figures")
    p.add_argument("--layout", choices=["side", "overlay"], default="side",
                   help="side: a panel per gait; overlay: stick figures in one panel after DTW alignment (default side)")
    p.add_argument("--out", required=True, help="output file, .mp4 or .gif")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_animate)

    p = sub.add_parser("demo", help="the main job on embedded defaults (what `make demo` runs)")
    p.add_argument("--duration", type=float, default=10.0, help="simulated seconds (default 10)")
    p.add_argument("--out", default="out/demo", help="folder for figures (default out/demo)")
    p.set_defaults(func=cmd_demo)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run one subcommand. The user's mistakes (exo_gait.errors.UserError: a bad value, name, spec or
    path, a damaged bag) print one line, `exo-gait <command>: error: <message>`, and exit 2, as
    argparse reports a bad option; `--debug` shows their traceback. Any other exception is a bug of
    the program (a ValueError of its own code included) and keeps its traceback (exit 1)."""
    parser = build_parser()
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.DEBUG if args.debug else logging.INFO if args.verbose else logging.WARNING,
                        format="[exo-gait] %(levelname)s %(name)s: %(message)s")
    try:
        return int(args.func(args) or 0)
    except UserError as exc:
        if args.debug:
            raise
        message = " ".join(str(exc).split()) or type(exc).__name__
        print(f"exo-gait {args.command}: error: {message}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # whatever read our output went away (`exo-gait ... | head`): no error of ours
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # the exit's flush writes nowhere
        return 141  # as a tool that SIGPIPE ended


if __name__ == "__main__":
    sys.exit(main())
