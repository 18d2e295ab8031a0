"""Small Lightning callbacks dfx needs beyond Lightning's own."""

from __future__ import annotations

import statistics
import time

import lightning as L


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


class RngState(L.Callback):
    """Saves torch's RNG states (model noise, timesteps) in each checkpoint and restores them on resume.

    Lightning restores weights, optimizer and loop counters but not the RNGs, so without this a resumed
    run would draw its noise from the re-seeded start of the stream. The states are applied just before
    the first resumed step, after the trainer's own setup has drawn whatever it draws. (A training step
    draws from torch only; numpy's and Python's generators are not used there.)
    """

    def __init__(self):
        self._pending: dict | None = None

    def state_dict(self) -> dict:
        import torch

        states = {"torch": torch.get_rng_state()}
        if torch.cuda.is_available() and torch.cuda.is_initialized():
            states["cuda"] = torch.cuda.get_rng_state_all()
        return states

    def load_state_dict(self, state_dict: dict) -> None:
        self._pending = state_dict

    def on_train_batch_start(self, trainer, pl_module, batch, batch_idx) -> None:
        if self._pending is None:
            return
        import torch

        states, self._pending = self._pending, None
        torch.set_rng_state(states["torch"])
        if "cuda" in states and torch.cuda.is_available():
            torch.cuda.set_rng_state_all(states["cuda"])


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
        self.report = {"world_size": trainer.world_size, "ranks_identical": identical, "checksums": gathered.tolist()}
        if not identical:
            raise RuntimeError(f"ranks ended with different weights: {gathered.tolist()}")
