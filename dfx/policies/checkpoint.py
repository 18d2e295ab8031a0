"""Load a policy from a dfx checkpoint (no Lightning needed): the checkpoint carries its config."""

from __future__ import annotations

from pathlib import Path

import torch
from omegaconf import DictConfig, OmegaConf

from dfx.errors import CheckpointError
from dfx.policies.factory import build_policy
from dfx.policies.lerobot_checkpoint import is_lerobot_checkpoint, load_lerobot_checkpoint

__all__ = ["CheckpointError", "check_compatible", "load_policy", "read_checkpoint"]


def read_checkpoint(path: str | Path, map_location: str = "cpu") -> dict:
    """The contents of a ``dfx.train`` checkpoint file (the one place dfx reads one), or a CheckpointError."""
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"checkpoint {path} does not exist (train one with `python -m dfx.train`)")
    try:
        ckpt = torch.load(path, map_location=map_location, weights_only=False)
    except Exception as err:  # noqa: BLE001 - any failure to read means the same thing to the user
        raise CheckpointError(f"checkpoint {path} is unreadable or corrupted ({type(err).__name__}: {err})") from err
    if not isinstance(ckpt, dict):
        raise CheckpointError(f"{path} is not a dfx checkpoint (no config or weights in it)")
    return ckpt


def load_policy(path: str | Path, map_location: str = "cpu"):
    """``(policy, cfg)`` of a checkpoint written by ``dfx.train`` (weights, normalizers and config; the
    policy's ``global_step`` is the checkpoint's), or of a ``pretrained_model`` folder that
    ``lerobot-train`` wrote for a dfx policy type."""
    path = Path(path)

    if is_lerobot_checkpoint(path):  # lerobot-train's pretrained_model folder of a dfx policy
        return load_lerobot_checkpoint(path)
    ckpt = read_checkpoint(path, map_location)
    cfg = (ckpt.get("hyper_parameters") or {}).get("cfg")
    if cfg is None or "state_dict" not in ckpt:
        raise CheckpointError(f"{path} is not a dfx checkpoint (no config or weights in it)")
    cfg = OmegaConf.create(cfg)
    try:
        policy = build_policy(cfg)
    except Exception as err:  # noqa: BLE001
        raise CheckpointError(f"checkpoint {path}: its config no longer builds a policy ({err})") from err
    state = {k.removeprefix("policy."): v for k, v in ckpt["state_dict"].items() if k.startswith("policy.")}
    try:
        policy.load_state_dict(state, strict=True)
    except RuntimeError as err:  # missing/unexpected keys or shapes: the weights are not this config's
        detail = str(err).split("\n", 1)[-1].strip()[:400]
        raise CheckpointError(
            f"checkpoint {path}: its weights do not fit the policy its config builds (model={cfg.model.name}): {detail}"
        ) from err
    policy.eval()
    policy.global_step = int(ckpt.get("global_step", 0))  # recorded by evaluations (which step was rolled out)
    return policy, cfg


def check_compatible(cfg: DictConfig, task_cfg: DictConfig) -> None:
    """The checkpoint's shapes must match the task it is evaluated on."""
    for key in ("state_dim", "action_dim"):
        if cfg.task[key] != task_cfg[key]:
            raise CheckpointError(
                f"the checkpoint was trained on task={cfg.task.name} with {key}={cfg.task[key]}, but "
                f"task={task_cfg.name} has {key}={task_cfg[key]}: evaluate it on a compatible task"
            )
    if task_cfg.env is None:
        raise CheckpointError(f"task={task_cfg.name} has no simulator to evaluate in (env: null)")
