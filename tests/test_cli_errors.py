"""Bad input on the command line reads like a CLI's error: one line `exo-gait <command>: error:
<message>` on stderr and exit code 2, as argparse does; `--debug` shows the traceback."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

BIN = Path(sys.executable).parent
REPO = Path(__file__).resolve().parents[1]


def exo_gait(*args: str, cwd: Path = REPO) -> subprocess.CompletedProcess:
    return subprocess.run([str(BIN / "exo-gait"), *args], capture_output=True, text=True, cwd=cwd, timeout=300)


@pytest.fixture(scope="module")
def truncated_bag(tmp_path_factory) -> Path:
    import shutil

    bag = tmp_path_factory.mktemp("bags") / "truncated"
    shutil.copytree(REPO / "bags" / "healthy", bag)
    mcap = next(bag.glob("*.mcap"))
    mcap.write_bytes(mcap.read_bytes()[: mcap.stat().st_size // 3])
    return bag


@pytest.fixture(scope="module")
def bad_metadata_bag(tmp_path_factory) -> Path:
    import shutil

    bag = tmp_path_factory.mktemp("bags") / "bad_metadata"
    shutil.copytree(REPO / "bags" / "healthy", bag)
    (bag / "metadata.yaml").write_text("rosbag2_bagfile_information: [not, a, mapping\n")
    return bag


CASES = {
    "unknown condition": (["walk", "--condition", "foo", "--duration", "0.1"], "walk", "foo"),
    "bad spec value": (["walk", "--condition", "hamstrings.fmax=abc", "--duration", "0.1"], "walk", "abc"),
    "bad push": (["walk", "--push", "twenty", "--duration", "0.1"], "walk", "IMPULSE@TIME"),
    "bad weight": (["optimize-reflex", "--weight", "grf=abc", "--out", "x.yaml"], "optimize-reflex", "not a number"),
    "unknown --optimize-also": (["optimize-reflex", "--optimize-also", "fade", "--out", "x.yaml"], "optimize-reflex",
                                "'fade'"),
    "bad seeds": (["robustness", "--seeds", "one-two", "--duration", "0.1"], "robustness", "A-B"),
    "missing policy file": (["evaluate", "--condition", "healthy", "--policy", "no/such.pt", "--rollouts", "1",
                             "--duration", "0.1"], "evaluate", "no/such.pt"),
    "bad --set": (["train", "--config", "params/train/gail_gp.yaml", "--set", "env.nsimm=4"], "train", "nsimm"),
    "up: unknown condition": (["up", "--condition", "foo", "--duration", "0.1"], "up", "foo"),
    "up: missing policy file": (["up", "--policy", "no/such.pt", "--duration", "0.1"], "up", "no/such.pt"),
    "up: existing record directory": (["up", "--record", "bags/healthy", "--duration", "0.1"], "up", "bags/healthy"),
    "replay: topic not in the bag": (["replay", "bags/healthy", "--topics", "/nope"], "replay", "/nope"),
    "missing reflex file": (["walk", "--reflex", "no/such.yaml", "--duration", "0.1"], "walk",
                            "no/such.yaml: no such reflex parameter file"),
    "missing training config": (["train", "--config", "no/such.yaml"], "train", "no such training config"),
    "missing matrix": (["sweep", "--matrix", "no/such.yaml", "--status"], "sweep", "no such matrix file"),
    "bad video name": (["animate", "--condition", "healthy", "--out", "x.avi"], "animate", "expected a .mp4 or .gif"),
    "zero rollouts": (["evaluate", "--condition", "healthy", "--rollouts", "0"], "evaluate", "rollouts: got 0"),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_known_bad_input_gives_one_line_and_exit_code_2(case):
    args, command, needle = CASES[case]
    out = exo_gait(*args)
    assert out.returncode == 2, (out.returncode, out.stderr[-2000:])
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"exo-gait {command}: error: "), out.stderr[-2000:]
    assert needle in lines[0] and "Traceback" not in out.stderr


@pytest.mark.parametrize("bag", ["truncated_bag", "bad_metadata_bag"])
def test_a_broken_reference_bag_is_named_in_one_line(bag, request):
    path = request.getfixturevalue(bag)
    out = exo_gait("evaluate", "--condition", "healthy", "--rollouts", "1", "--duration", "0.1", "--reference", str(path))
    assert out.returncode == 2, out.stderr[-2000:]
    line, = out.stderr.strip().splitlines()
    assert line.startswith("exo-gait evaluate: error: ") and str(path) in line


@pytest.mark.parametrize("bag", ["truncated_bag", "bad_metadata_bag"])
def test_up_names_a_broken_reference_bag_in_one_line_before_any_node_starts(bag, request):
    path = request.getfixturevalue(bag)
    out = exo_gait("up", "--duration", "0.1", "--reference-bag", str(path))
    assert out.returncode == 2, out.stderr[-2000:]
    line, = out.stderr.strip().splitlines()  # no domain line, no node output: nothing started
    assert line.startswith("exo-gait up: error: ") and str(path) in line


def test_debug_shows_the_traceback():
    out = exo_gait("--debug", "walk", "--condition", "foo", "--duration", "0.1")
    assert out.returncode == 1 and "Traceback" in out.stderr and "foo" in out.stderr


def test_a_value_error_raised_inside_a_library_is_a_bug_and_keeps_its_traceback(monkeypatch):
    """Our checks' UserErrors are one line and exit 2; numpy's ValueError (a shape bug of ours) propagates."""
    import numpy as np

    from exo_gait import cli

    def buggy(args):
        return np.zeros(3).reshape(2)  # ValueError raised in numpy

    def checked(args):
        from exo_gait.physics.impairments import parse_condition

        return parse_condition("hamstrings.fmax=abc")  # ValueError raised by our check

    monkeypatch.setattr(cli, "cmd_walk", buggy)
    with pytest.raises(ValueError, match="reshape"):
        cli.main(["walk"])
    monkeypatch.setattr(cli, "cmd_walk", checked)
    assert cli.main(["walk"]) == 2


def test_the_programs_own_errors_keep_their_traceback_even_when_raised_in_its_code(monkeypatch, capsys):
    """Only exo_gait.errors.UserError is the user's mistake. A ValueError raised by the project's own
    code (here a metric given arrays of different lengths: a bug of its caller) and a missing file
    the program itself opens are bugs: they propagate with their traceback instead of becoming a
    "user input" line (before, any ValueError raised in exo_gait's code and any FileNotFoundError were)."""
    import numpy as np

    from exo_gait import cli
    from exo_gait.errors import MissingInput, UserError

    def own_value_error(args):
        from exo_gait.evaluation.metrics import mse

        return mse(np.zeros((3, 2)), np.zeros((4, 2)))  # ValueError raised in exo_gait/evaluation/metrics.py

    def own_missing_file(args):
        return (cli.Path(__file__).parent / "no_such_internal_file.yaml").read_text()

    def user_missing_file(args):
        raise MissingInput("no/such.yaml: no such file; give an existing one")

    monkeypatch.setattr(cli, "cmd_walk", own_value_error)
    with pytest.raises(ValueError, match="time samples") as err:
        cli.main(["walk"])
    assert not isinstance(err.value, UserError)
    monkeypatch.setattr(cli, "cmd_walk", own_missing_file)
    with pytest.raises(FileNotFoundError):
        cli.main(["walk"])
    monkeypatch.setattr(cli, "cmd_walk", user_missing_file)
    capsys.readouterr()
    assert cli.main(["walk"]) == 2
    assert capsys.readouterr().err == "exo-gait walk: error: no/such.yaml: no such file; give an existing one\n"


def test_user_errors_are_value_errors_and_file_errors_where_they_name_a_path():
    """`except ValueError` around a check keeps working; a missing input is also a FileNotFoundError."""
    from exo_gait.bags import BagError
    from exo_gait.errors import AlreadyExists, MissingInput, UserError
    from exo_gait.physics.impairments import ConditionError, parse_condition

    assert issubclass(BagError, UserError) and issubclass(ConditionError, UserError) and issubclass(UserError, ValueError)
    assert issubclass(MissingInput, FileNotFoundError) and issubclass(AlreadyExists, FileExistsError)
    with pytest.raises(UserError, match="foo"):
        parse_condition("foo")


def test_a_reader_that_goes_away_ends_the_command_quietly(tmp_path):
    """`exo-gait ... | head`: the pipe closed before the output is written ends the command as
    SIGPIPE ends a Unix tool (141), without a traceback."""
    proc = subprocess.Popen([str(BIN / "exo-gait"), "impairment-moments", "--from-json",
                             "docs/results/impairment_moments.json"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=REPO)
    proc.stdout.close()  # before the interpreter has even imported the package
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=120) == 141 and "Traceback" not in err and "BrokenPipe" not in err, err
