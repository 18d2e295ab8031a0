"""No result is lost or silently replaced, no setting silently ignored, bad input is one line before work."""

import json
import shutil
from pathlib import Path

import pytest
import yaml

from dfx.config import check_overrides, validate_train_config
from dfx.errors import BusyError, ConfigError
from dfx.eval.spec import EvalSpec, Output
from dfx.locks import path_lock
from tests.conftest import make_cfg, run_cli, run_main


@pytest.fixture(scope="module")
def finished_run(tmp_path_factory):
    """A finished df_tiny run on reach-v3 (trained by dfx.train, evaluated with 1 episode)."""
    tmp = tmp_path_factory.mktemp("reliability")
    run = tmp / "run"
    run_cli("dfx.train", "model=df_tiny", "task=reach-v3", "task.episodes_per_task=2", "debug=smoke",
            "eval.episodes_per_task=1", "task.max_episode_steps=60", f"paths.data_dir={tmp / 'data'}",
            f"hydra.run.dir={run}")
    return run


# --- 1. results files: atomic, locked, checked before any rollout ----------------------------------

def test_an_atomic_write_that_fails_leaves_nothing(tmp_path):
    from dfx.atomic import write_json

    with pytest.raises(TypeError):
        write_json(tmp_path / "r.json", {"x": object()})
    assert list(tmp_path.iterdir()) == []
    write_json(tmp_path / "r.json", {"x": 1})
    assert json.loads((tmp_path / "r.json").read_text()) == {"x": 1} and len(list(tmp_path.iterdir())) == 1


def test_a_second_evaluation_into_the_same_file_is_refused_before_rollouts(finished_run, tmp_path):
    from dfx.eval.checkpoint_eval import evaluate_checkpoint

    out = tmp_path / "same.json"
    with path_lock(tmp_path / ".same.json.lock", "held by the other evaluation", wait=False):
        with pytest.raises(BusyError, match="same.json"):
            evaluate_checkpoint(
                finished_run / "checkpoints/last.ckpt",
                EvalSpec(episodes_per_task=1, max_steps=8),
                output=Output(out=out),
            )
    assert not out.exists()


def test_an_unwritable_output_folder_fails_before_rollouts(finished_run, tmp_path):
    from dfx.eval.checkpoint_eval import evaluate_checkpoint

    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    with pytest.raises(ConfigError, match="cannot be written"):
        evaluate_checkpoint(
            finished_run / "checkpoints/last.ckpt", EvalSpec(episodes_per_task=1), output=Output(out=blocker / "r.json")
        )


# --- 3. a checkpoint of an unfinished run, a checkpoint in the wrong run -----------------------------


def test_unfinished_runs_are_evaluated_only_when_asked_and_say_so(finished_run, tmp_path):
    from dfx.eval.checkpoint_eval import evaluate_checkpoint

    copy = tmp_path / "copy"
    shutil.copytree(finished_run, copy, ignore=shutil.ignore_patterns("tensorboard"))
    (copy / "done").unlink()
    stopped = evaluate_checkpoint(
        copy / "checkpoints/last.ckpt",
        EvalSpec(episodes_per_task=1, max_steps=8),
        output=Output(out=tmp_path / "s.json", tensorboard=False),
    )
    assert stopped["run_state"] == "stopped"  # killed or crashed: evaluated, and the file says so
    with path_lock(copy / ".lock", "the training process", wait=False):  # as if it were still training
        with pytest.raises(ConfigError, match="still training.*unfinished=true"):
            evaluate_checkpoint(
                copy / "checkpoints/last.ckpt",
                EvalSpec(episodes_per_task=1, max_steps=8),
                output=Output(out=tmp_path / "a.json"),
            )
        assert not (tmp_path / "a.json").exists()
        r = evaluate_checkpoint(
            copy / "checkpoints/last.ckpt",
            EvalSpec(episodes_per_task=1, max_steps=8),
            output=Output(out=tmp_path / "a.json", unfinished=True, tensorboard=False),
        )
    assert r["run_state"] == "training" and r["global_step"] > 0


def test_a_checkpoint_whose_model_differs_from_its_run_is_refused(finished_run, tmp_path):
    from dfx.eval.checkpoint_eval import evaluate_checkpoint
    from dfx.policies.checkpoint import CheckpointError

    copy = tmp_path / "copy"
    shutil.copytree(finished_run, copy, ignore=shutil.ignore_patterns("tensorboard"))
    cfg = yaml.safe_load((copy / "config.yaml").read_text())
    cfg["model"]["name"], cfg["model"]["method"] = "fm_tiny", "fm"  # a DF checkpoint dropped into a baseline run
    (copy / "config.yaml").write_text(yaml.safe_dump(cfg))
    with pytest.raises(CheckpointError, match="not a checkpoint of the run it lies in.*model.method"):
        evaluate_checkpoint(copy / "checkpoints/last.ckpt", EvalSpec(episodes_per_task=1, max_steps=8))
    assert not (copy / "evals").exists()


