"""Where a policy loses the moving goal: the hand-goal distance over one episode of `reach-moving-v3`, for two
checkpoints on the same layouts (each chunk run whole, as the evaluation does without latency).

    PYTHONPATH=. python scripts/moving_tracking.py RUN_A@NFE RUN_B@NFE [--layouts 89000005 89000027]

RUN is a run directory (its checkpoints/last.ckpt is loaded). The distance is the hand's (state[:3]) to the
goal's (state[-3:]); success is reach-v3's own (its gripper centre within 5 cm), so the two differ by the
gripper's offset.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import torch

from dfx.envs.adapter import adapter
from dfx.policies.checkpoint import load_policy

TASK = "reach-moving-v3"


def episode(policy, cfg, layout: int, nfe: int) -> tuple[np.ndarray, bool]:
    sim = adapter("metaworld")
    env = sim.make(TASK, dict(cfg.task.env_options))
    obs, generator, distances = sim.reset(env, layout), torch.Generator().manual_seed(0), []
    while len(distances) < cfg.task.max_episode_steps:
        chunk = policy.predict_chunk(torch.from_numpy(obs[None]), [sim.instruction(TASK)], nfe=nfe,
                                     generator=[generator]).numpy()[0]
        for action in chunk:
            obs, _, _, _, info = env.step(action)
            distances.append(float(np.linalg.norm(obs[:3] - obs[-3:])))
            if info["success"]:
                return np.array(distances), True
            if len(distances) == cfg.task.max_episode_steps:
                break
    return np.array(distances), False


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("runs", nargs="+", help="RUN_DIR@NFE")
    parser.add_argument("--layouts", nargs="+", type=int, default=[89000005, 89000027, 89000032, 89000046])
    args = parser.parse_args()
    for layout in args.layouts:
        for spec in args.runs:
            run, nfe = spec.rsplit("@", 1)
            policy, cfg = load_policy(Path(run) / "checkpoints" / "last.ckpt")
            policy.eval()
            d, success = episode(policy, cfg, layout, int(nfe))
            at = " ".join(f"{d[min(i, len(d) - 1)] * 100:.1f}" for i in (25, 50, 100, 200, 300, len(d) - 1))
            print(f"layout {layout} {Path(run).parent.name}@{nfe}: {'success' if success else 'timeout'} at step "
                  f"{len(d)}; closest {d.min() * 100:.1f} cm at step {int(d.argmin()) + 1}; cm at steps 25/50/100/"
                  f"200/300/last: {at}", flush=True)


if __name__ == "__main__":
    main()
