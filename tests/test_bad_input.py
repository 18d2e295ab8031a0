"""Bad input fails before any work with one clear line, a non-zero exit, and nothing left behind (issue 10)."""

import json

import pytest

from dfx.config import ConfigError
from dfx.data.demos import ensure_demos
from dfx.policies.checkpoint import CheckpointError
from dfx.training.run import train
from tests.conftest import make_cfg, run_cli, run_main


def one_clear_line(proc, *fragments):
    assert proc.returncode == 1, proc.stderr[-2000:]
    lines = [line for line in proc.stderr.splitlines() if line.strip()]
    assert "Traceback" not in proc.stderr and lines and lines[-1].startswith("error: "), proc.stderr[-2000:]
    for fragment in fragments:
        assert fragment in lines[-1], lines[-1]


@pytest.mark.parametrize(
    ("overrides", "fragments"),
    [
        (["eval.nfe=[0]"], ["eval.nfe=[0]", "integers >= 1"]),
        (["variant=d2d", "eval.nfe=[1,3]"], ["eval.nfe=[1, 3] has [3]", "order d2d runs 1 or 2"]),
        (["model=shortcut", "eval.nfe=[4,3]"], ["eval.nfe=[4, 3] has [3]", "never trained at", "power of 2 up to 64"]),
        (["eval.nfe=[]"], ["eval.nfe=[] is empty"]),
        (["shared_layers=9"], ["shared_layers=9", "0..4"]),
        (["model=_tiny"], ["model=_tiny is not a model preset"]),
        (["comm=on", "train_source=predicted"], ["comm=on with train_source=predicted"]),
        (["eval.episodes_per_task=-1"], ["eval.episodes_per_task=-1"]),
    ],
)
def test_invalid_training_values_name_the_key(overrides, fragments):
    from hydra import compose, initialize_config_dir

    from dfx.config import CONF_DIR, validate_train_config

    with initialize_config_dir(config_dir=CONF_DIR, version_base="1.3"):
        cfg = compose("train", overrides=overrides, return_hydra_config=True)
    with pytest.raises(ConfigError) as err:
        validate_train_config(cfg)
    for fragment in fragments:
        assert fragment in str(err.value)


@pytest.mark.parametrize("overrides", [["eval.nfe=[0]"], ["model=_tiny"]])
def test_invalid_values_fail_with_one_line_before_any_directory_is_made(tmp_path, overrides):
    proc = run_cli("dfx.train", *overrides, f"paths.output_dir={tmp_path}", check=False)
    one_clear_line(proc, overrides[0].split("[")[0])
    assert not any(tmp_path.iterdir())  # no stray run directory


def test_generate_needs_a_positive_episode_count(tmp_path):
    for n in (0, -1):
        proc = run_main("dfx.generate", "task=synthetic", f"episodes_per_task={n}", f"root={tmp_path / 'x'}",
                       check=False)
        one_clear_line(proc, f"episodes_per_task={n} must be an integer >= 1")
    assert not (tmp_path / "x").exists()


def test_help_lists_only_choosable_options():
    out = run_cli("dfx.train", "--help").stdout
    groups = {
        line.split(":")[0]: line.split(": ", 1)[1].split(", ")
        for line in out.splitlines() if ": " in line and not line.startswith(" ")
    }
    assert "df_small" in groups["model"] and not [o for o in groups["model"] if o.startswith("_")]
    assert "mt10" in groups["task"] and not [o for o in groups["task"] if o.startswith("_")]


@pytest.fixture(scope="module")
def reach(tmp_path_factory):
    """A 2-episode reach-v3 dataset and df_tiny / fm_tiny checkpoints trained on it for 2 steps."""
    base = tmp_path_factory.mktemp("reach")
    root = ensure_demos(make_cfg("task=reach-v3").task, base, root=base / "reach", episodes_per_task=2)
    ckpts = {}
    for model in ("df_tiny", "fm_tiny"):
        cfg = make_cfg("task=reach-v3", f"model={model}", f"data.root={root}", "debug=smoke",
                       "trainer.max_steps=2", "data.batch_size=8")
        ckpts[model] = train(cfg, base / model)["checkpoint"]
    return root, ckpts


def test_a_dataset_of_other_tasks_is_refused(reach, tmp_path):
    root, _ = reach
    cfg = make_cfg("task=push-v3", "model=df_tiny", f"data.root={root}")
    with pytest.raises(ConfigError, match=r"holds demonstrations of \['reach-v3'\].*task=push-v3"):
        train(cfg, tmp_path / "run")
    assert not (tmp_path / "run").exists()


def test_resuming_from_a_checkpoint_of_another_model_names_both(reach, tmp_path):
    root, ckpts = reach
    cfg = make_cfg("task=reach-v3", "model=df_tiny", f"data.root={root}", f"ckpt_path={ckpts['fm_tiny']}")
    with pytest.raises(CheckpointError, match=r"model.name=fm_tiny, model.method=fm.*model.name=df_tiny"):
        train(cfg, tmp_path / "run")


def test_evaluate_refuses_bad_settings_and_keeps_the_results_file(reach):
    from dfx.eval.checkpoint_eval import evaluate_checkpoint
    from dfx.eval.spec import EvalSpec
    from dfx.rundir import RunDir

    _, ckpts = reach
    results = RunDir.of_checkpoint(ckpts["df_tiny"]).results_path
    results.write_text('{"kept": true}')
    for kwargs, match in (({"nfe": []}, r"nfe=\[\] is empty"), ({"nfe": [0]}, "integers >= 1"),
                          ({"episodes_per_task": 0}, "episodes_per_task=0")):
        with pytest.raises(ConfigError, match=match):
            evaluate_checkpoint(ckpts["df_tiny"], EvalSpec(**kwargs))
    assert json.loads(results.read_text()) == {"kept": True}
    proc = run_main("dfx.evaluate", f"ckpt={ckpts['df_tiny']}", "nfe=[]", check=False)
    one_clear_line(proc, "nfe=[] is empty")


def test_a_reevaluation_writes_beside_the_training_record_never_over_it(reach):
    from dfx.rundir import RunDir

    _, ckpts = reach
    run_dir = RunDir.of_checkpoint(ckpts["fm_tiny"]).path
    (run_dir / "results.json").write_text('{"training": true}')
    run_main("dfx.evaluate", f"ckpt={ckpts['fm_tiny']}", "nfe=[1]", "episodes_per_task=2")
    out = run_dir / "evals" / "reach-v3-nfe1-2ep.json"
    assert json.loads(out.read_text())["by_nfe"]["1"]["episodes"] == 2
    assert json.loads((run_dir / "results.json").read_text()) == {"training": True}
    again = run_main("dfx.evaluate", f"ckpt={ckpts['fm_tiny']}", "nfe=[1]", "episodes_per_task=2", check=False)
    one_clear_line(again, "exists: pass overwrite=true")
