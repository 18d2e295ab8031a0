"""Shortcut models (Frans, Hafner, Levine, Abbeel, "One Step Diffusion via Shortcut Models", 2024): a flow
conditioned on its step size, trained so that one step of size ``d`` equals two of ``d/2``.

In dfx's flow time (x_τ = τ·ε + (1 − τ)·A, τ = 1 noise, 0 data) the network ``s(x_τ, τ, d)`` is the jump
direction: ``x_{τ−d} ≈ x_τ − d·s(x_τ, τ, d)``. Each batch is two parts:

- flow matching (a fraction 1 − ``model.bootstrap_fraction``): ``s(x_τ, τ, 0) ≈ ε − A``, τ from the
  baseline's schedule;
- self-consistency (the rest): ``d`` drawn from {2/M, 4/M, ..., 1} (M = ``model.min_step_inverse``), τ from
  the grid {d, 2d, ..., 1}, target ``sg(½·[s(x_τ, τ, d/2) + s(x', τ − d/2, d/2)])`` with
  ``x' = x_τ − (d/2)·s(x_τ, τ, d/2)``; the finest half-step (1/M) is the flow itself (d = 0).

Sampling with K steps: d = 1/K from τ = 1, ``x ← x − d·s(x, τ, d)``; dfx evaluates K = 1, 2, 4.
"""

from __future__ import annotations

import torch

from dfx.methods import Method, register
from dfx.models.context import LayerwiseContext
from dfx.models.dit import TwoTimeFlowDiT
from dfx.policies.base import NetworkPolicy, masked_mean
from dfx.policies.configuration import ShortcutConfig
from dfx.policies.factory import build_network_policy
from dfx.policies.schedules import sample_flow_time


class ShortcutPolicy(NetworkPolicy):
    method = "shortcut"
    default_nfe = 1


    def step_sizes(self, n: int, device) -> torch.Tensor:
        """``n`` step sizes d ∈ {2/M, ..., 1/2, 1}, uniform over the levels."""
        levels = int(self.config.min_step_inverse).bit_length() - 1  # log2 M: d = 2^-k for k in 0..levels-1
        return 2.0 ** -torch.randint(0, levels, (n,), device=device).float()

    def compute_loss(self, context: LayerwiseContext, actions: torch.Tensor, valid: torch.Tensor):
        c = self.config
        idx = torch.arange(actions.shape[0], device=actions.device).repeat_interleave(c.repeats)
        context, actions, valid = context.index_select(idx), actions[idx], valid[idx]
        n = actions.shape[0]
        n_boot = int(round(c.bootstrap_fraction * n))
        eps = torch.randn_like(actions)
        tau = sample_flow_time(n, c.time_s, actions.device)
        d = torch.zeros(n, device=actions.device)
        target = eps - actions
        if n_boot:
            db = self.step_sizes(n_boot, actions.device)
            # τ on the grid {d, 2d, ..., 1}: j ∈ 1..1/d
            tau[:n_boot] = db * torch.floor(torch.rand(n_boot, device=actions.device) / db + 1).clamp(max=1 / db)
            target = target.clone()
            head = context.index_select(torch.arange(n_boot, device=actions.device))
            target[:n_boot] = self.bootstrap_target(head, eps[:n_boot], actions[:n_boot], tau[:n_boot], db)
            d[:n_boot] = db
        x = tau[:, None, None] * eps + (1 - tau[:, None, None]) * actions
        err = (self.model(context, x, tau, d) - target) ** 2
        loss = masked_mean(err, valid[..., None])
        return loss, {"loss": loss.detach()}

    @torch.no_grad()
    def bootstrap_target(self, context, eps, actions, tau, d) -> torch.Tensor:
        """``½·[s(x_τ, τ, d/2) + s(x', τ − d/2, d/2)]`` without gradient; half-steps of 1/M query the flow (0)."""
        half = d / 2
        cond = torch.where(half <= 1.0 / self.config.min_step_inverse, torch.zeros_like(half), half)
        x = tau[:, None, None] * eps + (1 - tau[:, None, None]) * actions
        first = self.model(context, x, tau, cond)
        x_mid = x - half[:, None, None] * first
        second = self.model(context, x_mid, tau - half, cond)
        return (first + second) / 2

    def sample(self, context: LayerwiseContext, nfe: int | None = None, generator=None) -> dict:
        k = self.default_nfe if nfe is None else nfe
        if k < 1:
            raise ValueError(f"nfe must be >= 1, got {nfe}")
        b = context.batch_size
        x = self.noise(b, context.layers[0].device, generator)
        kv = self.model.precompute_context(context)
        d = torch.full((b,), 1.0 / k, device=x.device)
        for step in range(k):
            tau = torch.full((b,), 1.0 - step / k, device=x.device)
            x = x - d[:, None, None] * self.model(context, x, tau, d, kv_cache=kv)
        return {"actions": x, "nfe": k}


def build(cfg) -> ShortcutPolicy:
    return build_network_policy(cfg, ShortcutPolicy, TwoTimeFlowDiT)


def untrained_nfes(cfg, nfes: list[int]) -> str | None:
    """K steps take steps of d = 1/K, which the model was trained at only on its grid {2/M, ..., 1/2, 1}
    (M = model.min_step_inverse): other K are refused rather than sampled off what it learned."""
    m = int(cfg.model.get("min_step_inverse", 128))
    off = [k for k in nfes if k & (k - 1) or 2 * k > m]
    return (f"{off}, steps of size 1/NFE that this shortcut model never trained at: its steps are "
            f"{{2/{m}, ..., 1/2, 1}}, so NFE is a power of 2 up to {m // 2}") if off else None


register(Method("shortcut", "shortcut model", build,
                "integers >= 1 (steps of a shortcut model, each of size 1/NFE)",
                config=ShortcutConfig, short="SC",
                nfe_rule=untrained_nfes))
