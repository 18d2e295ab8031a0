"""A learnable toy task without a simulator: a 2-D point reaches or flees a goal, by instruction.

State ``(6,)`` = position, goal, previous action; action ``(2,)`` = velocity command in [-1, 1].
The instruction alone decides the direction, so a policy must read the text as well as the
state. ``synthetic_vision`` adds a small camera image that shows the goal as a bright dot.
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np

from dfx.episode import Episode

STEP = 0.1  # position change per unit action


def render_goal(goal: np.ndarray, size: int) -> np.ndarray:
    """``(size, size, 3)`` uint8 picture: dark background, the goal (in [-1, 1]²) as a 3×3 dot."""
    img = np.full((size, size, 3), 20, dtype=np.uint8)
    col, row = np.clip(((goal + 1) / 2 * (size - 1)).round().astype(int), 1, size - 2)
    img[row - 1 : row + 2, col - 1 : col + 2] = (255, 200, 40)
    return img


def synthetic_episode(rng: np.random.Generator, reach: bool, steps: int, image_size: int | None) -> dict:
    pos, goal = rng.uniform(-0.5, 0.5, 2), rng.uniform(-1, 1, 2)
    previous = np.zeros(2)
    states, actions = [], []
    for _ in range(steps):
        direction = goal - pos if reach else pos - goal
        action = np.clip(3.0 * direction, -1, 1) + rng.normal(0, 0.02, 2)
        states.append(np.concatenate([pos, goal, previous]))
        actions.append(action)
        pos, previous = pos + STEP * action, action
    out = {"states": np.array(states, np.float32), "actions": np.array(actions, np.float32)}
    if image_size:
        out["images"] = {"observation.image": np.repeat(render_goal(goal, image_size)[None], steps, 0)}
    return out


def synthetic_episodes(settings: dict, summary: dict) -> Iterator[Episode]:
    """``episodes_per_task`` episodes per instruction (the first reaches, the second flees).

    ``summary`` is left empty: there is no expert that could fail."""
    reach_text, flee_text = settings["tasks"]
    rng = np.random.default_rng(settings.get("seed", 0))
    for text, reach in ((reach_text, True), (flee_text, False)):
        for _ in range(settings["episodes_per_task"]):
            ep = synthetic_episode(rng, reach, settings["max_episode_steps"], settings.get("image_size"))
            yield Episode(ep["states"], ep["actions"], text, ep.get("images"))
