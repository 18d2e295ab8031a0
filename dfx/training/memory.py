"""How much memory a training run needs, per device, before anything is built (issue: paper-scale
presets on a machine that cannot hold them end in ``can't allocate memory`` after minutes).

An estimate, not a measurement: weights, gradients and AdamW's two moments per parameter (sharded
over the devices under FSDP, replicated otherwise), plus activations kept for the backward pass at
the batch size, ~34 bytes per token and hidden unit per layer at 16-bit precision (Korthikanti et
al., 2022; twice that in fp32) for the VLM's and the expert's layers. ``make gpu-check`` measures the
real peak to compare against.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

from dfx.errors import ConfigError
from dfx.methods import method
from dfx.policies.parameters import meta_policy, parameter_report

GiB = 1024**3
HEADROOM = 0.9  # the run may use this share of the machine or device; the rest is the OS, CUDA context...


@dataclass
class MemoryEstimate:
    devices: int
    sharded: bool
    params: int
    state_bytes: float        # per device: weights + gradients + optimizer moments
    activation_bytes: float   # per device
    precision: str

    @property
    def total_bytes(self) -> float:
        return self.state_bytes + self.activation_bytes

    def describe(self) -> str:
        shard = f", sharded over {self.devices} devices" if self.sharded else ""
        per = "per device" if self.devices > 1 else "in all"
        return (f"~{self.total_bytes / GiB:.1f} GiB {per} ({self.params / 1e6:,.1f}M parameters: weights, gradients "
                f"and AdamW state {self.state_bytes / GiB:.1f} GiB{shard}; activations at the batch size "
                f"{self.activation_bytes / GiB:.1f} GiB; {self.precision})")


def bytes_per_parameter(precision: str) -> tuple[float, float, float]:
    """(weights, gradients, AdamW moments) bytes per trainable parameter under Lightning's precision."""
    if precision in ("bf16-true", "16-true"):
        return 2, 2, 4
    return 4, 4, 8  # 32-true, and *-mixed (fp32 master weights; autocast only changes activations)


def layer_tokens(cfg) -> list[tuple[int, int, int]]:
    """(layers, tokens per sample, hidden width) of each stack the backward pass keeps activations of."""
    m = cfg.model
    horizon, action_dim = cfg.data.horizon, cfg.task.action_dim

    repeats = int(m.get("repeats", 1) or 1)
    paths = method(m.method).paths
    # a second path (DF's discrete one) reads one token per scalar (H·D) besides the H continuous ones
    expert_tokens = (horizon * action_dim + horizon) if paths == 2 else horizon
    stacks = [(int(m.depth) * paths, expert_tokens * repeats, int(m.dim))]
    enc = m.get("encoder") or {}
    if enc.get("type") == "vlm":
        vlm = enc.vlm.config
        images = len(enc.get("image_keys") or [])
        patches = int(enc.get("max_pixels") or 50176) // (14 * 14) // 4  # Qwen2.5-VL: 14 px patches, 2x2 merge
        text = int(vlm.text_config.num_hidden_layers), patches * images + 64, int(vlm.text_config.hidden_size)
        vision = int(vlm.vision_config.depth), patches * 4 * images, int(vlm.vision_config.hidden_size)
        if not enc.get("freeze", False):
            stacks += [text, vision]
    return stacks


def estimate(cfg, params: int) -> MemoryEstimate:
    t = cfg.trainer
    devices = int(t.get("devices", 1) or 1) * int(t.get("num_nodes", 1) or 1)
    sharded = "fsdp" in str(t.get("strategy", "")) and devices > 1
    precision = str(t.get("precision", "32-true"))
    w, g, o = bytes_per_parameter(precision)
    state = params * (w + g + o) / (devices if sharded else 1)
    per_token = 34 if ("16" in precision) else 68
    act = sum(layers * tokens * width * per_token for layers, tokens, width in layer_tokens(cfg))
    activation = act * int(cfg.data.batch_size) / devices  # the global batch is split over the devices
    return MemoryEstimate(devices, sharded, params, state, activation, precision)


def available_bytes(cfg) -> tuple[float, str]:
    """(bytes one device may use, what that is): the GPU's memory under a GPU trainer, else the machine's
    available memory. ``DFX_MEMORY_LIMIT_GB`` replaces the measured figure (tests, shared machines)."""
    limit = os.environ.get("DFX_MEMORY_LIMIT_GB")
    if limit:
        return float(limit) * GiB, f"DFX_MEMORY_LIMIT_GB={limit}"
    if str(cfg.trainer.get("accelerator", "cpu")) in ("gpu", "cuda"):
        import torch

        if not torch.cuda.is_available():
            return 0.0, "no CUDA device on this machine"
        props = torch.cuda.get_device_properties(0)
        return float(props.total_memory), f"{props.name}, {props.total_memory / GiB:.0f} GiB"
    with open("/proc/meminfo") as handle:
        info = {line.split(":")[0]: int(line.split()[1]) * 1024 for line in handle}
    avail = info.get("MemAvailable", info.get("MemTotal", 0))
    return float(avail), f"this machine's available memory, {avail / GiB:.0f} GiB"


def check_fits(cfg, policy=None) -> MemoryEstimate | None:
    """Refuse, in one line, a run whose estimate exceeds the machine or device (None for LeRobot peers
    and methods without a DiT preset, which count themselves). ``policy``: ``cfg``'s policy on the meta
    device if the caller has built it (dfx.train's contract check), else built here."""
    if not method(cfg.model.method).dit:  # LeRobot peers and plugins without a DiT preset
        return None
    est = estimate(cfg, parameter_report(policy if policy is not None else meta_policy(cfg))["total"])
    avail, what = available_bytes(cfg)
    if est.total_bytes > HEADROOM * avail:
        advice = ("a smaller preset (model=df_small or df_base on a CPU)" if avail < 64 * GiB or "CUDA" in what
                  else "a smaller preset")
        if str(cfg.trainer.get("accelerator", "cpu")) == "cpu":
            advice = f"trainer=gpu (one GPU, bf16) or trainer=fsdp trainer.devices=N on a GPU machine, or {advice}"
        else:
            advice = f"trainer=fsdp with more trainer.devices, a smaller data.batch_size, or {advice}"
        raise ConfigError(
            f"model={cfg.model.name} needs {est.describe()}, more than {what}: use {advice} "
            "(python -m dfx.params model=... trainer=... prints the estimate)"
        )
    return est
