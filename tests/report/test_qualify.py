"""A candidate suite's rule (issue 33): listed rows far enough under the reference, separated, at 3 seeds."""

import numpy as np
import pytest

from dfx.errors import ConfigError
from dfx.eval.paired import Paired
from dfx.report.qualify import qualify_lines

SPEC = {"below": 15, "rows": ["model=regression@1", "model=fm_small@1"]}
KEYS = {"model=regression@1": ("model=regression", 1), "model=fm_small@1": ("model=fm_small", 1)}


def measured(delta, lo, hi, seeds=3):
    return Paired(delta=delta, ci=(lo, hi), se=0.01, p_improvement=0.2, mde80=0.05, seeds=seeds, episodes=100)


def verdict_of(regression, fm1):
    paired = {("model=regression", 1, "toy"): regression, ("model=fm_small", 1, "toy"): fm1}
    return qualify_lines(SPEC, paired, ["toy"], KEYS.get)[-1].split(" | ")[-1].rstrip(" |")


def test_both_rows_far_below_and_separated_at_three_seeds_qualify():
    assert verdict_of(measured(-0.30, -0.40, -0.20), measured(-0.18, -0.25, -0.11)) == "qualifies"


def test_a_row_too_close_or_not_separated_says_which_and_why():
    close = verdict_of(measured(-0.30, -0.40, -0.20), measured(-0.10, -0.15, -0.05))
    assert close == "does not qualify: model=fm_small@1 only -10.0 (needs ≤ -15)"
    wide = verdict_of(measured(-0.20, -0.45, +0.05), measured(-0.18, -0.25, -0.11))
    assert wide == "does not qualify: model=regression@1's interval reaches +5.0 (needs to exclude 0)"
    missing = qualify_lines(SPEC, {("model=regression", 1, "toy"): measured(-0.3, -0.4, -0.2)}, ["toy"], KEYS.get)
    assert missing[-1].endswith("model=fm_small@1 not measured |") and "| — |" in missing[-1]


def test_a_pilot_seed_meets_the_rule_only_so_far():
    pilot = verdict_of(measured(-0.30, -0.40, -0.20, seeds=1), measured(-0.18, -0.25, -0.11, seeds=1))
    assert pilot == "meets it so far (1 seed; qualifies at 3)"
    assert verdict_of(measured(-0.05, -0.1, 0.0, seeds=1), measured(-0.18, -0.25, -0.11, seeds=1)).startswith(
        "does not meet it (1 seed): model=regression@1 only -5.0")


@pytest.mark.parametrize("spec", [{"rows": ["a@1"]}, {"below": 15, "rows": []}, {"below": -5, "rows": ["a@1"]}, "x"])
def test_a_malformed_rule_is_refused(spec):
    with pytest.raises(ConfigError, match="table.qualify"):
        qualify_lines(spec, {}, ["toy"], KEYS.get)


def test_the_aggregated_table_says_whether_each_suite_qualifies(tmp_path):
    from dfx.cli.aggregate import aggregate
    from tests.test_aggregate_paired import write_multirun, write_run

    sweep = tmp_path / "cand"
    write_multirun(sweep, "cand", {"title": "toy candidates", "delta_vs": "model=fm@10",
                                   "qualify": {"below": 15, "rows": ["model=reg@1", "model=fm1@1"]}})
    rng = np.random.default_rng(0)
    for seed, spread in zip(range(3), (0, 1, -1)):
        good = (rng.random(100) < 0.9).astype(int)
        worse = good.copy()
        worse[np.flatnonzero(good == 1)[:30 + 2 * spread]] = 0  # 30, 32, 28 points below
        slightly = good.copy()
        slightly[np.flatnonzero(good == 1)[:5 + spread]] = 0  # 5, 6, 4
        write_run(sweep, "model=fm", seed, {"a": good.tolist()})
        write_run(sweep, "model=reg", seed, {"a": worse.tolist()}, nfe=1)
        write_run(sweep, "model=fm1", seed, {"a": slightly.tolist()}, nfe=1)
    part = aggregate(sweep)["md"].read_text().split("#### Does the suite qualify?")[1]
    # ± t(2) · sd/√3: 4.303 · 2/√3 = 5.0 and 4.303 · 1/√3 = 2.5 points
    assert "| toy | -30.0 [-35.0, -25.0] | -5.0 [-7.5, -2.5] | 3 | does not qualify: model=fm1@1 only -5.0" in part
    assert "each at least 15 points below model=fm@10" in part
