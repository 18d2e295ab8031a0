"""Paired comparison of a table row with its reference row (one implementation, used by the aggregator).

The evaluator gives every checkpoint the same evaluation seeds, so two rows trained with the same
seed indices are compared episode by episode: episode (task, evaluation seed) of training seed s
in the row is paired with the same episode of seed s in the reference.

- ``delta``: mean over seeds of the mean over tasks of the mean paired difference (row − ref).
- ``ci``: 95% percentile interval of a two-stage paired bootstrap: training seeds resampled with
  replacement, and within each drawn seed the episodes of every task, pairs kept together.
- ``p_improvement``: rliable's probability of improvement, P(row > ref): per task, the share of
  (row seed, ref seed) pairs whose success rates are ordered row > ref (ties count 1/2), averaged
  over tasks.
- ``mde80``: the smallest |Δ| a two-sided 5% test detects with 80% power at this size,
  (z₀.₉₇₅ + z₀.₈) × the bootstrap standard error of Δ (measured variance, not assumed).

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


def rates(episodes: Episodes) -> dict[str, dict[str, float]]:
    return {s: {t: float(np.mean(list(e.values()))) for t, e in tasks.items() if e} for s, tasks in episodes.items()}


def paired_delta(row: Episodes, ref: Episodes, n_resamples: int = 4000, seed: int = 0, level: float = 0.95) -> Paired:
    pairs = _pairs(row, ref)
    if not pairs:
        nan = math.nan
        return Paired(nan, (nan, nan), nan, nan, nan, 0, 0)
    diffs = [[x - y for x, y in tasks] for tasks in pairs]
    delta = float(np.mean([np.mean([d.mean() for d in tasks]) for tasks in diffs]))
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
    se = float(np.std(boot, ddof=1))
    return Paired(
        delta=delta,
        ci=(float(lo), float(hi)),
        se=se,
        p_improvement=probability_of_improvement(rates(row), rates(ref)),
        mde80=(Z_975 + Z_80) * se,
        seeds=n_seeds,
        episodes=sum(x.size for x, _ in pairs[0]),
    )