# --- 2 and 4. the run directory before its lock; settings nothing reads ------------------------------


def test_a_refused_launch_touches_nothing_of_the_running_run(finished_run, tmp_path):
    run = tmp_path / "running"
    shutil.copytree(finished_run, run, ignore=shutil.ignore_patterns("tensorboard"))
    (run / "done").unlink()
    before = {p.relative_to(run): p.read_bytes() for p in run.rglob("*") if p.is_file() and p.name != ".lock"}
    with path_lock(run / ".lock", "the training process", wait=False):
        proc = run_cli(
            "dfx.train",
            "model=df_tiny",
            "task=reach-v3",
            "debug=smoke",
            "eval.episodes_per_task=3",
            f"paths.data_dir={tmp_path / 'data'}",
            f"hydra.run.dir={run}",
            check=False,
        )
    assert proc.returncode == 1 and "in use by another process" in proc.stderr
    after = {p.relative_to(run): p.read_bytes() for p in run.rglob("*") if p.is_file() and p.name != ".lock"}
    assert after == before  # .hydra/overrides.yaml and config.yaml included


def test_relaunching_a_finished_run_with_other_eval_settings_says_they_were_not_applied(finished_run, tmp_path):
    proc = run_cli(
        "dfx.train",
        "model=df_tiny",
        "task=reach-v3",
        "task.episodes_per_task=2",
        "debug=smoke",
        "eval.episodes_per_task=5",
        "task.max_episode_steps=60",
        f"paths.data_dir={tmp_path / 'data'}",
        "model.lr=0.0123",
        f"hydra.run.dir={finished_run}",
    )
    assert "already finished" in proc.stdout
    assert "not applied to this finished run: eval.episodes_per_task=5 (run used 1)" in proc.stdout
    assert "trained otherwise than this launch trains it (model.lr: 0.001 there, 0.0123 here): delete" in proc.stdout
    assert "python -m dfx.evaluate ckpt=" in proc.stdout and "episodes_per_task=5" in proc.stdout
    assert "eval.episodes_per_task=5" not in (finished_run / ".hydra/overrides.yaml").read_text()


@pytest.mark.parametrize(
    "overrides, words",
    [
        (["model=fm_small", "comm=on"], "comm=on is a Discrete Forcing setting"),
        (["model=fm_small", "alpha=0.5"], "alpha=0.5 is a Discrete Forcing setting"),
        (["model=lerobot_act", "shared_layers=1"], "shared_layers=1 is a Discrete Forcing setting"),
        (["+foo=1"], "no part of dfx reads 'foo'"),
        (["+nfee=1"], "did you mean eval.nfe"),
    ],
)
def test_settings_nothing_reads_are_refused(overrides, words):
    cfg = make_cfg(*overrides)
    with pytest.raises(ConfigError, match=words):
        check_overrides(cfg, overrides)


def test_df_settings_on_df_are_fine():
    check_overrides(make_cfg("alpha=0.5", "comm=on"), ["alpha=0.5", "comm=on"])


# --- 5. numbers, mandatory values, --help ---------------------------------------------------------


@pytest.mark.parametrize(
    "override, words",
    [
        ("seed=-1", "seed=-1 must be an integer >= 0"),
        ("seed=x", "seed='x' must be an integer"),
        ("trainer.max_steps=abc", "trainer.max_steps='abc' must be an integer >= 1"),
        ("data.batch_size=abc", "data.batch_size='abc' must be an integer >= 1"),
        ("model.lr=abc", "model.lr='abc' must be a number > 0"),
        ("alpha=abc", "alpha='abc' must be a number"),
        ("alpha=1.5", r"alpha=1.5.*\[0, 1\]"),
        ("shared_layers=x", "shared_layers='x' must be an integer >= 0"),
        ("shared_layers=7", "shared_layers=7.*0..4"),
    ],
)
def test_bad_numbers_are_one_clear_error(override, words):
    with pytest.raises(ConfigError, match=words):
        validate_train_config(make_cfg(override))


@pytest.mark.parametrize(
    "cli", ["dfx.generate", "dfx.evaluate", "dfx.reevaluate", "dfx.params", "dfx.bench", "dfx.structure"]
)
def test_every_cli_answers_help_with_its_own_options(cli):
    proc = run_main(cli, "--help")
    assert proc.returncode == 0 and "== Options" in proc.stdout and "error:" not in proc.stdout + proc.stderr
    assert f"\n``python -m {cli}" in "\n" + proc.stdout, proc.stdout[:300]  # the command's own docstring


