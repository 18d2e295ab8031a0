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

Skewed scenarios (issue 54), where the per-seed Δ are not symmetric around the truth and the truth is
the expected Δ (not 0): one seed in five, or in three, of the row trains worse by 1 or 2 logits on every
task (a run that trains worse, as records show), and a reference at the ceiling (task rates 0.97-0.99)
beside a row whose seeds spread. For them the table adds how often the flag of
:func:`dfx.eval.paired.lopsided` fires and the t interval's coverage when it fires and when it does not.
"""

from __future__ import annotations

import argparse

import numpy as np

from dfx.eval.paired import LOPSIDED_RULE, bootstrap_interval, lopsided

SCENARIOS = {"episode noise only": 0.0, "small": 0.02, "moderate": 0.04, "large": 0.08, "very large": 0.16,
             "extreme": 0.30}
TASK_RATES = (0.60, 0.70, 0.80, 0.85, 0.90)


SKEWED = {  # name → (row's seed × method sd, share of bad row seeds, their logit shift, ceiling reference)
    "one seed in five worse by 1 logit": (0.0, 0.2, 1.0, False),
    "one seed in five worse by 2 logits": (0.0, 0.2, 2.0, False),
    "one seed in three worse by 1 logit": (0.0, 1 / 3, 1.0, False),
    "one seed in three worse by 2 logits": (0.0, 1 / 3, 2.0, False),
    "reference at the ceiling, row spread 8 pt": (0.08, 0.0, 0.0, True),
}
CEILING_RATES = (0.97, 0.98, 0.98, 0.99, 0.99)


def success_levels(rng, shape, method_sd: float, seed_sd: float = 0.05, bad_share: float = 0.0,
                   bad_logits: float = 0.0, ceiling: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """(row, ref) success probabilities per (…, seed, task): a shared seed level around the task's rate,
    each method's seed × method effect (the reference's none at the ceiling), and for a ``bad_share`` of
    the row's seeds a shift of ``bad_logits`` down on every task."""
    from scipy.special import expit, logit

    rates = np.asarray(CEILING_RATES if ceiling else TASK_RATES)
    level = rates + rng.normal(0, 0.0 if ceiling else seed_sd, shape)  # this seed's level, shared by both
    p_row = np.clip(level + rng.normal(0, method_sd, shape), 0.02, 0.99 if ceiling else 0.98)
    p_ref = np.clip(level + (0.0 if ceiling else rng.normal(0, method_sd, shape)), 0.02, 0.99 if ceiling else 0.98)
    if bad_share:
        bad = rng.random(shape[:-1])[..., None] < bad_share  # the whole seed trains worse
        p_row = np.where(bad, expit(logit(p_row) - bad_logits), p_row)
    return p_row, p_ref


def simulate(rng, reps: int, seeds: int, method_sd: float, episodes: int = 50, seed_sd: float = 0.05,
             rho: float = 0.6, **skew) -> np.ndarray:
    """Paired differences (row − ref), shape (reps, seeds, tasks, episodes). An outcome is a success
    when the policy's level beats ρ·(the layout's difficulty, shared by both) + √(1−ρ²)·(its own luck).
    ``skew``: :func:`success_levels`' bad seeds or ceiling reference."""
    from scipy.stats import norm

    shape = (reps, seeds, len(TASK_RATES))
    p_row, p_ref = success_levels(rng, shape, method_sd, seed_sd, **skew)
    layout = rho * rng.normal(size=(*shape, episodes))  # the same evaluation seed for both checkpoints
    luck = np.sqrt(1 - rho**2) * rng.normal(size=(2, *shape, episodes))
    row = norm.ppf(p_row)[..., None] > layout + luck[0]
    ref = norm.ppf(p_ref)[..., None] > layout + luck[1]
    return row.astype(float) - ref.astype(float)


def true_delta(rng, method_sd: float, draws: int = 200_000, **skew) -> float:
    """The expected per-seed Δ (what a table's Δ estimates): the mean of p_row − p_ref over many seeds."""
    p_row, p_ref = success_levels(rng, (draws, len(TASK_RATES)), method_sd, **skew)
    return float((p_row - p_ref).mean())


def skewed_coverage(seeds: int, method_sd: float, reps: int, rng, **skew) -> dict:
    """The t interval's coverage of the expected Δ, overall and split by the lopsided flag."""
    from scipy import stats

    truth = true_delta(rng, method_sd, **skew)
    per_seed = simulate(rng, reps, seeds, method_sd, **skew).mean(axis=(2, 3))
    mean, se = per_seed.mean(1), per_seed.std(1, ddof=1) / np.sqrt(seeds)
    hits = np.abs(mean - truth) <= stats.t.ppf(0.975, seeds - 1) * se
    flags = np.array([lopsided(row) for row in per_seed])
    share = lambda where: float(hits[where].mean()) if where.any() else float("nan")  # noqa: E731
    return {"truth": truth, "t": float(hits.mean()), "flagged": float(flags.mean()),
            "t_flagged": share(flags), "t_unflagged": share(~flags)}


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
    if args.reps < 2:  # the t interval needs a spread; coverage needs replications
        parser.error(f"--reps {args.reps}: give at least 2 replications per scenario (default 4000)")
    if args.boot_reps < 0:
        parser.error(f"--boot-reps {args.boot_reps}: give 0 (skip the bootstrap) or more")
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

    print(f"\n#### Skewed per-seed Δ: coverage of the expected Δ ({args.reps} replications)\n")
    print(f"Flag ({LOPSIDED_RULE}): how often it fires, and the t interval's coverage when it does and when it "
          "does not.\n")
    print("| scenario | seeds | true Δ (pt) | t coverage | flagged | t coverage, flagged | t coverage, not flagged |")
    print("|---|---|---|---|---|---|---|")
    pct = lambda x: "—" if x != x else f"{100 * x:.1f}%"  # noqa: E731 - NaN: the flag never fired
    results = []
    for name, (sd, share, shift, ceiling) in SKEWED.items():
        for seeds in (3, 5):
            c = skewed_coverage(seeds, sd, args.reps, rng, bad_share=share, bad_logits=shift, ceiling=ceiling)
            results.append((seeds, c))
            print(f"| {name} | {seeds} | {100 * c['truth']:+.1f} | {pct(c['t'])} | {pct(c['flagged'])} | "
                  f"{pct(c['t_flagged'])} | {pct(c['t_unflagged'])} |")
    flagged = [c["t_flagged"] for _, c in results if c["t_flagged"] == c["t_flagged"]]
    lows = {n: min(c["t"] for s, c in results if s == n) for n in (3, 5)}
    print(f"\nReading: a row marked ‡ holds the seed that stands apart, and its interval is wide: it covered at "
          f"least {100 * min(flagged):.1f}% in every skewed scenario, so ‡ warns of a lopsided row, not of a "
          f"short interval. The risk is the sample that lacks the bad seed: its interval is narrow around the "
          f"good seeds and misses the expected Δ (coverage without the flag down to "
          f"{100 * min(c['t_unflagged'] for _, c in results):.1f}%), and no interval computed from those seeds "
          f"can see a seed they do not hold. Overall the t interval covered at least {100 * lows[3]:.1f}% at 3 "
          f"seeds and {100 * lows[5]:.1f}% at 5 in these scenarios (the symmetric ones: 95%): where a verdict "
          "hinges on a row whose runs may train worse now and then, more seeds, not another interval, is what "
          "narrows the risk.")

