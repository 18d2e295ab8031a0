"""Paper-vs-dfx verdicts from a claimed Δ and a measured paired interval."""

from dfx.eval.paired import Paired
from dfx.report.verdict import claimed_sign, verdict


def measured(delta, lo, hi):
    return Paired(delta=delta, ci=(lo, hi), se=0.01, p_improvement=0.5, mde80=0.03, seeds=3, episodes=250)


def test_claims_read_as_signs():
    assert claimed_sign(-1.6) == -1 and claimed_sign("+") == 1 and claimed_sign("−") == -1
    assert claimed_sign(0.1) == 0 and claimed_sign("+0.1") == 0 and claimed_sign("2.5") == 1


def test_verdicts_follow_the_interval_and_compare_with_the_papers_number():
    assert verdict(-1.6, measured(-0.03, -0.05, -0.01)) == "agrees, same size"
    assert verdict(-1.6, measured(-0.45, -0.56, -0.34)) == "agrees, larger here"  # d2d's -44.9 vs the paper's -1.6
    assert verdict(+5.0, measured(0.02, 0.01, 0.03)) == "agrees, smaller here"
    assert verdict(-1.6, measured(0.03, 0.01, 0.05)) == "disagrees"
    # a point estimate on the paper's side with an interval over 0 is not a confirmation
    assert verdict(-1.6, measured(-0.03, -0.07, 0.01)) == "not separated; paper's value inside"
    assert verdict(-6.0, measured(0.0, -0.02, 0.02)) == "not separated; paper's value excluded"
    assert verdict("+", measured(0.02, 0.001, 0.04)) == "agrees"
    # a claim of no effect needs the whole interval within the equivalence margin, not just 0 inside it
    assert verdict(0.1, measured(0.01, -0.02, 0.025)) == "agrees (no effect, within ±3)"
    assert verdict(0.1, measured(0.01, -0.05, 0.06)) == "inconclusive (wider than ±3)"
    assert verdict(0.1, measured(-0.04, -0.06, -0.02)) == "disagrees (dfx separates it)"
    assert verdict(-1.6, None) == "not measured"


def test_holm_keeps_only_what_survives_the_family():
    from dfx.eval.paired import holm
    from dfx.report.verdict import holm_line

    adjusted = holm({"a": 0.01, "b": 0.04, "c": 0.03, "d": float("nan")})
    assert adjusted["a"] == 0.03 and adjusted["c"] == 0.06 and adjusted["b"] == 0.06  # 3·.01, max(.03, 2·.03), 1·.04
    rows = {(r, 2, "toy"): Paired(0.05, (0.01, 0.09), 0.01, 0.6, 0.03, 3, 250, p_value=p)
            for r, p in (("a", 0.01), ("b", 0.04), ("c", 0.03))}
    line = holm_line(rows, list(rows))
    assert "1 of the 3 separated at 5% each stay separated" in line and "b@2 toy" in line and "a@2" not in line


def test_a_verdict_on_fewer_than_three_seeds_says_it_is_provisional():
    from dfx.report.verdict import verdict_lines

    key = ("variant=d2d", 2)
    ends = {}
    for seeds in (1, 2, 3):
        p = Paired(delta=-0.05, ci=(-0.08, -0.02), se=0.01, p_improvement=0.3, mde80=0.03, seeds=seeds, episodes=250)
        ends[seeds] = verdict_lines({"variant=d2d": -1.6}, {(*key, "toy"): p}, ["toy"], lambda name: key)[-1]
    assert ends[1].endswith("| agrees, larger here (1 seed, provisional) |")
    assert ends[2].endswith("| agrees, larger here (2 seeds, provisional) |")
    assert ends[3].endswith("| agrees, larger here |")
