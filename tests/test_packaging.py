"""The package builds with colcon in a clean workspace, its install runs from any directory, and its commands answer --help."""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from exo_gait.cli import build_parser

REPO = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent


def _tracked_files() -> list[str]:
    """What a clone holds: the tracked files, and the new ones git does not ignore (work not yet committed)."""
    out = subprocess.run(["git", "ls-files", "--cached", "--others", "--exclude-standard"], cwd=REPO,
                         capture_output=True, text=True, check=True).stdout
    return [line for line in out.splitlines() if line and (REPO / line).is_file()]


@pytest.fixture(scope="module")
def colcon_install(tmp_path_factory) -> dict:
    """A plain `colcon build` (no --symlink-install) of a clean copy of the package in a fresh
    workspace: {"prefix": install/exo_gait, "site": its site-packages, "env": the environment
    `source install/setup.bash` gives (PYTHONPATH, AMENT_PREFIX_PATH)}."""
    if not (BIN / "colcon").exists():
        pytest.skip("colcon is not installed in this environment")
    ws = tmp_path_factory.mktemp("ws")
    src = ws / "src" / "exo_gait"
    for rel in _tracked_files():  # a clean copy: only what a clone has
        (src / rel).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(REPO / rel, src / rel)
    env = {**os.environ, "PATH": f"{BIN}:{os.environ['PATH']}"}
    build = subprocess.run([str(BIN / "colcon"), "build"], cwd=ws, env=env, capture_output=True, text=True)
    assert build.returncode == 0, f"colcon build failed:\n{build.stdout[-3000:]}\n{build.stderr[-3000:]}"
    prefix = ws / "install" / "exo_gait"
    site = next((prefix / "lib").glob("python3*/site-packages"))
    joined = lambda *parts: os.pathsep.join(p for p in parts if p)  # noqa: E731
    env = {**env, "PYTHONPATH": joined(str(site), os.environ.get("PYTHONPATH", "")),
           "AMENT_PREFIX_PATH": joined(str(prefix), os.environ.get("AMENT_PREFIX_PATH", ""))}
    return {"prefix": prefix, "site": site, "env": env, "src": src}


def test_colcon_builds_an_installable_ros_package(colcon_install, tmp_path):
    install, site, env = colcon_install["prefix"], colcon_install["site"], colcon_install["env"]
    assert (install / "share" / "ament_index" / "resource_index" / "packages" / "exo_gait").exists()
    assert (install / "share" / "exo_gait" / "package.xml").exists()
    assert (install / "lib" / "exo_gait" / "exo-gait").exists()  # where `ros2 run` looks
    assert (site / "exo_gait" / "physics" / "model" / "h0914.xml").exists()
    # the installed copy runs (from the install tree, not the source tree)
    out = subprocess.run(
        [sys.executable, "-c", "import exo_gait, json, sys; from exo_gait.cli import main; sys.exit(main(['info', '--json']))"],
        cwd=tmp_path, env={**env, "PYTHONPATH": str(site)}, capture_output=True, text=True, check=True,
    )
    assert json.loads(out.stdout)["total_mass"] == pytest.approx(74.5, abs=0.1)


