"""Short real runs on a synthetic LeRobotDataset: the loss goes down, runs resume, errors are clear."""

import importlib.metadata
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import torch

from dfx.config import PROJECT_DIR
from dfx.data.datamodule import ChunkDataModule
from dfx.data.datasets import DatasetNotFoundError
from dfx.training.module import PolicyModule
from dfx.training.run import dataset_root, train
from tests.conftest import make_cfg, run_cli


def tiny_overrides(root, run_dir, *extra):
    return [
        "task=synthetic",
        f"data.root={root}",
        f"paths.output_dir={run_dir}",
        "trainer.enable_progress_bar=false",
        "trainer.log_every_n_steps=5",
        *extra,
    ]


def fixed_loss(module: PolicyModule, batch) -> float:
    torch.manual_seed(123)
    module.eval()
    with torch.no_grad():
        return module.policy(batch)[0].item()


@pytest.mark.parametrize("model", ["df_tiny", "fm_tiny"])
def test_short_run_lowers_the_loss(model, synthetic_root, tmp_path):
    cfg = make_cfg(
        *tiny_overrides(
            synthetic_root,
            tmp_path,
            f"model={model}",
            "trainer.max_steps=150",
            "trainer.val_check_interval=150",
            "data.batch_size=32",
        )
    )
    from omegaconf import OmegaConf

    data = ChunkDataModule(synthetic_root, horizon=cfg.data.horizon, batch_size=256, val_fraction=0.1)
    data.setup()
    batch = data.train_set[list(range(0, len(data.train_set), 3))]
    torch.manual_seed(0)
    untrained = PolicyModule(OmegaConf.to_container(cfg, resolve=True))
    untrained.policy.state_normalizer.fit(data.train_set.state)
    untrained.policy.action_normalizer.fit(data.train_set.action)
    before = fixed_loss(untrained, batch)
    metrics = train(cfg, tmp_path / "run")
    trained = PolicyModule.load_from_checkpoint(metrics["checkpoint"], map_location="cpu")
    after = fixed_loss(trained, batch)
    assert metrics["global_step"] == 150
    assert after < 0.6 * before, (before, after)
    assert (tmp_path / "run" / "config.yaml").is_file()
    recorded = (tmp_path / "run" / "environment.txt").read_text().splitlines()
    assert f"torch=={importlib.metadata.version('torch')}" in recorded
    assert list((tmp_path / "run" / "tensorboard").glob("events.out.tfevents.*"))


def test_missing_dataset_root_says_how_to_create_it(tmp_path):
    cfg = make_cfg("task=synthetic", f"data.root={tmp_path / 'nowhere'}")
    with pytest.raises(DatasetNotFoundError, match="python -m dfx.generate task=synthetic"):
        dataset_root(cfg)


def test_dataset_with_other_shapes_fails_clearly(synthetic_root):
    data = ChunkDataModule(synthetic_root, horizon=4, batch_size=8, state_dim=39, action_dim=4)
    with pytest.raises(ValueError, match="observation.state.*expects"):
        data.setup()


def test_chunks_come_from_delta_timestamps_with_padding(synthetic_root):
    data = ChunkDataModule(synthetic_root, horizon=8, batch_size=8, val_fraction=0.0)
    data.setup()
    s = data.train_set
    steps = 40  # synthetic episodes have 40 frames
    assert s.action.shape[1:] == (8, 2) and len(s) == 40 * steps
    # the last frame of the first episode: only its own action is real, the rest is padding
    assert s.action_is_pad[steps - 1].tolist() == [False] + [True] * 7
    assert not s.action_is_pad[0].any()
    # chunk t starts at action t and continues with t+1 (same episode)
    assert torch.equal(s.action[0, 1], s.action[1, 0])


def test_train_val_split_is_by_episode_and_disjoint():
    from dfx.data.sampling import split_episodes

    train, val = split_episodes(40, 0.1)
    assert len(val) == 4 and not set(train) & set(val) and sorted(train + val) == list(range(40))
    assert split_episodes(40, 0.1) == (train, val)


def _launch(args, log, env=None):
    return subprocess.Popen([sys.executable, "-m", "dfx.train", *args], cwd=PROJECT_DIR, stdout=log,
                            stderr=subprocess.STDOUT, env={**os.environ, **(env or {})})


