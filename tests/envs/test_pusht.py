"""LeRobot's PushT as a dfx suite: its adapter (seeded layouts, success signal, holding still), and a dfx
policy trained with ``debug=smoke`` on a small dataset written in PushT's own feature schema
(observation.state 2, observation.environment_state 16, action 2), then evaluated in gym-pusht."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from tests.conftest import run_cli, run_main


def adapter():
    from dfx.envs.adapter import adapter as by_name

    return by_name("pusht")


def test_pusht_resets_by_seed_reports_success_and_holds_still():
    sim = adapter()
    assert sim.fps == 10.0 and sim.known_tasks() == ("pusht",)
    env = sim.make("pusht")
    other, again, first = (sim.reset(env, s) for s in (4, 3, 3))
    assert first.shape == (18,) and np.array_equal(first, again) and not np.array_equal(first, other)
    hold = sim.hold_action(None, 2, first)
    assert hold.tolist() == first[:2].tolist()  # absolute actions: aim at where the agent is
    state, _, _, _, info = env.step(hold)
    assert info["success"] is False and np.allclose(state[:2], first[:2], atol=1.0)
    seeds = {sim.episode_seed("pusht", split, i) for split in ("demo", "eval") for i in range(1000)}
    assert len(seeds) == 2000  # evaluation seeds never repeat a demonstration's layout
    sim.close(env)


def write_pusht_dataset(root: Path, episodes: int = 4, steps: int = 25) -> Path:
    """Rollouts of a crude policy (the agent steered towards the block) in lerobot/pusht_keypoints' schema."""
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    feats = {
        "observation.state": {"dtype": "float32", "shape": (2,), "names": None},
        "observation.environment_state": {"dtype": "float32", "shape": (16,), "names": None},
        "action": {"dtype": "float32", "shape": (2,), "names": None},
    }
    sim = adapter()
    env = sim.make("pusht")
    ds = LeRobotDataset.create("local/pusht_tiny", fps=10, features=feats, root=root, use_videos=False)
    for i in range(episodes):
        state = sim.reset(env, sim.episode_seed("pusht", "demo", i))
        for _ in range(steps):
            block = state[2:].reshape(8, 2).mean(0)
            action = (state[:2] + np.clip(block - state[:2], -20, 20)).astype(np.float32)
            ds.add_frame({"observation.state": state[:2], "observation.environment_state": state[2:],
                          "action": action, "task": sim.instruction("pusht")})
            state, *_ = env.step(action)
        ds.save_episode()
    ds.finalize()
    sim.close(env)
    return root


@pytest.mark.slow  # a training subprocess
def test_a_dfx_policy_trains_on_pusht_data_and_is_evaluated_in_gym_pusht(tmp_path):
    """Through ``data.repo_id``, as with LeRobot's hub dataset: here LeRobot's cache already holds it (offline)."""
    write_pusht_dataset(tmp_path / "lerobot_home" / "local" / "pusht_tiny")
    run = tmp_path / "run"
    run_cli("dfx.train", "model=df_tiny", "task=pusht", "data.repo_id=local/pusht_tiny", "debug=smoke",
            "eval.episodes_per_task=2", "task.max_episode_steps=30", f"hydra.run.dir={run}",
            env={"HF_LEROBOT_HOME": str(tmp_path / "lerobot_home"), "HF_HUB_OFFLINE": "1"})
    result = json.loads((run / "results.json").read_text())["by_nfe"]["2"]
    episodes = result["tasks"]["pusht"]["episodes_detail"]
    assert len(episodes) == 2 and all(e["steps"] == 30 for e in episodes)  # no success in 30 steps: full length
    metrics = json.loads((run / "metrics.json").read_text())
    assert metrics["suite"] == "pusht" and metrics["eval_wall_s"] > 0  # what the run cost: dfx.queue's estimate
    # under latency, sync execution aims at where the agent is while the call runs
    out = tmp_path / "latency.json"
    run_main("dfx.evaluate", f"ckpt={next(run.rglob('*.ckpt'))}", "episodes_per_task=1", "latency=250",
             f"out={out}")
    again = json.loads(out.read_text())["by_nfe"]["2"]
    assert again["control_hz"] == 10.0 and again["latency_steps_mean"] == 3.0 and again["held_share"] > 0  # ceil(2.5)


def test_a_hub_dataset_that_cannot_be_fetched_is_one_clear_error(tmp_path):
    out = run_cli("dfx.train", "task=pusht", "model=df_tiny", "data.repo_id=lerobot/no_such_dataset",
                  f"hydra.run.dir={tmp_path / 'run'}", check=False, env={"HF_HUB_OFFLINE": "1"})
    assert out.returncode == 1 and "data.repo_id=lerobot/no_such_dataset" in out.stderr and "data.root" in out.stderr


def test_pusht_has_no_generator_and_says_what_to_train_on(tmp_path):
    out = run_main("dfx.generate", "task=pusht", f"root={tmp_path / 'x'}", check=False)
    assert out.returncode == 1 and "lerobot/pusht_keypoints" in out.stderr and "data.root" in out.stderr
    assert not (tmp_path / "x").exists()
