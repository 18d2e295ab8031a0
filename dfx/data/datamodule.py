"""Train/val action chunks of a LeRobotDataset root for Lightning, split by episode (``dfx.data.sampling``).

State-only datasets are gathered once into tensors (``dfx.data.chunks``); datasets with cameras are read
lazily through ``LeRobotDataset.__getitem__`` (``dfx.data.datasets.JoinedState``) so images are decoded per
batch.
"""

from __future__ import annotations

from pathlib import Path

import lightning as L
import numpy as np
import torch
from torch.utils.data import DataLoader
from torchdata.stateful_dataloader import StatefulDataLoader

from dfx.data.chunks import ChunkDataset, Chunks, already_batched, materialize
from dfx.data.datasets import STATE, JoinedState, horizon_timestamps, open_dataset
from dfx.data.sampling import EpochStream, split_episodes
from dfx.data.writer import ENV_STATE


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
        batched = {} if self.lazy else {"collate_fn": already_batched}  # ChunkDataset returns whole batches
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
