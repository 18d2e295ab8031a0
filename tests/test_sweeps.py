"""Sweeps and tables: golden aggregation, a real tiny sweep, resumable relaunch, early failure."""

import json
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import yaml

from dfx.cli.aggregate import aggregate
from dfx.config import PROJECT_DIR
from dfx.rundir import LAUNCHES, record_launch
from dfx.sweep import expand_overrides
from tests.conftest import run_cli

FIXTURES = Path(__file__).parent / "fixtures"
SWEEP_ARGS = ["--config-dir", str(FIXTURES / "sweeps"), "--config-name", "tiny"]


def test_aggregate_matches_the_golden_table(tmp_path):
    sweep = tmp_path / "sweep_mini"
    shutil.copytree(FIXTURES / "sweep_mini", sweep)
    paths = aggregate(sweep, tmp_path / "tables")
    golden = (FIXTURES / "sweep_mini.golden.md").read_text().replace("SWEEP/", f"{sweep}/")
    assert paths["md"].read_text() == golden
    tex = paths["tex"].read_text()
    assert r"\toprule" in tex and r"\textbf{" in tex and r"\bottomrule" in tex
    csv = paths["csv"].read_text().splitlines()
    assert csv[0].startswith("row,nfe,suite") and len(csv) == 1 + 6


def test_missing_runs_are_judged_against_every_launch(tmp_path):
    # The fixture's grid was launched first; a later launch of one extra seed rewrote multirun.yaml.
    sweep = tmp_path / "sweep_mini"
    shutil.copytree(FIXTURES / "sweep_mini", sweep)
    record_launch(sweep, expand_overrides(["model=df_small,fm_small", "seed=0,1,2", "task=mt10,bimodal"]))
    later = ["model=df_small", "seed=3", "task=mt10"]
    (sweep / "multirun.yaml").write_text(
        yaml.safe_dump({"hydra": {"sweeper": {"params": {}}, "overrides": {"task": later}}})
    )
    record_launch(sweep, [[*later, "hydra.launcher.n_jobs=2"]])
    table = aggregate(sweep, tmp_path / "tables")["md"].read_text()
    missing = [line for line in table.splitlines() if line.startswith("- missing:")]
    assert missing == ["- missing: model=fm_small seed=2 task=bimodal", "- missing: model=df_small seed=3 task=mt10"]


def test_expand_overrides_is_a_cartesian_product():
    combos = expand_overrides(["a=1,2", "b=x", "c=3,4"])
    assert len(combos) == 4 and ["a=1", "b=x", "c=3"] in combos


def test_tiny_sweep_end_to_end_gives_a_table_with_both_rows(tmp_path):
    sweep = tmp_path / "tiny"
    out = run_cli(
        "dfx.train",
        *SWEEP_ARGS,
        "task=reach-v3",
        "task.episodes_per_task=2",
        "task.max_episode_steps=60",
        f"paths.data_dir={tmp_path / 'data'}",
        "debug=smoke",
        "eval.episodes_per_task=2",
        "eval.nfe=[2]",
        f"hydra.sweep.dir={sweep}",
        timeout=600,
    ).stdout
    assert "2 runs" in out and "2 to run" in out  # the plan printed before launching
    (launch,) = yaml.safe_load((sweep / LAUNCHES).read_text())
    assert len(launch["runs"]) == 2
    paths = aggregate(sweep, tmp_path / "tables")
    table = paths["md"].read_text()
    assert "model=df_tiny" in table and "model=fm_tiny" in table and "reach-v3" in table
    assert "Not in the table" not in table


def test_a_typo_in_a_sweep_fails_before_any_run(tmp_path):
    sweep = tmp_path / "typo"
    for bad, word in (
        ("model.lamda_1step=0,1", "lamda_1step"),
        ("order=d2c,d2x", "order/d2x"),
        ("alpha=0.3,o.5", "alpha"),
    ):
        proc = run_cli(
            "dfx.train",
            "-m",
            bad,
            "task=synthetic",
            f"paths.data_dir={tmp_path}",
            "trainer.max_steps=1",
            f"hydra.sweep.dir={sweep}",
            check=False,
        )
        assert proc.returncode != 0 and word in proc.stderr + proc.stdout
        assert not list(sweep.glob("*/seed=*"))  # nothing launched


def test_killed_sweep_relaunch_skips_finished_and_resumes_partial(synthetic_root, tmp_path):
    sweep = tmp_path / "resume"
    args = [
        "dfx.train",
        *SWEEP_ARGS,
        "task=synthetic",
        f"data.root={synthetic_root}",
        "trainer.max_steps=240",
        "data.batch_size=16",  # ~40% of the step time of the default 64; the kill still lands mid-run
        "callbacks.checkpoint.every_n_train_steps=20",
        "trainer.val_check_interval=240",
        "trainer.enable_progress_bar=false",
        f"hydra.sweep.dir={sweep}",
    ]
    with open(tmp_path / "first.log", "w") as log:
        proc = subprocess.Popen([sys.executable, "-m", *args], cwd=PROJECT_DIR, stdout=log, stderr=subprocess.STDOUT)
        deadline = time.time() + 300
        second = None
        while time.time() < deadline and proc.poll() is None:
            finished = list(sweep.glob("*/seed=0/done"))
            ckpts = [p for p in sweep.glob("*/seed=0/checkpoints/last.ckpt") if not (p.parents[1] / "done").exists()]
            if finished and ckpts:
                second = ckpts[0].parents[1]
                break
            time.sleep(0.2)
        time.sleep(0.5)
        proc.send_signal(signal.SIGKILL)
        proc.wait()
    assert second is not None, (tmp_path / "first.log").read_text()[-3000:]
    first = finished[0].parent
    first_metrics = (first / "metrics.json").read_text()
    out = run_cli(*args, timeout=600).stdout
    assert "1 finished (skipped)" in out and "already finished" in out
    assert (first / "metrics.json").read_text() == first_metrics  # not retrained
    resumed = json.loads((second / "metrics.json").read_text())
    assert resumed["resumed_from_step"] and resumed["resumed_from_step"] > 0 and resumed["global_step"] == 240


def test_aggregate_a_later_evaluation_of_some_runs(tmp_path):
    sweep = tmp_path / "sweep_mini"
    shutil.copytree(FIXTURES / "sweep_mini", sweep)
    for seed, value in ((0, 0.9), (1, 0.8), (2, 0.85)):
        run = sweep / "model=df_small,task=mt10" / f"seed={seed}"
        ev = json.loads((run / "metrics.json").read_text())["eval"]["2"] | {"success": value}
        (run / "results_more.json").write_text(json.dumps({"by_nfe": {"2": ev}}))
    paths = aggregate(sweep, tmp_path / "tables", eval_file="results_more.json", only=["task=mt10"])
    table = paths["md"].read_text()
    assert paths["md"].name == "sweep_mini-task=mt10-results_more.md"
    assert "85.0 ± " in table and "bimodal" not in table.split("\n")[2]
    assert "no results_more.json" in table  # the baseline runs have no such file: listed, not averaged
