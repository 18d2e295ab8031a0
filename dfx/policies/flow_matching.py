"""The flow-matching baseline: Gaussian source, L_FM only, K-step Euler (SPEC §6)."""

from __future__ import annotations

import torch

from dfx.methods import Method, register
from dfx.models.context import LayerwiseContext
from dfx.models.dit import FlowMatchingDiT
from dfx.policies.base import ActionPolicy, masked_mean
from dfx.policies.configuration import FlowMatchingConfig
from dfx.policies.factory import expert_parts
from dfx.policies.schedules import sample_flow_time


class FlowMatchingPolicy(ActionPolicy):
    """``S = ε``; trains ``f(A^τ, τ) ≈ ε − A`` with the same time schedule and R copies as DF."""

    method = "fm"
    default_nfe = 10

    def __init__(
        self,
        encoder,
        model: FlowMatchingDiT,
        *,
        state_dim: int,
        action_dim: int,
        horizon: int,
        config: FlowMatchingConfig,
    ):
        super().__init__(encoder, state_dim=state_dim, action_dim=action_dim, horizon=horizon)
        self.config = config
        self.model = model

    def compute_loss(self, context: LayerwiseContext, actions: torch.Tensor, valid: torch.Tensor):
        idx = torch.arange(actions.shape[0], device=actions.device).repeat_interleave(self.config.repeats)
        context, actions, valid = context.index_select(idx), actions[idx], valid[idx]
        eps = torch.randn_like(actions)
        tau = sample_flow_time(actions.shape[0], self.config.time_s, actions.device)
        x = tau[:, None, None] * eps + (1 - tau[:, None, None]) * actions
        err = (self.model(context, x, tau) - (eps - actions)) ** 2
        loss = masked_mean(err, valid[..., None])
        return loss, {"loss": loss.detach(), "loss_fm": loss.detach()}

    def sample(self, context: LayerwiseContext, nfe: int | None = None, generator=None, use_cache: bool = True):
        """Euler from τ = 1 to 0 in ``nfe`` uniform steps: ``x ← x − (1/K)·f(x, τ)``.

        ``estimates[n]`` is the clean-action estimate ``x − τ·f(x, τ)`` of the (n+1)-th pass
        (the structure analysis' baseline@n, SPEC §7).
        """
        k = self.default_nfe if nfe is None else nfe
        if k < 1:
            raise ValueError(f"nfe must be >= 1, got {nfe}")
        b = context.batch_size
        x = self.noise(b, context.layers[0].device, generator)
        kv = self.model.precompute_context(context) if use_cache else None
        estimates = []
        for step in range(k):
            tau = torch.full((b,), 1.0 - step / k, device=x.device)
            v = self.model(context, x, tau, kv_cache=kv)
            estimates.append(x - tau[:, None, None] * v)
            x = x - v / k
        return {"actions": x, "estimates": estimates, "nfe": k}


def build(cfg) -> FlowMatchingPolicy:
    config, encoder, dims, arch = expert_parts(cfg)
    return FlowMatchingPolicy(encoder, FlowMatchingDiT(**arch), **dims, config=config)


register(Method("fm", "flow matching", build, "integers >= 1 (Euler steps of the flow-matching baseline)",
                baseline=True, config=FlowMatchingConfig, short="FM",
                paper_ms={"action": {10: 145.46, 4: 58.05, 2: 29.20}, "e2e": {10: 200.43, 4: 119.86, 2: 93.29}}))
