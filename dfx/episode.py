"""One demonstration episode: the type the experts (dfx/envs, dfx/data/synthetic) produce and the
dataset writer (dfx/data/writer) consumes, below both so that neither imports the other."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class Episode:
    """One demonstration: ``states (T, S)``, executed ``actions (T, D)``, its instruction, optional images."""

    states: np.ndarray
    actions: np.ndarray
    instruction: str
    images: dict[str, np.ndarray] | None = None  # key → (T, H, W, 3) uint8
