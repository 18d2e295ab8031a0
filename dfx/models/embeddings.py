"""Token encoders, time embeddings and output heads of the action DiT (SPEC §3)."""

from __future__ import annotations

import math

import torch
from torch import nn


def sinusoidal_embedding(t: torch.Tensor, dim: int, max_period: float = 10_000.0) -> torch.Tensor:
    """Sinusoidal features of ``t`` in [0, 1] (scaled by 1000 as in DiT), shape ``(*t.shape, dim)``."""
    half = dim // 2
    freqs = torch.exp(-math.log(max_period) * torch.arange(half, device=t.device, dtype=torch.float32) / half)
    args = (t.float() * 1000.0)[..., None] * freqs
    emb = torch.cat([torch.cos(args), torch.sin(args)], dim=-1)
    if dim % 2:
        emb = torch.cat([emb, torch.zeros_like(emb[..., :1])], dim=-1)
    return emb


def mlp(d_in: int, d_hidden: int, d_out: int) -> nn.Sequential:
    return nn.Sequential(nn.Linear(d_in, d_hidden), nn.GELU(approximate="tanh"), nn.Linear(d_hidden, d_out))


class TimeEmbedding(nn.Module):
    """Sinusoid of a per-sample level (τ, γ or the corruption level ρ) → MLP → ``(B, 1, d)``.

    The result conditions every adaLN of the path (one per token, broadcast over the sequence).
    """

    def __init__(self, dim: int):
        super().__init__()
        self.dim = dim
        self.mlp = nn.Sequential(nn.Linear(dim, dim), nn.SiLU(), nn.Linear(dim, dim))

    def forward(self, t: torch.Tensor) -> torch.Tensor:
        return self.mlp(sinusoidal_embedding(t, self.dim))[:, None, :]


class ContinuousActionEncoder(nn.Module):
    """``H`` continuous tokens: ``MLP([Linear(D→d)(x) ; sinusoid(τ)]) → d`` plus a learned position."""

    def __init__(self, action_dim: int, horizon: int, dim: int):
        super().__init__()
        self.dim = dim
        self.inp = nn.Linear(action_dim, dim)
        self.mix = nn.Sequential(nn.Linear(2 * dim, dim), nn.SiLU(), nn.Linear(dim, dim))
        self.pos = nn.Parameter(torch.zeros(1, horizon, dim))
        nn.init.normal_(self.pos, std=0.02)

    def forward(self, x: torch.Tensor, t: torch.Tensor) -> torch.Tensor:
        h = self.inp(x)
        tau = sinusoidal_embedding(t, self.dim)[:, None, :].expand_as(h)
        return self.mix(torch.cat([h, tau], dim=-1)) + self.pos


class DiscreteActionEncoder(nn.Module):
    """``H·D`` discrete tokens: embedding(z) plus a learned position (one token per scalar, SPEC §2)."""

    def __init__(self, vocab_size: int, num_tokens: int, dim: int):
        super().__init__()
        self.embed = nn.Embedding(vocab_size, dim)
        self.pos = nn.Parameter(torch.zeros(1, num_tokens, dim))
        nn.init.normal_(self.embed.weight, std=0.02)
        nn.init.normal_(self.pos, std=0.02)

    def forward(self, z: torch.Tensor) -> torch.Tensor:
        return self.embed(z) + self.pos


class OutputHead(nn.Module):
    """LayerNorm then ``MLP(d → d → out)``: 255 logits per discrete token, or D velocities per step."""

    def __init__(self, dim: int, out_dim: int):
        super().__init__()
        self.norm = nn.LayerNorm(dim)
        self.mlp = mlp(dim, dim, out_dim)

    def forward(self, h: torch.Tensor) -> torch.Tensor:
        return self.mlp(self.norm(h))
