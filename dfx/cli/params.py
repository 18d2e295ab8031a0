"""``python -m dfx.params model=NAME [format=json]``: parameter counts of a model config.

Built on the meta device, so paper-scale configs are counted without allocating their weights.
"""

from __future__ import annotations

import json

from dfx.cli.compose import compose_cli
from dfx.config import validate_train_config
from dfx.errors import ConfigError, report_errors
from dfx.methods import method
from dfx.policies.parameters import meta_policy, parameter_report


def human(n: int) -> str:
    for unit, scale in (("B", 1e9), ("M", 1e6), ("K", 1e3)):
        if n >= scale:
            return f"{n / scale:.2f}{unit}"
    return str(n)


def format_table(name: str, cfg, report: dict) -> str:
    m = cfg.model
    if not method(report["method"]).dit:  # a LeRobot peer (or a plugin): one network, no per-path structure
        kind = f"{'LeRobot' if method(report['method']).peer else 'method'} {report['method']}"
        return f"model={name} ({kind}): {report['total']:,} parameters ({human(report['total'])})"
    head = f"model={name} (method {report['method']}), d={m.dim}, L={m.depth} per path"
    if method(report["method"]).paths == 2:  # DF: two execution paths over shared layers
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
        raise ConfigError(f"format={cfg.format!r} must be 'table' or 'json'")
    report = parameter_report(meta_policy(cfg))
    memory = None
    if method(cfg.model.method).dit:  # LeRobot peers (and plugins without a DiT preset) count themselves
        from dfx.training.memory import available_bytes, estimate

        est = estimate(cfg, report["total"])
        avail, what = available_bytes(cfg)
        memory = {"training_bytes_per_device": est.total_bytes, "state_bytes_per_device": est.state_bytes,
                  "activation_bytes_per_device": est.activation_bytes, "devices": est.devices,
                  "fits": est.total_bytes <= 0.9 * avail, "available": what}
    if cfg.format == "json":
        print(
            json.dumps(
                {
                    "model": cfg.model.name,
                    "dim": cfg.model.get("dim"),
                    "depth": cfg.model.get("depth"),
                    "shared_layers": cfg.shared_layers,
                    **report,
                    "memory": memory,
                }
            )
        )
    else:
        print(format_table(cfg.model.name, cfg, report))
        if memory is not None:
            print(f"training memory (estimate): {est.describe()}; "
                  f"{'fits' if memory['fits'] else 'does not fit'} ({what})")

