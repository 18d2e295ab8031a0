"""Where inference time goes: per-operator CPU (and CUDA) time of DF@2 and FM@2 (torch.profiler)."""

from __future__ import annotations

import torch


def profile_passes(df, fm, state, tasks, context, device, calls: int = 20) -> str:
    """Where the time goes: per-pass and per-operator CPU time of DF@2 and FM@2 (torch.profiler)."""
    from torch.profiler import ProfilerActivity, profile

    with torch.inference_mode():
        ctx_df = context if context is not None else df.encode(state, tasks)
        ctx_fm = context if context is not None else fm.encode(state, tasks)
        activities = [ProfilerActivity.CPU] + ([ProfilerActivity.CUDA] if device.type == "cuda" else [])
        out = []
        for name, policy, ctx, nfe in (("DF@2", df, ctx_df, 2), ("FM@2", fm, ctx_fm, 2)):
            for _ in range(3):
                policy.sample(ctx, nfe=nfe)
            with profile(activities=activities) as prof:
                for _ in range(calls):
                    policy.sample(ctx, nfe=nfe)
            out.append(f"--- {name}, {calls} calls ---")
            out.append(prof.key_averages().table(sort_by="self_cpu_time_total", row_limit=14))
    return "\n".join(out)
