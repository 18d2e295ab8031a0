"""Real Hydra composition: every option composes, bad values fail early and say what is allowed."""

from pathlib import Path

import pytest
from hydra.errors import MissingConfigException

from dfx.config import CONF_DIR, ConfigError, run_name, validate_train_config
from tests.conftest import make_cfg, run_cli


def group_options(group: str) -> list[str]:
    return sorted(p.stem for p in (Path(CONF_DIR) / group).glob("*.yaml") if not p.stem.startswith("_"))


@pytest.mark.parametrize(
    "group", ["model", "order", "comm", "source", "task", "data", "trainer", "logger", "callbacks", "variant", "debug"]
)
def test_every_option_composes_and_validates(group):
    options = group_options(group)
    assert options
    for option in options:
        overrides = [f"{group}={option}"]
        if group in ("comm",) and option == "on":
            overrides.append("order=d2c")
        cfg = make_cfg(*overrides)
        validate_train_config(cfg)


ABLATION_KEYS = ("order.name", "comm.branch_comm", "source.name", "model.lambda_1step", "train_source")


@pytest.mark.parametrize(
    "variant, change",
    [("df", {}), ("d2d", {"order.name": "d2d"}), ("c2c", {"order.name": "c2c"}),
     ("no_guided_source", {"source.name": "gaussian"}), ("no_one_step", {"model.lambda_1step": 0.0}),
     ("branch_comm", {"comm.branch_comm": True}), ("predicted_source", {"train_source": "predicted"})],
)
def test_each_ablation_row_differs_from_df_in_exactly_its_own_setting(variant, change):
    # predicted_source once composed to train_source=gt: train.yaml's own keys were applied after it
    from omegaconf import OmegaConf

    df, row = make_cfg("variant=df"), make_cfg(f"variant={variant}")
    differ = {k: OmegaConf.select(row, k) for k in ABLATION_KEYS if OmegaConf.select(row, k) != OmegaConf.select(df, k)}
    assert differ == change


@pytest.mark.parametrize("method", ["df", "fm"])
def test_the_yaml_defaults_of_each_method_are_its_policy_configs_defaults(method):
    """conf/model/_df.yaml / _fm.yaml and the run's top-level knobs show the dataclass defaults (one truth)."""
    from dataclasses import fields

    from omegaconf import OmegaConf

    from dfx.policies.configuration import DiscreteForcingConfig, FlowMatchingConfig, policy_config

    kind = {"df": DiscreteForcingConfig, "fm": FlowMatchingConfig}[method]
    shown = OmegaConf.load(Path(CONF_DIR) / "model" / f"_{method}.yaml")
    defaults = {f.name: f.default for f in fields(kind)}
    assert {k: shown[k] for k in defaults if k in shown} == {k: v for k, v in defaults.items() if k in shown}
    cfg = policy_config(make_cfg(f"model={method}_small"))
    for key in ("alpha", "order", "source", "train_source", "branch_comm"):
        if key in defaults:
            assert getattr(cfg, key) == defaults[key], key


def test_the_debug_preset_is_a_tiny_run_that_keeps_overrides():
    cfg = make_cfg("debug=smoke", "trainer.max_steps=7")
    assert cfg.trainer.max_steps == 7 and cfg.trainer.val_check_interval == 7 and cfg.eval.episodes_per_task == 1


def test_trainer_logger_and_callbacks_are_lightnings_classes():
    cfg = make_cfg("trainer=ddp")
    assert cfg.trainer._target_ == "lightning.pytorch.Trainer" and cfg.trainer.strategy == "ddp"
    assert cfg.trainer.precision == "bf16-mixed" and cfg.callbacks.checkpoint.every_n_train_steps == 1000
    assert make_cfg().callbacks.checkpoint.every_n_train_steps == 250
    assert make_cfg("logger=csv").logger._target_.endswith("CSVLogger")


def test_model_names_pair_methods_and_scales():
    names = group_options("model")
    for scale in ("tiny", "small", "base", "1b", "2b6", "5b"):
        assert f"df_{scale}" in names and f"fm_{scale}" in names
    cfg = make_cfg("model=df_5b", "shared_layers=2")
    assert cfg.model.method == "df" and cfg.shared_layers == 2 and cfg.model.name == "df_5b"


