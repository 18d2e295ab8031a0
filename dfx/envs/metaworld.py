"""Meta-World v3 behind the simulator interface: goal-observable, seeded continuous layouts
(``metaworld_env``), its tasks and instructions (``metaworld_tasks``), its scripted experts
(``metaworld_experts``)."""

from __future__ import annotations

import numpy as np

from dfx.envs.adapter import Simulator, register_adapter


class MetaWorldAdapter(Simulator):
    name = "metaworld"
    generator_version = 3  # bump when the experts write other data for the same settings

    @property
    def render_version(self) -> int:
        from dfx.envs.metaworld_env import RENDER_VERSION

        return RENDER_VERSION

    @property
    def fps(self) -> float:
        from dfx.envs.metaworld_env import FPS

        return FPS

    def known_tasks(self) -> tuple[str, ...]:
        from dfx.envs.metaworld_tasks import TASKS

        return TASKS

    def check_tasks(self, tasks) -> list[str]:
        from dfx.envs.metaworld_tasks import check_tasks

        return check_tasks(tasks)

    def instruction(self, task: str) -> str:
        from dfx.envs.metaworld_tasks import INSTRUCTIONS

        return INSTRUCTIONS[task]

    def vocabulary(self) -> list[str]:
        from dfx.envs.metaworld_tasks import INSTRUCTIONS

        return list(INSTRUCTIONS.values())

    def episode_seed(self, task: str, split: str, index: int) -> int:
        from dfx.envs.metaworld_tasks import episode_seed

        return episode_seed(task, split, index)

    def make(self, task: str, options: dict | None = None):
        from dfx.envs.metaworld_env import make_env

        return make_env(task, options)

    def reset(self, env, seed: int) -> np.ndarray:
        from dfx.envs.metaworld_env import reset

        return reset(env, seed)

    def render(self, env, size: int, camera: str) -> np.ndarray:
        from dfx.envs.metaworld_env import render

        return render(env, size, camera)

    def close(self, env) -> None:
        from dfx.envs.metaworld_env import close_renderers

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
        from dfx.envs.metaworld_experts import expert_episodes

        return expert_episodes(settings, summary)

    def single_tasks(self) -> dict[str, dict]:
        return {task: {"defaults": ["_metaworld", "_self_"], "name": task, "tasks": [task]}
                for task in self.known_tasks()}


register_adapter("metaworld", MetaWorldAdapter)
