"""Closed-loop evaluation on Meta-World (SPEC §7): paired seeds, whole chunks, batched policy calls.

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
from dataclasses import asdict, dataclass

import numpy as np
import torch

from dfx.eval.stats import stratified_bootstrap_ci, wilson_interval

log = logging.getLogger(__name__)

# The evaluation protocol's version, recorded in every results file; tables never mix two.
# 1: one noise generator per task, shared by the batch (before 2026-12-18).
# 2: one generator per episode and policy call (episode_generator).
PROTOCOL = 2


@dataclass
class EpisodeResult:
    seed: int
    success: bool
    steps: int
    fault: str | None = None
    done: bool = False


def episode_generator(task: str, index: int, call: int) -> torch.Generator:
    """The noise of evaluation episode ``index`` of ``task`` at its ``call``-th policy call."""
    import zlib

    key = np.random.SeedSequence([zlib.crc32(task.encode()), index, call]).generate_state(2, np.uint32)
    return torch.Generator().manual_seed(int(key[0]) << 32 | int(key[1]))


def rollout_batch(
    policy, envs, seeds, instruction, nfe, max_steps, noise_keys, call_times, progress=None, latency=None
) -> list[EpisodeResult]:
    """Run ``len(seeds)`` episodes of one task together (one env per episode).

    ``noise_keys``: one ``(task, evaluation index)`` per episode (its noise: :func:`episode_generator`),
    or None for torch's global generator.

    ``latency`` (:class:`dfx.eval.latency.Latency`): the world moves on for ``k`` steps per call, each
    episode holding its last action (a robot's previous chunk is used up at replanning), and the new
    chunk starts at index ``k``. None or ``none``: the world waits (k = 0).
    """
    from dfx.envs.metaworld_env import reset

    results = [EpisodeResult(int(s), False, 0) for s in seeds]
    obs = {i: reset(env, s) for i, (env, s) in enumerate(zip(envs, seeds))}
    running = list(obs)
    last: dict[int, np.ndarray] = {}  # each episode's last executed action (a robot at rest before its first)
    calls = dict.fromkeys(obs, 0)  # policy calls so far, per episode
    while running:
        state = torch.from_numpy(np.stack([obs[i] for i in running]))
        generators = None if noise_keys is None else [episode_generator(*noise_keys[i], calls[i]) for i in running]
        for i in running:
            calls[i] += 1
        start = time.perf_counter()
        chunk = policy.predict_chunk(state, [instruction] * len(running), nfe=nfe, generator=generators).numpy()
        call_times.append(time.perf_counter() - start)
        k = latency.delay_steps(call_times[-1]) if latency is not None else 0
        for row, i in enumerate(list(running)):
            r = results[i]
            held = last.get(i, np.zeros_like(chunk[row][0]))
            for action in [held] * k + list(chunk[row][k:]):  # k = 0: the whole chunk, as without latency
                try:
                    if not np.isfinite(action).all():
                        raise FloatingPointError("policy produced a non-finite action")
                    obs[i], _, _, truncated, info = envs[i].step(action)
                    last[i] = action
                    if getattr(envs[i], "_did_see_sim_exception", False):
                        raise RuntimeError("MuJoCo became unstable (simulator exception)")
                except Exception as err:  # noqa: BLE001 - any fault ends this episode only
                    r.fault, r.done = f"{type(err).__name__}: {err}", True
                    break
                r.steps += 1
                r.success = bool(info["success"])
                if r.success or truncated or r.steps >= max_steps:
                    r.done = True
                    break
            if r.done:
                running.remove(i)
                if progress is not None:
                    progress.update(1)
    return results


def evaluate_policy(
    policy,
    tasks: list[str],
    episodes_per_task: int,
    nfe: int | None = None,
    batch_size: int = 20,
    max_steps: int = 500,
    latency=None,
    env_options: dict | None = None,
) -> dict:
    """Success per task (Wilson 95%) and the suite mean (stratified bootstrap 95%).

    ``latency``: an ``eval.latency`` setting (``dfx.eval.latency``); None = the world waits."""
    from dfx.envs.metaworld_env import FPS
    from dfx.eval.latency import Latency

    nfe_used = nfe if nfe is not None else policy.default_nfe
    delay = Latency(latency, policy.method, nfe_used, FPS)
    horizon = getattr(policy, "horizon", None)
    if delay.fixed_steps is not None and horizon is not None and delay.fixed_steps >= horizon:
        log.warning(
            "eval.latency %s for %s@%d is at least the chunk length H=%d: each chunk arrives after its last "
            "action's time, so none of its actions run and the robot keeps holding its last action",
            delay.describe(), policy.method, nfe_used, horizon,
        )
    from tqdm import tqdm

    from dfx.envs.metaworld_env import make_env
    from dfx.envs.metaworld_tasks import INSTRUCTIONS, check_tasks, episode_seed

    policy.eval()
    call_times: list[float] = []
    per_task = {}
    for task in check_tasks(tasks):
        seeds = [episode_seed(task, "eval", i) for i in range(episodes_per_task)]
        envs = [make_env(task, env_options) for _ in range(min(batch_size, episodes_per_task))]
        episodes = []
        # episodes done of this task (a terminal only: disable=None turns the bar off in logs and CI)
        bar = tqdm(total=len(seeds), desc=f"eval {task} NFE={nfe}", unit="ep", leave=False, disable=None)
        for b in range(0, len(seeds), len(envs)):
            batch = seeds[b : b + len(envs)]
            keys = [(task, j) for j in range(b, b + len(batch))]
            episodes += rollout_batch(
                policy, envs[: len(batch)], batch, INSTRUCTIONS[task], nfe, max_steps, keys, call_times, bar, delay,
            )
        bar.close()
        for env in envs:
            env.close()
        k = sum(e.success for e in episodes)
        per_task[task] = {
            "success": k / len(episodes),
            "successes": k,
            "episodes": len(episodes),
            "ci95": wilson_interval(k, len(episodes)),
            "faults": [e.fault for e in episodes if e.fault],
            "episodes_detail": [{k: v for k, v in asdict(e).items() if k != "done"} for e in episodes],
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