def test_top_level_knobs_exist():
    cfg = make_cfg()
    for key in ("shared_layers", "alpha", "order", "comm", "seed"):
        assert key in cfg
    assert cfg.shared_layers == cfg.model.default_shared_layers


@pytest.mark.parametrize(
    "overrides,words",
    [
        (["shared_layers=5"], ["shared_layers=5", "0..4"]),
        (["shared_layers=-1"], ["shared_layers=-1", "0..4"]),
        (["model=df_5b", "shared_layers=29"], ["shared_layers=29", "0..28"]),
        (["alpha=1.5"], ["alpha=1.5", "[0, 1]"]),
        (["alpha=-0.1"], ["alpha=-0.1", "[0, 1]"]),
        (["model.repeats=3"], ["model.repeats=3", "even"]),
        (["train_source=oracle"], ["train_source", "gt", "predicted"]),
        (["comm=on", "order=c2c"], ["comm=on", "d2c"]),
        (["model.heads=3"], ["model.dim", "model.heads"]),
        (["optim.fused=sometimes"], ["optim.fused", "true, false or auto"]),
        (["eval.latency=fast"], ["eval.latency", "none, measured"]),
        (["model=lerobot_act", "model.task_signal=words"], ["model.task_signal", "onehot"]),
        (["model=lerobot_act", "task=synthetic", "~task.agent_state_dim"], ["agent_state_dim"]),
    ],
)
def test_invalid_values_name_the_key_and_the_range(overrides, words):
    with pytest.raises(ConfigError) as err:
        validate_train_config(make_cfg(*overrides))
    for word in words:
        assert word in str(err.value)


def test_unknown_group_option_lists_the_choices():
    with pytest.raises(MissingConfigException) as err:
        make_cfg("order=x2y")
    message = str(err.value)
    assert "order/x2y" in message
    for option in ("d2c", "d2d", "c2c"):
        assert option in message


def test_exact_commands_compose(tmp_path):
    out = run_cli("dfx.train", "model=df_5b", "shared_layers=2", "--cfg", "job").stdout
    assert "name: df_5b" in out and "shared_layers: 2" in out
    bad = run_cli("dfx.train", "alpha=2.0", f"hydra.run.dir={tmp_path}", check=False)
    assert bad.returncode != 0 and "alpha=2.0" in bad.stderr + bad.stdout


def test_run_names_are_never_empty_or_nested():
    assert run_name("") == "default"
    assert "/" not in run_name("data.root=/tmp/x,alpha=0.3")
    assert len(run_name("a=" + "x" * 500)) <= 200


def test_sweep_run_paths_are_quoted_for_hydra():
    from dfx.config import quote_paths

    path = "outputs/sweeps/main/model=df_small,task=mt10/seed=0/checkpoints/last.ckpt"
    assert quote_paths([f"ckpt={path}", "nfe=[2,1]"]) == [f"ckpt='{path}'", "nfe=[2,1]"]
    assert quote_paths(["ckpt=plain/last.ckpt", f"out='{path}'"]) == ["ckpt=plain/last.ckpt", f"out='{path}'"]
    cfg = make_cfg(*quote_paths([f"data.root={path}"]))
    assert cfg.data.root == path


def test_evaluation_settings_are_not_part_of_a_run_identity():
    from hydra import compose, initialize_config_dir

    from dfx.config import CONF_DIR

    with initialize_config_dir(config_dir=CONF_DIR, version_base="1.3"):
        cfg = compose("train", overrides=["eval.episodes_per_task=10"], return_hydra_config=True)
    excluded = set(cfg.hydra.job.config.override_dirname.exclude_keys)
    assert {f"eval.{k}" for k in cfg.eval} <= excluded
    assert cfg.eval.episodes_per_task == 10
    with initialize_config_dir(config_dir=CONF_DIR, version_base="1.3"):
        assert compose("evaluate", overrides=["ckpt=x"]).episodes_per_task == 50  # the paper's protocol
        assert compose("train").eval.episodes_per_task == 50


def test_run_identity_reads_the_one_list_hydra_uses():
    from hydra import compose, initialize_config_dir

    from dfx.config import CONF_DIR
    from dfx.run_identity import default_suite, excluded_keys

    with initialize_config_dir(config_dir=CONF_DIR, version_base="1.3"):
        cfg = compose(config_name="train", return_hydra_config=True)
    assert list(cfg.hydra.job.config.override_dirname.exclude_keys) == list(excluded_keys())
    assert default_suite() == cfg.task.name == "mt10"


