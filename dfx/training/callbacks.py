"""Small Lightning callbacks dfx needs beyond Lightning's own."""

from __future__ import annotations

import logging
import statistics
import time

import lightning as L
from lightning.pytorch.callbacks import TQDMProgressBar

log = logging.getLogger("dfx.train")


class StepTimer(L.Callback):
    """Wall time of each training step (forward + backward + optimizer), for metrics.json and sweep ETAs."""

    def __init__(self):
        self.times: list[float] = []
        self._start = 0.0
        self.first_step: int | None = None

    def on_train_start(self, trainer, pl_module) -> None:
        self.first_step = trainer.global_step

    def on_train_batch_start(self, trainer, pl_module, batch, batch_idx) -> None:
        self._start = time.perf_counter()

    def on_train_batch_end(self, trainer, pl_module, outputs, batch, batch_idx) -> None:
        self.times.append(time.perf_counter() - self._start)

    def median_ms(self) -> float | None:
        # The first steps include warm-up (allocations, lazy init); skip them when there are enough.
        times = self.times[5:] if len(self.times) > 20 else self.times
        return 1000 * statistics.median(times) if times else None


class RankSeed(L.Callback):
    """Under DDP, rank r > 0 draws its noise, masks and times from seed + r (rank 0 keeps the run's seed).

    Every rank is seeded alike before the model is built, so their initial weights agree; after that
    identical streams would give every rank the same noise for different data. Rank 0 is left as it
    is, so a one-process run is unchanged.
    """

    def __init__(self, seed: int):
        self.seed = seed

    def on_fit_start(self, trainer, pl_module) -> None:
        if trainer.global_rank > 0:
            import torch

            torch.manual_seed(self.seed + trainer.global_rank)


class RngState(L.Callback):
    """Saves torch's RNG states (model noise, timesteps) in each checkpoint and restores them on resume.

    Lightning restores weights, optimizer and loop counters but not the RNGs, so without this a resumed
    run would draw its noise from the re-seeded start of the stream. The states are applied just before
    the first resumed step, after the trainer's own setup has drawn whatever it draws. (A training step
    draws from torch only; numpy's and Python's generators are not used there.) Under DDP every rank's
    state is gathered into the checkpoint and each rank gets its own back.
    """

    def __init__(self):
        self._pending: dict | None = None
        self._trainer = None

    def setup(self, trainer, pl_module, stage: str) -> None:
        self._trainer = trainer

    def state_dict(self) -> dict:
        import torch

        states = {"torch": torch.get_rng_state()}
        if torch.cuda.is_available() and torch.cuda.is_initialized():
            states["cuda"] = torch.cuda.get_rng_state_all()
        trainer = self._trainer
        if trainer is not None and trainer.world_size > 1:  # every rank calls state_dict when saving
            gathered = trainer.strategy.all_gather(states["torch"].to(trainer.strategy.root_device))
            states["torch_per_rank"] = [g.cpu() for g in gathered]
        return states

    def load_state_dict(self, state_dict: dict) -> None:
        self._pending = state_dict

    def on_train_batch_start(self, trainer, pl_module, batch, batch_idx) -> None:
        if self._pending is None:
            return
        import torch

        states, self._pending = self._pending, None
        per_rank = states.get("torch_per_rank")
        if per_rank is not None and len(per_rank) == trainer.world_size:
            torch.set_rng_state(per_rank[trainer.global_rank].to(torch.uint8))
        elif trainer.global_rank == 0:
            torch.set_rng_state(states["torch"])
        # else: resumed with another world size; RankSeed's per-rank stream stands
        if "cuda" in states and torch.cuda.is_available():
            torch.cuda.set_rng_state_all(states["cuda"])


class StepProgressBar(TQDMProgressBar):
    """Training progress in optimizer steps of ``max_steps`` (not epochs), with loss and time left.

    Lightning's bar counts batches of the current epoch (``Epoch 49/-2 1/1`` when an epoch is one
    batch). This one runs once from the resumed step to ``max_steps``; with the bar disabled
    (``trainer.enable_progress_bar=false``) it logs one line every ``every_n_steps`` steps instead.
    """

    def __init__(self, every_n_steps: int = 25, enabled: bool = True):
        super().__init__()
        if not enabled:
            self.disable()  # Lightning's own bars (validation) then stay silent too
        self.every_n_steps = max(1, every_n_steps)
        self._start_time = self._start_step = None

    def on_train_start(self, trainer, pl_module) -> None:
        self._start_time, self._start_step = time.perf_counter(), trainer.global_step
        if self.is_enabled:
            self.train_progress_bar = self.init_train_tqdm()
            self.train_progress_bar.reset(total=trainer.max_steps)
            self.train_progress_bar.initial = trainer.global_step
            self.train_progress_bar.n = trainer.global_step
            self.train_progress_bar.set_description("train steps")

    def on_train_epoch_start(self, trainer, *_) -> None:
        pass  # one bar over steps, not one per epoch

    def on_train_batch_end(self, trainer, pl_module, outputs, batch, batch_idx) -> None:
        step, total = trainer.global_step, trainer.max_steps
        loss = trainer.callback_metrics.get("train/loss")
        if self.is_enabled:
            self.train_progress_bar.n = step
            if loss is not None:
                self.train_progress_bar.set_postfix(loss=f"{float(loss):.4f}", refresh=False)
            self.train_progress_bar.refresh()
        elif step % self.every_n_steps == 0 or step == total:
            done = step - self._start_step
            rate = done / max(time.perf_counter() - self._start_time, 1e-9)
            left = (total - step) / rate if rate > 0 else float("nan")
            text = f"loss {float(loss):.4f}, " if loss is not None else ""
            log.info("step %d/%d: %s%.0f ms/step, %s left", step, total, text, 1000 / max(rate, 1e-9), _minutes(left))

    def on_train_epoch_end(self, trainer, pl_module) -> None:
        pass

    def on_train_end(self, trainer, pl_module) -> None:
        if self.is_enabled:
            self.train_progress_bar.close()


def _minutes(seconds: float) -> str:
    if seconds != seconds:  # nan
        return "?"
    return f"{int(seconds // 60)} min {int(seconds % 60):02d} s"


class RankConsistency(L.Callback):
    """After training, checks that every rank holds the same weights (DDP/FSDP sanity) and says so.

    Each rank reduces its parameters to a few float64 checksums; rank 0 compares the gathered
    values. A mismatch raises, because the checkpoint would then be one rank's weights only.
    """

    def __init__(self):
        self.report: dict | None = None

    def on_train_end(self, trainer, pl_module) -> None:
        import torch

        if trainer.world_size == 1:
            return
        with torch.no_grad():
            flat = [p.detach().double().flatten() for p in pl_module.parameters()]
            v = torch.cat(flat)
            idx = torch.arange(v.numel(), dtype=torch.float64, device=v.device)
            checksum = torch.stack([v.sum(), (v * v).sum(), (v * torch.cos(idx)).sum()])
        gathered = trainer.strategy.all_gather(checksum).reshape(trainer.world_size, -1).cpu()
        identical = bool((gathered == gathered[0]).all())
        seeds = trainer.strategy.all_gather(torch.tensor([torch.initial_seed()], device=v.device)).flatten().tolist()
        self.report = {"world_size": trainer.world_size, "ranks_identical": identical, "checksums": gathered.tolist(),
                       "torch_seeds": seeds}
        if not identical:
            raise RuntimeError(f"ranks ended with different weights: {gathered.tolist()}")
