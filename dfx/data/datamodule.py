"""Action chunks from a LeRobotDataset root: train/val split by episode, batches for Lightning.

A chunk at frame t is ``observation.state[t]`` with ``action[t : t+H]``, exactly what LeRobot's
``delta_timestamps`` returns (past the episode's end the last action repeats and
``action_is_pad`` is true). A dataset that keeps the scene's state apart from the robot's
(``observation.environment_state``, e.g. LeRobot's PushT keypoints) gives the policy both, joined.
State-only datasets are small, so their chunks are gathered once
into tensors (vectorized, from the parquet columns); datasets with cameras are read lazily
through ``LeRobotDataset.__getitem__`` so images are decoded per batch.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from pathlib import Path

import lightning as L
import numpy as np
import torch
from torch.utils.data import DataLoader, Dataset, Sampler
from torchdata.stateful_dataloader import StatefulDataLoader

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


@dataclass
class Chunks:
    """All chunks of a dataset as tensors; row i is the chunk starting at frame i."""

    state: torch.Tensor  # (N, S)
    action: torch.Tensor  # (N, H, D)
    action_is_pad: torch.Tensor  # (N, H) bool
    task_index: torch.Tensor  # (N,)
    episode_index: torch.Tensor  # (N,)
    tasks: list[str]  # task_index → instruction

    def select(self, rows: torch.Tensor) -> Chunks:
        return Chunks(*(getattr(self, f.name)[rows] for f in fields(self) if f.name != "tasks"), self.tasks)


def materialize(ds) -> Chunks:
    """Every chunk of ``ds`` (opened with ``delta_timestamps`` for ``action``), without per-item reads."""
    keys = state_keys(ds.meta.features)
    needed = [*keys, "action", "episode_index", "index", "task_index"]
    cols = ds.hf_dataset.select_columns(needed).with_format("numpy")[:]  # never decodes camera images
    episode = cols["episode_index"]
    if np.any(np.diff(episode) < 0) or np.any(np.diff(cols["index"]) != 1):
        raise ValueError("dataset frames are not stored episode by episode in order")
    offsets = np.round(np.array(ds.delta_timestamps["action"]) * ds.fps).astype(int)
    # First and last frame (row) of every row's episode.
    change = np.flatnonzero(np.diff(episode)) + 1
    starts, ends = np.r_[0, change], np.r_[change, len(episode)] - 1
    per_row = np.repeat(np.arange(len(starts)), ends - starts + 1)
    rows = np.arange(len(episode))[:, None] + offsets[None, :]
    lo, hi = starts[per_row][:, None], ends[per_row][:, None]
    pad = (rows < lo) | (rows > hi)
    # (frames, dim) even for a 1-dim feature, which the datasets library returns as a flat column
    frame_actions = np.asarray(cols["action"], dtype=np.float32).reshape(len(episode), -1)
    actions = frame_actions[np.clip(rows, lo, hi)]
    return Chunks(
        state=torch.from_numpy(np.concatenate(
            [np.asarray(cols[key], dtype=np.float32).reshape(len(episode), -1) for key in keys], axis=1)),
        action=torch.from_numpy(actions),
        action_is_pad=torch.from_numpy(pad),
        task_index=torch.from_numpy(cols["task_index"].astype(np.int64)),
        episode_index=torch.from_numpy(episode.astype(np.int64)),
        tasks=task_names(ds.meta),
    )


class ChunkDataset(Dataset):
    """Chunks held as tensors. ``ds[i]`` is one sample, ``ds[list]`` (and ``__getitems__``) a batch."""

    def __init__(self, chunks: Chunks):
        self.chunks = chunks
        self.state, self.action, self.action_is_pad = chunks.state, chunks.action, chunks.action_is_pad

    def __len__(self) -> int:
        return len(self.state)

    def __getitem__(self, index):
        c = self.chunks
        if isinstance(index, int):
            return {
                "observation.state": c.state[index],
                "action": c.action[index],
                "action_is_pad": c.action_is_pad[index],
                "task": c.tasks[int(c.task_index[index])],
            }
        index = torch.as_tensor(index, dtype=torch.long)
        return {
            "observation.state": c.state[index],
            "action": c.action[index],
            "action_is_pad": c.action_is_pad[index],
            "task": [c.tasks[i] for i in c.task_index[index].tolist()],
        }

    def __getitems__(self, indices: list[int]) -> dict:
        return self[list(indices)]  # one gather per batch instead of one dict per sample


class EpochStream(Sampler[int]):
    """Training indices for a whole run: ``total`` indices, epoch after epoch of the data.

    Epoch e is a permutation drawn from ``(seed, e)`` alone, and the epochs are concatenated into one
    stream, so Lightning sees a single epoch of ``max_steps`` batches. A checkpoint therefore never
    falls on an epoch boundary, where a resumed data loader would restart from an exhausted iterator
    and skip an epoch; mid-stream positions resume exactly (the loader fast-forwards to them).
    """

    def __init__(self, n: int, total: int, seed: int):
        if n < 1:
            raise ValueError("cannot sample from an empty training split")
        self.n, self.total, self.seed = n, total, seed

    def __len__(self) -> int:
        return self.total

    def __iter__(self):
        left, epoch = self.total, 0
        while left > 0:
            seed = int(np.random.SeedSequence([self.seed, epoch]).generate_state(1)[0])
            perm = torch.randperm(self.n, generator=torch.Generator().manual_seed(seed))[:left]
            yield from perm.tolist()
            left, epoch = left - len(perm), epoch + 1


def _already_batched(batch):
    return batch


def split_episodes(n_episodes: int, val_fraction: float, seed: int = 0) -> tuple[list[int], list[int]]:
    """Disjoint train/val episode lists (a fixed permutation: the same split for every run)."""
    n_val = round(n_episodes * val_fraction)
    if val_fraction > 0 and n_episodes >= 2:
        n_val = min(max(1, n_val), n_episodes - 1)
    order = np.random.default_rng(seed).permutation(n_episodes)
    return sorted(order[n_val:].tolist()), sorted(order[:n_val].tolist())


class ChunkDataModule(L.LightningDataModule):
    """Train/val chunks of horizon H from a LeRobotDataset root, split by episode."""

    def __init__(
        self,
        root: str | Path,
        horizon: int,
        batch_size: int,
        val_fraction: float = 0.1,
        state_dim: int | None = None,
        action_dim: int | None = None,
        num_workers: int = 0,
        seed: int = 0,
        steps: int | None = None,
        image_key: str | None = None,
        image_size: int | None = None,
    ):
        super().__init__()
        self.seed, self.steps = seed, steps
        self.image_key, self.image_size = image_key, image_size
        self.root, self.horizon, self.batch_size = Path(root), horizon, batch_size
        self.val_fraction, self.num_workers = val_fraction, num_workers
        self.expected = {"observation.state": state_dim, "action": action_dim}
        self.train_set = self.val_set = None

    def _check_features(self, meta) -> None:
        for key, dim in self.expected.items():
            if key not in meta.features:
                raise ValueError(f"dataset {self.root} has no '{key}' feature (it has {sorted(meta.features)})")
            shape = tuple(meta.features[key]["shape"])
            if key == STATE and ENV_STATE in meta.features:  # the policy reads both, joined
                shape = (int(np.prod(shape)) + int(np.prod(meta.features[ENV_STATE]["shape"])),)
            joined = f", with {ENV_STATE} joined" if key == STATE and ENV_STATE in meta.features else ""
            if dim is not None and shape != (dim,):
                cfg_key = "task.state_dim" if key == "observation.state" else "task.action_dim"
                raise ValueError(
                    f"dataset {self.root}: {key} has shape {shape}, but the task config expects ({dim},) "
                    f"({cfg_key}{joined}): "
                    "train with the task= the dataset was generated for"
                )
        if self.image_key is not None and self.image_key not in meta.camera_keys:
            raise ValueError(f"dataset {self.root} has no camera '{self.image_key}' (data.image_key); its cameras: "
                             f"{sorted(meta.camera_keys) or 'none'}")

    def setup(self, stage: str | None = None) -> None:
        if self.train_set is not None:
            return
        meta = open_dataset(self.root).meta
        self._check_features(meta)
        self.train_episodes, self.val_episodes = split_episodes(meta.total_episodes, self.val_fraction)
        delta = horizon_timestamps(self.horizon, meta.fps)
        self.lazy = bool(meta.camera_keys)
        # One chunk table for both splits (and the normalizers); camera datasets are read per sample.
        self._frames = materialize(open_dataset(self.root, delta))
        if self.lazy:
            camera = {"image_key": self.image_key, "image_size": self.image_size}
            self.train_set = JoinedState(open_dataset(self.root, delta, self.train_episodes), **camera)
            self.val_set = (JoinedState(open_dataset(self.root, delta, self.val_episodes), **camera)
                            if self.val_episodes else [])
        else:
            self.train_set = ChunkDataset(self._frames.select(self._rows(self._frames, self.train_episodes)))
            self.val_set = ChunkDataset(self._frames.select(self._rows(self._frames, self.val_episodes)))

    @staticmethod
    def _rows(chunks: Chunks, episodes: list[int]) -> torch.Tensor:
        return torch.nonzero(torch.isin(chunks.episode_index, torch.tensor(episodes, dtype=torch.long))).flatten()

    def train_states_and_actions(self) -> tuple[torch.Tensor, torch.Tensor]:
        """Every training-split frame's state and action (what the normalizers are fitted on)."""
        rows = self._rows(self._frames, self.train_episodes)
        return self._frames.state[rows], self._frames.action[rows, 0]

    def _loader(self, dataset, shuffle: bool) -> DataLoader:
        batched = {} if self.lazy else {"collate_fn": _already_batched}  # ChunkDataset returns whole batches
        # Own generators: starting a pass must never draw from torch's global (training noise) RNG.
        kwargs = dict(batch_size=self.batch_size, num_workers=self.num_workers, **batched,
                      generator=torch.Generator().manual_seed(self.seed))
        if not shuffle:
            return DataLoader(dataset, shuffle=False, **kwargs)
        # One stream of batches for the whole run (see EpochStream); stateful, so the checkpoint holds the
        # position and a resumed run sees exactly the batches the uninterrupted run saw.
        steps = self.steps or max(1, len(dataset) // self.batch_size)
        sampler = EpochStream(len(dataset), steps * self.batch_size, self.seed)
        return StatefulDataLoader(dataset, sampler=sampler, **kwargs)

    def train_dataloader(self) -> DataLoader:
        return self._loader(self.train_set, shuffle=True)

    def val_dataloader(self) -> DataLoader:
        return self._loader(self.val_set, shuffle=False)


def make_datamodule(cfg, root: Path) -> ChunkDataModule:
    """A run's chunk data from its composed config, set up for fitting (one batch stream of ``max_steps``
    batches): training builds it so, and so does anything that reads the run's split (dfx.diagnose)."""
    data = ChunkDataModule(
        root,
        horizon=cfg.data.horizon,
        batch_size=cfg.data.batch_size,
        val_fraction=cfg.data.val_fraction,
        state_dim=cfg.task.state_dim,
        action_dim=cfg.task.action_dim,
        num_workers=cfg.data.num_workers,
        seed=cfg.seed,
        steps=cfg.trainer.max_steps,
        image_key=cfg.data.get("image_key"),
        image_size=cfg.task.get("image_size"),
    )
    data.setup("fit")
    return data
