"""Gaussian noise for one policy call, from one generator or from one generator per batch row.

Evaluation passes one generator per running episode (keyed by task, evaluation index and call
index, ``dfx.eval.rollout.episode_generator``), so an episode's noise never depends on which
other episodes share its batch: two checkpoints evaluated on one layout see the same noise.
"""

from __future__ import annotations

import torch


def randn(shape: tuple[int, ...], generator=None, device=None) -> torch.Tensor:
    """``torch.randn(shape)`` from ``generator``: None (global RNG), a ``torch.Generator``, or a list of
    them, one per row of ``shape[0]`` (each draws its own row)."""
    if generator is None:
        return torch.randn(shape, device=device)
    if isinstance(generator, (list, tuple)):
        if len(generator) != shape[0]:
            raise ValueError(f"{len(generator)} generators for a batch of {shape[0]} rows: pass one per row")
        rows = [torch.randn(shape[1:], generator=g, device=g.device) for g in generator]
        return torch.stack(rows).to(device) if rows else torch.empty(shape, device=device)
    return torch.randn(shape, generator=generator, device=generator.device).to(device)
