"""LightningModule around any dfx policy: logging, AdamW and warmup + cosine (SPEC §4.6)."""

from __future__ import annotations

import math

import lightning as L
import torch
from omegaconf import OmegaConf

from dfx.policies.base import masked_mean
from dfx.policies.factory import build_policy


def warmup_cosine(step: int, warmup_steps: int, total_steps: int, min_ratio: float) -> float:
    """Learning-rate factor: linear warm-up to 1, then cosine down to ``min_ratio`` at ``total_steps``."""
    if step < warmup_steps:
        return (step + 1) / warmup_steps
    progress = min(1.0, (step - warmup_steps) / max(1, total_steps - warmup_steps))
    return min_ratio + (1 - min_ratio) * 0.5 * (1 + math.cos(math.pi * progress))


class PolicyModule(L.LightningModule):
    """Holds the policy built from the run's resolved config (saved in every checkpoint)."""

    def __init__(self, cfg: dict):
        super().__init__()
        self.save_hyperparameters({"cfg": cfg})
        self.cfg = OmegaConf.create(cfg)
        self.policy = build_policy(self.cfg)

    def training_step(self, batch: dict, batch_idx: int) -> torch.Tensor:
        loss, logs = self.policy(batch)
        self.log_dict({f"train/{k}": v for k, v in logs.items()}, batch_size=len(batch["task"]))
        return loss

    def validation_step(self, batch: dict, batch_idx: int) -> None:
        n = len(batch["task"])
        # Validation must not move the training noise stream (a resumed run would then drift from an
        # uninterrupted one), and a fixed seed per batch makes val/loss comparable across evaluations.
        devices = [self.device.index or 0] if self.device.type == "cuda" else []
        with torch.random.fork_rng(devices=devices):
            torch.manual_seed(batch_idx)
            loss, _ = self.policy(batch)
        # Sampled chunks with fixed noise: how far generated actions are from the demonstrations.
        generator = torch.Generator().manual_seed(batch_idx)
        images = {k: batch[k] for k in self.policy.image_keys if k in batch}
        pred = self.policy.predict_chunk(batch["observation.state"], batch["task"], generator=generator, images=images)
        valid = ~batch["action_is_pad"]
        mse = masked_mean((pred - batch["action"]) ** 2, valid[..., None])
        self.log_dict({"val/loss": loss, "val/action_mse": mse}, batch_size=n)

    def configure_optimizers(self):
        optimizer, schedule = make_optimizer(
            self.parameters(), self.cfg.optim, self.trainer.max_steps, str(self.trainer.precision)
        )
        return {"optimizer": optimizer, "lr_scheduler": {"scheduler": schedule, "interval": "step"}}


def use_fused(setting, precision: str) -> bool:
    """``optim.fused``: true | false | auto (fused unless mixed precision, where Lightning refuses gradient
    clipping with an optimizer that unscales its own gradients)."""
    if setting == "auto":
        return "mixed" not in precision
    if setting in (True, False):
        return setting
    raise ValueError(f"optim.fused={setting!r} must be true, false or auto")


def make_optimizer(parameters, o, total_steps: int, precision: str = "32-true"):
    """``optim.optimizer`` (AdamW, a partial instantiated over ``parameters``) and its per-step warm-up +
    cosine schedule (SPEC §4.6) from the run's ``optim`` config.

    ``fused`` runs AdamW's update as one kernel: the same update, rounded differently in the last bit,
    ~6× faster (df_small: 40 → 6 ms per step on one CPU thread). Runs from before it existed read as
    ``optim.fused=false``, which reproduces them exactly.
    """
    from hydra.utils import instantiate

    fused = use_fused(o.get("fused", False), precision) or None
    optimizer = instantiate(o.optimizer, _convert_="all")(parameters, fused=fused)
    min_ratio = o.min_lr / o.optimizer.lr
    schedule = torch.optim.lr_scheduler.LambdaLR(
        optimizer, lambda step: warmup_cosine(step, o.warmup_steps, total_steps, min_ratio)
    )
    return optimizer, schedule
