"""``python -m dfx.bench model=df_small [ckpt=...] [out=DIR]``: inference latency in the paper's Table 5 shape.

DF (2 NFE) and the flow-matching baseline at NFE 10/4/2 of the same scale run in one process,
interleaved call by call, at batch 1 after warm-up. Each optimisation is its own row so its effect
shows: ``eager`` (no_grad, context keys/values recomputed in every pass), ``+kv_cache`` (each
layer's context keys/values computed once per call and reused by every pass), ``+inference_mode``,
and optionally ``+compile`` (torch.compile), and on CUDA ``+bf16`` and ``+cuda_graphs``.
Action latency = the expert only (context given); end-to-end = observation encoder + expert.
"""

from __future__ import annotations

import csv
import json
import sys
from pathlib import Path

import torch

from dfx.cli.compose import compose_cli, compose_config
from dfx.config import PROJECT_DIR, checked_nfes, to_plain
from dfx.errors import ConfigError, report_errors
from dfx.methods import method
from dfx.models.context import LayerwiseContext
from dfx.report.render import markdown_table
from dfx.threads import choose_threads
from dfx.timing.harness import Case, Timer, percentiles, run_bench, settings_for
from dfx.timing.twins import build_pair

COLUMNS = [
    "method",
    "nfe",
    "action_p50_ms",
    "action_p95_ms",
    "e2e_p50_ms",
    "e2e_p95_ms",
    "peak_mem_mb",
    "params_total",
    "params_per_path",
]


def markdown(rows: list[dict], header: str) -> str:
    head = ["method", "NFE", "setting", "action P50", "action P95", "e2e P50", "e2e P95", "peak MB", "params",
            "per path"]
    cells = [
        [r["method"], str(r["nfe"]), r["setting"], f"{r['action_p50_ms']:.2f}", f"{r['action_p95_ms']:.2f}",
         f"{r['e2e_p50_ms']:.2f}", f"{r['e2e_p95_ms']:.2f}", f"{r['peak_mem_mb']:.0f}",
         f"{r['params_total'] / 1e6:.2f}M", f"{r['params_per_path'] / 1e6:.2f}M"]
        for r in rows
    ]
    return header + "\n\n" + markdown_table(head, cells)


def ratios(rows: list[dict], setting: str) -> str:
    lat = {(r["method"], r["nfe"]): r["action_p50_ms"] for r in rows if r["setting"] == setting}
    df = lat.get(("DF", 2))
    parts = [f"DF@2 / FM@{n} = {df / lat[('FM', n)]:.2f}" for n in (10, 4, 2) if df and ("FM", n) in lat]
    return f"action-latency ratios ({setting}): " + ", ".join(parts)


