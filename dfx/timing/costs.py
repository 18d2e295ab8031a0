"""What a camera frame and a simulator step cost, next to what a policy costs (``dfx.bench mode=pixels``,
``mode=aloha_step``, ``mode=libero_step``; the figures docs/suites.md quotes).

- :func:`pixel_costs`: one 64×64 corner-camera frame of Meta-World against one simulator step; ``df_small``
  against ``df_small_pixels``, a training step (forward + backward) and a policy call at batch 1, interleaved
  in one process with random weights and inputs; and the evaluator's rollout of each (random weights, so
  an episode mostly runs to its step limit).
- :func:`aloha_step_costs`: one step of dfx's ALOHA adapter (physics only) against one of gym-aloha's own
  env (which renders its cameras every step), the same joint targets, interleaved.
- :func:`libero_step_costs`: a step and a reset of a LIBERO task through LeRobot's env (two cameras rendered
  each step) against the same task built without cameras (``task.env_options.cameras=false``), interleaved.
"""

from __future__ import annotations

import statistics
import time

import numpy as np
import torch

from dfx.config import compose_config
from dfx.envs.adapter import adapter
from dfx.eval.closed_loop import evaluate_policy
from dfx.eval.spec import EvalSpec
from dfx.policies.factory import build_policy

PIXEL_TASK, INSTRUCTION_TASK = "reach-v3", "move the gripper to the goal position"


def median_ms(times: list[float], skip: int) -> float:
    """The median of ``times`` (seconds) after ``skip`` warm-up entries, in ms."""
    return 1000 * statistics.median(times[min(skip, len(times) - 1):])


def timed(call) -> float:
    start = time.perf_counter()
    call()
    return time.perf_counter() - start


def pixel_costs(frames: int = 30, train_steps: int = 12, calls: int = 30, batch: int = 64, episodes: int = 5,
                max_steps: int = 500, warmup: int = 5) -> dict:
    """Medians in ms (module docstring) and each model's rollout at NFE 2: seconds and steps per episode."""
    torch.manual_seed(0)
    sim = adapter("metaworld")
    env = sim.make(PIXEL_TASK)
    sim.reset(env, 0)
    frame_s, step_s = [], []
    for _ in range(frames):
        frame_s.append(timed(lambda: sim.render(env, 64, "corner")))
        step_s.append(timed(lambda: env.step(np.zeros(4, np.float32))))
    sim.close(env)
    out = {"frame_ms": median_ms(frame_s, warmup), "sim_step_ms": median_ms(step_s, warmup), "models": {}}
    policies = {}
    for name in ("df_small", "df_small_pixels"):
        policy = build_policy(compose_config("train", [f"model={name}", "task=reach_pixels"]))
        policy.fit_normalizers(-torch.ones(2, 39), torch.ones(2, 4))
        policies[name] = policy
    horizon = next(iter(policies.values())).horizon
    training = {"observation.state": torch.randn(batch, 39), "action": torch.rand(batch, horizon, 4) * 2 - 1,
                "task": [INSTRUCTION_TASK] * batch, "action_is_pad": torch.zeros(batch, horizon, dtype=torch.bool),
                "observation.image": torch.rand(batch, 3, 64, 64)}
    train_s = {name: [] for name in policies}
    for _ in range(train_steps):
        for name, policy in policies.items():
            train_s[name].append(timed(lambda p=policy: p(training)[0].backward()))
    one = {"observation.image": torch.rand(1, 3, 64, 64)}
    call_s = {name: [] for name in policies}
    for _ in range(calls):
        for name, policy in policies.items():
            call_s[name].append(timed(lambda p=policy: p.predict_chunk(torch.zeros(1, 39), [INSTRUCTION_TASK],
                                                                       images=one)))
    for name, policy in policies.items():  # the evaluator's rollouts, batched as a table's 50 are
        image = (64, "corner") if policy.image_keys else None
        start = time.perf_counter()
        result = evaluate_policy(policy, [PIXEL_TASK], EvalSpec(episodes_per_task=episodes, batch_size=episodes,
                                                                max_steps=max_steps), nfe=2, image=image)
        steps = sum(e["steps"] for e in result["tasks"][PIXEL_TASK]["episodes_detail"])
        out["models"][name] = {"train_step_ms": median_ms(train_s[name], 2), "call_ms": median_ms(call_s[name], warmup),
                               "rollout_s_per_episode": (time.perf_counter() - start) / episodes,
                               "steps_per_episode": steps / episodes, "batched_calls": result["policy_calls"]}
    out["batch"] = batch
    return out


