"""Per-dimension min-max normalization to [-1, 1] (SPEC §1), fitted on the training split.

The statistics are buffers, so they travel with every checkpoint's ``state_dict``.
"""

from __future__ import annotations

import torch
from torch import nn


class MinMaxNormalizer(nn.Module):
    """``x → (x - centre) / half_range``; a constant dimension maps to 0 (and back to its value)."""

    def __init__(self, dim: int, min_range: float = 1e-6):
        super().__init__()
        self.dim, self.min_range = dim, min_range
        # Identity until fitted (centre 0, half range 1).
        self.register_buffer("centre", torch.zeros(dim))
        self.register_buffer("half_range", torch.ones(dim))

    @torch.no_grad()
    def fit(self, values: torch.Tensor) -> MinMaxNormalizer:
        """``values`` of shape ``(..., dim)``: every leading index is one sample."""
        values = torch.as_tensor(values, dtype=torch.float32)
        if values.shape[-1] != self.dim:
            raise ValueError(f"normalizer for {self.dim} dims was fitted on data with {values.shape[-1]}")
        flat = values.reshape(-1, self.dim)
        if not torch.isfinite(flat).all():
            raise ValueError("normalizer: the training data contain NaN or inf values")
        lo, hi = flat.min(0).values, flat.max(0).values
        half = (hi - lo) / 2
        self.centre.copy_((hi + lo) / 2)
        # A constant dimension (e.g. Meta-World's unused state slots) would divide by zero.
        self.half_range.copy_(torch.where(half < self.min_range, torch.ones_like(half), half))
        return self

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return (x - self.centre.to(x.dtype)) / self.half_range.to(x.dtype)

    def unnormalize(self, x: torch.Tensor) -> torch.Tensor:
        return x * self.half_range.to(x.dtype) + self.centre.to(x.dtype)
