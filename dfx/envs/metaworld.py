"""Meta-World v3 behind the simulator interface: goal-observable, seeded continuous layouts
(``metaworld_env``), its tasks and instructions (``metaworld_tasks``), its scripted experts
(``metaworld_experts``)."""

from __future__ import annotations

import numpy as np

from dfx.envs.adapter import Simulator, register_adapter
from dfx.envs.metaworld_env import FPS, RENDER_VERSION, close_renderers, make_env, render, reset
from dfx.envs.metaworld_experts import expert_episodes
from dfx.envs.metaworld_tasks import INSTRUCTIONS, TASKS, check_tasks, episode_seed


class MetaWorldAdapter(Simulator):
    name = "metaworld"
    generator_version = 3  # bump when the experts write other data for the same settings

    @property
    def render_version(self) -> int:
        return RENDER_VERSION

    @property
    def fps(self) -> float:
        return FPS

    def known_tasks(self) -> tuple[str, ...]:
        return TASKS

    def check_tasks(self, tasks) -> list[str]:
        return check_tasks(tasks)

    def instruction(self, task: str) -> str:
        return INSTRUCTIONS[task]

    def vocabulary(self) -> list[str]:
        return list(INSTRUCTIONS.values())

    def episode_seed(self, task: str, split: str, index: int) -> int:
        return episode_seed(task, split, index)

    def make(self, task: str, options: dict | None = None):
        return make_env(task, options)

    def reset(self, env, seed: int) -> np.ndarray:
        return reset(env, seed)

    def render(self, env, size: int, camera: str) -> np.ndarray:
        return render(env, size, camera)

    def close(self, env) -> None:
        close_renderers(env)
        env.close()

    def hold_action(self, last: np.ndarray | None, dim: int, obs: np.ndarray | None = None) -> np.ndarray:
        """No motion (Meta-World's actions are position deltas, so zero), the gripper keeping its last
        command (0 before the first) so it does not drop what it holds. [dfx] choice; docs/latency.md."""
        hold = np.zeros(dim, dtype=np.float32)
        if last is not None:
            hold[-1] = last[-1]
        return hold

    def expert_episodes(self, settings: dict, summary: dict):
        return expert_episodes(settings, summary)

    def single_tasks(self) -> dict[str, dict]:
        return {task: {"defaults": ["_metaworld", "_self_"], "name": task, "tasks": [task]}
                for task in self.known_tasks()}


register_adapter("metaworld", MetaWorldAdapter)
