"""What an ALOHA step costs (docs/suites.md, "LeRobot's simulators"): dfx's adapter (physics only) against gym-aloha's
own env (which renders its cameras every step), the same joint targets, interleaved in one process.

    OMP_NUM_THREADS=1 python scripts/aloha_step_cost.py
"""

from __future__ import annotations

import statistics
import time


def main() -> None:
    import gym_aloha  # noqa: F401 - registers gym_aloha/*
    import gymnasium as gym

    from dfx.envs.adapter import adapter

    sim = adapter("aloha")
    ours = sim.make("transfer_cube")
    state = sim.reset(ours, 0)
    theirs = gym.make("gym_aloha/AlohaTransferCube-v0", obs_type="pixels_agent_pos")
    theirs.reset(seed=0)
    hold = sim.hold_action(None, 14, state)
    times = {"dfx adapter": [], "gym-aloha env": []}
    for _ in range(20):
        for name, step in (("dfx adapter", ours.step), ("gym-aloha env", theirs.step)):
            start = time.perf_counter()
            step(hold)
            times[name].append(time.perf_counter() - start)
    for name, t in times.items():
        print(f"{name:14s} {1000 * statistics.median(t[2:]):8.2f} ms per step (median of {len(t) - 2})")
    print(f"ratio {statistics.median(times['gym-aloha env'][2:]) / statistics.median(times['dfx adapter'][2:]):.0f}x")
    theirs.close()


if __name__ == "__main__":
    main()
