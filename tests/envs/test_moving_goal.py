"""The dynamic task: reach-v3 with a goal that moves during the episode, its motion in the state."""

import numpy as np

from dfx.envs.metaworld_env import FPS, make_env, reset
from dfx.envs.moving_goal import VELOCITY_SLOTS


def goals(seed: int, steps: int = 40, options=None):
    env = make_env("reach-moving-v3", options)
    obs = [reset(env, seed)]
    for _ in range(steps):
        obs.append(env.step(np.zeros(4, np.float32))[0])
    env.close()
    return np.array(obs)


def test_the_goal_moves_on_its_circle_and_its_velocity_is_in_the_state():
    obs = goals(7)
    goal, velocity = obs[:, -3:], obs[:, VELOCITY_SLOTS]
    assert np.linalg.norm(goal[-1] - goal[0]) > 0.03  # it moved
    assert np.allclose(goal[:, 2], goal[0, 2])  # horizontally
    speed = 2 * np.pi * 0.08 / 4.0
    assert np.allclose(np.linalg.norm(velocity, axis=1), speed, rtol=1e-6)
    finite = (goal[1:] - goal[:-1]) * FPS  # the state's velocity is the goal's actual motion
    assert np.allclose(finite, (velocity[1:] + velocity[:-1]) / 2, atol=2e-3)


def test_seeded_motion_and_options():
    a, b, c = goals(7), goals(7), goals(8)
    assert np.array_equal(a, b) and not np.allclose(a[:, -3:], c[:, -3:])
    still = goals(7, options={"goal_radius": 0.0})
    assert np.allclose(still[:, -3:], still[0, -3:])


def test_success_is_judged_against_where_the_goal_is_now():
    env = make_env("reach-moving-v3")
    obs = reset(env, 3)
    for _ in range(60):  # chase the goal's current position
        hand, goal = obs[:3], obs[-3:]
        obs, _, _, _, info = env.step(np.clip(10 * np.r_[goal - hand, 0.0], -1, 1).astype(np.float32))
        if info["success"]:
            break
    assert info["success"] and np.linalg.norm(env.data.site("goal").xpos - obs[-3:]) < 1e-6


def test_the_dynamic_task_adds_no_word_to_the_vlm_vocabulary():
    import re

    from dfx.envs.metaworld_tasks import INSTRUCTIONS
    from dfx.envs.moving_goal import MOVING_TASKS

    words = lambda text: set(re.findall(r"\w+", text.lower()))  # noqa: E731
    metaworld = set().union(*(words(t) for k, t in INSTRUCTIONS.items() if k not in MOVING_TASKS))
    assert all(words(INSTRUCTIONS[k]) <= metaworld for k in MOVING_TASKS)
