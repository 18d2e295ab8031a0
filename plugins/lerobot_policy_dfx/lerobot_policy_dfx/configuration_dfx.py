"""LeRobot configs of dfx's policies: a dfx model preset plus LeRobot's chunking and optimizer fields."""

from __future__ import annotations

from dataclasses import dataclass, field

from lerobot.configs import NormalizationMode, PreTrainedConfig
from lerobot.configs.types import FeatureType
from lerobot.optim import AdamWConfig
from lerobot.optim.schedulers import CosineDecayWithWarmupSchedulerConfig


@PreTrainedConfig.register_subclass("dfx_df")
@dataclass
class DfxDiscreteForcingConfig(PreTrainedConfig):
    """Discrete Forcing (dfx model preset ``model``, e.g. df_small) as a LeRobot policy.

    ``overrides`` are more dfx config overrides (``["shared_layers=2", "alpha=0.5"]``). The optimizer and
    schedule are the preset's (SPEC §4.6: AdamW, warm-up + cosine), read from dfx's config unless a field
    is set; ``nfe`` is the sampling budget. A dataset with cameras (``observation.images.*`` or
    ``observation.image``): one of them (``image_key``; None: the only one) goes through dfx's camera encoder
    (``state_image``, as ``df_small_pixels``), resized to ``image_size`` × ``image_size`` as dfx resizes a
    dataset's frames; values stay in [0, 1], as dfx.train gives them (VISUAL: identity).
    """

    model: str = "df_small"
    overrides: list[str] = field(default_factory=list)
    nfe: int | None = None  # None: the method's default (DF: 2; baseline: 10)
    horizon: int = 8  # H: actions per chunk (paper: 8)
    n_action_steps: int = 8  # actions executed from each chunk before replanning
    image_key: str | None = None  # the camera feature the policy reads (None: the dataset's only one)
    image_size: int = 64  # its frames' side for dfx's camera encoder (a multiple of 8)
    # LeRobot's processors normalize (dfx's policy then sees [-1, 1] values, its own normalizers identity)
    normalization_mapping: dict[str, NormalizationMode] = field(
        default_factory=lambda: {
            "VISUAL": NormalizationMode.IDENTITY,
            "STATE": NormalizationMode.MIN_MAX,
            "ENV": NormalizationMode.MIN_MAX,
            "ACTION": NormalizationMode.MIN_MAX,
        }
    )
    # None: the dfx preset's own value (conf/model/<model>.yaml and conf/trainer/cpu.yaml, as dfx.train
    # trains it; dfx is the one source), a number: LeRobot's override
    optimizer_lr: float | None = None
    optimizer_betas: tuple[float, float] | None = None
    optimizer_eps: float = 1e-8
    optimizer_weight_decay: float | None = None
    optimizer_grad_clip_norm: float | None = None
    scheduler_warmup_steps: int | None = None
    scheduler_decay_steps: int | None = None  # None: the preset's trainer.max_steps (its cosine's length)
    scheduler_decay_lr: float | None = None

    def __post_init__(self):
        super().__post_init__()
        if self.n_action_steps > self.horizon:
            raise ValueError(f"n_action_steps={self.n_action_steps} cannot exceed horizon={self.horizon}")
        expected = "df_" if self.type == "dfx_df" else "fm_"
        if not self.model.startswith(expected):
            raise ValueError(f"policy type {self.type} takes a {expected}* dfx model preset, got model={self.model}")

    def preset_training(self) -> dict:
        """The optimizer and schedule dfx.train would use for this preset (+ overrides), LeRobot's names."""
        from dfx.config import compose_config

        cfg = compose_config("train", [f"model={self.model}", *self.overrides])
        o = cfg.optim
        preset = {"optimizer_lr": o.optimizer.lr, "optimizer_betas": tuple(o.optimizer.betas),
                  "optimizer_weight_decay": o.optimizer.weight_decay,
                  "optimizer_grad_clip_norm": cfg.trainer.gradient_clip_val, "scheduler_warmup_steps": o.warmup_steps,
                  "scheduler_decay_steps": cfg.trainer.max_steps, "scheduler_decay_lr": o.min_lr}
        return {k: v if getattr(self, k) is None else getattr(self, k) for k, v in preset.items()}

    def get_optimizer_preset(self) -> AdamWConfig:
        t = self.preset_training()
        return AdamWConfig(
            lr=t["optimizer_lr"],
            betas=t["optimizer_betas"],
            eps=self.optimizer_eps,
            weight_decay=t["optimizer_weight_decay"],
            grad_clip_norm=t["optimizer_grad_clip_norm"],
        )

    def get_scheduler_preset(self) -> CosineDecayWithWarmupSchedulerConfig:
        t = self.preset_training()
        return CosineDecayWithWarmupSchedulerConfig(
            num_warmup_steps=t["scheduler_warmup_steps"],
            num_decay_steps=t["scheduler_decay_steps"],
            peak_lr=t["optimizer_lr"],
            decay_lr=t["scheduler_decay_lr"],
        )

    def validate_features(self) -> None:
        if self.robot_state_feature is None or self.action_feature is None:
            raise ValueError("dfx policies need observation.state and action features")
        self.camera()

    def camera(self) -> str | None:
        """The camera feature the policy reads, or None (a state-only dataset)."""
        cameras = sorted(k for k, f in self.input_features.items() if f.type == FeatureType.VISUAL)
        if self.image_key is not None and self.image_key not in cameras:
            raise ValueError(f"policy.image_key={self.image_key} is not a camera of the dataset: it has "
                             f"{cameras or 'none'}")
        if self.image_key is None and len(cameras) > 1:
            raise ValueError(f"the dataset has {len(cameras)} cameras ({', '.join(cameras)}): choose the one dfx's "
                             "camera encoder reads with --policy.image_key=<one of them>")
        if self.image_size % 8:
            raise ValueError(f"policy.image_size={self.image_size} must be a multiple of 8 (the encoder's stem)")
        return self.image_key or (cameras[0] if cameras else None)

    @property
    def observation_delta_indices(self) -> None:
        return None

    @property
    def action_delta_indices(self) -> list[int]:
        return list(range(self.horizon))

    @property
    def reward_delta_indices(self) -> None:
        return None


@PreTrainedConfig.register_subclass("dfx_fm")
@dataclass
class DfxFlowMatchingConfig(DfxDiscreteForcingConfig):
    """dfx's flow-matching baseline (preset ``model``, e.g. fm_small) as a LeRobot policy."""

    model: str = "fm_small"
