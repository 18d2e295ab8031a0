"""One config per policy: every setting of Discrete Forcing and of its flow-matching baseline, with its
default (the paper's / SPEC's) and its check, in one place.

A run's composed config (``conf/model/_df.yaml`` / ``_fm.yaml``, the preset, and the top-level knobs
``shared_layers``, ``alpha``, ``order``, ``source``, ``train_source``, ``comm``) is read into one of these
by :func:`policy_config`; validation is constructing it, and the policy and its network take it whole.
The defaults are the dataclasses' alone: ``conf/model/_df.yaml`` and ``_fm.yaml`` start from them
(:func:`model_defaults`, registered with Hydra by ``dfx.config``) and the presets set what differs.
Errors name the run-config key, so they read the same from the command line as from Python.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

from omegaconf import OmegaConf

from dfx.errors import is_int, require
from dfx.methods import method

ORDERS = ("d2c", "d2d", "c2c")
SOURCES = ("discrete_guided", "gaussian")
TRAIN_SOURCES = ("gt", "predicted")


@dataclass(frozen=True)
class ExpertConfig:
    """The action expert's network and the training copies both methods share (SPEC §3, §4.1)."""

    dim: int = 128  # model.dim: width d
    depth: int = 4  # model.depth: L layers per execution path
    heads: int = 4  # model.heads
    mlp_ratio: float = 4.0  # model.mlp_ratio
    interleave: bool = True  # model.interleave: self-attention and context cross-attention alternate
    repeats: int = 8  # model.repeats: R copies of each sample per step
    time_s: float = 0.999  # model.time_s: the s of the flow-time schedule

    def __post_init__(self) -> None:
        require(is_int(self.depth) and self.depth >= 1, f"model.depth={self.depth!r} must be an integer >= 1")
        require(
            is_int(self.dim) and is_int(self.heads) and self.heads >= 1 and self.dim % self.heads == 0,
            f"model.dim={self.dim!r} must be divisible by model.heads={self.heads!r}",
        )
        require(0.0 < self.time_s <= 1.0, f"model.time_s={self.time_s!r} must be in (0, 1]")

    def network(self) -> dict:
        """Keyword arguments of the DiT (``dfx.models.dit``) this config describes."""
        return {"dim": self.dim, "depth": self.depth, "heads": self.heads, "mlp_ratio": self.mlp_ratio,
                "interleave": self.interleave}


@dataclass(frozen=True)
class FlowMatchingConfig(ExpertConfig):
    """The baseline (SPEC §6): Gaussian source, L_FM only, K Euler steps at inference."""

    def __post_init__(self) -> None:
        super().__post_init__()
        r = self.repeats
        require(is_int(r) and r >= 1, f"model.repeats={r!r} (R) must be an integer >= 1")


@dataclass(frozen=True)
class DiscreteForcingConfig(ExpertConfig):
    """Discrete Forcing (SPEC §4-6) and its ablations (SPEC §6)."""

    shared_layers: int = 1  # shared_layers: L_s of the L layers shared by both paths (paper: 2 of 24)
    num_bins: int = 255  # model.num_bins: discrete action bins per dimension
    alpha: float = 0.3  # alpha: source mix S = (1 − α)·ε + α·Q⁻¹(Z)
    order: str = "d2c"  # order: d2c (DF) | d2d | c2c
    source: str = "discrete_guided"  # source: discrete_guided | gaussian ("w/o discrete-guided source")
    train_source: str = "gt"  # train_source: gt | predicted (S from the discrete branch's argmax)
    branch_comm: bool = False  # comm.branch_comm: self-attention sees both branches' tokens
    w_vis: float = 0.0  # model.w_vis: CE weight on visible tokens (paper 0, release 0.1)
    lambda_1step: float = 0.5  # model.lambda_1step: weight of the one-step loss
    lambda_disc: float = 0.1  # model.lambda_disc: weight of the discrete loss
    p_1step: float = 1.0  # model.p_1step: fraction of continuous copies with the one-step loss

    def __post_init__(self) -> None:
        super().__post_init__()
        sl = self.shared_layers
        require(
            is_int(sl) and 0 <= sl <= self.depth,
            f"shared_layers={sl!r} is out of range: it must be an integer in 0..{self.depth} "
            f"(the model has depth L={self.depth} per execution path)",
        )
        a = self.alpha
        require(
            isinstance(a, (int, float)) and not isinstance(a, bool) and 0.0 <= a <= 1.0,
            f"alpha={a!r} is out of range: it must be a number in [0, 1]",
        )
        require(self.order in ORDERS, f"order={self.order!r} is unknown: choose one of {', '.join(ORDERS)}")
        require(self.source in SOURCES, f"source={self.source!r} is unknown: choose one of {', '.join(SOURCES)}")
        require(
            self.train_source in TRAIN_SOURCES,
            f"train_source={self.train_source!r} is unknown: choose one of {', '.join(TRAIN_SOURCES)}",
        )
        require(isinstance(self.branch_comm, bool), f"comm.branch_comm={self.branch_comm!r} must be true/false")
        r = self.repeats
        require(
            is_int(r) and r >= 2 and r % 2 == 0,
            f"model.repeats={r!r} (R) must be an even integer >= 2: half the copies train each branch",
        )
        require(
            not self.branch_comm or self.order == "d2c",
            f"comm=on (branch communication) is defined for order=d2c only, got order={self.order}",
        )
        require(
            not self.branch_comm or self.train_source == "gt",
            "comm=on with train_source=predicted is refused: branch communication feeds the continuous pass the "
            "tokens its source is built from, so training would mix ground-truth tokens with a predicted source "
            "(at inference both come from the prediction). Use comm=on with train_source=gt, or comm=off.",
        )
        for key in ("lambda_1step", "lambda_disc", "w_vis"):
            require(getattr(self, key) >= 0, f"model.{key}={getattr(self, key)!r} must be >= 0")
        require(0.0 <= self.p_1step <= 1.0, f"model.p_1step={self.p_1step!r} must be in [0, 1]")


