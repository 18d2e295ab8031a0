"""How far ALOHA policies get: the highest reward stage each evaluation episode reaches (gym-aloha's staged
reward; cube transfer: 1 the right gripper touches the cube, 2 lifts it, 3 the left gripper touches it, 4
holds it off the table = success), for checkpoints at their NFE. The episodes are the evaluator's own
(``dfx.eval.closed_loop.rollout_batch``: its layouts, its noise per episode and call, all episodes in one
batch as `eval.batch_size` = 50 runs them), so their successes are the record's.

    PYTHONPATH=. python scripts/aloha_stages.py RUN@NFE [RUN@NFE ...] [--episodes 50]

RUN is a run directory (its checkpoints/last.ckpt is loaded) trained on an ALOHA task.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from dfx.envs.adapter import adapter
from dfx.eval.closed_loop import rollout_batch
from dfx.policies.checkpoint import load_policy


class Stages:
    """An ALOHA scene that remembers the largest reward it has returned."""

    def __init__(self, env):
        self.env, self.best = env, 0

    def step(self, action):
        out = self.env.step(action)
        self.best = max(self.best, int(out[1]))
        return out

    def __getattr__(self, name):
        return getattr(self.env, name)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("runs", nargs="+", help="RUN_DIR@NFE")
    parser.add_argument("--episodes", type=int, default=50, help="the evaluator's first N episodes")
    args = parser.parse_args()
    sim = adapter("aloha")
    for spec in args.runs:
        run, nfe = spec.rsplit("@", 1)
        policy, cfg = load_policy(Path(run) / "checkpoints" / "last.ckpt")
        if cfg.task.env != "aloha":
            raise SystemExit(f"{run} was trained on task={cfg.task.name} (env {cfg.task.env}), not an ALOHA task")
        task = sim.check_tasks(cfg.task.tasks)[0]
        seeds = [sim.episode_seed(task, "eval", i) for i in range(args.episodes)]
        envs = [Stages(sim.make(task)) for _ in seeds]
        results = rollout_batch(policy, envs, seeds, sim.instruction(task), int(nfe), cfg.task.max_episode_steps,
                                [(task, i) for i in range(len(seeds))], [], sim=sim)
        reached = " ".join(f"≥{s}: {sum(e.best >= s for e in envs)}" for s in range(1, 5))
        print(f"{Path(run).parent.name}/{Path(run).name}@{nfe}: {sum(r.success for r in results)}/{len(seeds)} "
              f"succeed; highest stage reached {reached}; physics faults {sum(bool(r.fault) for r in results)}",
              flush=True)
        for env in envs:
            sim.close(env.env)


if __name__ == "__main__":
    main()
