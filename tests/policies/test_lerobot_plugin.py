"""Discrete Forcing as a LeRobot policy: lerobot-train trains it offline on a dfx dataset, and its
checkpoint (LeRobot's pretrained_model folder) runs in dfx's evaluator."""

import os
import subprocess
import sys
from pathlib import Path

import pytest
import torch

from dfx.eval.checkpoint_eval import evaluate_checkpoint
from dfx.eval.spec import EvalSpec, Output
from tests.conftest import make_cfg


@pytest.mark.slow  # starts training subprocesses
def test_lerobot_train_with_the_dfx_plugin_and_dfx_evaluation_of_its_checkpoint(tmp_path):
    from dfx.data.demos import ensure_demos

    root = ensure_demos(make_cfg("task=reach-v3", "task.episodes_per_task=3").task, tmp_path / "data")
    out = tmp_path / "lerobot"
    env = {**os.environ, "HF_HUB_OFFLINE": "1", "HF_DATASETS_OFFLINE": "1", "WANDB_MODE": "disabled"}
    cli = Path(sys.executable).parent / "lerobot-train"
    proc = subprocess.run(
        [str(cli), "--policy.type=dfx_df", "--policy.model=df_tiny", "--dataset.repo_id=local/reach",
         f"--dataset.root={root}", "--steps=4", "--batch_size=8", f"--output_dir={out}", "--save_freq=4",
         "--policy.push_to_hub=false", "--wandb.enable=false", "--policy.device=cpu", "--num_workers=0"],
        capture_output=True, text=True, timeout=600, env=env,
    )
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    folder = out / "checkpoints" / "000004" / "pretrained_model"
    assert (folder / "config.json").is_file() and (folder / "model.safetensors").is_file()

    import lerobot_policy_dfx  # noqa: F401 - LeRobot imports it itself; here for get_policy_class
    from lerobot.policies.factory import get_policy_class

    policy = get_policy_class("dfx_df").from_pretrained(folder)
    assert policy.dfx.method == "df"
    batch = {"observation.state": torch.zeros(2, 39), "task": ["reach the goal"] * 2}
    assert policy.predict_action_chunk(batch).shape == (2, 8, 4)
    policy.reset()
    assert policy.select_action(batch).shape == (2, 4) and len(policy._queue) == 7  # one chunk queued

    reach = make_cfg("task=reach-v3").task
    result = evaluate_checkpoint(
        folder, EvalSpec(episodes_per_task=1, max_steps=16), task_cfg=reach, output=Output(out=tmp_path / "r.json")
    )
    task = result["by_nfe"]["2"]["tasks"]["reach-v3"]
    assert result["method"] == "df" and task["episodes"] == 1 and 0 < task["episodes_detail"][0]["steps"] <= 16


def test_the_plugins_optimizer_and_schedule_are_the_dfx_presets():
    """One source: the LeRobot config reads lr, betas, warm-up, floor and length from dfx's preset."""
    from lerobot_policy_dfx.configuration_dfx import DfxDiscreteForcingConfig, DfxFlowMatchingConfig

    from tests.conftest import make_cfg

    cases = ((DfxDiscreteForcingConfig(), "df_small"), (DfxFlowMatchingConfig(model="fm_tiny"), "fm_tiny"))
    for config, preset in cases:
        cfg = make_cfg(f"model={preset}")
        opt, sched = config.get_optimizer_preset(), config.get_scheduler_preset()
        assert (opt.lr, tuple(opt.betas), opt.weight_decay) == (
            cfg.optim.optimizer.lr,
            tuple(cfg.optim.optimizer.betas),
            cfg.optim.optimizer.weight_decay,
        )
        assert (sched.num_warmup_steps, sched.num_decay_steps, sched.decay_lr) == (
            cfg.optim.warmup_steps,
            cfg.trainer.max_steps,
            cfg.optim.min_lr,
        )
    assert DfxDiscreteForcingConfig(overrides=["model.lr=2e-4"]).get_optimizer_preset().lr == 2e-4
    assert DfxDiscreteForcingConfig(optimizer_lr=1e-3).get_scheduler_preset().peak_lr == 1e-3


