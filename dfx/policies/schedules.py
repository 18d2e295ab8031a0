"""Random schedules of training: Beta(1.5, 1) masking levels and flow times (SPEC §4.2-4.3)."""

from __future__ import annotations

import torch

BETA_A, BETA_B = 1.5, 1.0


def sample_beta(n: int, device: torch.device | None = None) -> torch.Tensor:
    """``u ~ Beta(1.5, 1.0)``, mean 0.6: mass toward 1, the source/fully-masked end."""
    dist = torch.distributions.Beta(torch.tensor(BETA_A, device=device), torch.tensor(BETA_B, device=device))
    return dist.sample((n,))


def sample_mask(n: int, num_tokens: int, device: torch.device | None = None) -> torch.Tensor:
    """Boolean ``(n, num_tokens)``: ``m = max(1, round(u · L_d))`` positions per row, uniformly without replacement."""
    u = sample_beta(n, device)
    m = torch.round(u * num_tokens).clamp(min=1).long()
    ranks = torch.rand(n, num_tokens, device=device).argsort(dim=1).argsort(dim=1)
    return ranks < m[:, None]


def sample_flow_time(n: int, s: float = 0.999, device: torch.device | None = None) -> torch.Tensor:
    """``γ = s·u + (1 − s)`` with ``u ~ Beta(1.5, 1)``: in ``[1 − s, 1]``, dense near the source end (γ = 1)."""
    return s * sample_beta(n, device) + (1 - s)
