"""One AdamW step of a model preset on CUDA: measured peak memory and step time next to dfx's estimate.

    python scripts/gpu_step.py model=df_1b [trainer=gpu] [data.batch_size=8] [out=report.json]

Random weights and a random batch (images at the preset's resolution when it reads a VLM); bf16
autocast as ``trainer=gpu`` trains. Prints one JSON line; ``make gpu-check`` collects them.
"""

from __future__ import annotations

import json
import sys
import time

import torch


def main(argv: list[str]) -> dict:
    from dfx.cli.compose import compose_config
    from dfx.policies.factory import build_policy
    from dfx.policies.parameters import parameter_report
    from dfx.training.memory import GiB, estimate

    out = next((a.split("=", 1)[1] for a in argv if a.startswith("out=")), None)
    overrides = [a for a in argv if not a.startswith("out=")]
    cfg = compose_config("train", ["task=synthetic_vision", "trainer=gpu", *overrides])
    b = int(cfg.data.batch_size)
    torch.manual_seed(0)
    with torch.device("cuda"):
        policy = build_policy(cfg)
    params = parameter_report(policy)["total"]
    policy.fit_normalizers(-torch.ones(2, cfg.task.state_dim), torch.ones(2, cfg.task.action_dim))
    policy.cuda().train()
    opt = torch.optim.AdamW(policy.parameters(), lr=1e-5, fused=True)
    side = int((cfg.model.encoder.get("max_pixels") or 224 * 224) ** 0.5) if cfg.model.encoder.get("type") == "vlm" \
        else int(cfg.task.get("image_size", 28))
    batch = {
        "observation.state": torch.rand(b, cfg.task.state_dim, device="cuda") * 2 - 1,
        "action": torch.rand(b, cfg.data.horizon, cfg.task.action_dim, device="cuda") * 2 - 1,
        "action_is_pad": torch.zeros(b, cfg.data.horizon, dtype=torch.bool, device="cuda"),
        "task": ["pick up the object"] * b,
        **{k: torch.rand(b, 3, side, side, device="cuda") for k in (cfg.model.encoder.get("image_keys") or [])},
    }
    times = []
    for _ in range(3):  # the first step allocates the optimizer state; the median of 3 is the step
        torch.cuda.synchronize()
        start = time.perf_counter()
        with torch.autocast("cuda", dtype=torch.bfloat16, enabled="bf16" in str(cfg.trainer.precision)):
            loss, _ = policy(batch)
        loss.backward()
        opt.step()
        opt.zero_grad(set_to_none=True)
        torch.cuda.synchronize()
        times.append(time.perf_counter() - start)
    est = estimate(cfg, params)
    report = {
        "model": cfg.model.name, "batch_size": b, "precision": str(cfg.trainer.precision), "params": params,
        "step_ms_median_of_3": 1000 * sorted(times)[1], "first_step_ms": 1000 * times[0],
        "peak_gib": torch.cuda.max_memory_allocated() / GiB, "estimate_gib": est.total_bytes / GiB,
        "device": torch.cuda.get_device_name(0), "loss": float(loss),
    }
    print(json.dumps(report))
    if out:
        with open(out, "a") as handle:
            handle.write(json.dumps(report) + "\n")
    return report


if __name__ == "__main__":
    main(sys.argv[1:])