def test_the_install_carries_every_data_file_the_code_reads(colcon_install, tmp_path):
    """share/exo_gait holds the package's data trees file for file (documentation and the lab's
    policy checkpoints aside: the policies a user runs only), and the installed code finds it there:
    through ament_index_python, not through the source tree."""
    from exo_gait.resources import DATA, SHIPPED_POLICIES, installed

    share = colcon_install["prefix"] / "share" / "exo_gait"
    src = colcon_install["src"]
    for top in DATA:
        shipped = {p.relative_to(src).as_posix() for p in (src / top).rglob("*")
                   if p.is_file() and installed(p.relative_to(src).as_posix())}
        there = {p.relative_to(share).as_posix() for p in (share / top).rglob("*") if p.is_file()}
        assert shipped, f"{top}: nothing in the clean copy; the data tree moved? (exo_gait.resources.DATA)"
        assert there == shipped, (f"share/exo_gait/{top} differs from the repository's: missing "
                                  f"{sorted(shipped - there)[:5]}, extra {sorted(there - shipped)[:5]}; "
                                  "see setup.py DATA_TREES")
    policies = {p.relative_to(share).as_posix() for p in (share / "params" / "policies").rglob("*.pt")}
    assert policies == set(SHIPPED_POLICIES)
    assert not (share / "params" / "parked").exists()  # a sweep's runs trained part-way stay in the repository
    assert not installed("params/parked/thesis_setting/vail_gp_unified_s0.tar.gz")
    assert sum((share / p).stat().st_size for p in policies) < 5e6  # bytes: no lab checkpoints
    code = ("import json, exo_gait; from exo_gait import resources as r; from exo_gait.control.reflex_params import "
            "reflex_file_for; from exo_gait.learning.train import load_config; print(json.dumps({'pkg': exo_gait.__file__, "
            "'root': str(r.locate()[0]), 'how': r.locate()[1], 'reflex': str(reflex_file_for('weak_hamstring')), "
            "'adapted': str(reflex_file_for('weak_hamstring', physics='mujoco')), "
            "'config': load_config('params/train/gail_gp.yaml').name}))")
    out = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=colcon_install["env"], capture_output=True,
                         text=True)
    assert out.returncode == 0, out.stderr[-3000:]
    got = json.loads(out.stdout)
    assert got["pkg"].startswith(str(colcon_install["site"])), f"imported {got['pkg']}, not the install's copy"
    assert (got["how"], got["root"]) == ("share", str(share)), got
    assert got["reflex"] == str(share / "params" / "reflex" / "thesis_sets" / "healthy.yaml")  # the default physics' shared set
    assert got["adapted"] == str(share / "params" / "reflex" / "mujoco" / "weak_hamstring.yaml")


@pytest.mark.benchmark  # a graph from the install; fast twin: the install carries every data file and finds it
@pytest.mark.ros
def test_installed_graph_walks_from_another_directory_and_records_where_asked(colcon_install, tmp_path):
    """From a working directory that is neither the repository nor the install, the installed
    `exo-gait up` runs the installed simulator, reflex controller, assist policy (a policy file
    named relative to that directory) and DTW evaluator (the installed healthy bag) for 2 s of
    lock-step walk, and the recording lands in that directory. The policy was trained on the previous
    physics with the patient's adapted reflex set, so the graph runs that physics (--physics mujoco:
    the install's params/reflex/mujoco/ and bags/mujoco/)."""
    from ros_graph import domain_for

    work = tmp_path / "elsewhere"
    work.mkdir()
    shutil.copy2(REPO / "params" / "policies" / "gail_gp_short_hamstring_s0.pt", work / "my_policy.pt")
    exe = colcon_install["prefix"] / "lib" / "exo_gait" / "exo-gait"
    env = {**colcon_install["env"], "ROS_DOMAIN_ID": str(domain_for("installed_graph")),
           "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST"}
    out = subprocess.run([str(exe), "up", "--condition", "short_hamstring", "--physics", "mujoco", "--policy", "my_policy.pt",
                          "--duration", "2", "--record", "rec/walk", "--json"],
                         cwd=work, env=env, capture_output=True, text=True, timeout=180)
    assert out.returncode == 0, f"exo-gait up from the install failed:\n{out.stdout[-3000:]}\n{out.stderr[-3000:]}"
    result = json.loads(out.stdout)
    logs = Path(result["logs"])
    assert all(code == 0 for code in result["exit_codes"].values()), (result["exit_codes"], logs)
    assert set(result["exit_codes"]) >= {"simulator", "reflex_controller", "assist_policy", "dtw_evaluator"}
    assert result["sim_time"] == pytest.approx(2.0, abs=0.02) and not result["falls"], result
    assert result["commands"]["accepted"] >= 195, result["commands"]  # the policy answered every period
    assert result["evaluation_problem"] is None and result["dtw"] is not None, result  # found the installed bag
    bag = work / "rec" / "walk"
    assert result["bag"] == str(bag), f"recorded into {result['bag']}; asked for rec/walk in {work}"
    assert (bag / "metadata.yaml").is_file() and list(bag.glob("*.mcap")), sorted(work.rglob("*"))
    from exo_gait.bags import read_gait_bag

    rec = read_gait_bag(bag)
    assert len(rec.t) >= 195 and rec.t[-1] - rec.t[0] == pytest.approx(2.0, abs=0.05)
    from exo_gait.physics.model import DOF_NAMES

    tx = DOF_NAMES.index("pelvis_tx")
    assert float(rec.q[-1, tx] - rec.q[0, tx]) > 0.5, "the pelvis did not move forward: the graph did not walk"
    assert not (colcon_install["prefix"] / "share" / "exo_gait" / "rec").exists()