@pytest.mark.parametrize("model", ["mip", "shortcut", "meanflow"])
def test_a_few_step_presets_own_settings_show_its_policy_configs_defaults(model):
    """conf/model/<model>.yaml shows each setting the method adds to the baseline's config at its default."""
    from dataclasses import fields

    from dfx.methods import method
    from dfx.policies.configuration import FlowMatchingConfig

    cfg = make_cfg(f"model={model}")
    own = {f.name: f.default for f in fields(method(cfg.model.method).config_class())}.items()
    base = {f.name for f in fields(FlowMatchingConfig)}
    added = {k: v for k, v in own if k not in base}
    assert added and {k: cfg.model[k] for k in added} == added


def test_the_default_run_is_the_main_sweeps_mt10_df_small_seed_0():
    """docs/runs.md quotes that record as the default run's success: they must train identically."""
    from dfx.config import compose_config, compose_sweep
    from dfx.run_identity import training_of

    assert training_of(compose_config("train", [])) == training_of(
        compose_sweep("main", ["seed=0", "task=mt10", "model=df_small"]))


def test_a_policy_config_default_is_the_composed_configs_own(monkeypatch):
    """The dataclass is the one home of a default: a DF config whose lambda_1step default changes composes
    to a run config with the new value in every df preset, and policy_config reads it back."""
    from dataclasses import dataclass

    from dfx.config import register_model_defaults
    from dfx.policies.configuration import MODEL_DEFAULTS, DiscreteForcingConfig, policy_config

    @dataclass(frozen=True)
    class Changed(DiscreteForcingConfig):
        lambda_1step: float = 0.25

    try:
        register_model_defaults({"_df_defaults": Changed})
        for model in ("df_tiny", "df_small", "df_base"):
            cfg = make_cfg(f"model={model}")
            assert cfg.model.lambda_1step == 0.25 and policy_config(cfg).lambda_1step == 0.25
        assert make_cfg("model=df_small", "model.lambda_1step=0").model.lambda_1step == 0  # overrides still win
    finally:
        register_model_defaults(MODEL_DEFAULTS)
    assert make_cfg("model=df_small").model.lambda_1step == DiscreteForcingConfig.lambda_1step == 0.5


def test_a_field_methods_defaults_live_in_its_dataclass_and_its_preset_holds_only_what_differs():
    """model=meanflow's interval_fraction comes from MeanFlowConfig (changed there, the composed config has it);
    no field preset repeats a default of its config, and its node carries only the fields FM lacks."""
    from dataclasses import dataclass, fields

    import yaml

    from dfx.config import register_model_defaults
    from dfx.policies.configuration import (
        MODEL_DEFAULTS,
        FlowMatchingConfig,
        MeanFlowConfig,
        model_defaults,
        policy_config,
    )

    @dataclass(frozen=True)
    class Changed(MeanFlowConfig):
        interval_fraction: float = 0.5

    try:
        register_model_defaults({"_meanflow_defaults": Changed})
        cfg = make_cfg("model=meanflow")
        assert cfg.model.interval_fraction == 0.5 and policy_config(cfg).interval_fraction == 0.5
    finally:
        register_model_defaults(MODEL_DEFAULTS)
    assert make_cfg("model=meanflow").model.interval_fraction == MeanFlowConfig.interval_fraction == 0.25
    assert set(model_defaults(MeanFlowConfig)) == {"interval_fraction", "weight_power", "weight_eps", "time_mu",
                                                    "time_sigma"}
    for node, cls in MODEL_DEFAULTS.items():
        preset = Path(CONF_DIR) / "model" / f"{node.removeprefix('_').removesuffix('_defaults')}.yaml"
        if cls is FlowMatchingConfig or not preset.is_file():
            continue
        own = yaml.safe_load(preset.read_text())
        assert f"_{preset.stem}_defaults" in own["defaults"], preset
        repeated = {f.name for f in fields(cls) if f.name in own and own[f.name] == f.default}
        assert not repeated, f"{preset} repeats its config's defaults {sorted(repeated)}: drop them"