@pytest.mark.slow  # lerobot-train and lerobot-eval subprocesses
def test_lerobot_eval_runs_a_dfx_policy_trained_by_lerobot_train_in_pusht(tmp_path):
    """LeRobot's own evaluator on dfx's policy: trained on a PushT dataset in LeRobot's keypoint schema (its
    observation.environment_state joined to observation.state by the plugin), rolled out in gym-pusht."""
    import json

    from tests.envs.test_pusht import write_pusht_dataset

    root = write_pusht_dataset(tmp_path / "pusht_tiny")
    out, evaluation = tmp_path / "lerobot", tmp_path / "eval"
    env = {**os.environ, "HF_HUB_OFFLINE": "1", "HF_DATASETS_OFFLINE": "1", "WANDB_MODE": "disabled"}
    bin_dir = Path(sys.executable).parent
    train = subprocess.run(
        [
            str(bin_dir / "lerobot-train"),
            "--policy.type=dfx_df",
            "--policy.model=df_tiny",
            "--dataset.repo_id=local/pusht",
            f"--dataset.root={root}",
            "--steps=4",
            "--batch_size=8",
            f"--output_dir={out}",
            "--save_freq=4",
            "--policy.push_to_hub=false",
            "--wandb.enable=false",
            "--policy.device=cpu",
            "--num_workers=0",
        ],
        capture_output=True,
        text=True,
        timeout=600,
        env=env,
    )
    assert train.returncode == 0, train.stdout[-3000:] + train.stderr[-3000:]
    folder = out / "checkpoints" / "last" / "pretrained_model"
    # in-process vector envs: LeRobot's subprocess envs do not import gym_pusht (docs/suites.md)
    proc = subprocess.run(
        [
            str(bin_dir / "lerobot-eval"),
            f"--policy.path={folder}",
            "--env.type=pusht",
            "--env.obs_type=environment_state_agent_pos",
            "--env.episode_length=20",
            "--eval.n_episodes=2",
            "--eval.batch_size=1",
            "--eval.use_async_envs=false",
            "--policy.device=cpu",
            f"--output_dir={evaluation}",
        ],
        capture_output=True,
        text=True,
        timeout=600,
        env=env,
    )
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    overall = json.loads((evaluation / "eval_info.json").read_text())["overall"]
    assert overall["n_episodes"] == 2 and 0.0 <= overall["pc_success"] <= 100.0
    # and dfx's evaluator runs the same checkpoint in the same simulator (the state split for LeRobot's normalizers)
    result = evaluate_checkpoint(
        folder,
        EvalSpec(episodes_per_task=1, max_steps=16),
        task_cfg=make_cfg("task=pusht").task,
        output=Output(out=tmp_path / "dfx.json"),
    )
    assert result["by_nfe"]["2"]["tasks"]["pusht"]["episodes_detail"][0]["steps"] == 16


def test_an_env_whose_features_cannot_feed_the_checkpoint_is_named_not_a_tensor_size():
    """A policy trained on Meta-World's split (4-dim robot state + 35-dim environment state): an env that
    gives only agent_pos (LeRobot's Meta-World env), or a robot state of another size, says so."""
    from lerobot.configs.types import FeatureType, PolicyFeature
    from lerobot_policy_dfx.configuration_dfx import DfxDiscreteForcingConfig
    from lerobot_policy_dfx.modeling_dfx import DfxDiscreteForcingPolicy

    config = DfxDiscreteForcingConfig(model="df_tiny", device="cpu")
    config.input_features = {
        "observation.state": PolicyFeature(type=FeatureType.STATE, shape=(4,)),
        "observation.environment_state": PolicyFeature(type=FeatureType.ENV, shape=(35,)),
    }
    config.output_features = {"action": PolicyFeature(type=FeatureType.ACTION, shape=(4,))}
    policy = DfxDiscreteForcingPolicy(config)
    task = ["reach the goal"]
    fed = {"observation.state": torch.zeros(1, 4), "observation.environment_state": torch.zeros(1, 35), "task": task}
    assert policy.predict_action_chunk(fed).shape[-1] == 4
    with pytest.raises(ValueError, match=r"trained with observation.environment_state \(35 dims"):
        policy.predict_action_chunk({"observation.state": torch.zeros(1, 4), "task": task})
    with pytest.raises(ValueError, match="observation.state has 14 dims here, the policy was trained on 4"):
        policy.predict_action_chunk({"observation.state": torch.zeros(1, 14), "task": task})
