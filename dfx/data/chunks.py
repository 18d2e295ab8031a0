"""Action chunks: a chunk at frame t is ``observation.state[t]`` with ``action[t : t+H]``, exactly what LeRobot's
``delta_timestamps`` returns (past the episode's end the last action repeats and ``action_is_pad`` is true).

State-only datasets are small, so their chunks are gathered once into tensors (:func:`materialize`,
vectorized, from the parquet columns) and served batch by batch (:class:`ChunkDataset`).
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np
import torch
from torch.utils.data import Dataset

from dfx.data.datasets import state_keys, task_names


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


def already_batched(batch):
    """The collate function of a :class:`ChunkDataset` loader: its items are whole batches."""
    return batch
