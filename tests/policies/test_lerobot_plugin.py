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


def camera_policy(cameras: dict[str, tuple], **fields):
    from lerobot.configs.types import FeatureType, PolicyFeature
    from lerobot_policy_dfx.configuration_dfx import DfxDiscreteForcingConfig
    from lerobot_policy_dfx.modeling_dfx import DfxDiscreteForcingPolicy

    config = DfxDiscreteForcingConfig(model="df_tiny", device="cpu", image_size=16, **fields)
    config.input_features = {"observation.state": PolicyFeature(type=FeatureType.STATE, shape=(4,)),
                             **{k: PolicyFeature(type=FeatureType.VISUAL, shape=s) for k, s in cameras.items()}}
    config.output_features = {"action": PolicyFeature(type=FeatureType.ACTION, shape=(4,))}
    return DfxDiscreteForcingPolicy(config)


def test_a_camera_dataset_trains_the_plugin_through_dfxs_camera_encoder():
    """LeRobot's camera features (observation.images.*): the named one feeds dfx's state_image encoder at the
    config's size (frames of another size are resized as dfx resizes a dataset's); the loss reaches the camera
    stem; an env without that camera, or two cameras and none named, is one clear error."""
    policy = camera_policy({"observation.images.top": (3, 24, 24)})
    assert policy.dfx.image_keys == ["observation.image"]
    batch = {"observation.state": torch.zeros(3, 4), "observation.images.top": torch.rand(3, 3, 24, 24),
             "action": torch.rand(3, 8, 4) * 2 - 1, "action_is_pad": torch.zeros(3, 8, dtype=torch.bool),
             "task": ["reach the goal"] * 3}
    loss, _ = policy.forward(batch)
    loss.backward()
    stem = [p for name, p in policy.dfx.named_parameters() if "cameras" in name]
    assert stem and any(p.grad is not None and p.grad.abs().sum() > 0 for p in stem)
    g = torch.Generator().manual_seed(0)
    chunk = policy.predict_action_chunk({k: v for k, v in batch.items() if k != "action"}, generator=g)
    assert chunk.shape == (3, 8, 4)
    other = policy.predict_action_chunk({**batch, "observation.images.top": torch.rand(3, 3, 16, 16)})
    assert not torch.equal(chunk, other)  # the frames matter
    with pytest.raises(ValueError, match="trained on camera observation.images.top, which the batch"):
        policy.predict_action_chunk({"observation.state": torch.zeros(1, 4), "task": ["reach the goal"]})
    with pytest.raises(ValueError, match="2 cameras .* --policy.image_key"):
        camera_policy({"observation.images.top": (3, 16, 16), "observation.images.wrist": (3, 16, 16)})
    two = camera_policy({"observation.images.top": (3, 16, 16), "observation.images.wrist": (3, 16, 16)},
                        image_key="observation.images.wrist")
    assert two.config.camera() == "observation.images.wrist"


def write_metaworld_camera_dataset(root: Path, episodes: int = 3, steps: int = 12) -> Path:
    """reach-v3 frames in the features LeRobot's Meta-World env gives a policy (observation.state = hand xyz +
    gripper, observation.image), 32 × 32 here, from a crude policy steering the hand to the goal."""
    import numpy as np
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    from dfx.envs.adapter import adapter

    feats = {"observation.state": {"dtype": "float32", "shape": (4,), "names": None},
             "observation.image": {"dtype": "image", "shape": (32, 32, 3), "names": ["height", "width", "channel"]},
             "action": {"dtype": "float32", "shape": (4,), "names": None}}
    sim = adapter("metaworld")
    env = sim.make("reach-v3")
    ds = LeRobotDataset.create("local/mw_cam", fps=80, features=feats, root=root, use_videos=False)
    for i in range(episodes):
        obs = sim.reset(env, sim.episode_seed("reach-v3", "demo", i))
        for _ in range(steps):
            action = np.r_[np.clip(10 * (obs[-3:] - obs[:3]), -1, 1), 0.0].astype(np.float32)
            frame = sim.render(env, 32, "corner")
            ds.add_frame({"observation.state": obs[:4].astype(np.float32), "observation.image": frame,
                          "action": action, "task": sim.instruction("reach-v3")})
            obs, *_ = env.step(action)
        ds.save_episode()
    ds.finalize()
    sim.close(env)
    return root