def test_package_xml_declares_what_a_ros_user_needs():
    text = (REPO / "package.xml").read_text()
    assert '<package format="3">' in text and "<build_type>ament_python</build_type>" in text
    for dep in ("rclpy", "std_msgs", "sensor_msgs", "rosgraph_msgs", "diagnostic_msgs"):
        assert f"<exec_depend>{dep}</exec_depend>" in text


def test_every_subcommand_has_help():
    sub = next(a for a in build_parser()._actions if a.dest == "command")
    assert {"info", "bench", "walk", "optimize-reflex", "demo"} <= set(sub.choices)
    for name in sub.choices:
        out = subprocess.run([str(BIN / "exo-gait"), name, "--help"], capture_output=True, text=True)
        assert out.returncode == 0, out.stderr
        assert out.stdout.startswith(f"usage: exo-gait {name}")
        help_text = " ".join(out.stdout.split())
        for action in sub.choices[name]._actions:  # every option is listed with a help text of its own
            for flag in action.option_strings:
                assert flag in out.stdout, (name, flag)
            if action.option_strings and action.dest != "help":
                assert action.help and " ".join(action.help.split()[:3]) in help_text, (name, action.dest)


def test_info_json_lists_the_model():
    out = subprocess.run([str(BIN / "exo-gait"), "info", "--json"], capture_output=True, text=True, check=True)
    info = json.loads(out.stdout)
    assert len(info["dof"]) == 9 and len(info["muscles"]) == 14 and len(info["exo_actuators"]) == 4
    assert info["timestep"] == 0.001


def test_foxglove_layout_reads_only_topics_and_fields_an_exo_gait_bag_has():
    """docs/foxglove/exo_gait.json: every panel's message path names a topic of this project and a
    field (with an index inside the message) that exists in its message type."""
    import re

    from exo_gait.physics.model import DOF_NAMES, EXO_JOINTS
    from exo_gait.ros.graph import RECORDED_BY_DEFAULT

    layout = json.loads((REPO / "docs" / "foxglove" / "exo_gait.json").read_text())
    fields = {"/joint_states": {"position": len(DOF_NAMES), "velocity": len(DOF_NAMES), "effort": len(DOF_NAMES)},
              "/exo_effort_controller/commands": {"data": len(EXO_JOINTS)}, "/leg_states": {"data": 2},
              "/gait_evaluation/dtw": {"data": None}}
    paths = [s["value"] for panel in layout["configById"].values() for s in panel.get("paths", [])]
    paths += [panel["topicPath"] for panel in layout["configById"].values() if "topicPath" in panel]
    assert len(paths) >= 15
    for path in paths:
        topic, _, rest = path.partition(".")
        assert topic in RECORDED_BY_DEFAULT, path
        if not rest:
            continue
        field, index = re.fullmatch(r"(\w+)(?:\[(\d+)\])?", rest).groups()
        assert field in fields[topic], path
        if index is not None:
            assert int(index) < fields[topic][field], path
    # the layout's panels are all placed
    placed = re.findall(r'"(\w+![\w]+)"', json.dumps(layout["layout"]))
    assert set(placed) == set(layout["configById"])


def test_nodes_yaml_names_only_parameters_the_nodes_declare():
    """params/nodes.yaml (ROS form) sets each node's parameters; a misspelt or stale key would set
    nothing, silently."""
    import importlib

    import yaml

    data = yaml.safe_load((REPO / "params/nodes.yaml").read_text())
    for node, section in data.items():
        declared = set(importlib.import_module(f"exo_gait.ros.{node}").PARAMETERS) | {"use_sim_time"}
        assert set(section["ros__parameters"]) <= declared, (node, set(section["ros__parameters"]) - declared)
