"""Shared test fixtures."""
from __future__ import annotations

import os
from pathlib import Path

import pytest
import torch

from exo_gait.ros.graph import FASTDDS_TRANSPORTS

# the test process's own ROS participants use the transport the node processes use, and discovery
# never leaves this host (the nodes' environment forces it too: exo_gait.ros.graph.node_env); each
# test takes its own ROS_DOMAIN_ID (ros_graph.domain_for)
os.environ.setdefault("FASTDDS_BUILTIN_TRANSPORTS", FASTDDS_TRANSPORTS)
os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"

# The tests' networks are tiny: a second intra-op thread gains nothing, and its OpenMP threads spin
# against any other load on a 2-core machine (the point-mass PPO test: 5.7 s on one thread, 62-74 s
# on two beside a training run). The trainer still sets its own (update_threads) for its updates.
torch.set_num_threads(1)

REPO = Path(__file__).resolve().parents[1]


SCONE_FILES = REPO / "third_party" / "scone-h0914"
"""SCONE's H0914 files shipped with the project (Apache-2.0, see NOTICE): a clone tests itself."""


@pytest.fixture(scope="session")
def hfd_path() -> Path:
    path = SCONE_FILES / "H0914.hfd"
    assert path.exists(), f"{path} is part of the repository; restore it (git checkout third_party)"
    return path