@report_errors
def main(argv: list[str] | None = None) -> None:
    from omegaconf import open_dict

    print(f"[dfx.bench] {choose_threads(apply=True)[1]}", flush=True)  # before any torch work
    args = list(sys.argv[1:] if argv is None else argv)
    cfg = compose_cli("bench", args)
    with open_dict(cfg):
        cfg.bench_overrides = [o for o in args if not o.startswith("model=")]
    device = torch.device(
        "cuda"
        if cfg.device == "auto" and torch.cuda.is_available()
        else "cpu"
        if cfg.device == "auto"
        else cfg.device
    )
    if cfg.mode == "train":
        return train_bench(cfg)
    if cfg.mode == "passes":
        return passes_bench(cfg, device)
    if cfg.mode == "calls":
        return calls_bench(cfg, device, list(cfg.models), "each model at each NFE it evaluates",
                           only=to_plain(cfg.calls_nfe))
    if cfg.mode in COSTS:
        return costs_bench(cfg)
    if cfg.mode != "latency":
        raise ConfigError(f"mode={cfg.mode!r} is not one of latency, train, passes, calls, {', '.join(COSTS)}")
    if method(cfg.model.method).peer:
        return peer_bench(cfg, device)
    torch.manual_seed(0)
    df, fm = build_pair(cfg, device)
    state = torch.randn(1, cfg.task.state_dim, device=device)
    tasks = ["pick up the puck and place it at the goal"]
    context = None
    if cfg.context == "random":  # a VLM-sized random context instead of dfx's encoder (paper-scale latency)
        layers = [torch.randn(1, cfg.context_tokens, cfg.context_dim, device=device) for _ in range(cfg.model.depth)]
        context = LayerwiseContext(layers, None)
    cases = []
    for setting in settings_for(device, cfg.compile, cfg.bf16, cfg.cuda_graphs):
        cases.append(Case(df, 2, setting, state, tasks, context))
        cases += [Case(fm, int(n), setting, state, tasks, context) for n in cfg.nfe]
    rows = run_bench(cases, device, cfg.calls, cfg.warmup, e2e=context is None)
    where = torch.cuda.get_device_name(device) if device.type == "cuda" else f"CPU, {torch.get_num_threads()} threads"
    header = (
        f"### Inference latency, model={cfg.model.name} vs its baseline, batch 1, {cfg.calls} calls "
        f"after {cfg.warmup} warm-up, interleaved ({where}; ms)"
    )
    table = markdown(rows, header)
    out = Path(cfg.out) if cfg.out else Path(PROJECT_DIR) / "outputs" / "bench" / cfg.model.name
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "bench.csv", "w", newline="") as f:  # method names the setting too: "DF (+kv_cache)"
        writer = csv.DictWriter(f, fieldnames=COLUMNS)
        writer.writeheader()
        writer.writerows({**{k: r[k] for k in COLUMNS}, "method": f"{r['method']} ({r['setting']})"} for r in rows)
    notes = [ratios(rows, s.label) for s in settings_for(device, cfg.compile, cfg.bf16, cfg.cuda_graphs)]
    if device.type == "cpu":
        notes.append("peak MB on CPU is the process's peak resident set (shared by all rows).")
    text = table + "\n\n" + "\n".join(f"- {n}" for n in notes) + "\n"
    (out / "bench.md").write_text(text)
    print(text)
    if cfg.profile:
        from dfx.timing.profiling import profile_passes

        print(profile_passes(df, fm, state, tasks, context, device))
    print(f"wrote {out / 'bench.csv'} and {out / 'bench.md'}")


def passes_bench(cfg, device) -> None:
    """``mode=passes``: one pass of each kind at each of ``batch_sizes`` (DF's discrete and continuous
    passes, one baseline step), so DF@2's cost can be read in baseline steps at a robot's batch (1) and
    at an evaluator's (50)."""
    from dfx.timing.profiling import pass_times

    if not method(cfg.model.method).df_knobs:
        raise ConfigError(f"mode=passes times Discrete Forcing's two passes: model={cfg.model.name} is not a DF model")
    if not cfg.batch_sizes or any(not isinstance(b, int) or b < 1 for b in cfg.batch_sizes):
        raise ConfigError(f"batch_sizes={list(cfg.batch_sizes)} must list positive integers, e.g. batch_sizes=[1,50]")
    torch.manual_seed(0)
    df, fm = build_pair(cfg, device)
    where = torch.cuda.get_device_name(device) if device.type == "cuda" else f"CPU, {torch.get_num_threads()} threads"
    print(f"### One pass each, model={cfg.model.name}, median of {cfg.calls} interleaved calls after {cfg.warmup} "
          f"warm-up, with the context's K/V cached ({where}; ms)\n")
    print(pass_times(df, fm, cfg.task.state_dim, list(cfg.batch_sizes), cfg.calls, cfg.warmup, device))


def peer_bench(cfg, device) -> None:
    """A LeRobot peer (model=lerobot_*) next to DF@2 of df_small: whole-chunk calls at batch 1."""
    calls_bench(cfg, device, [cfg.model.name, "df_small"], f"model={cfg.model.name} vs DF@2 (df_small)",
                only={"df_small": [2]})


