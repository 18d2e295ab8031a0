"""``python -m dfx.bench model=df_small [ckpt=...] [out=DIR]``: inference latency in the paper's Table 5 shape.

DF (2 NFE) and the flow-matching baseline at NFE 10/4/2 of the same scale run in one process,
interleaved call by call, at batch 1 after warm-up. Each optimisation is its own row so its effect
shows: ``eager`` (no_grad, context keys/values recomputed in every pass), ``+kv_cache`` (each
layer's context keys/values computed once per call and reused by every pass), ``+inference_mode``,
and optionally ``+compile`` (torch.compile), and on CUDA ``+bf16`` and ``+cuda_graphs``.
Action latency = the expert only (context given); end-to-end = observation encoder + expert.
"""

from __future__ import annotations

import contextlib
import copy
import csv
import json
import resource
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from dfx.config import CONF_DIR, PROJECT_DIR, quote_paths
from dfx.errors import ConfigError, report_errors
from dfx.models.context import LayerwiseContext
from dfx.policies.lerobot_peer import PEERS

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


@dataclass
class Setting:
    label: str
    cache: bool = True
    inference_mode: bool = True
    compile: bool = False
    bf16: bool = False
    cuda_graphs: bool = False


def settings_for(device: torch.device, compile_: bool, bf16: bool, cuda_graphs: bool) -> list[Setting]:
    rows = [
        Setting("eager", cache=False, inference_mode=False),
        Setting("+kv_cache", inference_mode=False),
        Setting("+inference_mode"),
    ]
    if compile_:
        rows.append(Setting("+compile", compile=True))
    if device.type == "cuda" and bf16:
        rows.append(Setting("+bf16", bf16=True))
        if cuda_graphs:
            rows.append(Setting("+bf16+cuda_graphs", bf16=True, cuda_graphs=True))
    return rows


class Timer:
    """Wall time of one call: CUDA events with synchronisation on GPU, perf_counter on CPU."""

    def __init__(self, device: torch.device):
        self.cuda = device.type == "cuda"

    def __call__(self, fn) -> float:
        if self.cuda:
            start, end = torch.cuda.Event(enable_timing=True), torch.cuda.Event(enable_timing=True)
            torch.cuda.synchronize()
            start.record()
            fn()
            end.record()
            torch.cuda.synchronize()
            return start.elapsed_time(end)
        start = time.perf_counter()
        fn()
        return 1000 * (time.perf_counter() - start)


class Case:
    """One (policy, NFE, setting) row: callables for the expert alone and for encoder + expert."""

    def __init__(self, policy, nfe: int, setting: Setting, state, tasks, context: LayerwiseContext | None):
        self.policy, self.nfe, self.setting = policy, nfe, setting
        self.state, self.tasks = state, tasks
        self.context = context if context is not None else self._encode()
        if setting.compile:  # a private copy, so the other rows keep the eager model
            self.policy = policy = copy.deepcopy(policy)
            policy.model.forward = torch.compile(policy.model.forward, dynamic=False)
        self.sample = policy.sample
        self.graph = None

    def _grad_mode(self):
        return torch.inference_mode() if self.setting.inference_mode else torch.no_grad()

    def _autocast(self):
        if self.setting.bf16:
            return torch.autocast("cuda", dtype=torch.bfloat16)
        return contextlib.nullcontext()

    def _encode(self):
        with torch.no_grad():
            return self.policy.encode(self.state, self.tasks)

    def action(self):
        if self.setting.cuda_graphs:
            return self._graph_replay()
        with self._grad_mode(), self._autocast():
            return self.sample(self.context, nfe=self.nfe, use_cache=self.setting.cache)["actions"]

    def e2e(self):
        with self._grad_mode(), self._autocast():
            context = self.policy.encode(self.state, self.tasks)
            return self.sample(context, nfe=self.nfe, use_cache=self.setting.cache)["actions"]

    def _graph_replay(self):
        if self.graph is None:  # capture once, with static inputs (the context tensors)
            stream = torch.cuda.Stream()
            stream.wait_stream(torch.cuda.current_stream())
            with torch.cuda.stream(stream), torch.no_grad(), self._autocast():
                for _ in range(3):
                    self.sample(self.context, nfe=self.nfe)
            torch.cuda.current_stream().wait_stream(stream)
            self.graph = torch.cuda.CUDAGraph()
            with torch.cuda.graph(self.graph), torch.no_grad(), self._autocast():
                self.out = self.sample(self.context, nfe=self.nfe)["actions"]
        self.graph.replay()
        return self.out


