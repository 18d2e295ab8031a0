"""What every action policy shares: normalization, observation encoding and the policy interface."""

from __future__ import annotations

import torch
from torch import nn

from dfx.models.context import LayerwiseContext
from dfx.policies.noise import randn
from dfx.policies.normalizer import MinMaxNormalizer


def masked_mean(values: torch.Tensor, weights: torch.Tensor) -> torch.Tensor:
    """Weighted mean, 0 when no weight is set (e.g. every step of a chunk is padding)."""
    weights = weights.to(values.dtype).expand_as(values)
    return (values * weights).sum() / weights.sum().clamp_min(1.0)


class ActionPolicy(nn.Module):
    """Normalizers + observation encoder + an action expert. Knows nothing of Lightning.

    Subclasses implement ``compute_loss(context, actions, valid)`` and ``sample(context, nfe, generator)``.
    The evaluator only calls :meth:`predict_chunk`.
    """

    method: str
    default_nfe: int

    def __init__(self, encoder: nn.Module, *, state_dim: int, action_dim: int, horizon: int):
        super().__init__()
        self.encoder = encoder
        self.image_keys: list[str] = list(getattr(encoder, "image_keys", []))
        self.state_dim, self.action_dim, self.horizon = state_dim, action_dim, horizon
        self.state_normalizer = MinMaxNormalizer(state_dim)
        self.action_normalizer = MinMaxNormalizer(action_dim)

    def fit_normalizers(self, states: torch.Tensor, actions: torch.Tensor) -> None:
        """Min-max ranges of the training frames' states and actions (SPEC §1)."""
        self.state_normalizer.fit(states)
        self.action_normalizer.fit(actions)

    def encode(self, state: torch.Tensor, tasks: list[str], images: dict | None = None) -> LayerwiseContext:
        """Raw states ``(B, S)``, instructions and (for a VLM encoder) camera images → layer-wise context."""
        if state.shape[-1] != self.state_dim:
            raise ValueError(f"state has {state.shape[-1]} dims, the policy was built for {self.state_dim}")
        if self.image_keys:
            return self.encoder(self.state_normalizer(state.float()), list(tasks), images)
        return self.encoder(self.state_normalizer(state.float()), list(tasks))

    def forward(self, batch: dict) -> tuple[torch.Tensor, dict[str, torch.Tensor]]:
        """Training loss on a LeRobot batch (``observation.state``, ``action`` (B, H, D), ``task``)."""
        actions = batch["action"]
        if actions.shape[1:] != (self.horizon, self.action_dim):
            raise ValueError(
                f"action chunks have shape {tuple(actions.shape[1:])}, expected ({self.horizon}, {self.action_dim})"
            )
        pad = batch.get("action_is_pad")
        valid = torch.ones(actions.shape[:2], dtype=torch.bool, device=actions.device) if pad is None else ~pad
        images = {k: batch[k] for k in self.image_keys if k in batch}
        context = self.encode(batch["observation.state"], batch["task"], images)
        target = self.action_normalizer(actions.float()).clamp(-1.0, 1.0)
        return self.compute_loss(context, target, valid)

    def compute_loss(self, context, actions, valid) -> tuple[torch.Tensor, dict[str, torch.Tensor]]:
        raise NotImplementedError

    def sample(self, context: LayerwiseContext, nfe: int | None = None, generator=None) -> dict:
        raise NotImplementedError

    def noise(self, batch_size: int, device, generator: torch.Generator | None) -> torch.Tensor:
        """ε for one call; a seeded ``generator`` (or one per row) makes evaluation deterministic (SPEC §5)."""
        return randn((batch_size, self.horizon, self.action_dim), generator, device)

    @torch.inference_mode()
    def predict_chunk(
        self,
        state: torch.Tensor,
        tasks: list[str],
        nfe: int | None = None,
        generator: torch.Generator | None = None,
        images: dict | None = None,
    ) -> torch.Tensor:
        """Raw observations → raw action chunks ``(B, H, D)``, clipped to the training range."""
        out = self.sample(self.encode(state, tasks, images), nfe=nfe, generator=generator)
        return self.action_normalizer.unnormalize(out["actions"].clamp(-1.0, 1.0))


class NetworkPolicy(ActionPolicy):
    """A policy of one network and its policy config (the few-step methods): ``policy.model``, ``policy.config``."""

    def __init__(self, encoder: nn.Module, model: nn.Module, *, state_dim: int, action_dim: int, horizon: int, config):
        super().__init__(encoder, state_dim=state_dim, action_dim=action_dim, horizon=horizon)
        self.config, self.model = config, model
