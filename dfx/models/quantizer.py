"""Uniform scalar quantizer for normalized actions (SPEC §2)."""

from __future__ import annotations

import torch


class Quantizer:
    """Maps values in [-1, 1] to ``num_bins`` bins and back to bin centres.

    ``Q(x) = clamp(floor((x + 1) / 2 · B), 0, B − 1)`` and ``Q⁻¹(z) = (z + 0.5) / B · 2 − 1``.
    Bin-centre decoding is unbiased with |x − Q⁻¹(Q(x))| ≤ 1/B on [-1, 1] (SPEC §2, [dfx]).
    The id ``num_bins`` is the [MASK] token, so the vocabulary has ``num_bins + 1`` entries.
    """

    def __init__(self, num_bins: int = 255):
        if num_bins < 2:
            raise ValueError(f"num_bins must be >= 2, got {num_bins}")
        self.num_bins = num_bins

    @property
    def mask_id(self) -> int:
        return self.num_bins

    @property
    def vocab_size(self) -> int:
        return self.num_bins + 1

    def encode(self, x: torch.Tensor) -> torch.Tensor:
        z = torch.floor((x + 1.0) / 2.0 * self.num_bins)
        return z.clamp(0, self.num_bins - 1).long()

    def decode(self, z: torch.Tensor, check: bool = True) -> torch.Tensor:
        """Bin centres. ``check=False`` skips the [MASK] test (a host sync, not allowed inside a CUDA
        graph) where tokens come from an argmax over the bins and cannot be [MASK]."""
        if check and (z == self.mask_id).any():
            raise ValueError("cannot decode [MASK] tokens; predict them first")
        return (z.float() + 0.5) / self.num_bins * 2.0 - 1.0
