"""DF and the flow-matching baseline of one scale, side by side (the bench compares them call by call)."""

from __future__ import annotations

import torch

from dfx.config import compose_config
from dfx.methods import baseline, proposed
from dfx.policies.checkpoint import load_policy
from dfx.policies.factory import build_policy


def twin_model(model_cfg) -> str:
    """The other method's preset of the same scale: df_small ↔ fm_small (``model.scale``)."""
    other = baseline().name if model_cfg.method == proposed().name else proposed().name
    return f"{other}_{model_cfg.scale}"


def build_pair(cfg, device):
    """DF and baseline policies of the same scale (random weights, or the given checkpoints)."""
    other = compose_config("bench", [*cfg.bench_overrides, f"model={twin_model(cfg.model)}"])
    policies = {}
    for c in (cfg, other):
        ckpt = cfg.ckpt if c.model.method == proposed().name else cfg.baseline_ckpt
        policy = load_policy(ckpt)[0] if ckpt else build_policy(c)
        if not ckpt:
            policy.state_normalizer.fit(torch.stack([-torch.ones(c.task.state_dim), torch.ones(c.task.state_dim)]))
            policy.action_normalizer.fit(torch.stack([-torch.ones(c.task.action_dim), torch.ones(c.task.action_dim)]))
        policies[c.model.method] = policy.to(device).eval()
    return policies[proposed().name], policies[baseline().name]
