"""MeanFlow (Geng, Deng, Bai, Kolter, He, "Mean Flows for One-step Generative Modeling", 2025; MP1 uses it
for robot policies at one evaluation): a network of the average velocity over an interval.

dfx's flow time is MeanFlow's own (z_t = (1 − t)·A + t·ε, t = 1 noise, 0 data; instantaneous velocity
v = ε − A). ``u(z_t, r, t)`` is the average velocity from r to t, so ``z_r = z_t − (t − r)·u``. Training
uses the MeanFlow identity ``u = v − (t − r)·du/dt`` with ``du/dt = v·∂_z u + ∂_t u`` (one Jacobian-vector
product, tangent (v, 0, 1) for (z, r, t)):

    loss = sg(w)·‖u_θ(z_t, r, t) − sg(v − (t − r)·du_θ/dt)‖²,   w = 1/(‖Δ‖² + c)^p (adaptive weight)

with (t, r) from a logit-normal pair (μ = −0.4, σ = 1, sorted) and r = t on a fraction
1 − ``model.interval_fraction`` of rows (where it is flow matching). The network sees (t, t − r).
Sampling with K steps: t = 1, 1 − 1/K, ..., ``z ← z − (1/K)·u(z, t − 1/K, t)``; dfx evaluates K = 1, 2.
The JVP runs attention through PyTorch's math kernel (the fused CPU kernel has no forward-mode AD).
"""

from __future__ import annotations

import torch

from dfx.methods import Method, register
from dfx.models.context import LayerwiseContext
from dfx.models.dit import TwoTimeFlowDiT
from dfx.policies.base import NetworkPolicy
from dfx.policies.configuration import MeanFlowConfig
from dfx.policies.factory import build_network_policy


class MeanFlowPolicy(NetworkPolicy):
    method = "meanflow"
    default_nfe = 1


    def times(self, n: int, device) -> tuple[torch.Tensor, torch.Tensor]:
        c = self.config
        pair = torch.sigmoid(c.time_mu + c.time_sigma * torch.randn(2, n, device=device))
        t, r = pair.max(dim=0).values, pair.min(dim=0).values
        same = torch.rand(n, device=device) >= c.interval_fraction
        return t, torch.where(same, t, r)

    def average_velocity(self, context, z, r, t, kv=None) -> torch.Tensor:
        return self.model(context, z, t, t - r, kv_cache=kv)

    def compute_loss(self, context: LayerwiseContext, actions: torch.Tensor, valid: torch.Tensor):
        from torch.nn.attention import SDPBackend, sdpa_kernel

        c = self.config
        idx = torch.arange(actions.shape[0], device=actions.device).repeat_interleave(c.repeats)
        context, actions, valid = context.index_select(idx), actions[idx], valid[idx]
        t, r = self.times(actions.shape[0], actions.device)
        eps = torch.randn_like(actions)
        z = t[:, None, None] * eps + (1 - t[:, None, None]) * actions
        v = eps - actions
        with sdpa_kernel(SDPBackend.MATH):
            u, du_dt = torch.func.jvp(lambda z_, r_, t_: self.average_velocity(context, z_, r_, t_), (z, r, t),
                                      (v, torch.zeros_like(r), torch.ones_like(t)))
        target = (v - (t - r)[:, None, None] * du_dt).detach()
        mask = valid[..., None].to(u.dtype).expand_as(u)
        delta_sq = (((u - target) ** 2) * mask).sum(dim=(1, 2))  # ‖Δ‖² over each chunk's valid steps
        weight = (delta_sq.detach() + c.weight_eps) ** -c.weight_power
        loss = (weight * delta_sq).mean()
        plain = delta_sq.sum() / mask.sum().clamp_min(1.0)
        return loss, {"loss": loss.detach(), "loss_mse": plain.detach()}

    def sample(self, context: LayerwiseContext, nfe: int | None = None, generator=None) -> dict:
        k = self.default_nfe if nfe is None else nfe
        if k < 1:
            raise ValueError(f"nfe must be >= 1, got {nfe}")
        b = context.batch_size
        z = self.noise(b, context.layers[0].device, generator)
        kv = self.model.precompute_context(context)
        for step in range(k):
            t = torch.full((b,), 1.0 - step / k, device=z.device)
            r = t - 1.0 / k
            z = z - (1.0 / k) * self.average_velocity(context, z, r, t, kv)
        return {"actions": z, "nfe": k}


def build(cfg) -> MeanFlowPolicy:
    return build_network_policy(cfg, MeanFlowPolicy, TwoTimeFlowDiT)


register(Method("meanflow", "MeanFlow", build,
                "integers >= 1 (MeanFlow steps, each over 1/NFE of the flow)",
                config=MeanFlowConfig, short="MF"))