def peak_memory_mb(case: Case, device: torch.device) -> float:
    """CUDA: peak allocated during this row's calls. CPU: the process's peak resident set (all rows)."""
    if device.type == "cuda":
        torch.cuda.synchronize()
        torch.cuda.reset_peak_memory_stats()
        for _ in range(3):
            case.e2e()
        torch.cuda.synchronize()
        return torch.cuda.max_memory_allocated() / 2**20
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def percentiles(values: list[float]) -> tuple[float, float]:
    return float(np.percentile(values, 50)), float(np.percentile(values, 95))


def run_bench(cases: list[Case], device, calls: int, warmup: int, e2e: bool = True) -> list[dict]:
    timer = Timer(device)
    action = {id(c): [] for c in cases}
    full = {id(c): [] for c in cases}
    for i in range(warmup + calls):
        for c in cases:  # interleaved: every row sees the same machine state
            a = timer(c.action)
            f = timer(c.e2e) if e2e and not c.setting.cuda_graphs else float("nan")
            if i >= warmup:
                action[id(c)].append(a)
                full[id(c)].append(f)
    rows = []
    for c in cases:
        from dfx.policies.parameters import parameter_report

        report = parameter_report(c.policy)
        a50, a95 = percentiles(action[id(c)])
        e50, e95 = percentiles(full[id(c)]) if e2e and not c.setting.cuda_graphs else (float("nan"),) * 2
        rows.append(
            {
                "method": "DF" if c.policy.method == "df" else "FM",
                "nfe": c.nfe,
                "setting": c.setting.label,
                "action_p50_ms": a50,
                "action_p95_ms": a95,
                "e2e_p50_ms": e50,
                "e2e_p95_ms": e95,
                "peak_mem_mb": peak_memory_mb(c, device),
                "params_total": report["total"],
                "params_per_path": report.get("continuous_path", report.get("path")),
            }
        )
    return rows


def markdown(rows: list[dict], header: str) -> str:
    lines = [
        header,
        "",
        "| method | NFE | setting | action P50 | action P95 | e2e P50 | e2e P95 | peak MB | params | per path |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(
            f"| {r['method']} | {r['nfe']} | {r['setting']} | {r['action_p50_ms']:.2f} | "
            f"{r['action_p95_ms']:.2f} | {r['e2e_p50_ms']:.2f} | {r['e2e_p95_ms']:.2f} | "
            f"{r['peak_mem_mb']:.0f} | {r['params_total'] / 1e6:.2f}M | {r['params_per_path'] / 1e6:.2f}M |"
        )
    return "\n".join(lines)


def ratios(rows: list[dict], setting: str) -> str:
    lat = {(r["method"], r["nfe"]): r["action_p50_ms"] for r in rows if r["setting"] == setting}
    df = lat.get(("DF", 2))
    parts = [f"DF@2 / FM@{n} = {df / lat[('FM', n)]:.2f}" for n in (10, 4, 2) if df and ("FM", n) in lat]
    return f"action-latency ratios ({setting}): " + ", ".join(parts)


def build_pair(cfg, device):
    """DF and baseline policies of the same scale (random weights, or the given checkpoints)."""
    from hydra import compose

    from dfx.policies.checkpoint import load_policy
    from dfx.policies.factory import build_policy

    name = cfg.model.name
    twin = name.replace("df_", "fm_") if name.startswith("df_") else name.replace("fm_", "df_")
    other = compose(config_name="bench", overrides=[*cfg.bench_overrides, f"model={twin}"])
    policies = {}
    for c in (cfg, other):
        ckpt = cfg.ckpt if c.model.method == "df" else cfg.baseline_ckpt
        policy = load_policy(ckpt)[0] if ckpt else build_policy(c)
        if not ckpt:
            policy.state_normalizer.fit(torch.stack([-torch.ones(c.task.state_dim), torch.ones(c.task.state_dim)]))
            policy.action_normalizer.fit(torch.stack([-torch.ones(c.task.action_dim), torch.ones(c.task.action_dim)]))
        policies[c.model.method] = policy.to(device).eval()
    return policies["df"], policies["fm"]


