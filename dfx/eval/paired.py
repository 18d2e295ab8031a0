"""Paired comparison of a table row with its reference row (one implementation, used by the aggregator).

The evaluator gives every checkpoint the same evaluation seeds, so two rows trained with the same
seed indices are compared episode by episode: episode (task, evaluation seed) of training seed s
in the row is paired with the same episode of seed s in the reference.

- ``delta``: mean over seeds of the per-seed Δ_s, the mean over tasks of the mean paired difference
  (row − ref) of seed s.
- ``ci``: 95% Student-t interval over the per-seed Δ_s (n − 1 degrees of freedom). Training seeds are
  the unit that is replicated: each Δ_s already averages its seed's paired episodes, so its spread
  across seeds carries both episode noise and how much the two methods' seeds disagree. The two-stage
  bootstrap used before (seeds, then episodes) covered 75-90% where seeds disagree: at 3 seeds its seed
  stage cannot reach beyond the three values. ``python -m dfx.bench mode=coverage`` measures both.
  One seed: no seed-to-seed spread, so the interval is the episode bootstrap of that seed alone
  (``episodes_only``), which tables mark as provisional. Seeds whose Δ_s agree exactly (two seeds both
  at −2 points, as counts out of 50 episodes can) give the t interval zero width, a claim of certainty
  the episodes do not carry: there too the interval is the episode bootstrap, and there is no p-value.
- ``p_value``: two-sided one-sample t-test of Δ_s = 0 (for Holm's family-wise correction per table);
  NaN where the interval is the episode bootstrap (the comparison stays outside Holm's family).
- ``p_improvement``: rliable's probability of improvement, P(row > ref): per task, the share of
  (row seed, ref seed) pairs whose success rates are ordered row > ref (ties count 1/2), averaged
  over tasks, over the seeds Δ pairs (those both rows have, on their common evaluation episodes): a
  seed only one row has (main's 5 against a table's 3) would weigh in P and not in Δ.
- ``mde80``: the smallest |Δ| a two-sided 5% t-test detects with 80% power at this size and spread,
  (t₀.₉₇₅ + t₀.₈) × SE, SE = sd(Δ_s)/√n.

Inputs map seed → task → {evaluation seed: success (0/1)}.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

Episodes = dict[str, dict[str, dict[int, float]]]  # training seed → task → evaluation seed → success
Z_975, Z_80 = 1.959964, 0.841621


@dataclass
class Paired:
    delta: float
    ci: tuple[float, float]
    se: float
    p_improvement: float
    mde80: float
    seeds: int
    episodes: int  # pairs per seed, summed over tasks (of the first seed)
    p_value: float = math.nan
    per_seed: tuple[float, ...] = ()
    episodes_only: bool = False  # one seed, or seeds agreeing exactly: the interval holds episode noise only


def _pairs(row: Episodes, ref: Episodes) -> list[list[tuple[np.ndarray, np.ndarray]]]:
    """Per common seed, per common task: aligned success arrays over the common evaluation seeds."""
    out = []
    for seed in sorted(set(row) & set(ref), key=str):
        tasks = []
        for task in sorted(set(row[seed]) & set(ref[seed])):
            common = sorted(set(row[seed][task]) & set(ref[seed][task]))
            if common:
                x = np.array([row[seed][task][e] for e in common], dtype=float)
                y = np.array([ref[seed][task][e] for e in common], dtype=float)
                tasks.append((x, y))
        if tasks:
            out.append(tasks)
    return out


def probability_of_improvement(row: dict[str, dict[str, float]], ref: dict[str, dict[str, float]]) -> float:
    """rliable's P(row > ref) from per-seed, per-task success rates (seed → task → rate)."""
    tasks = sorted({t for s in row.values() for t in s} & {t for s in ref.values() for t in s})
    per_task = []
    for task in tasks:
        xs = [s[task] for s in row.values() if task in s]
        ys = [s[task] for s in ref.values() if task in s]
        wins = sum((x > y) + 0.5 * (x == y) for x in xs for y in ys)
        per_task.append(wins / (len(xs) * len(ys)))
    return float(np.mean(per_task)) if per_task else math.nan


def paired_rates(row: Episodes, ref: Episodes) -> tuple[dict, dict]:
    """(row, ref) success rates (seed → task → rate) over the seeds, tasks and episodes both have: what Δ pairs."""
    out_row, out_ref = {}, {}
    for seed in set(row) & set(ref):
        for task in set(row[seed]) & set(ref[seed]):
            common = set(row[seed][task]) & set(ref[seed][task])
            if common:
                out_row.setdefault(seed, {})[task] = float(np.mean([row[seed][task][e] for e in common]))
                out_ref.setdefault(seed, {})[task] = float(np.mean([ref[seed][task][e] for e in common]))
    return out_row, out_ref


def rates(episodes: Episodes) -> dict[str, dict[str, float]]:
    return {s: {t: float(np.mean(list(e.values()))) for t, e in tasks.items() if e} for s, tasks in episodes.items()}


LOPSIDED_GAP, LOPSIDED_RATIO = 0.10, 3.0
LOPSIDED_RULE = ("one seed's Δ lies more than 10 points from the median of the others and more than 3× as far as "
                 "the others' range")


