"""Shared test fixtures."""
from __future__ import annotations

import os
from pathlib import Path

import pytest

from exo_gait.nodes.graph import FASTDDS_TRANSPORTS

# the test process's own ROS participants use the transport the node processes use
os.environ.setdefault("FASTDDS_BUILTIN_TRANSPORTS", FASTDDS_TRANSPORTS)
os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")

REPO = Path(__file__).resolve().parents[1]


def shared_reference() -> Path:
    """`../shared/reference` beside the checkout (CI lays shared/ there), or $EXO_GAIT_SHARED."""
    root = Path(os.environ.get("EXO_GAIT_SHARED", REPO.parent / "shared"))
    return root / "reference"


@pytest.fixture(scope="session")
def hfd_path() -> Path:
    path = shared_reference() / "scone-h0914" / "H0914.hfd"
    if not path.exists():
        pytest.skip(f"SCONE reference model not found at {path} (set EXO_GAIT_SHARED)")
    return path
