"""LeRobot's own policies (Diffusion Policy, ACT) as dfx peers: same chunks, same trainer, same evaluator.

The policy classes are LeRobot's (``lerobot.policies.diffusion``, ``lerobot.policies.act``), built from
features dfx derives from the task; only the plumbing is dfx's:

- **Inputs** as in LeRobot's Meta-World integration: ``observation.state`` = the first
  ``task.agent_state_dim`` entries of dfx's state (Meta-World: hand xyz + gripper, 4), and
  ``observation.environment_state`` = the rest (35): nothing dropped or duplicated.
- **The task** (dfx's adaptation: these policies read no language): with ``model.task_signal=onehot``
  the one-hot of the task's instruction among the suite's is appended to the environment state;
  ``none`` gives them no task signal.
- **Normalization** by LeRobot's own processor step (``NormalizerProcessorStep``) with each policy's
  ``normalization_mapping`` and statistics of the training episodes (kept in the checkpoint). Their
  presets do not normalize ENV features; dfx gives the environment state the policy's STATE mode.
- **NFE**: Diffusion Policy's denoising steps (DDIM); ACT predicts a chunk in one pass (NFE 1).
"""

from __future__ import annotations

import torch
from omegaconf import OmegaConf
from torch import nn

from dfx.errors import ConfigError
from dfx.methods import Method, peers, register
from dfx.policies.factory import task_instructions
from dfx.policies.noise import randn


def peer_classes(kind: str):
    """(config class, policy class) of a LeRobot policy, imported only when a peer is built."""
    if kind == "diffusion":
        from lerobot.policies.diffusion.configuration_diffusion import DiffusionConfig
        from lerobot.policies.diffusion.modeling_diffusion import DiffusionPolicy

        return DiffusionConfig, DiffusionPolicy
    if kind == "act":
        from lerobot.policies.act.configuration_act import ACTConfig
        from lerobot.policies.act.modeling_act import ACTPolicy

        return ACTConfig, ACTPolicy
    raise ValueError(f"model.method={kind!r} is not a LeRobot peer: one of {peers()}")