def lopsided(per_seed) -> bool:
    """Whether one seed's Δ sits apart from the rest (``LOPSIDED_RULE``): the case where a t interval over
    per-seed Δ leans on symmetry it may not have (``python -m dfx.coverage`` measures both cases)."""
    x = np.asarray(per_seed, dtype=float)
    if x.size < 3:
        return False
    for i in range(x.size):
        others = np.delete(x, i)
        gap = abs(x[i] - np.median(others))
        if gap > LOPSIDED_GAP and gap > LOPSIDED_RATIO * (others.max() - others.min()):
            return True
    return False


def t_interval(values, level: float = 0.95) -> tuple[float, tuple[float, float], float, float, float]:
    """(mean, interval, SE, two-sided p of mean = 0, detectable Δ at 80% power) of per-seed values, t with
    n − 1 degrees of freedom; NaN where n < 2."""
    from scipy import stats

    x = np.asarray(values, dtype=float)
    n = x.size
    mean = float(x.mean()) if n else math.nan
    if n < 2:
        return mean, (math.nan, math.nan), math.nan, math.nan, math.nan
    # values equal up to rounding (0.2 three times has a std of 1e-17) have no spread at all
    se = 0.0 if np.ptp(x) <= 1e-12 else float(x.std(ddof=1) / math.sqrt(n))
    t = stats.t.ppf((1 + level) / 2, n - 1)
    if se == 0:
        p = 1.0 if mean == 0 else 0.0
    else:
        p = float(2 * stats.t.sf(abs(mean) / se, n - 1))
    return mean, (mean - t * se, mean + t * se), se, p, float((t + stats.t.ppf(0.8, n - 1)) * se)


def bootstrap_interval(diffs: list[list[np.ndarray]], n_resamples: int = 4000, seed: int = 0,
                       level: float = 0.95) -> tuple[tuple[float, float], float]:
    """(interval, SE) of the two-stage paired bootstrap: training seeds resampled with replacement, and
    within each drawn seed the episodes of every task, pairs kept together. Kept for one-seed cells and
    for ``dfx.bench mode=coverage``, which shows why it is not the tables' interval at 2+ seeds."""
    rng = np.random.default_rng(seed)
    n_seeds = len(diffs)
    # Stage 2 first: for each draw slot j and each seed s, a task-stratified resample of s's episodes.
    slot_means = np.empty((n_seeds, n_seeds, n_resamples))  # (slot, seed, resample)
    for j in range(n_seeds):
        for s, tasks in enumerate(diffs):
            slot_means[j, s] = np.mean([d[rng.integers(0, d.size, (n_resamples, d.size))].mean(1) for d in tasks], 0)
    # Stage 1: which seed fills each slot.
    drawn = rng.integers(0, n_seeds, (n_resamples, n_seeds))
    boot = slot_means[np.arange(n_seeds)[None, :], drawn, np.arange(n_resamples)[:, None]].mean(1)
    lo, hi = np.quantile(boot, [(1 - level) / 2, (1 + level) / 2])
    return (float(lo), float(hi)), float(np.std(boot, ddof=1))


def per_seed_deltas(row: Episodes, ref: Episodes) -> dict:
    """seed → that seed's paired Δ (mean over tasks of the mean paired episode difference), as
    :func:`paired_delta` averages them; seeds without a common episode are left out."""
    seeds = [s for s in sorted(set(row) & set(ref), key=str)
             if any(set(row[s].get(t, {})) & set(ref[s][t]) for t in ref[s])]
    return {s: float(np.mean([(x - y).mean() for x, y in tasks])) for s, tasks in zip(seeds, _pairs(row, ref))}


def paired_delta(row: Episodes, ref: Episodes, n_resamples: int = 4000, seed: int = 0, level: float = 0.95) -> Paired:
    pairs = _pairs(row, ref)
    if not pairs:
        nan = math.nan
        return Paired(nan, (nan, nan), nan, nan, nan, 0, 0)
    diffs = [[x - y for x, y in tasks] for tasks in pairs]
    per_seed = [float(np.mean([d.mean() for d in tasks])) for tasks in diffs]
    delta, ci, se, p, mde = t_interval(per_seed, level)
    only_episodes = len(per_seed) == 1 or se == 0  # no seed-to-seed spread to build a t interval on
    if only_episodes:
        ci, se = bootstrap_interval(diffs, n_resamples, seed, level)
        mde, p = (Z_975 + Z_80) * se, math.nan
    return Paired(
        delta=delta,
        ci=ci,
        se=se,
        p_improvement=probability_of_improvement(*paired_rates(row, ref)),
        mde80=mde,
        seeds=len(per_seed),
        episodes=sum(x.size for x, _ in pairs[0]),
        p_value=p,
        per_seed=tuple(per_seed),
        episodes_only=only_episodes,
    )


def holm(p_values: dict) -> dict:
    """Holm's step-down adjusted p-values (family-wise error over the given comparisons); NaN stays NaN."""
    items = sorted(((p, k) for k, p in p_values.items() if not math.isnan(p)))
    m, running, out = len(items), 0.0, {k: math.nan for k in p_values}
    for i, (p, k) in enumerate(items):
        running = max(running, min(1.0, (m - i) * p))
        out[k] = running
    return out
