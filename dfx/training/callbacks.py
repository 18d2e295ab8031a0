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