@pytest.mark.parametrize("cli, key", [("dfx.evaluate", "ckpt"), ("dfx.reevaluate", "sweep")])
def test_a_missing_mandatory_value_is_one_line(cli, key):
    proc = run_main(cli, check=False)
    assert proc.returncode == 1 and f"{key} is required" in proc.stderr and "Traceback" not in proc.stderr


# --- 6. tables from folders that are sweeps; suites without a simulator -----------------------------


@pytest.mark.parametrize("cli", ["dfx.aggregate", "dfx.reevaluate"])
def test_a_folder_that_is_no_sweep_is_refused(cli, tmp_path):
    args = [str(tmp_path)] if cli == "dfx.aggregate" else [f"sweep={tmp_path}"]
    proc = run_main(cli, *args, check=False)
    assert proc.returncode == 1 and "holds no sweep or run" in proc.stderr
    assert list(tmp_path.iterdir()) == []


def test_a_synthetic_sweep_gets_its_training_metrics(tmp_path):
    sweep = tmp_path / "sweep"
    run_cli(
        "dfx.train",
        "-m",
        "alpha=0.3,0.7",
        "task=synthetic",
        "model=df_tiny",
        "debug=smoke",
        f"paths.data_dir={tmp_path / 'data'}",
        f"hydra.sweep.dir={sweep}",
    )
    table = run_main("dfx.aggregate", str(sweep)).stdout
    assert "no closed-loop evaluation" in table and "alpha=0.3" in table and "alpha=0.7" in table
    assert "broken" not in table and "no finished runs" not in table


# --- 7. memory ------------------------------------------------------------------------------------


def test_a_run_that_cannot_fit_stops_in_one_line_and_leaves_no_directory(tmp_path):
    run = tmp_path / "run"
    proc = run_cli(
        "dfx.train",
        "model=df_tiny",
        "task=synthetic",
        "debug=smoke",
        f"hydra.run.dir={run}",
        f"paths.data_dir={tmp_path / 'data'}",
        env={"DFX_MEMORY_LIMIT_GB": "0.0001"},
        check=False,
    )
    assert proc.returncode == 1 and "needs ~" in proc.stderr and "DFX_MEMORY_LIMIT_GB=0.0001" in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1 and not run.exists()


def test_the_estimate_shards_over_fsdp_devices():
    from dfx.training.memory import estimate

    one = estimate(make_cfg("model=df_5b", "trainer=gpu"), 5_000_000_000)
    eight = estimate(make_cfg("model=df_5b", "trainer=fsdp", "trainer.devices=8"), 5_000_000_000)
    assert one.state_bytes == 5e9 * 16 and eight.state_bytes == pytest.approx(one.state_bytes / 8)
    assert eight.activation_bytes == pytest.approx(one.activation_bytes / 8)


@pytest.mark.parametrize("key", ["paths.data_dir", "paths.output_dir"])
def test_a_folder_that_cannot_be_created_is_one_line_before_work(key, tmp_path):
    blocker = tmp_path / "a-file"
    blocker.write_text("")
    with pytest.raises(ConfigError, match=f"{key}=.*cannot be created: .*a-file is not a folder"):
        validate_train_config(make_cfg(f"{key}={blocker / 'x'}"))


def test_ctrl_c_during_an_evaluation_is_one_line_and_leaves_no_file(finished_run, tmp_path):
    import os
    import signal
    import subprocess
    import sys

    from dfx.config import PROJECT_DIR

    out = tmp_path / "r.json"
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "dfx.evaluate",
            f"ckpt={finished_run / 'checkpoints/last.ckpt'}",
            "episodes_per_task=50",
            "batch_size=5",
            f"out={out}",
        ],
        cwd=PROJECT_DIR,
        stderr=subprocess.PIPE,
        stdout=subprocess.DEVNULL,
        text=True,
        env={**os.environ, "HYDRA_FULL_ERROR": "0"},
    )
    for line in proc.stderr:  # wait for the rollouts to start
        if "evaluating" in line:
            break
    proc.send_signal(signal.SIGINT)
    rest = proc.stderr.read()
    assert proc.wait(timeout=60) == 130
    assert "interrupted: nothing partial was written" in rest and "Traceback" not in rest
    assert not out.exists() and not list(tmp_path.glob(".r.json.*.tmp"))


