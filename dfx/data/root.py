"""Which dataset a run trains on: ``data.root`` (checked against the suite's tasks) or the suite's
generated demonstrations (created if missing)."""

from __future__ import annotations

from pathlib import Path

from omegaconf import DictConfig

from dfx.data.datasets import open_dataset, require_dataset, task_names
from dfx.data.demos import ensure_demos
from dfx.data.writer import VIDEO_BACKEND
from dfx.envs.adapter import adapter
from dfx.errors import ConfigError


def dataset_root(cfg: DictConfig) -> Path:
    """``data.root`` if given (must exist), ``data.repo_id`` (a LeRobot hub dataset, fetched once into
    LeRobot's cache, ``HF_LEROBOT_HOME``), else the task's generated dataset (created if missing)."""
    repo_id = cfg.data.get("repo_id")
    if repo_id is not None:
        if cfg.data.root is not None:
            raise ConfigError(f"data.root={cfg.data.root} and data.repo_id={repo_id} name two datasets: pass one")
        root = hub_dataset(str(repo_id))
        check_dataset_tasks(root, cfg.task)
        return root
    if cfg.data.root is not None:
        root = require_dataset(cfg.data.root, cfg.task.name)
        check_dataset_tasks(root, cfg.task)
        return root
    return ensure_demos(cfg.task, cfg.paths.data_dir)


def hub_dataset(repo_id: str) -> Path:
    """The local folder of LeRobot's dataset ``repo_id``: LeRobot's cache if it holds it (no network),
    else downloaded there by LeRobot (needs the hub)."""
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    try:
        return Path(LeRobotDataset(repo_id, video_backend=VIDEO_BACKEND).root)
    except Exception as err:  # noqa: BLE001 - offline, unknown id, no permission: one message
        raise ConfigError(
            f"data.repo_id={repo_id}: LeRobot could not open it ({type(err).__name__}: {str(err)[:300]}). It needs the "
            "hub once (then it is read from LeRobot's cache, HF_LEROBOT_HOME); offline, pass data.root=<a local copy>"
        ) from err


def check_dataset_tasks(root: Path, task_cfg: DictConfig) -> None:
    """A simulator task trains on demonstrations of its own tasks (else it would evaluate what it never saw)."""
    if task_cfg.get("env") is None:
        return  # the user's own data: nothing to evaluate against

    sim = adapter(task_cfg.env)
    expected = {sim.instruction(t) for t in sim.check_tasks(task_cfg.tasks)}
    held = set(task_names(open_dataset(root).meta))
    if held != expected:
        by_text = {sim.instruction(t): t for t in sim.known_tasks()}
        names = sorted(by_text.get(t, repr(t)) for t in held)
        raise ConfigError(
            f"data.root={root} holds demonstrations of {names}, but task={task_cfg.name} trains and evaluates "
            f"{list(task_cfg.tasks)}: pass the task= the dataset was generated for, or leave data.root unset"
        )
