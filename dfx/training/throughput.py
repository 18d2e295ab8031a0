"""Training throughput: dfx's Lightning step next to a bare PyTorch loop over the same work.

``python -m dfx.bench mode=train model=df_small`` times both on one policy configuration, one
optimizer recipe (AdamW + warm-up/cosine, gradient clipping) and one batch stream, in alternating
blocks so that both see the same machine state. A step is everything between two consecutive
batches: data, forward, backward, clipping, optimizer and scheduler, and for Lightning its loop,
logging and dfx's callbacks (the real trainer of ``dfx.train``, only without validation and
intermediate checkpoints inside the timed window). The difference is the framework's overhead.
"""

from __future__ import annotations

import copy
import logging
import statistics
import tempfile
import time
from pathlib import Path

import lightning as L
import torch
from omegaconf import DictConfig, open_dict

from dfx.report.render import markdown_table
from dfx.training.module import make_optimizer
from dfx.training.run import make_callbacks, make_datamodule, make_module, make_trainer, quiet_lightning


class BatchClock(L.Callback):
    """Time between consecutive training batches (the whole step, data included)."""

    def __init__(self):
        self.starts: list[float] = []

    def on_train_batch_start(self, trainer, pl_module, batch, batch_idx) -> None:
        self.starts.append(time.perf_counter())

    def on_train_end(self, trainer, pl_module) -> None:
        self.starts.append(time.perf_counter())

    def step_ms(self) -> list[float]:
        return [1000 * (b - a) for a, b in zip(self.starts, self.starts[1:])]


def block_config(cfg: DictConfig, steps: int) -> DictConfig:
    """The run's config for one timed block: ``steps`` steps, no validation or checkpoint inside it."""
    cfg = copy.deepcopy(cfg)
    with open_dict(cfg):
        cfg.trainer.max_steps = steps
        cfg.trainer.val_check_interval = steps + 1
        cfg.trainer.limit_val_batches = 0
        cfg.callbacks.checkpoint.every_n_train_steps = steps + 1
        cfg.trainer.enable_progress_bar = False
        cfg.trainer.log_every_n_steps = min(cfg.trainer.log_every_n_steps, steps)
    return cfg


def lightning_block(cfg: DictConfig, data, module) -> list[float]:
    """``cfg.trainer.max_steps`` steps of dfx's own trainer (make_trainer, its callbacks and logger)."""
    clock = BatchClock()
    quiet_lightning()
    logging.getLogger("lightning.pytorch").setLevel(logging.WARNING)  # no "GPU available" lines per block
    with tempfile.TemporaryDirectory(prefix="dfx-bench-") as run_dir:
        trainer = make_trainer(cfg, Path(run_dir), [clock, *make_callbacks(cfg, Path(run_dir)).values()])
        trainer.fit(module, datamodule=data)
    return clock.step_ms()


def bare_block(cfg: DictConfig, data, policy: torch.nn.Module) -> list[float]:
    """The same steps as a plain loop: batch → loss → backward → clip → AdamW → schedule."""
    t = cfg.trainer
    optimizer, schedule = make_optimizer(policy.parameters(), cfg.optim, t.max_steps, str(t.precision))
    policy.train()
    times = []
    batches = iter(data.train_dataloader())
    bf16 = str(t.precision).startswith("bf16")  # Lightning's bf16-mixed is this autocast
    for _ in range(t.max_steps):
        start = time.perf_counter()
        batch = next(batches)
        with torch.autocast(t.accelerator if t.accelerator != "auto" else "cpu", dtype=torch.bfloat16, enabled=bf16):
            loss, _ = policy(batch)
        loss.backward()
        if t.gradient_clip_val:
            torch.nn.utils.clip_grad_norm_(policy.parameters(), t.gradient_clip_val)
        optimizer.step()
        schedule.step()
        optimizer.zero_grad(set_to_none=True)
        times.append(1000 * (time.perf_counter() - start))
    return times


def summary(times: list[float]) -> dict:
    q = statistics.quantiles(times, n=10)
    return {"median_ms": statistics.median(times), "p10_ms": q[0], "p90_ms": q[-1], "steps": len(times)}


def measure(cfg: DictConfig, root: Path, steps: int, rounds: int, skip: int) -> dict:
    """Alternate ``rounds`` Lightning and bare blocks of ``steps`` steps; drop each block's first ``skip``."""
    if steps <= skip + 1:
        raise ValueError(f"train_steps={steps} must exceed train_skip={skip} + 1 (the warm-up steps dropped per block)")
    cfg = block_config(cfg, steps)
    L.seed_everything(cfg.seed, verbose=False)
    data = make_datamodule(cfg, root)
    module = make_module(cfg, data)
    bare_policy = copy.deepcopy(module.policy)  # same weights and normalizers, outside Lightning
    timed = {"lightning": [], "bare": []}
    for _ in range(rounds):
        timed["lightning"] += lightning_block(cfg, data, module)[skip:]
        timed["bare"] += bare_block(cfg, data, bare_policy)[skip:]
    out = {name: summary(times) for name, times in timed.items()}
    out["overhead"] = out["lightning"]["median_ms"] / out["bare"]["median_ms"] - 1
    return out


def report(cfg: DictConfig, result: dict, threads: int) -> str:
    stats = ("median_ms", "p10_ms", "p90_ms")
    cells = [[name, *(f"{result[name][k]:.1f}" for k in stats)] for name in ("lightning", "bare")]
    return (
        f"### Training step, model={cfg.model.name}, task={cfg.task.name}, batch {cfg.data.batch_size}, "
        f"precision {cfg.trainer.precision} ({threads} threads; ms per step, {result['bare']['steps']} timed "
        "steps each, alternating blocks)\n\n"
        + markdown_table(["loop", "median", "P10", "P90"], cells)
        + f"\n\n- Lightning overhead over the bare loop: {100 * result['overhead']:+.1f}% (medians)"
    )
