"""The Minimal Iterative Policy (Pan et al., "Much Ado About Noising", ICLR 2026): two supervised
evaluations of one network, no distribution fitted.

With ``t*`` = ``model.t_star`` (0.9, the authors' default) and dfx's flow time τ (1 = the start, 0 = the
data), the authors' public code trains

    step 1: g(0, τ=1 | o) ≈ A                      weighted 1/t*²
    step 2: g(A + (1 − t*)·ε, τ=1−t* | o) ≈ A       weighted 1/(1 − t*)²

and samples ``a = g(g(0, τ=1), τ=1−t*)``: the second pass refines the first from inputs it saw with
noise. (Their paper writes step 2's input as ``t*·A + (1 − t*)·ε``; their code drops the ``t*`` factor,
which matters little at t* near 1. dfx follows the code.) fm_small's network, so the baseline's
parameters per path; no noise at sampling, so evaluation is deterministic.
"""

from __future__ import annotations

import torch

from dfx.methods import Method, register
from dfx.models.context import LayerwiseContext
from dfx.models.dit import FlowMatchingDiT
from dfx.policies.base import NetworkPolicy, masked_mean
from dfx.policies.configuration import MIPConfig
from dfx.policies.factory import build_network_policy


class MIPPolicy(NetworkPolicy):
    method = "mip"
    default_nfe = 2


    def _pass(self, context, x, tau: float, kv=None) -> torch.Tensor:
        return self.model(context, x, torch.full((x.shape[0],), tau, device=x.device), kv_cache=kv)

    def compute_loss(self, context: LayerwiseContext, actions: torch.Tensor, valid: torch.Tensor):
        t = self.config.t_star
        idx = torch.arange(actions.shape[0], device=actions.device).repeat_interleave(self.config.repeats)
        context, actions, valid = context.index_select(idx), actions[idx], valid[idx]
        first = self._pass(context, torch.zeros_like(actions), 1.0)
        noisy = actions + (1 - t) * torch.randn_like(actions)
        second = self._pass(context, noisy, 1.0 - t)
        loss_1 = masked_mean((first - actions) ** 2, valid[..., None]) / t**2
        loss_2 = masked_mean((second - actions) ** 2, valid[..., None]) / (1 - t) ** 2
        loss = loss_1 + loss_2
        return loss, {"loss": loss.detach(), "loss_first": loss_1.detach(), "loss_second": loss_2.detach()}

    def sample(self, context: LayerwiseContext, nfe: int | None = None, generator=None) -> dict:
        if nfe not in (None, 2):
            raise ValueError(f"MIP makes 2 evaluations, got nfe={nfe}")
        kv = self.model.precompute_context(context)
        x = torch.zeros(context.batch_size, self.horizon, self.action_dim, device=context.layers[0].device)
        first = self._pass(context, x, 1.0, kv)
        return {"actions": self._pass(context, first, 1.0 - self.config.t_star, kv), "first": first, "nfe": 2}


def build(cfg) -> MIPPolicy:
    return build_network_policy(cfg, MIPPolicy, FlowMatchingDiT)


register(Method("mip", "MIP (minimal iterative policy)", build,
                "2 (MIP: a regression pass, then a refinement of it)", fixed_nfes=(2,),
                config=MIPConfig, short="MIP"))