@pytest.mark.slow  # starts training subprocesses
def test_killed_run_resumes_exactly_from_last_checkpoint(synthetic_root, tmp_path):
    # Validation at every checkpoint (it runs after the save) must not shift the training noise.
    # Batches of 16 (~40% of the step time of 64): 200 steps still cross 2 epochs (90 steps each).
    extra = ("model=df_tiny", "trainer.max_steps=200", "callbacks.checkpoint.every_n_train_steps=20",
             "trainer.val_check_interval=20", "trainer.limit_val_batches=2", "data.batch_size=16")
    args = tiny_overrides(synthetic_root, tmp_path, *extra)
    # One thread per process: the uninterrupted reference trains beside the run that gets killed, and
    # every run compared bit for bit computes with the same thread count.
    one_thread = {"OMP_NUM_THREADS": "1"}
    straight = tmp_path / "straight"
    with open(tmp_path / "straight.log", "w") as straight_log, open(tmp_path / "first.log", "w") as log:
        reference = _launch(tiny_overrides(synthetic_root, straight, *extra), straight_log, one_thread)
        proc = _launch(args, log, one_thread)
        deadline = time.time() + 600
        while not list(tmp_path.glob("runs/*/seed=0/checkpoints/last.ckpt")) and time.time() < deadline:
            assert proc.poll() is None, (tmp_path / "first.log").read_text()[-2000:]
            time.sleep(0.2)
        time.sleep(0.3)  # the checkpoint is written; the kill lands a few steps later, well before step 200
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        (last,) = tmp_path.glob("runs/*/seed=0/checkpoints/last.ckpt")
        run_dir = last.parent.parent
        assert not (run_dir / "done").exists()
        killed_at = torch.load(last, map_location="cpu", weights_only=False)["global_step"]
        assert 0 < killed_at < 200
        run_cli("dfx.train", *args, env=one_thread)  # the same command again
        assert reference.wait(timeout=600) == 0, (tmp_path / "straight.log").read_text()[-2000:]
    metrics = json.loads((run_dir / "metrics.json").read_text())
    assert metrics["resumed_from_step"] >= killed_at and metrics["global_step"] == 200
    assert (run_dir / "done").exists()
    again = run_cli("dfx.train", *args)  # finished: nothing is retrained
    assert "already finished" in again.stdout
    # Resuming is exact: same data order, same noise, so the same weights as a run never killed.
    (straight_last,) = straight.glob("runs/*/seed=0/checkpoints/last.ckpt")
    resumed = torch.load(last, map_location="cpu", weights_only=False)["state_dict"]
    uninterrupted = torch.load(straight_last, map_location="cpu", weights_only=False)["state_dict"]
    assert resumed.keys() == uninterrupted.keys()
    for key in resumed:
        torch.testing.assert_close(resumed[key], uninterrupted[key], rtol=0, atol=0, msg=key)


@pytest.mark.slow  # starts a training subprocess
def test_a_terminated_run_exits_non_zero_and_is_not_taken_for_finished(synthetic_root, tmp_path):
    # Lightning stops a SIGTERM'd fit with exit status 0; a queue reading the status must see 143.
    args = tiny_overrides(synthetic_root, tmp_path, "model=df_tiny", "trainer.max_steps=5000",
                          "callbacks.checkpoint.every_n_train_steps=5")
    with open(tmp_path / "run.log", "w") as log:
        proc = _launch(args, log, {"OMP_NUM_THREADS": "1", "HYDRA_FULL_ERROR": "0"})
        deadline = time.time() + 600
        while not list(tmp_path.glob("runs/*/seed=0/checkpoints/last.ckpt")) and time.time() < deadline:
            assert proc.poll() is None, (tmp_path / "run.log").read_text()[-2000:]
            time.sleep(0.2)
        proc.send_signal(signal.SIGTERM)
        assert proc.wait(timeout=120) == 143
    text = (tmp_path / "run.log").read_text()
    assert "terminated (SIGTERM): the run is not finished" in text and "Traceback" not in text
    (run_dir,) = tmp_path.glob("runs/*/seed=0")
    assert not (run_dir / "done").exists() and not (run_dir / "metrics.json").exists()
    assert (run_dir / "checkpoints" / "last.ckpt").exists()  # the same command resumes from it


def test_corrupted_checkpoint_fails_clearly_and_is_kept(synthetic_root, tmp_path):
    from dfx.config import run_name

    run_dir = tmp_path / "runs" / run_name(f"data.root={synthetic_root},model=df_tiny,task=synthetic") / "seed=0"
    (run_dir / "checkpoints").mkdir(parents=True)
    (run_dir / "checkpoints" / "last.ckpt").write_bytes(b"not a checkpoint")
    proc = run_cli("dfx.train", *tiny_overrides(synthetic_root, tmp_path, "model=df_tiny"), check=False)
    assert proc.returncode != 0
    assert "corrupted" in proc.stderr and "Nothing was deleted" in proc.stderr
    assert (run_dir / "checkpoints" / "last.ckpt").read_bytes() == b"not a checkpoint"


def test_multirun_sweep_composes_and_runs(synthetic_root, tmp_path):
    sweep = tmp_path / "sweep"
    run_cli(
        "dfx.train",
        "-m",
        "alpha=0.3,0.5,0.7",
        *tiny_overrides(synthetic_root, tmp_path, "model=df_tiny"),
        "trainer.max_steps=3",
        "trainer.val_check_interval=3",
        "eval.episodes_per_task=0",
        f"hydra.sweep.dir={sweep}",
    )
    for a in ("0.3", "0.5", "0.7"):
        run = next(Path(sweep).glob(f"*alpha={a}*/seed=0"))
        assert json.loads((run / "metrics.json").read_text())["global_step"] == 3
