import json

from dfx.policies.parameters import meta_policy, parameter_report
from tests.conftest import make_cfg, run_main


def test_paper_scale_counts_on_the_meta_device():
    policy = meta_policy(make_cfg("model=df_5b"))
    assert all(p.is_meta for p in policy.parameters())
    report = parameter_report(policy)
    assert 0.8e9 < report["expert_total"] < 1.0e9  # ~900M action expert
    assert report["unique_layers"] == 2 + 2 * (28 - 2)


def test_json_report_and_paths_match_the_baseline():
    df = json.loads(run_main("dfx.params", "model=df_small", "format=json").stdout)
    fm = json.loads(run_main("dfx.params", "model=fm_small", "format=json").stdout)
    assert df["continuous_path"] == fm["expert_total"]
    assert (
        df["expert_total"]
        == df["shared"] + df["discrete_branch"] + df["continuous_branch"] + df["discrete_io"] + df["continuous_io"]
    )
    assert df["total"] == df["expert_total"] + df["encoder"]


def test_table_lists_every_part():
    out = run_main("dfx.params", "model=df_tiny").stdout
    for label in (
        "expert total",
        "discrete path",
        "continuous path",
        "shared layers",
        "discrete branch",
        "continuous branch",
        "observation encoder",
    ):
        assert label in out