def test_a_run_stopped_before_its_last_step_is_unfinished_and_its_evaluation_never_takes_the_final_name(
    finished_run, tmp_path
):
    """A SIGTERM-stopped run (checkpoint before max_steps, no one training it) is evaluated only with
    unfinished=true, into a file named by its step whose header says it is not final; the final evaluation
    after the resume is not blocked by it, and a table reading that file leaves it out, naming it."""
    import json

    import torch

    from dfx.eval.checkpoint_eval import evaluate_checkpoint
    from dfx.report.runs import final_evaluation

    copy = tmp_path / "copy"
    shutil.copytree(finished_run, copy, ignore=shutil.ignore_patterns("tensorboard", "evals"))
    (copy / "done").unlink()
    ckpt = copy / "checkpoints" / "last.ckpt"
    state = torch.load(ckpt, map_location="cpu", weights_only=False)
    state["global_step"] = 1  # as if stopped at step 1 of the smoke run's 3
    torch.save(state, ckpt)
    with pytest.raises(ConfigError, match="stopped before its last step.*unfinished=true"):
        evaluate_checkpoint(ckpt, EvalSpec(episodes_per_task=1, max_steps=8), output=Output(reevaluation=True))
    r = evaluate_checkpoint(
        ckpt,
        EvalSpec(episodes_per_task=1, max_steps=8),
        output=Output(reevaluation=True, unfinished=True, tensorboard=False),
    )
    written = sorted((copy / "evals").glob("*.json"))
    assert [p.name for p in written] == ["reach-v3-nfe2-1ep-step1.json"]
    assert r["final"] is False and not final_evaluation(json.loads(written[0].read_text()))
    state["global_step"] = 3
    torch.save(state, ckpt)  # resumed and finished: the final evaluation takes its own name
    evaluate_checkpoint(
        ckpt, EvalSpec(episodes_per_task=1, max_steps=8), output=Output(reevaluation=True, tensorboard=False)
    )
    assert (copy / "evals" / "reach-v3-nfe2-1ep.json").is_file()


# --- issue 55: every setting read or refused ---------------------------------------------------------


def test_an_added_key_no_cli_reads_is_refused_naming_the_nearest(tmp_path):
    proc = run_main("dfx.evaluate", f"ckpt={tmp_path / 'x.ckpt'}", "+nfee=1", check=False)
    assert proc.returncode == 1 and "Traceback" not in proc.stderr
    assert "+nfee=1: python -m dfx.evaluate reads no 'nfee' (did you mean nfe?)" in proc.stderr


def test_each_latency_component_must_be_at_least_zero():
    from dfx.eval.latency import parse

    with pytest.raises(ConfigError, match="ms_per_nfe and fixed_ms must each be >= 0"):
        parse({"ms_per_nfe": -10, "fixed_ms": 40}, "df", 2)
    assert parse({"ms_per_nfe": 10, "fixed_ms": 0}, "df", 2) is not None


def test_a_where_that_matches_no_run_and_an_eval_file_no_run_has_are_errors(tmp_path):
    from dfx.cli.aggregate import aggregate
    from dfx.cli.reevaluate import sweep_runs
    from tests.test_aggregate_paired import write_sweep

    sweep = write_sweep(tmp_path)
    with pytest.raises(ConfigError, match=r"no finished run of .* has task=nope \(they have task=toy\)"):
        sweep_runs(sweep, {"task": "nope"})
    with pytest.raises(ConfigError, match=r"was launched with tsk= \(their keys: seed, task, variant\)"):
        sweep_runs(sweep, {"tsk": "toy"})
    with pytest.raises(ConfigError, match="--eval-file evals/nope.json: none of the 6 finished runs"):
        aggregate(sweep, eval_file="evals/nope.json")


def test_the_queue_refuses_a_value_training_would_refuse_and_coverage_needs_replications():
    from dfx.cli.coverage import main as coverage
    from dfx.cli.queue import queue_lines

    with pytest.raises(ConfigError, match=r"alpha=1.5 is out of range"):
        queue_lines("alpha", ["alpha=1.5"], Path("/nonexistent"))
    for reps in ("0", "-3"):
        with pytest.raises(SystemExit) as err:
            coverage(["--reps", reps])
        assert err.value.code == 2


@pytest.mark.parametrize("after", [0.3, 1.5])
def test_ctrl_c_at_any_point_of_start_up_is_one_line_and_status_130(after, tmp_path):
    """SIGINT while the command still imports torch and the simulators (or once its own handling runs)."""
    import signal
    import subprocess
    import sys
    import time

    from dfx.config import PROJECT_DIR

    proc = subprocess.Popen(
        [sys.executable, "-m", "dfx.evaluate", f"ckpt={tmp_path / 'x.ckpt'}"],
        cwd=PROJECT_DIR,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    time.sleep(after)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    lines = [line for line in err.splitlines() if line.strip()]
    if proc.returncode == 1:  # it had already finished: the missing checkpoint's one line
        assert lines[-1].startswith("error: checkpoint"), err
        return
    assert proc.returncode == 130 and len(lines) == 1 and lines[0].startswith("interrupted"), err
