"""A dynamic Meta-World task: reach a goal that moves on a horizontal circle during the episode.

``reach-moving-v3`` is reach-v3 whose goal starts where reach-v3 puts it and then moves on a horizontal
circle through that point (radius ``goal_radius`` metres, one turn per ``goal_period_s`` seconds, a
seeded phase and direction). Success is reach-v3's own: the hand within 5 cm of the goal *now*. The goal's motion is
in the state: its position where goal-observable Meta-World puts it (the last 3 entries) and its
velocity in metres per second in the slots reach-v3 leaves unused (entries 11-13, the second
object's position). The previous frame (entries 18-35) is Meta-World's own previous observation, which
this wrapper does not see: its copy of those slots stays 0, so the state carries the goal's velocity
now, not its past. A policy that reacts late aims where the goal was: with ``eval.latency`` the
world moves on while it computes.
"""

from __future__ import annotations

import numpy as np

MOVING_TASKS = {"reach-moving-v3": "reach-v3"}  # dynamic task → the Meta-World task it moves the goal of
DEFAULT_OPTIONS = {"goal_radius": 0.08, "goal_period_s": 4.0}
VELOCITY_SLOTS = slice(11, 14)


class MovingGoal:
    """Wraps a goal-observable Meta-World env (``seed``/``reset``/``step``/``close`` like it)."""

    def __init__(self, env, fps: float, goal_radius: float, goal_period_s: float):
        if goal_radius < 0 or goal_period_s <= 0:
            raise ValueError(f"goal_radius={goal_radius} must be >= 0 and goal_period_s={goal_period_s} > 0")
        self.env, self.dt = env, 1.0 / fps
        self.radius, self.omega = goal_radius, 2 * np.pi / goal_period_s
        self._rng = np.random.default_rng(0)
        self.centre = self.phase = self.direction = None
        self.t = 0

    def __getattr__(self, name):  # everything else (data, model, max_path_length, ...) is the env's
        return getattr(self.env, name)

    def seed(self, seed: int) -> None:
        self.env.seed(seed)
        self._rng = np.random.default_rng(seed)

    def goal(self, t: int) -> np.ndarray:
        angle = self.phase + self.direction * self.omega * t * self.dt
        return self.centre + self.radius * np.array([np.cos(angle) - np.cos(self.phase), np.sin(angle)
                                                     - np.sin(self.phase), 0.0])

    def velocity(self, t: int) -> np.ndarray:
        angle = self.phase + self.direction * self.omega * t * self.dt
        return self.radius * self.direction * self.omega * np.array([-np.sin(angle), np.cos(angle), 0.0])

    def _place_goal(self) -> None:
        target = self.goal(self.t)
        self.env._target_pos = target
        self.env.model.site("goal").pos = target

    def _with_velocity(self, obs: np.ndarray) -> np.ndarray:
        obs = np.array(obs, copy=True)
        obs[VELOCITY_SLOTS] = self.velocity(self.t)
        obs[-3:] = self.env._target_pos
        return obs

    def reset(self, **kwargs):
        obs, info = self.env.reset(**kwargs)
        self.centre = np.array(self.env._target_pos, dtype=np.float64)
        self.phase = float(self._rng.uniform(0, 2 * np.pi))
        self.direction = float(self._rng.choice([-1.0, 1.0]))
        self.t = 0
        self._place_goal()
        return self._with_velocity(obs), info

    def step(self, action):
        self.t += 1
        self._place_goal()  # the goal moves first: the step's success is judged against where it is now
        obs, reward, terminated, truncated, info = self.env.step(action)
        return self._with_velocity(obs), reward, terminated, truncated, info

    def close(self) -> None:
        self.env.close()


def tracking_target(obs: np.ndarray, lead_s: float) -> np.ndarray:
    """Where a tracking expert aims: the goal ``lead_s`` seconds ahead along its current velocity."""
    return obs[-3:] + lead_s * obs[VELOCITY_SLOTS]
