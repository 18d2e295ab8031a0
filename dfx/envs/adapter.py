"""What dfx needs from a simulator, behind one interface: a suite names its adapter (``task.env``), and
the evaluator, the demonstration generator, the data checks and the policy's instruction vocabulary ask
it, never a simulator's modules.

An adapter (:class:`Simulator`) says which tasks it knows and their instructions, builds one env per
task (reused across episodes), resets it to the layout of a seed, names the seed of episode ``i`` of a
split (evaluation seeds disjoint from demonstration seeds), its control rate, what "holding still" is for
its action space, and (optionally) its scripted expert's demonstrations. An env's ``step(action)``
returns ``(obs, reward, terminated, truncated, info)`` with ``info["success"]``.

Every simulator registers itself in ``ADAPTERS`` (README, "Add a simulator"): a module
``dfx/envs/<name>.py`` that calls :func:`register_adapter` is found by ``task.env=<name>`` (Meta-World's is
``metaworld.py``); a module outside dfx is named in ``DFX_PLUGINS``.
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np

from dfx.errors import ConfigError
from dfx.methods import discover

DEFAULT_ENV = "metaworld"  # the embedded benchmark; its vocabulary is the VLM presets' (portable checkpoints)


class Simulator:
    """The interface; a subclass sets ``name``, ``fps``, ``generator_version`` and implements the methods."""

    name: str
    fps: float                 # control steps per second (what latency is converted at)
    generator_version = 1      # bump when its expert writes other data for the same settings
    render_version = 1         # bump when render() draws other frames (names the datasets that store frames)
    stores_environment_state = False  # its datasets keep the scene's state apart (task.agent_state_dim splits it)
    reward_stages = 0          # > 0: its reward counts stages 1..n of a task (success = n); dfx.diagnose reports
    #                            the highest stage each episode reaches

    def known_tasks(self) -> tuple[str, ...]:
        raise NotImplementedError

    def instruction(self, task: str) -> str:
        raise NotImplementedError

    def check_tasks(self, tasks) -> list[str]:
        unknown = [t for t in tasks if t not in self.known_tasks()]
        if unknown:
            raise ConfigError(f"unknown {self.name} task(s) {unknown}; known tasks: {', '.join(self.known_tasks())}")
        return list(tasks)

    def vocabulary(self) -> list[str]:
        """Every instruction it can give (a VLM encoder's word vocabulary)."""
        return [self.instruction(t) for t in self.known_tasks()]

    def episode_seed(self, task: str, split: str, index: int) -> int:
        """Seed of episode ``index`` of a split: demonstrations from 0, evaluations from 100 000 in a block of
        the task's own (disjoint for any dataset size here). Meta-World keeps its own rule."""
        import zlib

        return zlib.crc32(task.encode()) % 1000 * 1_000_000 + {"demo": 0, "eval": 100_000}[split] + index

    def refuse_options(self, options: dict | None) -> None:
        """For simulators whose tasks take no ``task.env_options``."""
        if options:
            raise ConfigError(f"task.env_options={options} is not supported for task.env={self.name}: leave it unset")

    def make(self, task: str, options: dict | None = None):
        raise NotImplementedError

    def reset(self, env, seed: int) -> np.ndarray:
        raise NotImplementedError

    def render(self, env, size: int, camera: str) -> np.ndarray:
        """The env's current camera frame, ``(size, size, 3)`` uint8 (suites with ``task.image_size``)."""
        raise ConfigError(f"task.env={self.name!r} renders no camera frames: drop task.image_size")

    def close(self, env) -> None:
        env.close()

    def hold_action(self, last: np.ndarray | None, dim: int, obs: np.ndarray | None = None) -> np.ndarray:
        """The action that holds still (latency), given the last action run (None before the first) and the
        current observation: zero by default (delta actions)."""
        return np.zeros(dim, dtype=np.float32)

    def expert_episodes(self, settings: dict, summary: dict) -> Iterator:
        """Demonstrations (``dfx.episode.Episode``) of ``settings['tasks']``; fills ``summary``."""
        raise ConfigError(f"task.env={self.name!r} has no scripted expert: train on your own data (data.root=...)")

    def single_tasks(self) -> dict[str, dict]:
        """``task=<name>`` suites of one task each (Hydra ConfigStore nodes), if it offers them."""
        return {}


ADAPTERS: dict[str, type] = {}


def register_adapter(name: str, cls: type) -> type:
    """Add a simulator (called by its own module at import)."""
    if name in ADAPTERS and ADAPTERS[name] is not cls:
        raise ConfigError(f"task.env={name!r} is registered twice (dfx/envs/adapter.py and a plugin)")
    ADAPTERS[name] = cls
    return cls


def adapter(env: str | None) -> Simulator:
    """The adapter of a suite's ``task.env``, or a clear error for a suite without a simulator."""
    if env is not None and env not in ADAPTERS:
        discover(str(env), "dfx.envs")
    if env not in ADAPTERS:
        known = ", ".join(ADAPTERS)
        raise ConfigError(f"task.env={env!r} has no simulator adapter (known: {known}): this suite cannot be "
                          "evaluated in closed loop")
    cls = ADAPTERS[env]
    missing = unimplemented(cls)
    if missing:
        raise ConfigError(f"task.env={env!r}: its adapter {cls.__name__} does not implement {', '.join(missing)} "
                          "(README, 'Add a simulator', lists an adapter's contract)")
    return cls()


REQUIRED = ("known_tasks", "instruction", "make", "reset")  # what every suite of a simulator calls


def unimplemented(cls: type) -> list[str]:
    """The parts of :class:`Simulator`'s contract ``cls`` leaves out: its required methods, ``name`` and ``fps``."""
    missing = [m for m in REQUIRED if getattr(cls, m) is getattr(Simulator, m)]
    missing += [a for a, kind in (("name", str), ("fps", (int, float)))  # a value, or a property computing it
                if not isinstance(getattr(cls, a, None), (kind, property))]
    return missing


def instruction_vocabulary(env: str | None) -> list[str]:
    """The instructions a suite's VLM vocabulary covers: its simulator's, else (no simulator) the default's."""
    return adapter(env or DEFAULT_ENV).vocabulary()


def single_task_suites() -> dict[str, dict]:
    """Every one-task suite the built-in simulators offer (``task=reach-wall-v3``)."""
    adapter(DEFAULT_ENV)  # registered on its first lookup
    suites = {}
    for name in ADAPTERS:
        suites |= adapter(name).single_tasks()
    return suites


def single_task_help() -> list[str]:
    adapter(DEFAULT_ENV)
    return [f"or any of the {len(adapter(name).single_tasks())} {name} task names, e.g. "
            f"{next(iter(adapter(name).single_tasks()), '')}" for name in ADAPTERS if adapter(name).single_tasks()]
