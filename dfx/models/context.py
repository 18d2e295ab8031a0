"""Layer-wise observation context: the interface between any observation encoder and the DiT."""

from __future__ import annotations

from dataclasses import dataclass

import torch


@dataclass
class LayerwiseContext:
    """One context tensor per DiT layer (SPEC §1), as a VLM's hidden states would give.

    ``layers[i]`` has shape ``(B, N, d_ctx)`` and conditions DiT layer ``i`` (shared layers
    included); ``mask`` is ``(B, N)`` with True for valid tokens, or None when all are valid.
    Any encoder (the small state+instruction transformer, or a VLM) only has to return this.
    """

    layers: list[torch.Tensor]
    mask: torch.Tensor | None = None

    @property
    def batch_size(self) -> int:
        return self.layers[0].shape[0]

    def index_select(self, index: torch.Tensor) -> LayerwiseContext:
        """Rows ``index`` of every layer (used to repeat a sample R times without re-encoding)."""
        return LayerwiseContext(
            [layer.index_select(0, index) for layer in self.layers],
            None if self.mask is None else self.mask.index_select(0, index),
        )

    def repeat_interleave(self, repeats: int) -> LayerwiseContext:
        index = torch.arange(self.batch_size, device=self.layers[0].device).repeat_interleave(repeats)
        return self.index_select(index)
