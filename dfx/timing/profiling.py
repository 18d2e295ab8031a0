"""Where inference time goes: per-operator CPU (and CUDA) time of DF@2 and FM@2 (torch.profiler)."""

from __future__ import annotations

import torch

from dfx.timing.harness import Timer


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


def pass_times(df, fm, state_dim: int, batch_sizes, calls: int, warmup: int, device) -> str:
    """Median wall time of each single pass at each batch size, interleaved call by call: DF's discrete
    pass (H·D tokens), DF's continuous pass (H tokens) and one baseline step (H tokens). On a device that
    is compute-bound the discrete pass costs about H·D / H times a continuous one, so DF@2 is not the
    cost of two baseline steps there."""
    import statistics
    from functools import partial

    timer = Timer(device)
    tasks = "pick up the puck and place it at the goal"
    lines = [
        f"| batch | DF discrete pass ({df.num_tokens} tokens) | DF continuous pass ({df.horizon} tokens) | "
        f"baseline step ({df.horizon} tokens) | discrete / baseline step |",
        "|---|---|---|---|---|",
    ]
    for b in batch_sizes:
        state = torch.randn(b, state_dim, device=device)
        with torch.inference_mode():
            ctx_df, ctx_fm = df.encode(state, [tasks] * b), fm.encode(state, [tasks] * b)
            kv_df, kv_fm = df.model.precompute_context(ctx_df), fm.model.precompute_context(ctx_fm)
            eps = df.noise(b, device, None)
            ones = torch.ones(b, device=device)
            passes = (  # the passes DF.sample and the baseline's Euler loop run, one each
                partial(df._predict_tokens, ctx_df, eps, kv_df),
                partial(df._continuous_step, ctx_df, eps, None, kv_df),
                partial(fm.model, ctx_fm, eps, ones, kv_fm),
            )
            ms = [[] for _ in passes]
            for i in range(warmup + calls):
                for times, run in zip(ms, passes):
                    elapsed = timer(run)
                    if i >= warmup:
                        times.append(elapsed)
        med = [statistics.median(t) for t in ms]
        lines.append(f"| {b} | {med[0]:.2f} | {med[1]:.2f} | {med[2]:.2f} | {med[0] / med[2]:.2f} |")
    return "\n".join(lines)