@report_errors
def main(argv: list[str] | None = None) -> None:
    from hydra import compose, initialize_config_dir
    from omegaconf import open_dict

    from dfx.threads import choose_threads

    print(f"[dfx.bench] {choose_threads(apply=True)[1]}", flush=True)  # before any torch work
    overrides = quote_paths(list(sys.argv[1:] if argv is None else argv))
    with initialize_config_dir(config_dir=CONF_DIR, version_base="1.3"):
        cfg = compose(config_name="bench", overrides=overrides)
        with open_dict(cfg):
            cfg.bench_overrides = [o for o in overrides if not o.startswith("model=")]
        device = torch.device(
            "cuda"
            if cfg.device == "auto" and torch.cuda.is_available()
            else "cpu"
            if cfg.device == "auto"
            else cfg.device
        )
        if cfg.mode == "train":
            return train_bench(cfg)
        if cfg.mode != "latency":
            raise ConfigError(f"mode={cfg.mode!r} is not one of latency, train")
        if cfg.model.method in PEERS:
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
        print(profile_passes(df, fm, state, tasks, context, device))
    print(f"wrote {out / 'bench.csv'} and {out / 'bench.md'}")


def peer_bench(cfg, device) -> None:
    """A LeRobot peer (model=lerobot_*) next to DF@2 of df_small: whole-chunk calls at batch 1 (end to end),
    interleaved, each NFE setting the peer evaluates."""
    from hydra import compose

    from dfx.policies.factory import build_policy, task_instructions

    torch.manual_seed(0)
    df_cfg = compose(config_name="bench", overrides=[*cfg.bench_overrides, "model=df_small"])
    state = torch.randn(1, cfg.task.state_dim, device=device)
    tasks = task_instructions(cfg.task)[:1]
    calls = []
    for c, nfes in ((cfg, list(cfg.model.eval_nfe)), (df_cfg, [2])):
        policy = build_policy(c)
        policy.fit_normalizers(-torch.ones(2, c.task.state_dim), torch.ones(2, c.task.action_dim))
        policy = policy.to(device).eval()
        for n in nfes:
            g = torch.Generator().manual_seed(0)
            calls.append((c.model.name, n, policy, lambda p=policy, n=n, g=g: p.predict_chunk(state, tasks, n, g)))
    timer, times = Timer(device), {i: [] for i in range(len(calls))}
    for i in range(cfg.warmup + cfg.calls):
        for j, (*_, fn) in enumerate(calls):
            t = timer(fn)
            if i >= cfg.warmup:
                times[j].append(t)
    from dfx.policies.parameters import parameter_report

    where = torch.cuda.get_device_name(device) if device.type == "cuda" else f"CPU, {torch.get_num_threads()} threads"
    lines = [f"### End-to-end latency, model={cfg.model.name} vs DF@2 (df_small), batch 1, {cfg.calls} calls "
             f"after {cfg.warmup} warm-up, interleaved ({where}; ms)", "",
             "| model | NFE | P50 | P95 | params |", "|---|---|---|---|---|"]
    for j, (name, n, policy, _) in enumerate(calls):
        p50, p95 = percentiles(times[j])
        lines.append(f"| {name} | {n} | {p50:.2f} | {p95:.2f} | {parameter_report(policy)['total'] / 1e6:.2f}M |")
    text = "\n".join(lines) + "\n"
    out = Path(cfg.out) if cfg.out else Path(PROJECT_DIR) / "outputs" / "bench" / cfg.model.name
    out.mkdir(parents=True, exist_ok=True)
    (out / "bench.md").write_text(text)
    print(text)
    print(f"wrote {out / 'bench.md'}")


def train_bench(cfg) -> None:
    """Training step time: dfx's Lightning loop vs a bare loop (dfx.training.throughput)."""
    from dfx.training.run import dataset_root
    from dfx.training.throughput import measure, report

    result = measure(cfg, dataset_root(cfg), cfg.train_steps, cfg.train_rounds, cfg.train_skip)
    text = report(cfg, result, torch.get_num_threads()) + "\n"
    out = Path(cfg.out) if cfg.out else Path(PROJECT_DIR) / "outputs" / "bench" / f"train-{cfg.model.name}"
    out.mkdir(parents=True, exist_ok=True)
    (out / "train_bench.md").write_text(text)
    (out / "train_bench.json").write_text(json.dumps(result, indent=2))
    print(text)
    print(f"wrote {out / 'train_bench.md'} and {out / 'train_bench.json'}")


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


if __name__ == "__main__":
    main()
