"""Regression: the chunk predicted directly from the observation, trained by MSE, 1 evaluation.

The control that asks whether a generative model is needed at all ("Much Ado About Noising", Pan et al.,
ICLR 2026). It runs fm_small's network (the same DiT blocks, time embedding and heads, so the same
parameters per path as the baseline) on a fixed input: a zero chunk at flow time τ = 1, the start of
the baseline's flow. Repeats are 1: with no noise and no time to draw, copies would be identical.
"""

from __future__ import annotations

import torch

from dfx.methods import Method, register
from dfx.models.context import LayerwiseContext
from dfx.models.dit import FlowMatchingDiT
from dfx.policies.base import NetworkPolicy, masked_mean
from dfx.policies.configuration import FlowMatchingConfig
from dfx.policies.factory import build_network_policy


class RegressionPolicy(NetworkPolicy):
    """``g(0, τ=1 | o) ≈ A``: loss ``mean (g − A)²`` over the chunk's valid steps."""

    method = "regression"
    default_nfe = 1


    def predict(self, context: LayerwiseContext) -> torch.Tensor:
        b = context.batch_size
        x = torch.zeros(b, self.horizon, self.action_dim, device=context.layers[0].device)
        return self.model(context, x, torch.ones(b, device=x.device))

    def compute_loss(self, context: LayerwiseContext, actions: torch.Tensor, valid: torch.Tensor):
        loss = masked_mean((self.predict(context) - actions) ** 2, valid[..., None])
        return loss, {"loss": loss.detach()}

    def sample(self, context: LayerwiseContext, nfe: int | None = None, generator=None) -> dict:
        if nfe not in (None, 1):
            raise ValueError(f"regression makes 1 evaluation, got nfe={nfe}")
        return {"actions": self.predict(context), "nfe": 1}


def build(cfg) -> RegressionPolicy:
    return build_network_policy(cfg, RegressionPolicy, FlowMatchingDiT)


register(Method("regression", "regression (MSE)", build, "1 (one regression pass)",
                fixed_nfes=(1,), config=FlowMatchingConfig, short="Reg"))
