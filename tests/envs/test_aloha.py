"""LeRobot's ALOHA scenes as dfx suites: the adapter (layouts from the seed as gym-aloha draws them, joint and
object state, holding still), and a dfx policy trained with ``debug=smoke`` on a small dataset written in the
suite's schema (observation.state 14, observation.environment_state 7, action 14), evaluated in the scene."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from tests.conftest import run_cli, run_main


def adapter():
    from dfx.envs.adapter import adapter as by_name

    return by_name("aloha")


def test_aloha_layouts_follow_the_seed_and_holding_still_keeps_the_joints():
    from gym_aloha.utils import sample_box_pose, sample_insertion_pose

    sim = adapter()
    assert sim.fps == 50.0 and sim.known_tasks() == ("transfer_cube", "insertion")
    cube = sim.make("transfer_cube")
    state = sim.reset(cube, 7)
    assert state.shape == (21,) and np.allclose(state[14:17], sample_box_pose(7)[:3], atol=0.05)
    hold = sim.hold_action(None, 14, state)
    after, reward, _, _, info = cube.step(hold)
    assert np.allclose(after[:14], state[:14], atol=0.05) and reward == 0 and info["success"] is False
    peg, socket = sample_insertion_pose(3)
    pair = sim.reset(sim.make("insertion"), 3)
    assert pair.shape == (28,) and np.allclose(pair[14:17], peg[:3], atol=0.05)
    assert np.allclose(pair[21:24], socket[:3], atol=0.05)
    # the grippers keep their last command while held (a held cube is not let go)
    last = np.zeros(14, dtype=np.float32)
    assert sim.hold_action(last, 14, state)[[6, 13]].tolist() == [0.0, 0.0]
    assert sim.render(cube, 32, "top").shape == (32, 32, 3)


def write_aloha_dataset(root: Path, episodes: int = 3, steps: int = 30) -> Path:
    """Rollouts that hold the arms still with a little noise, in the suite's schema."""
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    feats = {
        "observation.state": {"dtype": "float32", "shape": (14,), "names": None},
        "observation.environment_state": {"dtype": "float32", "shape": (7,), "names": None},
        "action": {"dtype": "float32", "shape": (14,), "names": None},
    }
    sim, rng = adapter(), np.random.default_rng(0)
    env = sim.make("transfer_cube")
    ds = LeRobotDataset.create("local/aloha_tiny", fps=50, features=feats, root=root, use_videos=False)
    for i in range(episodes):
        state = sim.reset(env, sim.episode_seed("transfer_cube", "demo", i))
        for _ in range(steps):
            action = (sim.hold_action(None, 14, state) + rng.normal(0, 0.01, 14)).astype(np.float32)
            ds.add_frame({"observation.state": state[:14], "observation.environment_state": state[14:],
                          "action": action, "task": sim.instruction("transfer_cube")})
            state, *_ = env.step(action)
        ds.save_episode()
    ds.finalize()
    return root


@pytest.mark.slow  # a training subprocess
def test_a_dfx_policy_trains_on_aloha_data_and_is_evaluated_in_the_scene(tmp_path):
    data = write_aloha_dataset(tmp_path / "aloha_tiny")
    run = tmp_path / "run"
    run_cli("dfx.train", "model=df_tiny", "task=aloha_transfer_cube", f"data.root={data}", "debug=smoke",
            "eval.episodes_per_task=2", "task.max_episode_steps=24", f"hydra.run.dir={run}")
    result = json.loads((run / "results.json").read_text())["by_nfe"]["2"]
    episodes = result["tasks"]["transfer_cube"]["episodes_detail"]
    assert len(episodes) == 2 and all(e["steps"] == 24 and not e["success"] for e in episodes)
    assert json.loads((run / "metrics.json").read_text())["suite"] == "aloha_transfer_cube"


def test_aloha_has_no_generator_yet_and_says_what_to_train_on(tmp_path):
    out = run_main("dfx.generate", "task=aloha_transfer_cube", f"root={tmp_path / 'x'}", check=False)
    assert out.returncode == 1 and "no scripted expert" in out.stderr and "data.root" in out.stderr
