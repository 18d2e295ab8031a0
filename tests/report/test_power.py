"""The power line under each table says which seed counts its intervals rest on."""

from dfx.eval.paired import Paired
from dfx.report.tables import power_lines


def paired(mde80, seeds):
    return Paired(delta=0.05, ci=(0.0, 0.1), se=mde80 / 2.8, p_improvement=0.6, mde80=mde80, seeds=seeds, episodes=250)


def test_power_line_names_the_smallest_detectable_delta_and_its_seeds():
    lines = power_lines({("a", 2, "toy"): paired(0.083, 3), ("b", 2, "toy"): paired(0.094, 3)})
    assert lines == ["- toy: 8.3-9.4 points (3 seeds × 250 paired episodes)"]


def test_a_row_short_of_seeds_shows_as_a_range_not_the_largest_count():
    lines = power_lines({("a", 2, "toy"): paired(0.083, 3), ("b", 2, "toy"): paired(0.094, 2)})
    assert lines == ["- toy: 8.3-9.4 points (2-3 seeds × 250 paired episodes)"]
    assert power_lines({("a", 2, "toy"): paired(0.05, 1)}) == ["- toy: 5.0 points (1 seed × 250 paired episodes)"]


def test_a_row_without_a_common_seed_does_not_enter_the_counts():
    nan = float("nan")
    unmeasured = Paired(nan, (nan, nan), nan, nan, nan, 0, 0)  # what paired_delta returns with no common seed
    lines = power_lines({("a", 2, "toy"): paired(0.083, 3), ("b", 2, "toy"): unmeasured})
    assert lines == ["- toy: 8.3 points (3 seeds × 250 paired episodes)"]
