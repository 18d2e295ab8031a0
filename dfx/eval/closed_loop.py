"""Closed-loop evaluation of a policy on a suite (SPEC §7; any ``dfx.envs`` adapter, Meta-World by default).

Every checkpoint sees the same evaluation seeds (disjoint from demonstration seeds), so two variants are
compared episode by episode. The episodes run in batches through the rollout engine (``dfx.eval.rollout``);
their outcomes become the record (``dfx.eval.records``).
"""

from __future__ import annotations

import logging

from tqdm import tqdm

from dfx.envs.adapter import adapter
from dfx.eval.latency import Latency
from dfx.eval.records import latency_record, suite_record, task_record
from dfx.eval.rollout import RolloutSpec, rollout_batch
from dfx.eval.spec import EvalSpec

log = logging.getLogger(__name__)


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

    policy.eval()
    call_times: list[float] = []
    per_task = {}
    for task in sim.check_tasks(tasks):
        how = RolloutSpec(sim.instruction(task), max_steps, nfe, delay if delay.kind != "none" else None,
                          latency_mode, sim, image)
        seeds = [sim.episode_seed(task, "eval", i) for i in range(episodes_per_task)]
        envs = [sim.make(task, env_options) for _ in range(min(batch_size, episodes_per_task))]
        episodes = []
        # episodes done of this task (a terminal only: disable=None turns the bar off in logs and CI)
        bar = tqdm(total=len(seeds), desc=f"eval {task} NFE={nfe}", unit="ep", leave=False, disable=None)
        for b in range(0, len(seeds), len(envs)):
            batch = seeds[b : b + len(envs)]
            keys = [(task, j) for j in range(b, b + len(batch))]
            episodes += rollout_batch(policy, envs[: len(batch)], batch, how, keys, call_times, bar)
        bar.close()
        for env in envs:
            sim.close(env)
        per_task[task] = task_record(episodes, delay.kind != "none")
        log.info("%-28s success %.2f (%d/%d)", task, per_task[task]["success"], per_task[task]["successes"],
                 len(episodes))
    out = suite_record(per_task, nfe_used, call_times)
    if delay.kind != "none":  # recorded only when charged, so records without latency stay as they were
        out |= latency_record(per_task, delay, latency_mode, spec.control_hz or sim.fps, call_times)
    return out


def nfe_list(nfe, default: int) -> list[int]:
    """``null`` → the method's default, a number → itself, a list → each."""
    if nfe is None:
        return [default]
    if isinstance(nfe, (int, float, str)):
        return [int(nfe)]
    return [int(n) for n in nfe]
