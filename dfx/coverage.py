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

from dfx.eval.paired import bootstrap_interval

SCENARIOS = {"episode noise only": 0.0, "small": 0.02, "moderate": 0.04, "large": 0.08, "very large": 0.16,
             "extreme": 0.30}
TASK_RATES = (0.60, 0.70, 0.80, 0.85, 0.90)


def simulate(rng, reps: int, seeds: int, method_sd: float, episodes: int = 50, seed_sd: float = 0.05,
             rho: float = 0.6) -> np.ndarray:
    """Paired differences (row − ref), shape (reps, seeds, tasks, episodes). An outcome is a success
    when the policy's level beats ρ·(the layout's difficulty, shared by both) + √(1−ρ²)·(its own luck)."""
    from scipy.stats import norm

    shape = (reps, seeds, len(TASK_RATES))
    level = np.asarray(TASK_RATES) + rng.normal(0, seed_sd, shape)  # this seed's level, shared by both
    p_row, p_ref = (np.clip(level + rng.normal(0, method_sd, shape), 0.02, 0.98) for _ in range(2))
    layout = rho * rng.normal(size=(*shape, episodes))  # the same evaluation seed for both checkpoints
    luck = np.sqrt(1 - rho**2) * rng.normal(size=(2, *shape, episodes))
    row = norm.ppf(p_row)[..., None] > layout + luck[0]
    ref = norm.ppf(p_ref)[..., None] > layout + luck[1]
    return row.astype(float) - ref.astype(float)


def coverage(seeds: int, method_sd: float, reps: int, boot_reps: int, rng) -> dict:
    from scipy import stats

    diffs = simulate(rng, reps, seeds, method_sd)
    per_seed = diffs.mean(axis=(2, 3))  # (reps, seeds): mean over tasks of the mean paired difference
    mean, se = per_seed.mean(1), per_seed.std(1, ddof=1) / np.sqrt(seeds)
    half = stats.t.ppf(0.975, seeds - 1) * se  # the tables' interval (dfx.eval.paired.t_interval)
    t_hits = np.abs(mean) <= half
    boot_hits = 0
    for r in range(boot_reps):
        (lo, hi), _ = bootstrap_interval([list(d) for d in diffs[r]], n_resamples=1000, seed=r)
        boot_hits += lo <= 0 <= hi
    return {"spread": float(per_seed.std(1, ddof=1).mean()), "t": float(t_hits.mean()),
            "bootstrap": boot_hits / boot_reps if boot_reps else float("nan")}


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--reps", type=int, default=4000, help="replications per scenario for the t-interval")
    parser.add_argument("--boot-reps", type=int, default=200, help="replications for the (slower) bootstrap")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    rng = np.random.default_rng(args.seed)
    print(f"### Coverage of the 95% interval of a paired Δ at a true Δ of 0 (5 tasks × 50 paired episodes; "
          f"t: {args.reps} replications, bootstrap: {args.boot_reps})\n")
    print(f"`python -m dfx.coverage --reps {args.reps} --boot-reps {args.boot_reps} --seed {args.seed}`\n")
    print("| seed × method effect (sd) | seeds | spread of per-seed Δ (pt) | t coverage | t false separated "
          "| bootstrap coverage | bootstrap false separated |")
    print("|---|---|---|---|---|---|---|")
    for name, sd in SCENARIOS.items():
        for seeds in (3, 5):
            c = coverage(seeds, sd, args.reps, args.boot_reps, rng)
            boot = (f"{100 * c['bootstrap']:.1f}% | {100 * (1 - c['bootstrap']):.1f}%" if args.boot_reps
                    else "— | —")
            print(f"| {name} ({100 * sd:.0f} pt) | {seeds} | {100 * c['spread']:.1f} | {100 * c['t']:.1f}% | "
                  f"{100 * (1 - c['t']):.1f}% | {boot} |")


if __name__ == "__main__":
    main()
