"""Closed-loop evaluation in a simulator (SPEC §7; any ``dfx.envs`` adapter, Meta-World by default):
paired seeds, whole chunks, batched policy calls.

Every checkpoint sees the same evaluation seeds (disjoint from demonstration seeds), so two
variants are compared episode by episode, and each episode draws its sampling noise from its own
generator keyed by (task, evaluation index, call index), so it gets the same noise whichever other
episodes share its batch. The policy predicts a chunk of H actions for all running episodes at
once; all H are executed before replanning. An episode succeeds if the task
reports success at any step (it stops there), fails after ``max_steps``, and a simulator fault
ends only that episode, recorded with its reason.
"""

from __future__ import annotations

import logging
import time
from dataclasses import asdict, dataclass, field

import numpy as np
import torch

from dfx.envs.adapter import DEFAULT_ENV, adapter
from dfx.eval.executors import executor
from dfx.eval.latency import Latency
from dfx.eval.spec import PROTOCOL, EvalSpec
from dfx.eval.stats import stratified_bootstrap_ci, wilson_interval

log = logging.getLogger(__name__)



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
    import zlib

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


def rollout_batch(
    policy, envs, seeds, instruction, nfe, max_steps, noise_keys, call_times, progress=None, latency=None,
    mode: str = "sync", sim=None, image: tuple[int, str] | None = None,
) -> list[EpisodeResult]:
    """Run ``len(seeds)`` episodes of one task together (one env per episode).

    ``noise_keys``: one ``(task, evaluation index)`` per episode (its noise: :func:`episode_generator`),
    or None for torch's global generator. ``latency`` (:class:`dfx.eval.latency.Latency`) charges each
    call ``k`` control steps; ``mode`` says what the robot does meanwhile, each mode an executor of
    ``dfx.eval.executors``: ``sync`` holds still for ``k`` steps, then runs the new chunk from its first action;
    ``async`` keeps running its queue during the call and switches at the first action not covered, asking
    again at ``async_keep`` queued actions; ``lerobot_async`` is LeRobot's async client (blended overlap,
    the next call at half a chunk).

    Without latency (or at 0 steps) both modes run every chunk whole, as an evaluation without latency.
    ``sim``: the simulator's adapter (``dfx.envs.adapter``; default: ``DEFAULT_ENV``'s). ``image``: (size,
    camera) of the frame the policy sees with each state (``observation.image``, float ``(B, 3, H, W)`` in
    [0, 1] as LeRobotDataset gives it in training), or None.
    """
    sim = sim or adapter(DEFAULT_ENV)
    execute = executor(mode)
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


def evaluate_policy(policy, tasks: list[str], spec: EvalSpec, nfe: int | None = None, env: str | None = "metaworld",
                    env_options: dict | None = None, image: tuple[int, str] | None = None) -> dict:
    """Success per task (Wilson 95%) and the suite mean (stratified bootstrap 95%) of ``policy`` at one
    ``nfe`` (None: its default), run as ``spec`` says (episodes, batch, steps, latency and what the robot does
    meanwhile, :func:`rollout_batch`; latency is charged at ``spec.control_hz``, else the simulator's rate).
    ``image``: (size, camera) for a policy that reads camera frames (:func:`rollout_batch`)."""
    sim = adapter(env)
    episodes_per_task, batch_size, max_steps = spec.episodes_per_task, spec.batch_size, spec.max_steps
    latency_mode = spec.latency_mode
    nfe_used = nfe if nfe is not None else policy.default_nfe
    delay = Latency(spec.latency, policy.method, nfe_used, spec.control_hz or sim.fps)
    from tqdm import tqdm

    policy.eval()
    # without latency nothing is ever held: records stay as they were before latency modes
    hidden = {"done"} | ({"held_steps", "chunk_steps"} if delay.kind == "none" else set())
    call_times: list[float] = []
    per_task = {}
    for task in sim.check_tasks(tasks):
        seeds = [sim.episode_seed(task, "eval", i) for i in range(episodes_per_task)]
        envs = [sim.make(task, env_options) for _ in range(min(batch_size, episodes_per_task))]
        episodes = []
        # episodes done of this task (a terminal only: disable=None turns the bar off in logs and CI)
        bar = tqdm(total=len(seeds), desc=f"eval {task} NFE={nfe}", unit="ep", leave=False, disable=None)
        for b in range(0, len(seeds), len(envs)):
            batch = seeds[b : b + len(envs)]
            keys = [(task, j) for j in range(b, b + len(batch))]
            episodes += rollout_batch(
                policy, envs[: len(batch)], batch, sim.instruction(task), nfe, max_steps, keys, call_times, bar,
                delay if delay.kind != "none" else None, latency_mode, sim, image,
            )
        bar.close()
        for env in envs:
            sim.close(env)
        k = sum(e.success for e in episodes)
        per_task[task] = {
            "success": k / len(episodes),
            "successes": k,
            "episodes": len(episodes),
            "ci95": wilson_interval(k, len(episodes)),
            "faults": [e.fault for e in episodes if e.fault],
            "episodes_detail": [{k: v for k, v in asdict(e).items() if k not in hidden} for e in episodes],
        }
        log.info("%-28s success %.2f (%d/%d)", task, k / len(episodes), k, len(episodes))
    groups = [[e["success"] for e in t["episodes_detail"]] for t in per_task.values()]
    out = {
        "protocol": PROTOCOL,
        "nfe": nfe_used,
        "success": float(np.mean([t["success"] for t in per_task.values()])),
        "success_ci95": stratified_bootstrap_ci(groups),
        "episodes": sum(t["episodes"] for t in per_task.values()),
        "policy_call_ms": 1000 * float(np.mean(call_times)) if call_times else float("nan"),
        "policy_calls": len(call_times),
        "tasks": per_task,
    }
    if delay.kind != "none":  # recorded only when charged, so records without latency stay as they were
        out["latency"] = delay.describe()
        out["latency_mode"] = latency_mode
        out["control_hz"] = spec.control_hz or sim.fps
        details = [e for t in per_task.values() for e in t["episodes_detail"]]
        out["held_steps_mean"] = float(np.mean([e["held_steps"] for e in details]))
        out["held_share"] = sum(e["held_steps"] for e in details) / max(1, sum(e["steps"] for e in details))
        out["chunk_steps_mean"] = float(np.mean([c for e in details for c in e["chunk_steps"]] or [0]))
        # control steps charged per call (varies with the machine's load under `measured`)
        out["latency_steps_mean"] = float(np.mean([delay.delay_steps(t) for t in call_times])) if call_times else 0.0
    return out


def nfe_list(nfe, default: int) -> list[int]:
    """``null`` → the method's default, a number → itself, a list → each."""
    if nfe is None:
        return [default]
    if isinstance(nfe, (int, float, str)):
        return [int(nfe)]
    return [int(n) for n in nfe]


def without_episode_details(result: dict) -> dict:
    """A result without its per-episode records (for metrics.json; results.json keeps them)."""
    tasks = {t: {k: v for k, v in d.items() if k != "episodes_detail"} for t, d in result["tasks"].items()}
    return {**result, "tasks": tasks}