@pytest.mark.slow  # a lerobot-train subprocess
def test_lerobot_train_trains_the_plugin_on_camera_data_and_it_reads_the_metaworld_envs_frames(tmp_path):
    """lerobot-train on a camera dataset in LeRobot's Meta-World features; the checkpoint then acts on frames of
    the size that env renders (480 × 480, resized to the config's image_size), and names a missing camera."""
    root = write_metaworld_camera_dataset(tmp_path / "mw_cam")
    out = tmp_path / "lerobot"
    env = {**os.environ, "HF_HUB_OFFLINE": "1", "HF_DATASETS_OFFLINE": "1", "WANDB_MODE": "disabled"}
    proc = subprocess.run(
        [str(Path(sys.executable).parent / "lerobot-train"), "--policy.type=dfx_df", "--policy.model=df_tiny",
         "--policy.image_size=16", "--dataset.repo_id=local/mw_cam", f"--dataset.root={root}", "--steps=4",
         "--batch_size=8", f"--output_dir={out}", "--save_freq=4", "--policy.push_to_hub=false",
         "--wandb.enable=false", "--policy.device=cpu", "--num_workers=0", "--dataset.video_backend=pyav"],
        capture_output=True, text=True, timeout=600, env=env,
    )
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    import lerobot_policy_dfx  # noqa: F401 - registers the policy types
    from lerobot.policies.factory import get_policy_class

    policy = get_policy_class("dfx_df").from_pretrained(out / "checkpoints" / "last" / "pretrained_model")
    assert policy.config.camera() == "observation.image" and policy.dfx.image_keys == ["observation.image"]
    frames = {"observation.state": torch.zeros(2, 4), "observation.image": torch.rand(2, 3, 480, 480),
              "task": ["reach the goal"] * 2}
    assert policy.select_action(frames).shape == (2, 4)
    with pytest.raises(ValueError, match="trained on camera observation.image, which the batch"):
        policy.predict_action_chunk({"observation.state": torch.zeros(2, 4), "task": ["reach the goal"] * 2})


def write_libero_camera_dataset(root: Path, episodes: int = 3, steps: int = 12) -> Path:
    """Random frames, states and actions in the features of LeRobot's LIBERO datasets (8-dim state, the agent
    view and the wrist camera, 7-dim action): what lerobot-train needs to build a policy for LeRobot's LIBERO env."""
    import numpy as np
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    camera = {"dtype": "image", "shape": (32, 32, 3), "names": ["height", "width", "channel"]}
    feats = {"observation.state": {"dtype": "float32", "shape": (8,), "names": None},
             "observation.images.image": camera, "observation.images.image2": camera,
             "action": {"dtype": "float32", "shape": (7,), "names": None}}
    ds = LeRobotDataset.create("local/libero_cam", fps=20, features=feats, root=root, use_videos=False)
    rng = np.random.default_rng(0)
    for _ in range(episodes):
        for _ in range(steps):
            ds.add_frame({"observation.state": rng.normal(size=8).astype(np.float32),
                          "observation.images.image": rng.integers(0, 255, (32, 32, 3), dtype=np.uint8),
                          "observation.images.image2": rng.integers(0, 255, (32, 32, 3), dtype=np.uint8),
                          "action": rng.uniform(-1, 1, 7).astype(np.float32),
                          "task": "pick up the alphabet soup and place it in the basket"})
        ds.save_episode()
    ds.finalize()
    return root


@pytest.mark.slow  # lerobot-train and lerobot-eval subprocesses, a LIBERO scene built
def test_lerobot_eval_runs_a_camera_trained_plugin_checkpoint_in_lerobots_libero_env_offline(tmp_path):
    """Trained by lerobot-train on LIBERO-shaped camera data (the agent view chosen of two cameras), the checkpoint
    runs in lerobot-eval's LIBERO env with the hub out of reach: the plugin points LIBERO at the installed assets."""
    import json

    root = write_libero_camera_dataset(tmp_path / "libero_cam")
    out, evaluation = tmp_path / "lerobot", tmp_path / "eval"
    env = {**os.environ, "HF_HUB_OFFLINE": "1", "HF_DATASETS_OFFLINE": "1", "WANDB_MODE": "disabled"}
    bin_dir = Path(sys.executable).parent
    train = subprocess.run(
        [str(bin_dir / "lerobot-train"), "--policy.type=dfx_df", "--policy.model=df_tiny", "--policy.image_size=16",
         "--policy.image_key=observation.images.image", "--dataset.repo_id=local/libero_cam", f"--dataset.root={root}",
         "--steps=4", "--batch_size=8", f"--output_dir={out}", "--save_freq=4", "--policy.push_to_hub=false",
         "--wandb.enable=false", "--policy.device=cpu", "--num_workers=0", "--dataset.video_backend=pyav"],
        capture_output=True, text=True, timeout=600, env=env,
    )
    assert train.returncode == 0, train.stdout[-3000:] + train.stderr[-3000:]
    proc = subprocess.run(
        [str(bin_dir / "lerobot-eval"), f"--policy.path={out / 'checkpoints' / 'last' / 'pretrained_model'}",
         "--env.type=libero", "--env.task=libero_object", "--env.task_ids=[0]", "--env.episode_length=5",
         "--env.observation_height=64", "--env.observation_width=64", "--eval.n_episodes=1", "--eval.batch_size=1",
         "--eval.use_async_envs=false", "--policy.device=cpu",
         f"--output_dir={evaluation}"],
        capture_output=True, text=True, timeout=600, env=env,
    )
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    assert "Downloading" not in proc.stdout + proc.stderr
    overall = json.loads((evaluation / "eval_info.json").read_text())["overall"]
    assert overall["n_episodes"] == 1 and 0.0 <= overall["pc_success"] <= 100.0
