"""Where exo_gait's data lies, and how paths a user gives are read.

The package's data (DATA: `params/` with the reflex sets, nodes.yaml, training configs, shipped
policies and experiment matrices; `bags/`, the gait bags; `third_party/scone-h0914/`, SCONE's
H0914 files) is found in one of two places (data_root):

- a source checkout: the repository that holds the imported `exo_gait` package (`package.xml` and
  `params/` beside it), as with `pip install -e .` or `colcon build --symlink-install`;
- the ament share directory, `ament_index_python.get_package_share_directory('exo_gait')`, where
  `colcon build` (setup.py's data_files) installs the same tree: `share/exo_gait/params/...`.

The checkout wins when the code itself runs from one, so a checkout never reads an older
install's data; otherwise the package is installed and its share directory is the only place.
Neither: DataNotFound says where it looked and what to do.

Paths a user gives (`--policy`, `--record`, `--config`, ...) are read against the user's working
directory, never against the repository (user_path, output_path). Inputs may also name the
package's own data by its place in the tree (`params/train/gail_gp.yaml`, `bags/healthy`):
input_path takes the working directory's file when there is one, else the package's, so the
repository-relative names of the docs work from any directory and from an install.
"""
from __future__ import annotations

import functools
import os
from pathlib import Path

PACKAGE = "exo_gait"
DATA = ("params", "bags", "third_party/scone-h0914")
"""The data trees, relative to data_root(); setup.py installs them into share/exo_gait/."""

SHIPPED_POLICIES = (
    "params/policies/thesis/gail_gp_short_hamstring_s0.pt",  # the demo's and the README's, on the body of record
    "params/policies/hyfydy/gail_gp_short_hamstring_s0.pt",  # the same cell on SCONE's D30 body (docs/results.md)
    "params/policies/wearable_short_hamstring_s0.pt",  # through a realistic device
    "params/policies/vail_gp_unified_s0.pt",  # one policy for several patients
)
"""The policy files an install carries: those a user runs. The lab's other checkpoints (the matrices'
runs, kept in the repository with their records) stay out of share/."""


LAB_SUFFIXES = (".md", ".ckpt.pkl", ".history.jsonl")
"""Data files the repository keeps and an install leaves out: documentation, and the reflex
optimizer's checkpoints and per-generation histories beside the sets it wrote (a rerun resumes them)."""


def installed(path: str) -> bool:
    """Whether the data file `path` (relative to data_root(), in one of DATA) is installed:
    every file but LAB_SUFFIXES', the sweeps' parked runs (params/parked/) and policy checkpoints
    other than SHIPPED_POLICIES."""
    if path.endswith(LAB_SUFFIXES) or path.startswith("params/parked/"):
        return False
    return not (path.startswith("params/policies/") and path.endswith(".pt")) or path in SHIPPED_POLICIES


class DataNotFound(FileNotFoundError):
    """The package's data is in neither a source checkout nor an ament share directory, or a
    file of it is missing there."""


def _package_dir() -> Path:
    import exo_gait

    return Path(exo_gait.__file__).resolve().parent


def import_root() -> Path:
    """The directory `exo_gait` is imported from (a checkout, or an install's site-packages):
    what a node process needs on PYTHONPATH to import the same code."""
    return _package_dir().parent


def checkout_root(package_dir: Path | None = None) -> Path | None:
    """The source checkout holding the package (`package.xml` and `params/` beside it), else None."""
    root = (package_dir or _package_dir()).parent
    return root if (root / "package.xml").is_file() and (root / "params").is_dir() else None


def share_root() -> Path | None:
    """The ament share directory of exo_gait (AMENT_PREFIX_PATH, as `source install/setup.bash`
    sets it) when it holds the data, else None."""
    try:
        from ament_index_python.packages import PackageNotFoundError, get_package_share_directory
    except ImportError:  # pragma: no cover - ros-jazzy-ament-index-python is a pinned requirement
        return None
    try:
        share = Path(get_package_share_directory(PACKAGE))
    except (PackageNotFoundError, LookupError, ValueError):
        return None
    return share if (share / "params").is_dir() else None


def locate(package_dir: Path | None = None) -> tuple[Path, str]:
    """(data root, "checkout" or "share"); raises DataNotFound when neither holds the data."""
    root = checkout_root(package_dir)
    if root is not None:
        return root, "checkout"
    share = share_root()
    if share is not None:
        return share, "share"
    prefixes = os.environ.get("AMENT_PREFIX_PATH", "")
    raise DataNotFound(
        f"exo_gait's data (params/, bags/) was not found: the package at {package_dir or _package_dir()} is not in "
        f"a source checkout (no package.xml and params/ beside it), and no ament share directory share/{PACKAGE}/"
        f"params is on AMENT_PREFIX_PATH ({prefixes or 'unset'}); source the colcon install "
        f"(`source install/setup.bash`) or install from the repository (`pip install -e .`)")


@functools.cache
def data_root() -> Path:
    """The root of the package's data: the checkout, else the share directory (see locate)."""
    return locate()[0]


def data_path(*parts: str | Path, must_exist: bool = True) -> Path:
    """A path of the package's data, e.g. data_path("params", "nodes.yaml"); DataNotFound when
    it is missing (unless must_exist is False)."""
    root = data_root()
    path = root.joinpath(*parts)
    if must_exist and not path.exists():
        rel = Path(*parts).as_posix()
        raise DataNotFound(f"{path}: {rel} is missing from exo_gait's data at {root}; expected it in the "
                           f"repository, or installed by `colcon build` (setup.py data_files)")
    return path


def user_path(path: str | Path) -> Path:
    """`path` absolute: as given when absolute, else against the current working directory
    (`~` expanded). Symbolic links are kept."""
    return Path(os.path.abspath(os.path.expanduser(os.fspath(path))))


output_path = user_path
"""Where a product the user names goes (a recording, a run folder, a results file): always
against the working directory, never into the package's data."""


def input_path(path: str | Path) -> Path:
    """A file or directory to read, absolute: `path` against the working directory when it
    exists there (or is absolute), else the package's data of that name when it has one
    (`bags/healthy`, `params/train/gail_gp.yaml`), else the working directory's (missing) path,
    for the reader's error to name."""
    here = user_path(path)
    if Path(os.path.expanduser(os.fspath(path))).is_absolute() or here.exists():
        return here
    try:
        packaged = data_root() / path
    except DataNotFound:
        return here
    return packaged if packaged.exists() else here


BUILTIN_POLICIES = ("zero", "pd")
"""The policies named rather than read from a file."""


def policy_input_path(spec: str | None) -> str | None:
    """A policy spec (a --policy, the graph's policy) with a policy file made absolute (input_path:
    the working directory's, else the package's); "zero", "pd", "" and None as they are."""
    if spec and str(spec).strip() not in BUILTIN_POLICIES:
        return str(input_path(str(spec).strip()))
    return spec
