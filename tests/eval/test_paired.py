"""Paired Δ, its bootstrap interval, rliable's probability of improvement and the power figure."""

import math

import numpy as np
import pytest

from dfx.eval.paired import paired_delta, probability_of_improvement
from dfx.eval.stats import stratified_bootstrap_ci


def episodes(successes_by_seed):
    """seed → task → list of 0/1 → the nested mapping with evaluation seeds 0..n-1."""
    return {s: {t: dict(enumerate(v)) for t, v in tasks.items()} for s, tasks in successes_by_seed.items()}


def test_delta_is_the_mean_over_seeds_of_task_means_of_paired_differences():
    row = episodes({"0": {"a": [1, 1, 0, 0], "b": [1, 1]}, "1": {"a": [1, 1, 1, 1], "b": [0, 0]}})
    ref = episodes({"0": {"a": [1, 0, 0, 0], "b": [1, 1]}, "1": {"a": [0, 0, 1, 1], "b": [0, 0]}})
    # seed 0: tasks a +1/4, b 0 → 1/8; seed 1: a +2/4, b 0 → 1/4; mean 3/16
    p = paired_delta(row, ref)
    assert p.delta == pytest.approx(3 / 16)
    assert p.seeds == 2 and p.episodes == 6
    assert p.ci[0] <= p.delta <= p.ci[1]


def test_only_common_seeds_and_evaluation_seeds_are_paired():
    row = {"0": {"a": {10: 1.0, 11: 1.0, 12: 1.0}}, "5": {"a": {10: 1.0}}}
    ref = {"0": {"a": {11: 0.0, 12: 1.0, 13: 0.0}}}
    p = paired_delta(row, ref)
    assert p.seeds == 1 and p.episodes == 2 and p.delta == pytest.approx(0.5)


def test_identical_rows_give_a_zero_interval_and_even_odds():
    row = episodes({"0": {"a": [1, 0, 1, 0]}, "1": {"a": [1, 1, 0, 0]}})
    p = paired_delta(row, row)
    assert p.delta == 0 and p.ci == (0.0, 0.0) and p.se == 0 and p.mde80 == 0
    assert p.p_improvement == 0.5


def test_probability_of_improvement_against_a_hand_count():
    # one task; row seeds 0.5, 1.0 vs ref seeds 0.5, 0.0: pairs (tie, >, >, >) → 3.5 / 4
    assert probability_of_improvement({"0": {"a": 0.5}, "1": {"a": 1.0}}, {"0": {"a": 0.5}, "1": {"a": 0.0}}) == 0.875
    # averaged over tasks: task b always worse → (0.875 + 0) / 2
    row = {"0": {"a": 0.5, "b": 0.0}, "1": {"a": 1.0, "b": 0.0}}
    ref = {"0": {"a": 0.5, "b": 1.0}, "1": {"a": 0.0, "b": 1.0}}
    assert probability_of_improvement(row, ref) == pytest.approx(0.4375)


def test_paired_interval_excludes_zero_where_unpaired_intervals_overlap():
    """Seeds differ a lot (60/75/90%), the row fixes 4, 3 and 5 failed episodes of 100 on the three seeds."""
    from scipy import stats

    rng = np.random.default_rng(0)
    ref, row = {}, {}
    for seed, rate, fixed in zip("012", (0.60, 0.75, 0.90), (4, 3, 5)):
        base = (rng.random(100) < rate).astype(float)
        better = base.copy()
        better[np.flatnonzero(base == 0)[:fixed]] = 1.0
        ref[seed], row[seed] = {"t": dict(enumerate(base))}, {"t": dict(enumerate(better))}

    def t_interval(runs):
        values = [np.mean(list(r["t"].values())) for r in runs.values()]
        half = stats.t.ppf(0.975, 2) * np.std(values, ddof=1) / math.sqrt(3)
        return np.mean(values) - half, np.mean(values) + half

    (rlo, rhi), (flo, fhi) = t_interval(row), t_interval(ref)
    assert rlo < fhi and flo < rhi  # unpaired 95% intervals overlap
    # per-seed episode bootstrap intervals overlap too
    for s in "012":
        a = stratified_bootstrap_ci([list(row[s]["t"].values())])
        b = stratified_bootstrap_ci([list(ref[s]["t"].values())])
        assert a[0] < b[1]
    p = paired_delta(row, ref)
    assert p.delta == pytest.approx(0.04)
    assert p.ci[0] > 0  # the paired interval excludes 0
    assert p.p_improvement > 0.5
    assert 0 < p.mde80 < 0.04


def test_the_interval_is_student_t_over_the_per_seed_deltas():
    """Per-seed Δ of +0.25, 0 and +0.5 (one task, 4 paired episodes each): mean 0.25, sd 0.25,
    half-width t(0.975, 2) · 0.25 / √3 = 4.303 · 0.1443 = 0.621; t = 0.25 / 0.1443 = 1.732, p = 0.225."""
    row = episodes({"0": {"a": [1, 1, 0, 0]}, "1": {"a": [1, 0, 0, 0]}, "2": {"a": [1, 1, 1, 0]}})
    ref = episodes({"0": {"a": [1, 0, 0, 0]}, "1": {"a": [1, 0, 0, 0]}, "2": {"a": [1, 0, 0, 0]}})
    p = paired_delta(row, ref)
    assert p.per_seed == (0.25, 0.0, 0.5) and p.delta == pytest.approx(0.25)
    assert p.ci == pytest.approx((0.25 - 0.6211, 0.25 + 0.6211), abs=1e-4)
    assert p.p_value == pytest.approx(0.2254, abs=1e-3) and not p.episodes_only
    one = paired_delta({"0": row["0"]}, {"0": ref["0"]})
    assert one.episodes_only and one.seeds == 1 and not math.isnan(one.ci[0])  # one seed: episode bootstrap


