"""Shared fixtures: composed configs (Hydra's compose API) and a small synthetic LeRobotDataset."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
import torch
from hydra import compose, initialize_config_dir

from dfx.config import CONF_DIR, PROJECT_DIR

torch.set_num_threads(2)


def make_cfg(*overrides: str, config_name: str = "train"):
    with initialize_config_dir(config_dir=CONF_DIR, version_base="1.3"):
        return compose(config_name=config_name, overrides=list(overrides))


@pytest.fixture(scope="session")
def synthetic_root(tmp_path_factory) -> Path:
    """20 episodes per instruction of the synthetic reach/flee task, written with LeRobot's writer."""
    from dfx.data.demos import ensure_demos

    root = tmp_path_factory.mktemp("data") / "synthetic"
    return ensure_demos(make_cfg("task=synthetic").task, root.parent, root=root)


def run_cli(*args: str, timeout: float = 900, check: bool = True) -> subprocess.CompletedProcess:
    """Run ``python -m <args>`` in the project folder, as a user would."""
    env = {**os.environ, "PYTHONUNBUFFERED": "1", "HYDRA_FULL_ERROR": "0"}
    proc = subprocess.run(
        [sys.executable, "-m", *args], cwd=PROJECT_DIR, capture_output=True, text=True, timeout=timeout, env=env
    )
    if check and proc.returncode != 0:
        raise AssertionError(f"{args} failed ({proc.returncode}):\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}")
    return proc
