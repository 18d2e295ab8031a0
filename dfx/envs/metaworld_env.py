"""Goal-observable Meta-World environments with seeded, continuous random initial layouts.

Facts (DESIGN.md): ``env.reset(seed=…)`` ignores the seed, so episodes are seeded with
``env.seed(s)`` before ``reset``; continuous random layouts need ``_freeze_rand_vec=False`` and
``seeded_rand_vec=True``; building an env is slow, so build one per task (or per batch slot) and
reseed it between episodes.
"""

from __future__ import annotations

import os
import warnings

import numpy as np

from dfx.envs import twin_goal
from dfx.envs.metaworld_tasks import check_tasks
from dfx.envs.moving_goal import DEFAULT_OPTIONS, MOVING_TASKS, MovingGoal

STATE_DIM, ACTION_DIM, FPS, MAX_STEPS = 39, 4, 80, 500
RENDER_VERSION = 2  # bump when render() draws other frames (1: with shadows); names datasets with frames
# Offscreen rendering without a display: EGL (Mesa's software renderer where there is no GPU). Read by
# MuJoCo when it is first imported, so it is set before Meta-World is; a user's own MUJOCO_GL wins.
os.environ.setdefault("MUJOCO_GL", "egl")


def quiet_metaworld() -> None:
    # Meta-World's scripted experts warn on every step whose gain saturates; the env clips anyway.
    warnings.filterwarnings("ignore", message=".*Constant\\(s\\) may be too high.*")
    warnings.filterwarnings("ignore", module="gymnasium")


def make_env(task: str, options: dict | None = None):
    """The task's env; a dynamic task (``reach-moving-v3``) is its Meta-World env with a moving goal,
    ``options`` its motion (``goal_radius``, ``goal_period_s``; task config ``env_options``)."""
    quiet_metaworld()
    from metaworld.env_dict import ALL_V3_ENVIRONMENTS_GOAL_OBSERVABLE

    check_tasks([task])
    if task in MOVING_TASKS:
        return MovingGoal(make_env(MOVING_TASKS[task]), FPS, **{**DEFAULT_OPTIONS, **(options or {})})
    if task in twin_goal.TWIN_TASKS:
        options = {**twin_goal.DEFAULT_OPTIONS, **(options or {})}
        return twin_goal.TwinGoal(make_env(twin_goal.TWIN_TASKS[task]), **options)
    env = ALL_V3_ENVIRONMENTS_GOAL_OBSERVABLE[f"{task}-goal-observable"](seed=0)
    env._freeze_rand_vec = False
    env.seeded_rand_vec = True
    env.max_path_length = MAX_STEPS
    return env


def reset(env, seed: int) -> np.ndarray:
    """Reset to the layout of ``seed`` (the same seed always gives the same layout)."""
    env.seed(int(seed))
    obs, _ = env.reset()
    return obs.astype(np.float32)


def render(env, size: int, camera: str = "corner") -> np.ndarray:
    """The env's current frame from ``camera``, ``(size, size, 3)`` uint8, upright, without shadows. One
    renderer per env and size, kept on the env (building one costs more than a frame).

    Shadows are off (``RENDER_VERSION`` 2): Mesa's software renderer spends about four fifths of a 64×64 frame
    on Meta-World's 4096² shadow map, and at 64 px the frame barely changes (``dfx.bench mode=pixels``)."""
    import mujoco

    renderers = env.__dict__.setdefault("_dfx_renderers", {})
    if size not in renderers:
        renderers[size] = mujoco.Renderer(env.model, size, size)
    renderer = renderers[size]
    renderer.update_scene(env.data, camera=camera)
    renderer.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = 0
    return renderer.render()[::-1].copy()  # Meta-World's corner cameras render upside down


def close_renderers(env) -> None:
    for renderer in env.__dict__.pop("_dfx_renderers", {}).values():
        renderer.close()
