"""A Meta-World task with two identical goals: reach either one.

``reach-twin-v3`` is reach-v3 with a second goal, the mirror image of reach-v3's across the vertical
plane through the hand's start (at least ``min_separation`` metres apart). Both are in the state:
reach-v3's where goal-observable Meta-World puts it (the last 3 entries), the twin in the slots reach-v3
leaves unused (entries 11-13, the second object's position). Success: the hand within 5 cm of either.
Its expert (style ``bimodal``) goes straight to one of them, and every layout is demonstrated once to
each, so nothing in the state says which: the mean of the demonstrations heads for the point between
them, where neither is. A candidate for the suite where the conditional mean fails (issue 33).
"""

from __future__ import annotations

import numpy as np

TWIN_TASKS = {"reach-twin-v3": "reach-v3"}  # task → the Meta-World task it adds a twin goal to
DEFAULT_OPTIONS = {"min_separation": 0.16}
TWIN_SLOTS = slice(11, 14)
SUCCESS_RADIUS = 0.05  # reach-v3's own threshold


class TwinGoal:
    """Wraps a goal-observable Meta-World env (``seed``/``reset``/``step``/``close`` like it)."""

    def __init__(self, env, min_separation: float):
        if min_separation < 0:
            raise ValueError(f"min_separation={min_separation} must be >= 0")
        self.env, self.min_separation = env, min_separation
        self.goals = None

    def __getattr__(self, name):  # everything else (data, model, max_path_length, ...) is the env's
        return getattr(self.env, name)

    def seed(self, seed: int) -> None:
        self.env.seed(seed)

    def _observe(self, obs: np.ndarray) -> np.ndarray:
        obs = np.array(obs, copy=True)
        obs[-3:], obs[TWIN_SLOTS] = self.goals
        return obs

    def reset(self, **kwargs):
        obs, info = self.env.reset(**kwargs)
        hand_x = float(obs[0])
        goal = np.array(self.env._target_pos, dtype=np.float64)
        half = max(abs(goal[0] - hand_x), self.min_separation / 2)
        side = 1.0 if goal[0] >= hand_x else -1.0
        goal[0] = hand_x + side * half
        twin = goal.copy()
        twin[0] = hand_x - side * half
        self.goals = (goal, twin)
        self.env._target_pos = goal
        self.env.model.site("goal").pos = goal
        return self._observe(obs), info

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        hand = np.asarray(obs[:3], dtype=np.float64)
        info = {**info, "success": float(min(np.linalg.norm(hand - g) for g in self.goals) < SUCCESS_RADIUS)}
        return self._observe(obs), reward, terminated, truncated, info

    def close(self) -> None:
        self.env.close()


def position_between(obs: np.ndarray) -> float:
    """Where the hand (state[:3]) is along the axis through the two goals: f = (hand − midpoint) · axis /
    (half the separation), 0 midway (where the demonstrations' mean heads and neither goal counts), ±1 at
    reach-v3's goal (+1, state[-3:]) or its twin (−1, state[11:14])."""
    goal, twin = obs[-3:], obs[TWIN_SLOTS]
    half = (goal - twin) / 2
    return float((obs[:3] - (goal + twin) / 2) @ half / (half @ half))
