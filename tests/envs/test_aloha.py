"""LeRobot's ALOHA scenes as dfx suites: the adapter (layouts from the seed as gym-aloha draws them, joint and
object state, holding still), and a dfx policy trained with ``debug=smoke`` on a small dataset written in the
suite's schema (observation.state 14, observation.environment_state 7, action 14), evaluated in the scene."""

from __future__ import annotations

import json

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


@pytest.mark.slow  # a generation and a training subprocess
def test_the_scripted_expert_writes_demonstrations_a_dfx_policy_trains_on_and_is_evaluated(tmp_path):
    data = tmp_path / "aloha_demos"
    out = run_main("dfx.generate", "task=aloha_transfer_cube", "task.episodes_per_task=2", f"root={data}").stdout
    assert "transfer_cube" in out and "expert success" in out and "(2/" in out
    info = json.loads((data / "meta" / "info.json").read_text())["features"]
    assert info["observation.state"]["shape"] == [14] and info["observation.environment_state"]["shape"] == [7]
    run = tmp_path / "run"
    run_cli("dfx.train", "model=df_tiny", "task=aloha_transfer_cube", f"data.root={data}", "debug=smoke",
            "eval.episodes_per_task=2", "task.max_episode_steps=24", f"hydra.run.dir={run}")
    result = json.loads((run / "results.json").read_text())["by_nfe"]["2"]
    episodes = result["tasks"]["transfer_cube"]["episodes_detail"]
    assert len(episodes) == 2 and all(e["steps"] == 24 and not e["success"] for e in episodes)
    assert json.loads((run / "metrics.json").read_text())["suite"] == "aloha_transfer_cube"
    # The diagnostics read the same run: stages from the evaluator's own episodes (so the record's successes),
    # and DF's passes offline on its validation chunks.
    stages = run_main("dfx.diagnose", f"run={run}", "nfe=2", "chunks=false",
                      f"out={tmp_path / 'stages.json'}").stdout
    assert "0/2 succeed (0 episodes end otherwise than the record); highest reward stage reached ≥1:" in stages
    assert "≥4: 0" in stages and "physics faults 0" in stages, stages
    passes = run_main("dfx.diagnose", f"run={run}", "nfe=[1,2]", "rollouts=false", "val_batches=1").stdout
    assert "DF@1 on validation chunks: MSE" in passes and "DF@2 on validation chunks: MSE" in passes, passes
    assert "pass-1 tokens" in passes and "DF@2 from oracle tokens MSE" in passes and "jitter" in passes


def test_the_expert_transfers_the_cube_in_the_joint_scene():
    """One scripted demonstration replayed in the scene dfx evaluates in ends in the scene's own success."""
    from dfx.envs.aloha_expert import transfer_cube_episode

    sim = adapter()
    states, actions, success = transfer_cube_episode(sim.make("transfer_cube"), 0)
    assert success and states.shape[1] == 21 and actions.shape == (len(states), 14)
    assert states[-1][16] > 0.1  # the cube is off the table (its centre rests at 0.02)


def test_the_expert_inserts_the_peg_in_the_joint_scene():
    """The scripted insertion, replayed in the joint scene, ends in the scene's own success (the peg touches the
    pin), with the peg and the socket both off the table."""
    from dfx.envs.aloha_expert import insertion_episode

    states, actions, success = insertion_episode(adapter().make("insertion"), 0)
    assert success and states.shape[1] == 28 and actions.shape == (len(states), 14)
    assert states[-1][16] > 0.05 and states[-1][23] > 0.05  # peg and socket centres rest at 0.01 and 0.022


def test_the_insertion_controller_turns_the_peg_onto_the_sockets_axis():
    """The pieces the insertion controller steers by, against hand-computed values."""
    from dm_control.utils.transformations import axisangle_to_quat, quat_mul

    from dfx.envs.aloha_expert import quat_about_y, x_axis

    assert np.allclose(x_axis(np.array([1.0, 0, 0, 0])), [1, 0, 0])
    assert np.allclose(x_axis(quat_about_y(90)), [0, 0, -1])  # the left gripper's DOWN: its x axis points down
    assert np.allclose(x_axis(quat_about_y(-90)), [0, 0, 1])
    assert np.allclose(x_axis(axisangle_to_quat(np.array([0, 0, np.pi / 2]))), [0, 1, 0])
    # the turn the controller accumulates, cross(peg axis, socket axis), turns the peg's axis towards the socket's
    peg, socket = np.array([1.0, 0, 0]), np.array([np.cos(0.2), 0, np.sin(0.2)])
    step = axisangle_to_quat(0.5 * np.cross(peg, socket))
    assert np.dot(x_axis(quat_mul(step, np.array([1.0, 0, 0, 0]))), socket) > np.dot(peg, socket)
