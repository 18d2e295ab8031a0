"""Meta-World wrappers, seeds and experts, on real MuJoCo at tiny sizes."""

import numpy as np
import pytest

from dfx.envs.metaworld_env import make_env, reset
from dfx.envs.metaworld_experts import DEFAULTS as OPTIONS
from dfx.envs.metaworld_experts import WALL_X, run_expert_episode
from dfx.envs.metaworld_tasks import INSTRUCTIONS, SPLIT, TASKS, check_tasks, episode_seed


def test_fifty_tasks_each_with_an_instruction():
    from metaworld.env_dict import ALL_V3_ENVIRONMENTS

    from dfx.envs.moving_goal import MOVING_TASKS
    from dfx.envs.twin_goal import TWIN_TASKS

    # Meta-World's 50, plus dfx's tasks built on one of them (moving goal, twin goal); every instruction distinct
    ours = {**MOVING_TASKS, **TWIN_TASKS}
    assert set(TASKS) == set(ALL_V3_ENVIRONMENTS) | set(ours) and set(ours.values()) <= set(TASKS)
    assert len(set(INSTRUCTIONS.values())) == len(TASKS) == 52


def test_demo_and_eval_seeds_never_overlap():
    demo = {episode_seed(t, "demo", i) for t in TASKS for i in range(0, SPLIT, 997)}
    evals = {episode_seed(t, "eval", i) for t in TASKS for i in range(0, SPLIT, 997)}
    assert not demo & evals
    for t in TASKS:  # within a task the two ranges are disjoint intervals
        assert episode_seed(t, "demo", SPLIT - 1) < episode_seed(t, "eval", 0)


def test_unknown_task_names_fail_clearly():
    with pytest.raises(ValueError, match="unknown Meta-World task"):
        check_tasks(["reach-v3", "fly-v3"])


def test_seeded_resets_are_continuous_and_repeatable():
    env = make_env("reach-v3")
    a, b, c = reset(env, 11), reset(env, 12), reset(env, 11)
    assert np.array_equal(a, c) and not np.allclose(a[-3:], b[-3:])
    assert a.shape == (39,)


def test_mixed_operators_take_different_routes_from_one_layout():
    """Each operator of the mixed expert succeeds, and their first moves point different ways."""
    env = make_env("push-v3")
    seed = episode_seed("push-v3", "demo", 0)
    first_moves = []
    for op in OPTIONS["operators"]:
        states, actions, first = run_expert_episode(env, "push-v3", seed, "mixed", {**OPTIONS, "operators": [op]}, 500)
        assert first is not None
        first_moves.append(actions[0, :3])
    direct, left, right = first_moves
    assert left[0] < direct[0] - 0.3 and right[0] > direct[0] + 0.3  # away from the start along x, opposite ways


@pytest.mark.parametrize("style", ["clean", "noisy", "multimodal", "mixed"])
def test_expert_styles_succeed(style):
    env = make_env("reach-v3")
    firsts = [
        run_expert_episode(env, "reach-v3", episode_seed("reach-v3", "demo", i), style, OPTIONS, 200)[2]
        for i in range(3)
    ]
    assert all(f is not None for f in firsts)


def test_bimodal_expert_goes_around_the_wall_on_both_sides():
    env = make_env("reach-wall-v3")
    sides = []
    for i in range(8):
        states, actions, first = run_expert_episode(
            env, "reach-wall-v3", episode_seed("reach-wall-v3", "demo", i), "bimodal", OPTIONS, 300
        )
        assert first is not None
        at_wall = states[np.argmin(np.abs(states[:, 1] - 0.75)), 0]  # hand x where it crosses the wall
        assert at_wall < -0.02 or at_wall > 0.22
        sides.append(at_wall > WALL_X)
    assert any(sides) and not all(sides)


def test_bimodal_demos_show_each_layout_with_both_routes(tmp_path):
    from dfx.data.datasets import open_dataset
    from dfx.data.demos import ensure_demos
    from tests.conftest import make_cfg

    task = make_cfg("task=bimodal", "task.tasks=[reach-wall-v3]", "task.episodes_per_task=4").task
    ds = open_dataset(ensure_demos(task, tmp_path, root=tmp_path / "bi"))
    cols = ds.hf_dataset.with_format("numpy")[:]
    first = [cols["observation.state"][cols["episode_index"] == e][0] for e in range(4)]
    assert np.allclose(first[0], first[1]) and np.allclose(first[2], first[3])  # same layout, twice
    assert not np.allclose(first[0], first[2])
    sides = []
    for e in range(4):
        s = cols["observation.state"][cols["episode_index"] == e]
        sides.append(s[np.argmin(np.abs(s[:, 1] - 0.75)), 0] > WALL_X)
    assert sides == [False, True, False, True]


def test_the_average_route_is_blocked_by_the_wall():
    """Straight through the middle, between the two routes, the hand cannot reach the goal."""
    env = make_env("reach-wall-v3")
    obs = reset(env, episode_seed("reach-wall-v3", "demo", 0))
    for _ in range(150):
        target = np.array([WALL_X, 0.84, 0.08])
        obs, _, _, _, info = env.step(np.append(np.clip(10 * (target - obs[:3]), -1, 1), -1.0))
        assert not info["success"]
    assert obs[1] < 0.75  # stuck in front of the wall
