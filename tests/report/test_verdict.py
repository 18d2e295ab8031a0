"""Paper-vs-dfx verdicts from a claimed Δ and a measured paired interval."""

from dfx.eval.paired import Paired
from dfx.report.verdict import claimed_sign, verdict


def measured(delta, lo, hi):
    return Paired(delta=delta, ci=(lo, hi), se=0.01, p_improvement=0.5, mde80=0.03, seeds=3, episodes=250)


def test_claims_read_as_signs():
    assert claimed_sign(-1.6) == -1 and claimed_sign("+") == 1 and claimed_sign("−") == -1
    assert claimed_sign(0.1) == 0 and claimed_sign("+0.1") == 0 and claimed_sign("2.5") == 1


def test_verdicts_follow_the_interval_not_the_point_estimate():
    assert verdict(-1.6, measured(-0.03, -0.05, -0.01)) == "agrees"
    assert verdict(-1.6, measured(0.03, 0.01, 0.05)) == "disagrees"
    # a point estimate on the paper's side with an interval over 0 is not a confirmation
    assert verdict(-1.6, measured(-0.03, -0.07, 0.01)) == "not separated at this power"
    assert verdict("+", measured(0.02, 0.001, 0.04)) == "agrees"
    # a claim of no effect agrees with an interval over 0 and is contradicted by a separated one
    assert verdict(0.1, measured(0.01, -0.02, 0.03)) == "agrees (no effect)"
    assert verdict(0.1, measured(-0.04, -0.06, -0.02)) == "disagrees (dfx separates it)"
    assert verdict(-1.6, None) == "not measured"


def test_a_verdict_on_fewer_than_three_seeds_says_it_is_provisional():
    from dfx.report.verdict import verdict_lines

    key = ("variant=d2d", 2)
    ends = {}
    for seeds in (1, 2, 3):
        p = Paired(delta=-0.05, ci=(-0.08, -0.02), se=0.01, p_improvement=0.3, mde80=0.03, seeds=seeds, episodes=250)
        ends[seeds] = verdict_lines({"variant=d2d": -1.6}, {(*key, "toy"): p}, ["toy"], lambda name: key)[-1]
    assert ends[1].endswith("| agrees (1 seed, provisional) |")
    assert ends[2].endswith("| agrees (2 seeds, provisional) |")
    assert ends[3].endswith("| agrees |")
