"""The timing harness: rows of (policy, NFE, optimisation setting), timed interleaved call by call.

Each optimisation is its own row so its effect shows: ``eager`` (no_grad, context keys/values
recomputed in every pass), ``+kv_cache``, ``+inference_mode``, optionally ``+compile``, and on CUDA
``+bf16`` and ``+cuda_graphs``. Action latency = the expert only; end-to-end = encoder + expert.
"""

from __future__ import annotations

import contextlib
import copy
import resource
import time
from dataclasses import dataclass

import numpy as np
import torch

from dfx.methods import short_label
from dfx.models.context import LayerwiseContext
from dfx.policies.parameters import parameter_report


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
        report = parameter_report(c.policy)
        a50, a95 = percentiles(action[id(c)])
        e50, e95 = percentiles(full[id(c)]) if e2e and not c.setting.cuda_graphs else (float("nan"),) * 2
        rows.append(
            {
                "method": short_label(c.policy.method),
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
