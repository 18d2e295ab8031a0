"""Which chunks a run trains and validates on, in which order: the episode split and the training stream."""

from __future__ import annotations

import numpy as np
import torch
from torch.utils.data import Sampler


def split_episodes(n_episodes: int, val_fraction: float, seed: int = 0) -> tuple[list[int], list[int]]:
    """Disjoint train/val episode lists (a fixed permutation: the same split for every run)."""
    n_val = round(n_episodes * val_fraction)
    if val_fraction > 0 and n_episodes >= 2:
        n_val = min(max(1, n_val), n_episodes - 1)
    order = np.random.default_rng(seed).permutation(n_episodes)
    return sorted(order[n_val:].tolist()), sorted(order[:n_val].tolist())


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
