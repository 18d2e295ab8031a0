"""Parameter counts of a policy: total, per execution path, shared, each branch, encoder (SPEC §3)."""

from __future__ import annotations

import torch
from torch import nn

from dfx.methods import method
from dfx.policies.factory import build_policy


def _count(modules: list[nn.Module]) -> int:
    return sum(p.numel() for m in modules for p in m.parameters())


def parameter_report(policy) -> dict:
    """Total, per execution path, shared, each branch and encoder (SPEC §3: report total AND per path)."""
    if hasattr(policy, "parameter_report"):  # a peer (LeRobot policy) counts itself
        return policy.parameter_report()
    model = policy.model
    groups = {name: _count(mods) for name, mods in model.parameter_groups().items()}
    expert = _count([model])
    encoder = _count([policy.encoder])
    report = {"method": policy.method, "expert_total": expert, "encoder": encoder, "total": expert + encoder}

    if method(policy.method).paths == 2:  # DF: two execution paths over shared layers
        report |= {
            "discrete_path": groups["shared"] + groups["discrete_branch"] + groups["discrete_io"],
            "continuous_path": groups["shared"] + groups["continuous_branch"] + groups["continuous_io"],
            **groups,
            "unique_layers": len(model.shared) + len(model.discrete_blocks) + len(model.continuous_blocks),
        }
    else:
        report |= {"path": expert, **groups, "unique_layers": len(model.blocks)}
    return report


def meta_policy(cfg):
    """The policy of ``cfg`` with every tensor on the meta device (no memory allocated)."""
    with torch.device("meta"):
        return build_policy(cfg)
