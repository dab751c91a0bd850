"""exo_gait.resources: the package's data is found in a checkout or an ament share directory, and
the paths a user gives are read against the user's working directory."""
from __future__ import annotations

from pathlib import Path

import pytest

from exo_gait import resources

REPO = Path(__file__).resolve().parents[1]


def fake_prefix(root: Path) -> Path:
    """An install prefix as colcon leaves it: the ament index marker and share/exo_gait/params."""
    (root / "share" / "ament_index" / "resource_index" / "packages").mkdir(parents=True)
    (root / "share" / "ament_index" / "resource_index" / "packages" / "exo_gait").write_text("")
    (root / "share" / "exo_gait" / "params").mkdir(parents=True)
    return root


def test_the_checkout_holds_the_data_when_the_code_runs_from_it():
    assert resources.locate() == (REPO, "checkout")
    assert resources.data_path("params", "nodes.yaml") == REPO / "params" / "nodes.yaml"
    assert resources.data_path("third_party", "scone-h0914", "H0914.hfd").is_file()


def test_an_installed_package_reads_the_ament_share_directory(tmp_path, monkeypatch):
    prefix = fake_prefix(tmp_path / "install")
    site = tmp_path / "install" / "lib" / "python3" / "site-packages" / "exo_gait"
    site.mkdir(parents=True)
    monkeypatch.setenv("AMENT_PREFIX_PATH", str(prefix))
    assert resources.locate(site) == (prefix / "share" / "exo_gait", "share")


def test_without_checkout_or_share_the_error_says_where_it_looked(tmp_path, monkeypatch):
    site = tmp_path / "site-packages" / "exo_gait"
    site.mkdir(parents=True)
    monkeypatch.setenv("AMENT_PREFIX_PATH", str(tmp_path / "nowhere"))
    with pytest.raises(resources.DataNotFound) as err:
        resources.locate(site)
    message = str(err.value)
    assert str(site) in message and "AMENT_PREFIX_PATH" in message and "source install/setup.bash" in message
    # a share directory without the data does not count either
    fake_prefix(tmp_path / "empty")
    (tmp_path / "empty" / "share" / "exo_gait" / "params").rmdir()
    monkeypatch.setenv("AMENT_PREFIX_PATH", str(tmp_path / "empty"))
    with pytest.raises(resources.DataNotFound):
        resources.locate(site)


def test_a_missing_data_file_names_itself():
    with pytest.raises(resources.DataNotFound, match="params/no_such.yaml is missing from exo_gait's data"):
        resources.data_path("params", "no_such.yaml")
    assert not resources.data_path("params", "no_such.yaml", must_exist=False).exists()


def test_user_paths_are_the_working_directory_s(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert resources.output_path("rec/walk") == tmp_path / "rec" / "walk"
    assert resources.output_path("/abs/x") == Path("/abs/x")
    # an input the working directory lacks is the package's of that name ...
    assert resources.input_path("bags/healthy") == REPO / "bags" / "healthy"
    assert resources.input_path("params/train/gail_gp.yaml") == REPO / "params" / "train" / "gail_gp.yaml"
    # ... the working directory's own wins ...
    (tmp_path / "bags" / "healthy").mkdir(parents=True)
    assert resources.input_path("bags/healthy") == tmp_path / "bags" / "healthy"
    # ... and one neither has is the working directory's, for the reader to report
    assert resources.input_path("my_policy.pt") == tmp_path / "my_policy.pt"


def test_commands_read_package_data_from_any_directory(tmp_path, monkeypatch):
    """train's config and expert bag, sweep's matrix and configs, the reference bag, the reflex
    sets: their repository-relative names work away from the repository, and outputs go to the
    working directory."""
    from exo_gait.control.reflex_params import reflex_file_for
    from exo_gait.experiments.sweep.schema import load_matrix
    from exo_gait.learning.train import expert_bags, load_config

    monkeypatch.chdir(tmp_path)
    cfg = load_config("params/train/gail_gp.yaml")  # no expert_bag: the default physics' healthy bag
    assert expert_bags(cfg) == [REPO / "bags" / "thesis" / "healthy"]
    assert expert_bags(load_config("params/train/gail_gp.yaml", ["env.physics=hyfydy"])) == [REPO / "bags" / "healthy"]
    matrix = load_matrix("params/experiments/smoke.yaml")
    assert all(Path(run.config).is_absolute() and Path(run.config).is_file() for run in matrix.runs)
    assert matrix.out_dir.is_relative_to(tmp_path) and matrix.policies_dir.is_relative_to(tmp_path)
    assert reflex_file_for("healthy", "params/reflex/healthy.yaml") == REPO / "params" / "reflex" / "healthy.yaml"
    with pytest.raises(FileNotFoundError, match="no such training config"):
        load_config("params/train/no_such.yaml")


def test_up_resolves_its_paths_against_the_working_directory(tmp_path, monkeypatch):
    from exo_gait.ros.graph import resolve_graph_paths

    monkeypatch.chdir(tmp_path)
    (tmp_path / "mine.pt").write_bytes(b"")
    policy, reference, record = resolve_graph_paths("mine.pt", "bags/healthy", "rec/walk")
    assert (policy, reference, record) == (str(tmp_path / "mine.pt"), str(REPO / "bags" / "healthy"),
                                           str(tmp_path / "rec" / "walk"))
    assert resolve_graph_paths("zero", None, None) == ("zero", None, None)
    assert resolve_graph_paths("params/policies/gail_gp_short_hamstring_s0.pt", None, None)[0] == \
        str(REPO / "params" / "policies" / "gail_gp_short_hamstring_s0.pt")
