"""ament_python / pip build of exo_gait.

`colcon build` installs the two Python packages, the ament index marker, package.xml, launch files
and the package's data (DATA_TREES: params, the gait bags, SCONE's H0914 files) into
share/exo_gait/, where exo_gait.resources finds them; `pip install -e .` gives the same console
scripts in a virtual environment, reading the data from the checkout.
Runtime dependencies are pinned in requirements.txt (torch must be the 2.13.0 CPU wheel, so it is
not listed here where a resolver could pull another build).
"""
import importlib.util
import os
from glob import glob

from setuptools import find_packages, setup

PACKAGE = "exo_gait"

NODES = [
    "simulator",
    "reflex_controller",
    "assist_policy",
    "dtw_evaluator",
    "bag_recorder",
    "bag_player",
]

DATA_TREES = ("params", "bags", "third_party/scone-h0914")  # exo_gait.resources.DATA


def installed(path: str) -> bool:
    """exo_gait.resources.installed, read from its source (setup.py runs before the package imports)."""
    spec = importlib.util.spec_from_file_location("_exo_gait_resources", os.path.join(PACKAGE, "resources.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.installed(path)


def data_tree(top: str) -> list[tuple[str, list[str]]]:
    """data_files entries installing the tree `top` under share/exo_gait/, directory by directory:
    the files exo_gait.resources.installed names (documentation and the lab's policy checkpoints
    stay in the repository)."""
    entries = []
    for folder, dirs, files in sorted(os.walk(top)):
        dirs.sort()
        keep = sorted(p for p in (os.path.join(folder, f) for f in files) if installed(p.replace(os.sep, "/")))
        if keep:
            entries.append((f"share/{PACKAGE}/{folder}", keep))
    return entries


setup(
    name=PACKAGE,
    version="0.1.0",
    packages=find_packages(exclude=["tests", "tests.*"]),
    package_data={"exo_gait": ["physics/model/*.xml"]},
    data_files=[
        ("share/ament_index/resource_index/packages", [f"resource/{PACKAGE}"]),
        (f"share/{PACKAGE}", ["package.xml"]),
        (f"share/{PACKAGE}/launch", glob("launch/*.py")),
    ] + [entry for top in DATA_TREES for entry in data_tree(top)],
    install_requires=["setuptools"],
    zip_safe=True,
    maintainer="exo_gait developers",
    maintainer_email="exo_gait@example.org",
    description="Exoskeleton assistance for pathological gait learned by inverse RL on H0914 in MuJoCo",
    license="Apache-2.0",
    tests_require=["pytest"],
    entry_points={
        "console_scripts": [f"{PACKAGE.replace('_', '-')}={PACKAGE}.cli:main"]
        + [f"{name}={PACKAGE}.ros.{name}:main" for name in NODES],
    },
)
