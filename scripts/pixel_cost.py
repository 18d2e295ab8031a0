"""What pixels cost (docs/suites.md, "Pixels"): one 64×64 corner-camera frame (and one with shadows, as render
version 1 drew them) against one simulator step, and df_small against df_small_pixels — a training step
(forward + backward at batch 64) and a policy call at batch 1, interleaved in one process, random weights
and inputs — and the evaluator's rollout of each (random weights: every episode runs its 500 steps).

    OMP_NUM_THREADS=1 python scripts/pixel_cost.py
"""

from __future__ import annotations

import statistics
import time

import numpy as np
import torch

from dfx.eval.spec import EvalSpec


def median_ms(times: list[float], skip: int) -> float:
    return 1000 * statistics.median(times[skip:])


def main() -> None:
    from dfx.config import compose_config
    from dfx.envs.metaworld_env import close_renderers, make_env, render, reset
    from dfx.policies.factory import build_policy

    torch.manual_seed(0)
    env = make_env("reach-v3")
    reset(env, 0)
    import mujoco

    shadowed = mujoco.Renderer(env.model, 64, 64)  # the frames of render version 1, for comparison
    frames, with_shadows, steps = [], [], []
    for _ in range(30):
        t = time.perf_counter()
        frame = render(env, 64, "corner")
        frames.append(time.perf_counter() - t)
        t = time.perf_counter()
        shadowed.update_scene(env.data, camera="corner")
        old = shadowed.render()[::-1]
        with_shadows.append(time.perf_counter() - t)
        t = time.perf_counter()
        env.step(np.zeros(4, np.float32))
        steps.append(time.perf_counter() - t)
    change = np.abs(frame.astype(float) - old).mean()
    shadowed.close()
    close_renderers(env)
    env.close()
    print(f"render 64×64: {median_ms(frames, 5):.1f} ms per frame ({median_ms(with_shadows, 5):.1f} ms with shadows; "
          f"mean |change| {change:.1f} of 255); simulator step {median_ms(steps, 5):.2f} ms")
    policies = {}
    for name in ("df_small", "df_small_pixels"):
        policy = build_policy(compose_config("train", [f"model={name}", "task=reach_pixels"]))
        policy.fit_normalizers(-torch.ones(2, 39), torch.ones(2, 4))
        policies[name] = policy
    b = 64
    batch = {"observation.state": torch.randn(b, 39), "action": torch.rand(b, 8, 4) * 2 - 1,
             "task": ["move the gripper to the goal position"] * b,
             "action_is_pad": torch.zeros(b, 8, dtype=torch.bool),
             "observation.image": torch.rand(b, 3, 64, 64)}
    train = {name: [] for name in policies}
    for _ in range(12):
        for name, policy in policies.items():
            t = time.perf_counter()
            policy(batch)[0].backward()
            train[name].append(time.perf_counter() - t)
    one = {"observation.image": torch.rand(1, 3, 64, 64)}
    calls = {name: [] for name in policies}
    for _ in range(30):
        for name, policy in policies.items():
            t = time.perf_counter()
            policy.predict_chunk(torch.zeros(1, 39), ["move the gripper to the goal position"], images=one)
            calls[name].append(time.perf_counter() - t)
    for name in policies:
        print(f"{name}: training step (batch {b}) {median_ms(train[name], 2):.0f} ms; "
              f"policy call (batch 1) {median_ms(calls[name], 5):.1f} ms")
    from dfx.eval.closed_loop import evaluate_policy

    for name, policy in policies.items():  # the evaluator's rollouts: 5 episodes batched, as 50 are in tables
        image = (64, "corner") if name.endswith("_pixels") else None
        t = time.perf_counter()
        out = evaluate_policy(
            policy, ["reach-v3"], EvalSpec(episodes_per_task=5, batch_size=5, max_steps=500), nfe=2, image=image
        )
        steps = sum(e["steps"] for e in out["tasks"]["reach-v3"]["episodes_detail"])
        print(
            f"{name}: rollout at NFE 2 {(time.perf_counter() - t) / 5:.1f} s per episode ({steps / 5:.0f} steps, "
            f"{out['policy_calls']} batched calls)"
        )


if __name__ == "__main__":
    main()
