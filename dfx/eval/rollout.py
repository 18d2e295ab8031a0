"""The rollout engine (SPEC §7): episodes of one task run together, whole chunks, batched policy calls.

Each episode draws its sampling noise from its own generator keyed by (task, evaluation index, call index),
so it gets the same noise whichever other episodes share its batch. The policy predicts a chunk of H actions
for all running episodes at once; how many of them run before the next call is the executor's choice
(``dfx.eval.executors``; without latency all H). An episode succeeds if the task reports success at any step
(it stops there), fails after ``max_steps``, and a simulator fault ends only that episode, recorded with its
reason.
"""

from __future__ import annotations

import time
import zlib
from dataclasses import dataclass, field

import numpy as np
import torch

from dfx.envs.adapter import DEFAULT_ENV, Simulator, adapter
from dfx.eval.executors import executor
from dfx.eval.latency import DEFAULT_MODE, Latency


@dataclass
class EpisodeResult:
    seed: int
    success: bool
    steps: int
    fault: str | None = None
    done: bool = False
    held_steps: int = 0  # steps the robot held still waiting for a chunk (latency)
    chunk_steps: list[int] = field(default_factory=list)  # how many actions of each chunk ran (latency)


def episode_generator(task: str, index: int, call: int) -> torch.Generator:
    """The noise of evaluation episode ``index`` of ``task`` at its ``call``-th policy call."""
    key = np.random.SeedSequence([zlib.crc32(task.encode()), index, call]).generate_state(2, np.uint32)
    return torch.Generator().manual_seed(int(key[0]) << 32 | int(key[1]))


class RunningEpisode:
    """One running episode: its env, last observation, result, and (async) the actions it has queued."""

    def __init__(self, env, seed: int, max_steps: int, sim):
        self.env, self.max_steps, self.sim = env, max_steps, sim
        self.obs = sim.reset(env, seed)
        self.result = EpisodeResult(int(seed), False, 0)
        self.queue: list[np.ndarray] = []
        self.last: np.ndarray | None = None
        self.calls = 0

    def run(self, actions, held: bool = False) -> int:
        """Execute ``actions`` until the episode ends; returns how many ran."""
        r = self.result
        ran = 0
        for action in actions:
            if r.done:
                break
            try:
                if not np.isfinite(action).all():
                    raise FloatingPointError("policy produced a non-finite action")
                self.obs, _, _, truncated, info = self.env.step(action)
                if not held:
                    self.last = action
                if getattr(self.env, "_did_see_sim_exception", False):
                    raise RuntimeError("MuJoCo became unstable (simulator exception)")
            except Exception as err:  # noqa: BLE001 - any fault ends this episode only
                r.fault, r.done = f"{type(err).__name__}: {err}", True
                break
            r.steps += 1
            ran += 1
            r.held_steps += held
            r.success = bool(info["success"])
            if r.success or truncated or r.steps >= self.max_steps:
                r.done = True
        return ran

    def hold(self, steps: int, dim: int) -> None:
        self.run([self.sim.hold_action(self.last, dim, self.obs)] * steps, held=True)


@dataclass(frozen=True)
class RolloutSpec:
    """How the episodes of one task run (:func:`rollout_batch`).

    ``latency`` (:class:`dfx.eval.latency.Latency`, or None) charges each call ``k`` control steps; ``mode``
    says what the robot does meanwhile, each mode an executor of ``dfx.eval.executors``: ``sync`` holds still
    for ``k`` steps, then runs the new chunk from its first action; ``async`` keeps running its queue during
    the call and switches at the first action not covered, asking again at ``async_keep`` queued actions;
    ``lerobot_async`` is LeRobot's async client (blended overlap, the next call at half a chunk). Without
    latency (or at 0 steps) every mode runs every chunk whole, as an evaluation without latency.
    ``sim``: the simulator's adapter (``dfx.envs.adapter``; None: ``DEFAULT_ENV``'s). ``image``: (size,
    camera) of the frame the policy sees with each state (``observation.image``, float ``(B, 3, H, W)`` in
    [0, 1] as LeRobotDataset gives it in training), or None.
    """

    instruction: str
    max_steps: int
    nfe: int | None = None  # None: the policy's default
    latency: Latency | None = None
    mode: str = DEFAULT_MODE
    sim: Simulator | None = None
    image: tuple[int, str] | None = None


def rollout_batch(policy, envs, seeds, spec: RolloutSpec, noise_keys=None, call_times: list | None = None,
                  progress=None) -> list[EpisodeResult]:
    """Run ``len(seeds)`` episodes of one task together (one env per episode), as ``spec`` says.

    ``noise_keys``: one ``(task, evaluation index)`` per episode (its noise: :func:`episode_generator`),
    or None for torch's global generator. ``call_times``: a list each call's seconds are appended to;
    ``progress``: a bar updated per finished episode.
    """
    instruction, max_steps, nfe, latency, image = spec.instruction, spec.max_steps, spec.nfe, spec.latency, spec.image
    call_times = [] if call_times is None else call_times
    sim = spec.sim or adapter(DEFAULT_ENV)
    execute = executor(spec.mode)
    episodes = [RunningEpisode(env, s, max_steps, sim) for env, s in zip(envs, seeds)]
    running = list(range(len(episodes)))
    # async: the delay the next call is expected to cost (steps): a fixed latency's, else the last call's
    expected = (latency.fixed_steps or 0) if latency is not None else 0
    while running:
        state = torch.from_numpy(np.stack([episodes[i].obs for i in running]))
        generators = None
        if noise_keys is not None:
            generators = [episode_generator(*noise_keys[i], episodes[i].calls) for i in running]
        for i in running:
            episodes[i].calls += 1
        frames = {}  # only a policy that reads camera frames is passed them
        if image is not None:
            pixels = np.stack([sim.render(episodes[i].env, *image) for i in running])
            frames["images"] = {"observation.image": torch.from_numpy(pixels).permute(0, 3, 1, 2).float() / 255.0}
        start = time.perf_counter()
        chunk = policy.predict_chunk(state, [instruction] * len(running), nfe=nfe, generator=generators,
                                     **frames).numpy()
        call_times.append(time.perf_counter() - start)
        k = latency.delay_steps(call_times[-1]) if latency is not None else 0
        dim = chunk.shape[-1]
        for row, i in enumerate(list(running)):
            ep = episodes[i]
            ran = execute.run(ep, chunk[row], k, expected, dim)
            if latency is not None:
                ep.result.chunk_steps.append(ran)
            if ep.result.done:
                running.remove(i)
                if progress is not None:
                    progress.update(1)
        expected = k
    return [ep.result for ep in episodes]
