"""``python -m dfx.coverage [--reps N]``: does the tables' "95%" interval of a paired Δ cover 95%?

Simulates what a table cell is made of, with a true Δ of 0: ``seeds`` training seeds × 5 tasks × 50
paired episodes. Each (seed, task) has a success probability around the task's base rate (seed-to-seed
spread shared by both methods), each method a further seed × method effect of standard deviation
``method_sd`` (how much the per-seed Δ disagree beyond episode noise), and each episode a difficulty
both methods share (correlation ρ = 0.6 of their latent outcomes: what pairing on the same
evaluation seed buys). Prints, per scenario and seed count, the spread of the per-seed Δ, the coverage
of each interval and how often it calls the rows "separated" (excludes 0):

- ``t``: Student-t over the per-seed paired Δ (``dfx.eval.paired.paired_delta``, the tables' interval);
- ``bootstrap``: the two-stage paired bootstrap the tables used before (seeds, then episodes).
"""

from __future__ import annotations

import argparse

import numpy as np

from dfx.eval.paired import bootstrap_interval, t_interval

SCENARIOS = {"episode noise only": 0.0, "small": 0.02, "moderate": 0.04, "large": 0.08, "very large": 0.16,
             "extreme": 0.30}
TASK_RATES = (0.60, 0.70, 0.80, 0.85, 0.90)


def simulate_cell(rng, seeds: int, method_sd: float, episodes: int = 50, seed_sd: float = 0.05, rho: float = 0.6):
    """Per seed, per task: the paired differences (row − ref) of ``episodes`` episodes. An outcome is a
    success when the policy's level beats ρ·(the layout's difficulty, shared) + √(1−ρ²)·(its own luck)."""
    from scipy.stats import norm

    diffs = []
    for _ in range(seeds):
        tasks = []
        for base in TASK_RATES:
            p = base + rng.normal(0, seed_sd)  # this seed's level on the task, shared by both methods
            p_row, p_ref = (np.clip(p + rng.normal(0, method_sd), 0.02, 0.98) for _ in range(2))
            layout = rng.normal(size=episodes)  # the same evaluation seed for both checkpoints
            luck = rng.normal(size=(2, episodes))
            shared = rho * layout
            row, ref = (norm.ppf(q) > shared + np.sqrt(1 - rho**2) * e for q, e in ((p_row, luck[0]), (p_ref, luck[1])))
            tasks.append(row.astype(float) - ref.astype(float))
        diffs.append(tasks)
    return diffs


def coverage(seeds: int, method_sd: float, reps: int, boot_reps: int, rng) -> dict:
    hits = {"t": 0, "bootstrap": 0}
    spread = []
    for r in range(reps):
        diffs = simulate_cell(rng, seeds, method_sd)
        per_seed = [np.mean([d.mean() for d in tasks]) for tasks in diffs]
        spread.append(np.std(per_seed, ddof=1))
        _, (lo, hi), *_ = t_interval(per_seed)
        hits["t"] += lo <= 0 <= hi
        if r < boot_reps:
            (lo, hi), _ = bootstrap_interval(diffs, n_resamples=1000, seed=r)
            hits["bootstrap"] += lo <= 0 <= hi
    return {"spread": float(np.mean(spread)), "t": hits["t"] / reps, "bootstrap": hits["bootstrap"] / boot_reps,
            "reps": reps, "boot_reps": boot_reps}


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--reps", type=int, default=2000, help="replications per scenario for the t-interval")
    parser.add_argument("--boot-reps", type=int, default=200, help="replications for the (slower) bootstrap")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    rng = np.random.default_rng(args.seed)
    print(f"### Coverage of the 95% interval of a paired Δ at a true Δ of 0 (5 tasks × 50 paired episodes; "
          f"t: {args.reps} replications, bootstrap: {args.boot_reps})\n")
    print("| seed × method effect (sd) | seeds | spread of per-seed Δ (pt) | t coverage | t false separated "
          "| bootstrap coverage | bootstrap false separated |")
    print("|---|---|---|---|---|---|---|")
    for name, sd in SCENARIOS.items():
        for seeds in (3, 5):
            c = coverage(seeds, sd, args.reps, args.boot_reps, rng)
            print(f"| {name} ({100 * sd:.0f} pt) | {seeds} | {100 * c['spread']:.1f} | {100 * c['t']:.1f}% | "
                  f"{100 * (1 - c['t']):.1f}% | {100 * c['bootstrap']:.1f}% | {100 * (1 - c['bootstrap']):.1f}% |")


if __name__ == "__main__":
    main()