def test_seeds_that_agree_exactly_get_the_episode_interval_and_no_p_value():
    """Two seeds both at Δ = +0.2 (10 paired episodes each, 2 more successes): the t interval would have zero
    width and p = 0, a certainty 20 episodes do not carry. The interval is the episode bootstrap instead
    (width > 0 around the 4 discordant pairs) and the Δ stays out of Holm (p NaN)."""
    row = episodes({s: {"a": [1, 1, 1, 1, 1, 0, 0, 0, 0, 0]} for s in ("0", "1")})
    ref = episodes({s: {"a": [1, 1, 1, 0, 0, 0, 0, 0, 0, 0]} for s in ("0", "1")})
    p = paired_delta(row, ref)
    assert p.per_seed == (0.2, 0.2) and p.delta == pytest.approx(0.2) and p.seeds == 2
    assert p.episodes_only and math.isnan(p.p_value)
    assert p.ci[0] < 0.2 < p.ci[1] and p.ci[1] - p.ci[0] > 0.2
    seeds = ("0", "1", "2")  # three times 0.2 has a float std of 1e-17: rounding is no spread
    three = paired_delta({s: row["0"] for s in seeds}, {s: ref["0"] for s in seeds})
    assert three.episodes_only and math.isnan(three.p_value)


def test_the_coverage_simulation_uses_the_tables_interval_and_keeps_95_percent():
    """dfx.coverage's vectorized interval is t_interval's, and at a true Δ of 0 it covers ~95% (400
    replications: 95% ± 2.2 points is within 2 standard errors)."""
    from scipy import stats

    from dfx.cli.coverage import coverage, simulate
    from dfx.eval.paired import t_interval

    rng = np.random.default_rng(0)
    diffs = simulate(rng, reps=5, seeds=3, method_sd=0.08)
    for r in range(5):
        per_seed = diffs[r].mean(axis=(1, 2))
        _, (lo, hi), *_ = t_interval(per_seed)
        half = stats.t.ppf(0.975, 2) * per_seed.std(ddof=1) / math.sqrt(3)
        assert (lo, hi) == pytest.approx((per_seed.mean() - half, per_seed.mean() + half))
    c = coverage(3, 0.16, reps=400, boot_reps=0, rng=np.random.default_rng(1))
    assert 0.928 <= c["t"] <= 0.972 and c["spread"] > 0.05


def test_probability_of_improvement_pools_the_seeds_delta_pairs_only():
    """A seed only the row has (main's seeds 3-4 beside a 3-seed table) weighs in neither Δ nor P(>ref)."""
    ref = episodes({"0": {"a": [1, 0]}, "1": {"a": [0, 0]}})
    row = episodes({"0": {"a": [1, 1]}, "1": {"a": [1, 0]}})
    extra = episodes({"0": {"a": [1, 1]}, "1": {"a": [1, 0]}, "9": {"a": [0, 0]}})
    assert paired_delta(extra, ref).p_improvement == paired_delta(row, ref).p_improvement
    # row 1.0, 0.5 against ref 0.5, 0.0: (>, >, tie, >) → 3.5 / 4
    assert paired_delta(row, ref).p_improvement == 0.875


def test_a_seed_apart_from_the_rest_is_flagged_by_the_stated_rule():
    from dfx.eval.paired import lopsided

    assert lopsided([0.00, 0.01, -0.15])  # 15 points from the others' median, they span 1
    assert not lopsided([0.00, 0.07, -0.15])  # 18.5 points away, but the others span 7: under 3× as far
    assert not lopsided([0.00, 0.01, -0.08])  # under 10 points
    assert not lopsided([0.00, -0.15])  # two seeds: no "rest" to stand apart from
    assert lopsided([0.02, 0.00, 0.01, 0.03, -0.20])


def test_the_skewed_scenarios_have_a_negative_truth_and_the_flag_splits_coverage():
    """One seed in three worse by 2 logits: the expected Δ is negative; flagged samples hold the bad seed and
    their t interval is wide, unflagged ones often miss it (the coverage the page shows)."""
    from dfx.cli.coverage import skewed_coverage

    c = skewed_coverage(3, 0.0, reps=300, rng=np.random.default_rng(0), bad_share=1 / 3, bad_logits=2.0)
    assert c["truth"] < -0.08 and 0.3 < c["flagged"] < 0.9
    assert c["t_flagged"] > 0.95 > c["t"] > c["t_unflagged"]


def test_per_seed_deltas_are_the_ones_paired_delta_averages_keyed_by_seed():
    from dfx.eval.paired import per_seed_deltas

    row = episodes({"0": {"a": [1, 1], "b": [0, 1]}, "1": {"a": [0, 0]}, "2": {"a": [1, 0]}})
    ref = episodes({"0": {"a": [0, 1], "b": [0, 0]}, "1": {"a": [1, 0]}})
    deltas = per_seed_deltas(row, ref)
    assert deltas == {"0": pytest.approx(0.5), "1": pytest.approx(-0.5)}  # seed 2: no reference
    assert tuple(deltas.values()) == pytest.approx(paired_delta(row, ref).per_seed)
