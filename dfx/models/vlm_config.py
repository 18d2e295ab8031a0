"""The VLM encoder's settings checked before any data or weights: no torch, so configuration reads it cheaply."""

from __future__ import annotations

from pathlib import Path

from dfx.errors import ConfigError


class VLMConfigError(ConfigError):
    """A VLM path or config that cannot work; raised before any training."""


def check_vlm_config(encoder_cfg) -> None:
    """Fail early (before data or weights) on a VLM setting that cannot work, saying what to change."""
    vlm = encoder_cfg.vlm
    if vlm.path:
        if not (Path(vlm.path) / "config.json").is_file():
            raise VLMConfigError(
                f"model.encoder.vlm.path={vlm.path} does not exist or has no config.json: point it at a local "
                "Hugging Face VLM folder (downloaded beforehand; dfx never downloads), or set it to null for a "
                "randomly initialised VLM built from model.encoder.vlm.config"
            )
        return
    if not vlm.get("config"):
        raise VLMConfigError("model.encoder.vlm needs a path or a config")
    text, vision = vlm.config.text_config, vlm.config.vision_config
    hidden, heads = text.hidden_size, text.num_attention_heads
    if hidden % heads:
        raise VLMConfigError(f"VLM text hidden_size={hidden} is not divisible by num_attention_heads={heads}")
    if vision.out_hidden_size != hidden:
        raise VLMConfigError(
            f"VLM vision_config.out_hidden_size={vision.out_hidden_size} must equal text_config.hidden_size={hidden} "
            "(the vision tower's merged tokens are inserted into the text sequence)"
        )
    mrope = (text.get("rope_scaling") or {}).get("mrope_section", [16, 24, 24])
    if sum(mrope) * 2 != hidden // heads:
        raise VLMConfigError(
            f"VLM rope_scaling.mrope_section={list(mrope)} must sum to head_dim/2 = {hidden // heads // 2} "
            f"(hidden_size {hidden} / {heads} heads)"
        )
    if vision.hidden_size % vision.num_heads:
        raise VLMConfigError(
            f"VLM vision hidden_size={vision.hidden_size} is not divisible by num_heads={vision.num_heads}"
        )