def pixel_lines(costs: dict) -> list[str]:
    lines = [f"render 64×64: {costs['frame_ms']:.1f} ms per frame; simulator step {costs['sim_step_ms']:.2f} ms"]
    for name, m in costs["models"].items():
        lines.append(f"{name}: training step (batch {costs['batch']}) {m['train_step_ms']:.0f} ms; policy call "
                     f"(batch 1) {m['call_ms']:.1f} ms; rollout at NFE 2 {m['rollout_s_per_episode']:.1f} s per "
                     f"episode ({m['steps_per_episode']:.0f} steps, {m['batched_calls']} batched calls)")
    return lines


def aloha_step_costs(steps: int = 20, warmup: int = 2) -> dict:
    """Median ms per step of dfx's ALOHA adapter and of gym-aloha's env, interleaved, holding still."""
    import gym_aloha  # noqa: F401 - heavy optional package, only this comparison needs it (registers gym_aloha/*)
    import gymnasium as gym

    sim = adapter("aloha")
    ours = sim.make("transfer_cube")
    hold = sim.hold_action(None, 14, sim.reset(ours, 0))
    theirs = gym.make("gym_aloha/AlohaTransferCube-v0", obs_type="pixels_agent_pos")
    theirs.reset(seed=0)
    times = {"dfx adapter": [], "gym-aloha env": []}
    for _ in range(steps):
        for name, env in (("dfx adapter", ours), ("gym-aloha env", theirs)):
            times[name].append(timed(lambda e=env: e.step(hold)))
    sim.close(ours)
    theirs.close()
    return {name: median_ms(t, warmup) for name, t in times.items()}


def libero_step_costs(steps: int = 20, warmup: int = 2, resets: int = 2, task: str = "libero_object_0") -> dict:
    """Median ms per step (holding still) and per reset of a LIBERO task with and without cameras, interleaved."""
    sim = adapter("libero")
    envs = {"with cameras": sim.make(task, {"cameras": True}), "without cameras": sim.make(task, {"cameras": False})}
    hold = sim.hold_action(None, 7)
    reset = {name: [] for name in envs}
    step = {name: [] for name in envs}
    try:
        for seed in range(resets):
            for name, env in envs.items():
                reset[name].append(timed(lambda e=env, s=seed: e.reset(s)))
        for _ in range(steps):
            for name, env in envs.items():
                step[name].append(timed(lambda e=env: e.step(hold)))
    finally:
        for env in envs.values():
            env.close()
    return {"task": task, **{f"{name} step": median_ms(t, warmup) for name, t in step.items()},
            **{f"{name} reset": median_ms(t, 0) for name, t in reset.items()}}


def libero_lines(costs: dict) -> list[str]:
    lines = [f"{name:22s} {costs[name]:9.1f} ms" for name in costs if name != "task"]
    return [f"LIBERO task {costs['task']}", *lines,
            f"ratio {costs['with cameras step'] / costs['without cameras step']:.0f}x a step, "
            f"{costs['with cameras reset'] / costs['without cameras reset']:.0f}x a reset"]


def aloha_lines(costs: dict) -> list[str]:
    lines = [f"{name:14s} {ms:8.2f} ms per step" for name, ms in costs.items()]
    return [*lines, f"ratio {costs['gym-aloha env'] / costs['dfx adapter']:.0f}x"]
