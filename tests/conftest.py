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

# Two threads, like CI's machine; OMP_NUM_THREADS=1 when the suite shares the cores with other work. Under
# `pytest -n 2` (`make test`: a worker per core), one for each worker and each process it starts.
if "PYTEST_XDIST_WORKER" in os.environ:
    os.environ.setdefault("OMP_NUM_THREADS", "1")
torch.set_num_threads(int(os.environ.get("OMP_NUM_THREADS", "2")))


def make_cfg(*overrides: str, config_name: str = "train"):
    with initialize_config_dir(config_dir=CONF_DIR, version_base="1.3"):
        return compose(config_name=config_name, overrides=list(overrides))


@pytest.fixture(scope="session")
def synthetic_root(tmp_path_factory) -> Path:
    """20 episodes per instruction of the synthetic reach/flee task, written with LeRobot's writer."""
    from dfx.data.demos import ensure_demos

    root = tmp_path_factory.mktemp("data") / "synthetic"
    return ensure_demos(make_cfg("task=synthetic").task, root.parent, root=root)


def run_cli(
    *args: str, timeout: float = 900, check: bool = True, env: dict | None = None
) -> subprocess.CompletedProcess:
    """Run ``python -m <args>`` in the project folder, as a user would (a new interpreter: ~10 s of
    imports; for what needs its own process: ``dfx.train``, kills, locks, exit codes of a real process)."""
    env = {**os.environ, "PYTHONUNBUFFERED": "1", "HYDRA_FULL_ERROR": "0", **(env or {})}
    proc = subprocess.run(
        [sys.executable, "-m", *args], cwd=PROJECT_DIR, capture_output=True, text=True, timeout=timeout, env=env
    )
    if check and proc.returncode != 0:
        raise AssertionError(f"{args} failed ({proc.returncode}):\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}")
    return proc


def run_main(module: str, *args: str, check: bool = True) -> subprocess.CompletedProcess:
    """``python -m <module> <args>`` without a new interpreter: the CLI's own ``main(argv)`` (parsing,
    error report, exit status) in this process, its stdout, and its stderr with its log lines.

    For the compose-API CLIs (all but ``dfx.train``, which is ``@hydra.main``). The thread count a CLI
    sets (bench) is put back afterwards.
    """
    import contextlib
    import importlib
    import io
    import logging

    out, err = io.StringIO(), io.StringIO()
    handler, root = logging.StreamHandler(err), logging.getLogger()
    level, threads = root.level, torch.get_num_threads()
    root.addHandler(handler)
    root.setLevel(logging.INFO)
    code = 0
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            importlib.import_module(module).main(list(args))
    except SystemExit as exit_:
        code = exit_.code if isinstance(exit_.code, int) else (0 if exit_.code is None else 1)
    finally:
        root.removeHandler(handler)
        root.setLevel(level)
        torch.set_num_threads(threads)
    proc = subprocess.CompletedProcess([module, *args], code, out.getvalue(), err.getvalue())
    if check and code != 0:
        raise AssertionError(f"{module} {args} failed ({code}):\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}")
    return proc
