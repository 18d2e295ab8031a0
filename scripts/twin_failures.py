"""Where policies fail on `twin` (two identical goals): how soon the hand picks a goal, and where failed
episodes end, for checkpoints at their NFE on the evaluator's first layouts (one episode at a time, each
chunk run whole, as the evaluation does without latency; the noise differs from the batched evaluation's,
so single episodes need not match its record).

    PYTHONPATH=. python scripts/twin_failures.py RUN@NFE [RUN@NFE ...] [--episodes 50]

RUN is a run directory (its checkpoints/last.ckpt is loaded). Along the axis through the two goals,
f = (hand − midpoint) · axis / (half the separation): 0 is midway, ±1 at a goal. The mean of the
demonstrations heads for f = 0, where neither goal counts; "picks a goal" is the first step with |f| > 0.5.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import torch

from dfx.envs.adapter import adapter
from dfx.envs.twin_goal import TWIN_SLOTS
from dfx.policies.checkpoint import load_policy

TASK = "reach-twin-v3"


def position_between(obs: np.ndarray) -> float:
    """f of the hand (state[:3]) between reach-v3's goal (state[-3:]) and its twin."""
    goal, twin = obs[-3:], obs[TWIN_SLOTS]
    half = (goal - twin) / 2
    return float((obs[:3] - (goal + twin) / 2) @ half / (half @ half))


def episode(policy, cfg, layout: int, nfe: int) -> tuple[bool, int | None, float]:
    """(success, first step with |f| > 0.5 or None, f at the end)."""
    sim = adapter("metaworld")
    env = sim.make(TASK, dict(cfg.task.env_options))
    obs, generator, steps, picked = sim.reset(env, layout), torch.Generator().manual_seed(0), 0, None
    while steps < cfg.task.max_episode_steps:
        chunk = policy.predict_chunk(torch.from_numpy(obs[None]), [sim.instruction(TASK)], nfe=nfe,
                                     generator=[generator]).numpy()[0]
        for action in chunk:
            obs, _, _, _, info = env.step(action)
            steps += 1
            if picked is None and abs(position_between(obs)) > 0.5:
                picked = steps
            if info["success"] or steps == cfg.task.max_episode_steps:
                sim.close(env)
                return bool(info["success"]), picked, position_between(obs)
    sim.close(env)
    return False, picked, position_between(obs)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("runs", nargs="+", help="RUN_DIR@NFE")
    parser.add_argument("--episodes", type=int, default=50, help="the evaluator's first N layouts")
    args = parser.parse_args()
    sim = adapter("metaworld")
    layouts = [sim.episode_seed(TASK, "eval", i) for i in range(args.episodes)]
    for spec in args.runs:
        run, nfe = spec.rsplit("@", 1)
        policy, cfg = load_policy(Path(run) / "checkpoints" / "last.ckpt")
        policy.eval()
        results = [episode(policy, cfg, layout, int(nfe)) for layout in layouts]
        failed = [end for success, _, end in results if not success]
        picks = [p for _, p, _ in results if p is not None]
        between = sum(abs(end) < 0.5 for end in failed)
        median = np.median(picks) if picks else float("nan")
        print(f"{Path(run).parent.name}/{Path(run).name}@{nfe}: {len(results) - len(failed)}/{len(results)} succeed; "
              f"picks a goal in {len(picks)}/{len(results)} (median step {median:.0f}); "
              f"of {len(failed)} failures {between} end between the goals (|f| < 0.5), "
              f"f at the end: {' '.join(f'{end:+.2f}' for end in sorted(failed))}", flush=True)


if __name__ == "__main__":
    main()
