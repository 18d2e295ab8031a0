"""``python -m dfx.params model=NAME [format=json]``: parameter counts of a model config.

Built on the meta device, so paper-scale configs are counted without allocating their weights.
"""

from __future__ import annotations

import json

import torch
from torch import nn

from dfx.cli import compose_cli
from dfx.config import validate_train_config
from dfx.errors import report_errors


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
    if policy.method == "df":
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
    from dfx.policies.factory import build_policy

    with torch.device("meta"):
        return build_policy(cfg)


def human(n: int) -> str:
    for unit, scale in (("B", 1e9), ("M", 1e6), ("K", 1e3)):
        if n >= scale:
            return f"{n / scale:.2f}{unit}"
    return str(n)


def format_table(name: str, cfg, report: dict) -> str:
    m = cfg.model
    if "dim" not in m:  # a LeRobot peer: one network, no per-path structure
        return f"model={name} (LeRobot {report['method']}): {report['total']:,} parameters ({human(report['total'])})"
    head = f"model={name} (method {report['method']}), d={m.dim}, L={m.depth} per path"
    if report["method"] == "df":
        head += f", L_s={cfg.shared_layers}, unique layers {report['unique_layers']}"
        rows = [
            ("expert total", "expert_total"),
            ("  discrete path", "discrete_path"),
            ("  continuous path", "continuous_path"),
            ("  shared layers", "shared"),
            ("  discrete branch", "discrete_branch"),
            ("  continuous branch", "continuous_branch"),
            ("  discrete tokens/time/head", "discrete_io"),
            ("  continuous tokens/time/head", "continuous_io"),
        ]
    else:
        rows = [
            ("expert total (= one path)", "expert_total"),
            ("  blocks", "blocks"),
            ("  continuous tokens/time/head", "continuous_io"),
        ]
    rows += [("observation encoder", "encoder"), ("total", "total")]
    width = max(len(label) for label, _ in rows) + 2
    lines = [head] + [f"{label:<{width}}{report[key]:>14,}  {human(report[key]):>8}" for label, key in rows]
    return "\n".join(lines)


@report_errors
def main(argv: list[str] | None = None) -> None:
    cfg = compose_cli("params", argv)
    validate_train_config(cfg)
    if cfg.format not in ("table", "json"):
        raise SystemExit(f"format={cfg.format!r} must be 'table' or 'json'")
    report = parameter_report(meta_policy(cfg))
    if cfg.format == "json":
        print(
            json.dumps(
                {
                    "model": cfg.model.name,
                    "dim": cfg.model.get("dim"),
                    "depth": cfg.model.get("depth"),
                    "shared_layers": cfg.shared_layers,
                    **report,
                }
            )
        )
    else:
        print(format_table(cfg.model.name, cfg, report))


if __name__ == "__main__":
    main()
