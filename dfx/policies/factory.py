"""Build a policy from a composed config: the one place that maps config keys to constructors."""

from __future__ import annotations

import torch
from omegaconf import DictConfig

from dfx.envs.adapter import adapter, instruction_vocabulary
from dfx.errors import ConfigError
from dfx.methods import method
from dfx.models.observation import StateImageInstructionEncoder, StateInstructionEncoder, StateSubset
from dfx.models.vlm import VLMEncoder, build_vlm
from dfx.policies.base import ActionPolicy
from dfx.policies.configuration import policy_config


def build_encoder(cfg: DictConfig):
    """The observation encoder named by ``model.encoder.type`` (``state_instruction``, ``state_image`` or
    ``vlm``), reading only the state entries ``task.policy_state`` names where the suite gives them."""
    indices = cfg.task.get("policy_state")
    if not indices:
        return observation_encoder(cfg, cfg.task.state_dim)

    indices = list(indices)
    bad = [i for i in indices if not isinstance(i, int) or not 0 <= i < cfg.task.state_dim]
    if bad or len(set(indices)) < len(indices):
        raise ConfigError(f"task.policy_state={indices} must be distinct entries of the {cfg.task.state_dim}-dim state")
    return StateSubset(observation_encoder(cfg, len(indices)), indices)


def observation_encoder(cfg: DictConfig, state_dim: int):
    """``build_encoder``'s encoder for states of ``state_dim`` entries."""
    m = cfg.model
    kind = m.encoder.get("type", "state_instruction")
    if kind == "vlm":
        from omegaconf import OmegaConf

        e = m.encoder
        config = OmegaConf.to_container(e.vlm.config, resolve=True) if e.vlm.get("config") else None

        # the vocabulary of every instruction of the suite's simulator, whatever the suite: checkpoints stay
        # portable across its suites
        vocabulary = instruction_vocabulary(cfg.task.get("env"))
        vlm, processor = build_vlm(e.vlm.path, config, e.min_pixels, e.max_pixels, vocabulary)
        return VLMEncoder(
            vlm=vlm,
            processor=processor,
            state_dim=state_dim,
            dit_depth=m.depth,
            context_dim=e.dim,
            image_keys=list(e.image_keys),
            freeze=e.freeze,
        )
    if kind == "state_image":  # camera frames as tokens of a small convolutional stem (pixel suites)
        size = cfg.task.get("image_size")
        if size and (not isinstance(size, int) or size < 8 or size % 8):
            raise ConfigError(f"task.image_size={size!r} must be a multiple of 8 "
                              "(the camera stem halves it three times)")
        if not size:
            raise ConfigError(f"model.encoder.type=state_image reads camera frames, but task={cfg.task.name} has "
                              "none: train on a pixel suite (task=reach_pixels), or a preset without a camera encoder")
        return StateImageInstructionEncoder(
            image_keys=["observation.image"], image_size=int(cfg.task.image_size), state_dim=state_dim,
            dim=m.encoder.dim, layers=m.encoder.layers, heads=m.encoder.heads, dit_depth=m.depth,
            state_tokens=m.encoder.state_tokens,
        )
    if kind != "state_instruction":
        raise ValueError(f"model.encoder.type={kind!r} is not one of ('state_instruction', 'state_image', 'vlm')")
    return StateInstructionEncoder(
        state_dim=state_dim,
        dim=m.encoder.dim,
        layers=m.encoder.layers,
        heads=m.encoder.heads,
        dit_depth=m.depth,
        state_tokens=m.encoder.state_tokens,
    )


def task_instructions(task_cfg: DictConfig) -> list[str]:
    """The suite's instructions in its own order (Meta-World task names map to their instruction)."""
    if task_cfg.env is not None:
        sim = adapter(task_cfg.env)
        return [sim.instruction(name) for name in sim.check_tasks(task_cfg.tasks)]
    return list(task_cfg.tasks)


def random_frames(policy: ActionPolicy, task_cfg: DictConfig, batch: int, device=None) -> dict:
    """Random camera frames in [0, 1] for each camera the policy reads, at the suite's size (a VLM's processor
    resizes whatever it is given: 224 where the suite names none), for timing a policy without a dataset."""
    size = task_cfg.get("image_size") or 224
    return {k: torch.rand(batch, 3, size, size, device=device) for k in policy.image_keys}


def build_policy(cfg: DictConfig) -> ActionPolicy:
    """``cfg`` is the composed train config (``model``, ``task``, ``data`` and the top-level knobs); the
    method's registry entry (``dfx.methods``) builds it."""
    return method(cfg.model.method).build(cfg)


def expert_parts(cfg: DictConfig):
    """A DiT method's checked policy config, encoder, policy dims and network kwargs (its registry config)."""
    config = policy_config(cfg)
    encoder = build_encoder(cfg)
    dims = dict(state_dim=cfg.task.state_dim, action_dim=cfg.task.action_dim, horizon=cfg.data.horizon)
    arch = dict(**config.network(), context_dim=encoder.context_dim, horizon=cfg.data.horizon,
                action_dim=cfg.task.action_dim)
    return config, encoder, dims, arch


def build_network_policy(cfg: DictConfig, policy_cls, network_cls):
    """``policy_cls(encoder, network_cls(**arch), ..., config=...)``: a method of one DiT network (its builder)."""
    config, encoder, dims, arch = expert_parts(cfg)
    return policy_cls(encoder, network_cls(**arch), **dims, config=config)
