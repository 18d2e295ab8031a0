"""What the evaluator needs from a simulator, behind one interface: a suite names its adapter
(``task.env``), and the closed loop, the policy's instruction vocabulary and the demonstration
checks ask it, never a simulator's modules.

An adapter says which tasks it knows and their instructions, builds one env per task (reused across
episodes), resets it to the layout of a seed, names the seed of episode ``i`` of a split (evaluation
seeds disjoint from demonstration seeds), its control rate, and what "holding still" is for its
action space. A second simulator is one more class and one line in ``ADAPTERS``.
"""

from __future__ import annotations

import numpy as np


class MetaWorldAdapter:
    """Meta-World v3, goal-observable, seeded continuous layouts (``dfx.envs.metaworld_env``)."""

    name = "metaworld"

    @property
    def fps(self) -> float:
        from dfx.envs.metaworld_env import FPS

        return FPS

    def check_tasks(self, tasks) -> list[str]:
        from dfx.envs.metaworld_tasks import check_tasks

        return check_tasks(tasks)

    def instruction(self, task: str) -> str:
        from dfx.envs.metaworld_tasks import INSTRUCTIONS

        return INSTRUCTIONS[task]

    def episode_seed(self, task: str, split: str, index: int) -> int:
        from dfx.envs.metaworld_tasks import episode_seed

        return episode_seed(task, split, index)

    def make(self, task: str, options: dict | None = None):
        from dfx.envs.metaworld_env import make_env

        return make_env(task, options)

    def reset(self, env, seed: int) -> np.ndarray:
        from dfx.envs.metaworld_env import reset

        return reset(env, seed)

    def hold_action(self, last: np.ndarray | None, dim: int) -> np.ndarray:
        """No motion (Meta-World's actions are position deltas, so zero), the gripper keeping its last
        command (0 before the first) so it does not drop what it holds. [dfx] choice; README, latency."""
        hold = np.zeros(dim, dtype=np.float32)
        if last is not None:
            hold[-1] = last[-1]
        return hold


ADAPTERS = {"metaworld": MetaWorldAdapter}


def adapter(env: str | None):
    """The adapter of a suite's ``task.env``, or a clear error for a suite without a simulator."""
    from dfx.errors import ConfigError

    if env not in ADAPTERS:
        known = ", ".join(ADAPTERS)
        raise ConfigError(f"task.env={env!r} has no simulator adapter (known: {known}): this suite cannot be "
                          "evaluated in closed loop")
    return ADAPTERS[env]()
