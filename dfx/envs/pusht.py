"""LeRobot's PushT (``gym-pusht``) behind the simulator interface, set up by LeRobot's own env config
(``lerobot.envs.configs.PushtEnv``: its gym id, control rate, episode length and keyword arguments).

The state is LeRobot's keypoint schema (``obs_type=environment_state_agent_pos``, as in
``lerobot/pusht_keypoints``): the agent's xy (``observation.state``, 2) and the T block's 8 keypoints
(``observation.environment_state``, 16), which dfx's data loader joins into an 18-dim state. An action is the
agent's target xy in the 512 × 512 workspace (absolute, so holding still is aiming at where the agent is).
Success is gym-pusht's own (``info["is_success"]``: the block covers more than 95% of the target). PushT has
no scripted expert here: train on LeRobot's dataset (``data.repo_id=lerobot/pusht_keypoints``, fetched once
with the hub) or on your own demonstrations, ``data.root=<LeRobotDataset>``.
"""

from __future__ import annotations

import numpy as np

from dfx.envs.adapter import Simulator, register_adapter
from dfx.errors import ConfigError

TASKS = {"pusht": "Push the T-shaped block onto the T-shaped target."}  # lerobot/pusht's task text
OBS_TYPE = "environment_state_agent_pos"


def lerobot_config():
    from lerobot.envs.configs import PushtEnv

    return PushtEnv(obs_type=OBS_TYPE)


class PushT:
    """gym-pusht's env with dfx's observation (one flat state) and ``info["success"]``."""

    def __init__(self, env):
        self.env = env

    @staticmethod
    def state(obs: dict) -> np.ndarray:
        return np.concatenate([obs["agent_pos"], obs["environment_state"]]).astype(np.float32)

    def reset(self, seed: int) -> np.ndarray:
        obs, _ = self.env.reset(seed=seed)
        return self.state(obs)

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(np.asarray(action, dtype=np.float64))
        return self.state(obs), reward, terminated, truncated, {**info, "success": bool(info["is_success"])}

    def close(self) -> None:
        self.env.close()


class PushTAdapter(Simulator):
    name = "pusht"

    @property
    def fps(self) -> float:
        return float(lerobot_config().fps)

    def known_tasks(self) -> tuple[str, ...]:
        return tuple(TASKS)

    def instruction(self, task: str) -> str:
        return TASKS[task]

    def make(self, task: str, options: dict | None = None) -> PushT:
        import gym_pusht  # noqa: F401 - registers gym_pusht/PushT-v0
        import gymnasium as gym

        self.check_tasks([task])
        self.refuse_options(options)
        config = lerobot_config()
        return PushT(gym.make(f"gym_{config.type}/{config.task}", **config.gym_kwargs))

    def reset(self, env: PushT, seed: int) -> np.ndarray:
        return env.reset(seed)

    def hold_action(self, last: np.ndarray | None, dim: int, obs: np.ndarray | None = None) -> np.ndarray:
        """Aim at where the agent is (PushT's actions are absolute target positions)."""
        if obs is not None:
            return np.asarray(obs[:dim], dtype=np.float32)
        return np.asarray(last, dtype=np.float32) if last is not None else np.zeros(dim, dtype=np.float32)

    def expert_episodes(self, settings: dict, summary: dict):
        raise ConfigError("task.env=pusht has no scripted expert in dfx: train on LeRobot's PushT demonstrations "
                          "(data.repo_id=lerobot/pusht_keypoints, fetched once with the hub) or on "
                          "your own LeRobotDataset (data.root=...) with observation.state (2), "
                          "observation.environment_state (16) and action (2)")


register_adapter("pusht", PushTAdapter)