def calls_bench(cfg, device, models: list[str], title: str, only: dict | None = None) -> dict:
    """Whole-chunk calls (observation encoder + expert) at batch 1, interleaved, of each model at each NFE
    it evaluates (``only``: a subset for some); writes bench.md and calls.json ``{model: {nfe: P50 ms}}``."""
    from dfx.policies.factory import build_policy, random_frames, task_instructions

    torch.manual_seed(0)
    state = torch.randn(1, cfg.task.state_dim, device=device)
    tasks = task_instructions(cfg.task)[:1]
    calls = []
    for name in models:
        c = compose_config("bench", [*cfg.bench_overrides, f"model={name}"])
        policy = build_policy(c)
        policy.fit_normalizers(-torch.ones(2, c.task.state_dim), torch.ones(2, c.task.action_dim))
        policy = policy.to(device).eval()
        images = random_frames(policy, c.task, 1, device)  # a pixel preset's camera frames, else none
        wanted = (only or {}).get(name)
        for n in checked_nfes(wanted, c.model.method, key=f"calls_nfe.{name}") if wanted else c.model.eval_nfe:
            g = torch.Generator().manual_seed(0)
            calls.append((name, int(n), policy,
                          lambda p=policy, n=n, g=g, i=images: p.predict_chunk(state, tasks, n, g, i)))
    timer, times = Timer(device), {i: [] for i in range(len(calls))}
    for i in range(cfg.warmup + cfg.calls):
        for j, (*_, fn) in enumerate(calls):
            t = timer(fn)
            if i >= cfg.warmup:
                times[j].append(t)
    from dfx.policies.parameters import parameter_report

    where = torch.cuda.get_device_name(device) if device.type == "cuda" else f"CPU, {torch.get_num_threads()} threads"
    cells, medians = [], {}
    for j, (name, n, policy, _) in enumerate(calls):
        p50, p95 = percentiles(times[j])
        medians.setdefault(name, {})[str(n)] = round(p50, 3)
        cells.append([name, str(n), f"{p50:.2f}", f"{p95:.2f}", f"{parameter_report(policy)['total'] / 1e6:.2f}M"])
    text = (
        f"### End-to-end latency, {title}, batch 1, {cfg.calls} calls after {cfg.warmup} warm-up, interleaved "
        f"({where}; ms)\n\n" + markdown_table(["model", "NFE", "P50", "P95", "params"], cells) + "\n"
    )
    out = Path(cfg.out) if cfg.out else Path(PROJECT_DIR) / "outputs" / "bench" / (
        cfg.model.name if cfg.mode == "latency" else cfg.mode)
    out.mkdir(parents=True, exist_ok=True)
    (out / "bench.md").write_text(text)
    (out / "calls.json").write_text(json.dumps({"where": where, "calls": cfg.calls, "p50_ms": medians}, indent=1)
                                    + "\n")
    print(text)
    print(f"wrote {out / 'bench.md'} and {out / 'calls.json'}")
    return medians


COSTS = ("pixels", "aloha_step", "libero_step")  # what a frame / a simulator step costs (dfx.timing.costs)


def costs_bench(cfg) -> dict:
    """``mode=pixels`` / ``aloha_step`` / ``libero_step``: the figures of :mod:`dfx.timing.costs`, printed and
    written to ``<out>/<mode>.json``."""
    from dfx.timing import costs

    if cfg.mode == "pixels":
        result = costs.pixel_costs(frames=cfg.calls, train_steps=cfg.pixel_train_steps, calls=cfg.calls,
                                   batch=cfg.pixel_batch, episodes=cfg.pixel_episodes, max_steps=cfg.pixel_max_steps,
                                   warmup=cfg.warmup)
        lines = costs.pixel_lines(result)
    elif cfg.mode == "aloha_step":
        result = costs.aloha_step_costs(steps=cfg.calls, warmup=cfg.warmup)
        lines = costs.aloha_lines(result)
    else:
        result = costs.libero_step_costs(steps=cfg.calls, warmup=cfg.warmup)
        lines = costs.libero_lines(result)
    where = f"CPU, {torch.get_num_threads()} threads"
    out = Path(cfg.out) if cfg.out else Path(PROJECT_DIR) / "outputs" / "bench" / cfg.mode
    out.mkdir(parents=True, exist_ok=True)
    (out / f"{cfg.mode}.json").write_text(json.dumps({"where": where, **result}, indent=1) + "\n")
    print(f"### {cfg.mode} ({where}; medians)\n\n" + "\n".join(lines))
    print(f"wrote {out / f'{cfg.mode}.json'}")
    return result


def train_bench(cfg) -> None:
    """Training step time: dfx's Lightning loop vs a bare loop (dfx.training.throughput)."""
    from dfx.data.root import dataset_root
    from dfx.training.throughput import measure, report

    result = measure(cfg, dataset_root(cfg), cfg.train_steps, cfg.train_rounds, cfg.train_skip)
    text = report(cfg, result, torch.get_num_threads()) + "\n"
    out = Path(cfg.out) if cfg.out else Path(PROJECT_DIR) / "outputs" / "bench" / f"train-{cfg.model.name}"
    out.mkdir(parents=True, exist_ok=True)
    (out / "train_bench.md").write_text(text)
    (out / "train_bench.json").write_text(json.dumps(result, indent=2))
    print(text)
    print(f"wrote {out / 'train_bench.md'} and {out / 'train_bench.json'}")

