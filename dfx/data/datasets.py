"""Opening a LeRobotDataset root (local, read-only, never the hub) and reading its items as a policy sees them.

A dataset that keeps the scene's state apart from the robot's (``observation.environment_state``, e.g.
LeRobot's PushT keypoints) gives the policy both, joined into ``observation.state``.
"""

from __future__ import annotations

from pathlib import Path

import torch
from torch.utils.data import Dataset

from dfx.data.demos import check_dataset_files
from dfx.data.writer import ENV_STATE, VIDEO_BACKEND
from dfx.envs.frames import IMAGE, resize_item_frame
from dfx.errors import DfxError

STATE = "observation.state"


def state_keys(features) -> list[str]:
    """The features a policy's state is made of, in order: the robot's, then the scene's where the dataset
    stores it apart (LeRobot's ``observation.environment_state``)."""
    return [key for key in (STATE, ENV_STATE) if key in features]


def joined_state(item: dict) -> dict:
    """A dataset item whose ``observation.state`` is the robot's and the scene's state joined."""
    if ENV_STATE in item:
        item = {**item, STATE: torch.cat([torch.as_tensor(item[STATE]).reshape(-1),
                                          torch.as_tensor(item.pop(ENV_STATE)).reshape(-1)])}
    return item


class JoinedState(Dataset):
    """A LeRobotDataset read item by item (camera datasets), its items through :func:`joined_state`; with
    ``image_key``, that camera is the policy's ``observation.image``, at ``image_size``
    (:func:`dfx.envs.frames.resize_item_frame`, the evaluator's resize)."""

    def __init__(self, dataset, image_key: str | None = None, image_size: int | None = None):
        self.dataset, self.image_key, self.image_size = dataset, image_key, image_size

    def __len__(self) -> int:
        return len(self.dataset)

    def __getitem__(self, index):
        item = joined_state(self.dataset[index])
        if self.image_key is not None:
            frame = item.pop(self.image_key)
            item[IMAGE] = resize_item_frame(frame, self.image_size) if self.image_size else frame
        return item


class DatasetNotFoundError(DfxError, FileNotFoundError):
    """No LeRobotDataset at the given root."""


def _has_dataset(root: Path) -> bool:
    return (root / "meta" / "info.json").is_file()


def require_dataset(root: str | Path, task_name: str) -> Path:
    root = Path(root)
    if not _has_dataset(root):
        raise DatasetNotFoundError(
            f"no LeRobotDataset at data.root={root} (expected {root / 'meta' / 'info.json'}). Create one with "
            f"`python -m dfx.generate task={task_name} root={root}`, or leave data.root unset to use "
            "(and generate if missing) the task's default dataset."
        )

    check_dataset_files(root)
    return root


def open_dataset(root: str | Path, delta_timestamps: dict | None = None, episodes: list[int] | None = None):
    """A read-only ``LeRobotDataset`` from a local root (never the hub)."""
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    root = Path(root)
    if not _has_dataset(root):
        raise DatasetNotFoundError(f"no LeRobotDataset at {root}")
    return LeRobotDataset(
        f"local/{root.name}",
        root=root,
        delta_timestamps=delta_timestamps,
        episodes=episodes,
        video_backend=VIDEO_BACKEND,
    )


def horizon_timestamps(horizon: int, fps: float) -> dict[str, list[float]]:
    return {"action": [k / fps for k in range(horizon)]}


def task_names(meta) -> list[str]:
    """Instructions ordered by ``task_index``."""
    return meta.tasks.sort_values("task_index").index.tolist()