# The few-step field's methods: flow matching's config and what each adds (their modules: dfx/policies/<name>.py)


@dataclass(frozen=True)
class MIPConfig(FlowMatchingConfig):
    t_star: float = 0.9  # model.t_star: the second pass's noise level is 1 − t*

    def __post_init__(self) -> None:
        super().__post_init__()
        require(0.0 < self.t_star < 1.0, f"model.t_star={self.t_star!r} must be in (0, 1)")


@dataclass(frozen=True)
class MeanFlowConfig(FlowMatchingConfig):
    interval_fraction: float = 0.25  # model.interval_fraction: rows with r ≠ t (paper: 25%)
    weight_power: float = 1.0        # model.weight_power: p of the adaptive weight (paper: 1)
    weight_eps: float = 1.0e-3       # model.weight_eps: c of the adaptive weight
    time_mu: float = -0.4            # model.time_mu / time_sigma: the logit-normal of (t, r) (paper's)
    time_sigma: float = 1.0

    def __post_init__(self) -> None:
        super().__post_init__()
        require(0.0 <= self.interval_fraction <= 1.0,
                f"model.interval_fraction={self.interval_fraction!r} must be in [0, 1]")
        require(self.weight_power >= 0 and self.weight_eps > 0,
                f"model.weight_power={self.weight_power!r} must be >= 0 and model.weight_eps > 0")
        require(self.time_sigma > 0, f"model.time_sigma={self.time_sigma!r} must be > 0")


@dataclass(frozen=True)
class ShortcutConfig(FlowMatchingConfig):
    bootstrap_fraction: float = 0.25  # model.bootstrap_fraction: rows trained for self-consistency (paper: 1/4)
    min_step_inverse: int = 128       # model.min_step_inverse: M, the finest step is 1/M (paper: 128)

    def __post_init__(self) -> None:
        super().__post_init__()
        require(0.0 <= self.bootstrap_fraction < 1.0,
                f"model.bootstrap_fraction={self.bootstrap_fraction!r} must be in [0, 1)")
        m = self.min_step_inverse
        require(is_int(m) and m >= 2 and m & (m - 1) == 0, f"model.min_step_inverse={m!r} must be a power of 2 >= 2")


# The paper's table knobs: fields of DF's config that sit at the run config's top, not under model (where each
# is read; order, source and comm are config groups)
TABLE_KNOBS = {"shared_layers": "shared_layers", "alpha": "alpha", "order": "order.name", "source": "source.name",
               "train_source": "train_source", "branch_comm": "comm.branch_comm"}


def model_defaults(config_cls: type) -> dict:
    """A policy config's defaults as a ``model`` group node (``conf/model/_df.yaml`` and ``_fm.yaml`` start from
    DF's and FM's, a field method's preset adds its own fields' on top of ``_fm``), so the dataclass is the one
    home of each default; the table knobs sit at the run config's top."""
    field_method = config_cls is not FlowMatchingConfig and issubclass(config_cls, FlowMatchingConfig)
    inherited = {f.name: f.default for f in fields(FlowMatchingConfig)} if field_method else {}
    return {f.name: f.default for f in fields(config_cls)
            if f.name not in TABLE_KNOBS and (f.name not in inherited or f.default != inherited[f.name])}


# conf/model nodes: the base of DF's and FM's presets, and each field method's own fields (its preset adds them)
MODEL_DEFAULTS = {"_df_defaults": DiscreteForcingConfig, "_fm_defaults": FlowMatchingConfig, "_mip_defaults": MIPConfig,
                  "_meanflow_defaults": MeanFlowConfig, "_shortcut_defaults": ShortcutConfig}


def policy_config(cfg) -> DiscreteForcingConfig | FlowMatchingConfig:
    """The policy config a composed run config describes (``model.method`` df or fm); checks every value."""
    m = cfg.model
    kind = method(m.method).config_class()
    top = {knob: OmegaConf.select(cfg, path) for knob, path in TABLE_KNOBS.items()}
    values = {f.name: top[f.name] if f.name in top else m.get(f.name, f.default) for f in fields(kind)}
    return kind(**values)
