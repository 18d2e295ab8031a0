"""Exact resume wherever the interruption falls relative to epoch boundaries (issue 10, item 3).

A run is crashed just after a checkpoint, relaunched (it resumes from ``last.ckpt``), and compared
bit for bit with the same run never interrupted. Two layouts: an epoch of a single batch (every
step ends an epoch, so each checkpoint sits on an epoch boundary) and epochs that end between
checkpoints (5 batches per epoch, a checkpoint every 7 steps).
"""

import copy

import pytest
import torch

from dfx.data.demos import ensure_demos
from dfx.training import run as training_run
from dfx.training.callbacks import StepTimer
from tests.conftest import make_cfg


class Crash(RuntimeError):
    pass


@pytest.fixture(scope="module")
def two_episode_root(tmp_path_factory):
    """2 synthetic episodes of 40 frames: 80 chunks."""
    root = tmp_path_factory.mktemp("tiny") / "synthetic-2ep"
    return ensure_demos(make_cfg("task=synthetic").task, root.parent, root=root, episodes_per_task=1)


def _cfg(root, out, batch_size, every):
    return make_cfg(
        "task=synthetic", "model=df_tiny", f"data.root={root}", f"paths.output_dir={out}",
        "data.val_fraction=0", f"data.batch_size={batch_size}", "trainer.max_steps=30",
        f"callbacks.checkpoint.every_n_train_steps={every}", "trainer.val_check_interval=1000",
        "trainer.enable_progress_bar=false", "trainer.log_every_n_steps=5",
    )


class CrashingTimer(StepTimer):
    def __init__(self, crash_at: int):
        super().__init__()
        self.crash_at = crash_at

    def on_train_batch_end(self, trainer, *args):
        super().on_train_batch_end(trainer, *args)
        if trainer.global_step == self.crash_at:
            raise Crash(f"stopped at step {self.crash_at}")


def _weights(run_dir):
    return torch.load(run_dir / "checkpoints" / "last.ckpt", map_location="cpu", weights_only=False)["state_dict"]


@pytest.mark.parametrize(("batch_size", "every", "crash_at"), [(64, 10, 13), (16, 7, 16)],
                         ids=["epoch-is-one-batch", "epoch-ends-between-checkpoints"])
def test_crashed_run_resumes_bit_exactly(two_episode_root, tmp_path, batch_size, every, crash_at):
    cfg = _cfg(two_episode_root, tmp_path, batch_size, every)
    straight = training_run.train(cfg, tmp_path / "straight")

    crashing = copy.deepcopy(cfg)  # the same run, with a step timer that stops it (callbacks are instantiated)
    crashing.callbacks.step_timer = {"_target_": f"{__name__}.CrashingTimer", "crash_at": crash_at}
    with pytest.raises(Crash):
        training_run.train(crashing, tmp_path / "resumed")
    resumed = training_run.train(cfg, tmp_path / "resumed")
    assert resumed["resumed_from_step"] == (crash_at // every) * every
    assert straight["global_step"] == resumed["global_step"] == 30
    a, b = _weights(tmp_path / "straight"), _weights(tmp_path / "resumed")
    for key in a:
        torch.testing.assert_close(a[key], b[key], rtol=0, atol=0, msg=key)
