"""The VLM observation encoder, offline: a tiny random Qwen2.5-VL, a real image dataset, a train step."""

import pytest
import torch

from dfx.config import validate_train_config
from dfx.data.demos import ensure_demos
from dfx.models.vlm import VLMConfigError
from dfx.policies.parameters import meta_policy, parameter_report
from dfx.training.run import train
from tests.conftest import make_cfg


@pytest.fixture(scope="module")
def vision_root(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("vision")
    return ensure_demos(make_cfg("task=synthetic_vision", "task.episodes_per_task=3").task, tmp, root=tmp / "sv")


def test_image_dataset_and_a_training_step_end_to_end(vision_root, tmp_path):
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    ds = LeRobotDataset("local/sv", root=vision_root, video_backend="pyav")
    assert ds.meta.camera_keys == ["observation.image"] and ds[0]["observation.image"].shape == (3, 28, 28)
    cfg = make_cfg(
        "model=df_tiny_vlm",
        "task=synthetic_vision",
        f"data.root={vision_root}",
        "trainer.max_steps=2",
        "data.batch_size=4",
        "trainer.val_check_interval=2",
        "trainer.limit_val_batches=1",
        "trainer.enable_progress_bar=false",
    )
    metrics = train(cfg, tmp_path / "run")
    assert metrics["global_step"] == 2 and metrics["final"]["val/action_mse"] >= 0
    from dfx.policies.checkpoint import load_policy

    policy, _ = load_policy(metrics["checkpoint"])
    img = ds[0]["observation.image"][None]
    chunk = policy.predict_chunk(ds[0]["observation.state"][None], [ds[0]["task"]], images={"observation.image": img})
    assert chunk.shape == (1, 8, 2) and torch.isfinite(chunk).all()


def test_the_encoder_gives_one_projected_context_per_dit_layer():
    policy = meta_policy(make_cfg("model=df_tiny_vlm", "task=synthetic_vision"))
    enc = policy.encoder
    assert len(enc.project) == 2 and enc.hidden == 32 and enc.context_dim == 64
    assert isinstance(enc.project[0][0], torch.nn.LayerNorm)  # widths differ: LayerNorm + Linear


def test_missing_vlm_path_fails_before_training(tmp_path):
    cfg = make_cfg("model=df_tiny_vlm", "task=synthetic_vision", f"model.encoder.vlm.path={tmp_path / 'no-model'}")
    with pytest.raises(VLMConfigError, match="does not exist or has no config.json"):
        validate_train_config(cfg)


@pytest.mark.parametrize(
    "override,words",
    [
        ("model.encoder.vlm.config.vision_config.out_hidden_size=48", "out_hidden_size=48"),
        ("model.encoder.vlm.config.text_config.num_attention_heads=5", "not divisible"),
        ("model.encoder.vlm.config.text_config.rope_scaling.mrope_section=[2,2,2]", "mrope_section"),
    ],
)
def test_widths_that_do_not_fit_fail_clearly(override, words):
    with pytest.raises(VLMConfigError, match=words.replace("[", r"\[")):
        validate_train_config(make_cfg("model=df_tiny_vlm", "task=synthetic_vision", override))


def test_paper_scale_totals():
    totals = {m: parameter_report(meta_policy(make_cfg(f"model={m}")))["total"] for m in ("df_1b", "df_2b6", "df_5b")}
    assert 0.9e9 < totals["df_1b"] < 1.1e9
    assert 2.4e9 < totals["df_2b6"] < 2.8e9
    assert 5.2e9 < totals["df_5b"] < 5.8e9