class LeRobotPeerPolicy(nn.Module):
    """dfx's policy interface (``forward(batch)``, ``predict_chunk``, ``fit_normalizers``) around a LeRobot policy."""

    image_keys: list[str] = []

    def __init__(
        self,
        kind: str,
        *,
        state_dim: int,
        action_dim: int,
        horizon: int,
        agent_state_dim: int,
        tasks: list[str],
        task_signal: str = "onehot",
        lerobot: dict | None = None,
    ):
        super().__init__()
        from lerobot.configs.types import FeatureType, PolicyFeature

        if not 0 < agent_state_dim < state_dim:
            raise ValueError(f"task.agent_state_dim={agent_state_dim} must be in 1..{state_dim - 1} (state_dim)")
        if task_signal not in ("onehot", "none"):
            raise ValueError(f"model.task_signal={task_signal!r} is not one of ('onehot', 'none')")
        self.method, self.kind = kind, kind
        self.default_nfe = 1 if kind == "act" else 10
        self.state_dim, self.action_dim, self.horizon = state_dim, action_dim, horizon
        self.agent_state_dim = agent_state_dim
        self.tasks = list(tasks) if task_signal == "onehot" else []
        env_dim = state_dim - agent_state_dim + len(self.tasks)
        features = {
            "observation.state": PolicyFeature(type=FeatureType.STATE, shape=(agent_state_dim,)),
            "observation.environment_state": PolicyFeature(type=FeatureType.ENV, shape=(env_dim,)),
        }
        action = {"action": PolicyFeature(type=FeatureType.ACTION, shape=(action_dim,))}
        config_cls, policy_cls = peer_classes(kind)
        chunk = {"horizon": horizon} if kind == "diffusion" else {"chunk_size": horizon}
        self.config = config_cls(
            input_features=features, output_features=action, n_action_steps=horizon, device="cpu",
            **chunk, **(lerobot or {}),
        )
        # LeRobot's presets leave ENV features unnormalized (IDENTITY); dfx scales the environment state
        # like the robot state, as DF's min-max normalizer scales its whole state (dfx's adaptation).
        self.config.normalization_mapping.setdefault("ENV", self.config.normalization_mapping["STATE"])
        self.peer = policy_cls(self.config)
        # Normalization statistics of the training episodes, per feature (state dict: saved with the weights).
        for key, dim in (("state", agent_state_dim), ("env", env_dim), ("action", action_dim)):
            for stat in ("min", "max", "mean", "std"):
                self.register_buffer(f"stat_{key}_{stat}", torch.zeros(dim))
        self._normalizer = None

    # ------------------------------------------------------------------ inputs and normalization
    def split(self, state: torch.Tensor, tasks: list[str]) -> dict[str, torch.Tensor]:
        """dfx's state (B, S) and instructions → LeRobot's observation.state / environment_state."""
        if state.shape[-1] != self.state_dim:
            raise ValueError(f"state has {state.shape[-1]} dims, the policy was built for {self.state_dim}")
        state = state.float()
        env = [state[:, self.agent_state_dim :]]
        if self.tasks:
            unknown = sorted({t for t in tasks if t not in self.tasks})
            if unknown:
                raise ValueError(f"task(s) {unknown} are not among the {len(self.tasks)} this peer was trained on")
            index = torch.tensor([self.tasks.index(t) for t in tasks], device=state.device)
            env.append(nn.functional.one_hot(index, len(self.tasks)).to(state.dtype))
        return {"observation.state": state[:, : self.agent_state_dim],
                "observation.environment_state": torch.cat(env, dim=-1)}

    def fit_normalizers(self, states: torch.Tensor, actions: torch.Tensor) -> None:
        """Statistics of the training frames. The task one-hot keeps min 0, max 1, mean 0, std 1, so either
        of LeRobot's modes leaves it a clean code ({-1, 1} under MIN_MAX, {0, 1} under MEAN_STD)."""
        states, actions = states.float(), actions.float()
        t = len(self.tasks)
        onehot = {"min": torch.zeros(t), "max": torch.ones(t), "mean": torch.zeros(t), "std": torch.ones(t)}
        parts = {"state": states[:, : self.agent_state_dim], "env": states[:, self.agent_state_dim :],
                 "action": actions}
        for key, values in parts.items():
            measured = {"min": values.min(0).values, "max": values.max(0).values,
                        "mean": values.mean(0), "std": values.std(0)}
            for stat, value in measured.items():
                full = torch.cat([value, onehot[stat]]) if key == "env" else value
                getattr(self, f"stat_{key}_{stat}").copy_(full)
        self._normalizer = None

    def _load_from_state_dict(self, *args, **kwargs):
        super()._load_from_state_dict(*args, **kwargs)
        self._normalizer = None  # rebuilt from the loaded statistics

    def normalizers(self):
        """LeRobot's normalize / unnormalize steps over the stored statistics (built once per fit or load)."""
        if self._normalizer is None:
            from lerobot.processor import NormalizerProcessorStep, UnnormalizerProcessorStep

            names = {"observation.state": "state", "observation.environment_state": "env", "action": "action"}
            stats = {feature: {s: getattr(self, f"stat_{key}_{s}").clone() for s in ("min", "max", "mean", "std")}
                     for feature, key in names.items()}
            features = {**self.config.input_features, **self.config.output_features}
            mapping = self.config.normalization_mapping
            self._normalizer = (NormalizerProcessorStep(features=features, norm_map=mapping, stats=stats),
                                UnnormalizerProcessorStep(features=features, norm_map=mapping, stats=stats))
        return self._normalizer

    def _normalized(self, obs: dict, actions: torch.Tensor | None = None) -> dict:
        from lerobot.processor import TransitionKey
        from lerobot.processor.converters import create_transition

        normalize, _ = self.normalizers()
        out = normalize(create_transition(observation=obs, action=actions))
        batch = dict(out[TransitionKey.OBSERVATION])
        if actions is not None:
            batch["action"] = out[TransitionKey.ACTION]
        return batch

    def _with_obs_steps(self, batch: dict) -> dict:
        """Diffusion Policy stacks ``n_obs_steps`` observations: dfx's chunks carry the current one."""
        if self.kind != "diffusion":
            return batch
        return {k: v.unsqueeze(1) if k.startswith("observation.") else v for k, v in batch.items()}

    # ------------------------------------------------------------------ dfx's policy interface
    def forward(self, batch: dict) -> tuple[torch.Tensor, dict[str, torch.Tensor]]:
        actions = batch["action"]
        if actions.shape[1:] != (self.horizon, self.action_dim):
            raise ValueError(
                f"action chunks have shape {tuple(actions.shape[1:])}, expected ({self.horizon}, {self.action_dim})"
            )
        inputs = self._normalized(self.split(batch["observation.state"], batch["task"]), actions.float())
        pad = batch.get("action_is_pad")
        inputs["action_is_pad"] = torch.zeros(actions.shape[:2], dtype=torch.bool) if pad is None else pad
        loss, logs = self.peer.forward(self._with_obs_steps(inputs))
        return loss, {"loss": loss.detach(), **{k: torch.as_tensor(v) for k, v in (logs or {}).items()}}

    @torch.inference_mode()
    def predict_chunk(self, state, tasks, nfe: int | None = None, generator=None, images=None) -> torch.Tensor:
        """Raw observations → raw action chunks ``(B, H, D)`` (seeded noise for Diffusion Policy's sampler)."""
        from lerobot.processor import TransitionKey
        from lerobot.processor.converters import create_transition

        self.peer.reset()  # a whole chunk from the current observation, never a queued one
        batch = self._with_obs_steps(self._normalized(self.split(state, tasks)))
        if self.kind == "diffusion":
            self.peer.diffusion.num_inference_steps = int(nfe or self.default_nfe)
            shape = (len(state), self.horizon, self.action_dim)
            noise = randn(shape, generator) if generator is not None else None
            chunk = self.peer.predict_action_chunk(batch, noise=noise)
        else:
            if nfe not in (None, 1):
                raise ValueError(f"ACT predicts a chunk in one pass: nfe={nfe} is not 1")
            chunk = self.peer.predict_action_chunk(batch)
        _, unnormalize = self.normalizers()
        return unnormalize(create_transition(action=chunk))[TransitionKey.ACTION]

    def parameter_report(self) -> dict:
        total = sum(p.numel() for p in self.peer.parameters())
        return {"method": self.method, "expert_total": total, "encoder": 0, "total": total, "path": total}


def build(cfg):
    """A LeRobot policy (model.method diffusion | act) behind dfx's policy interface."""
    m, t = cfg.model, cfg.task
    if t.get("policy_state"):
        raise ConfigError(f"task={t.name} lets the policy read only part of the state (task.policy_state), which "
                          "LeRobot's peers, reading LeRobot's own state split, do not: train a dfx preset on it")
    if t.get("agent_state_dim") is None:
        raise ValueError(f"task={t.name} has no agent_state_dim: LeRobot peers need the robot/environment state split")
    return LeRobotPeerPolicy(
        m.method,
        state_dim=t.state_dim,
        action_dim=t.action_dim,
        horizon=cfg.data.horizon,
        agent_state_dim=t.agent_state_dim,
        tasks=task_instructions(t),
        task_signal=m.task_signal,
        lerobot=OmegaConf.to_container(m.lerobot, resolve=True) if m.get("lerobot") else None,
    )


register(Method("diffusion", "Diffusion Policy (LeRobot)", build,
                "integers >= 1 (DDIM denoising steps of Diffusion Policy)", peer=True))
register(Method("act", "ACT (LeRobot)", build, "1 (ACT predicts a chunk in one pass)", fixed_nfes=(1,), peer=True))
