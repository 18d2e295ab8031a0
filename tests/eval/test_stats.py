import numpy as np
import pytest

from dfx.eval.stats import bootstrap_ci, stratified_bootstrap_ci, wilson_interval


def test_wilson_against_hand_computed_values():
    # k=0, n=10: upper bound z²/(n+z²) = 3.8416/13.8416
    lo, hi = wilson_interval(0, 10)
    assert lo == 0.0 and hi == pytest.approx(3.8416 / 13.8416, abs=1e-4)
    lo, hi = wilson_interval(5, 10)
    assert (lo, hi) == pytest.approx((0.2366, 0.7634), abs=1e-4)
    assert wilson_interval(0, 0) == (0.0, 1.0)


def test_bootstrap_contains_the_estimate_and_shrinks_with_more_samples():
    rng = np.random.default_rng(0)
    small, large = rng.random(20), rng.random(2000)
    lo_s, hi_s = bootstrap_ci(small)
    lo_l, hi_l = bootstrap_ci(large)
    assert lo_s <= small.mean() <= hi_s and lo_l <= large.mean() <= hi_l
    assert hi_l - lo_l < hi_s - lo_s


def test_stratified_bootstrap_of_task_means():
    groups = [[1, 1, 1, 1], [0, 0, 0, 0]]
    assert stratified_bootstrap_ci(groups) == (0.5, 0.5)  # no within-task variance
    lo, hi = stratified_bootstrap_ci([[1, 0, 1, 0], [1, 1, 1, 0]])
    assert lo <= 0.625 <= hi
