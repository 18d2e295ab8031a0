"""dfx's policies behind LeRobot's ``PreTrainedPolicy`` interface (no second implementation).

The dfx policy is built by dfx's own factory from the preset in the config; LeRobot's processors
normalize inputs and unnormalize actions, so the dfx policy's own normalizers are left as identity.
"""

from __future__ import annotations

import sys
from collections import deque

import torch
from lerobot.policies.pretrained import PreTrainedPolicy
from torch import Tensor

from dfx.envs.frames import IMAGE, resize_item_frame
from lerobot_policy_dfx.configuration_dfx import DfxDiscreteForcingConfig, DfxFlowMatchingConfig


def dfx_config(config: DfxDiscreteForcingConfig):
    """dfx's composed train config for ``config.model`` (+ ``config.overrides``), sized by its features."""
    from hydra import compose, initialize_config_dir

    from dfx.config import CONF_DIR

    env_state = config.env_state_feature  # observation.environment_state, joined to the robot's state
    state_dim = config.robot_state_feature.shape[0] + (env_state.shape[0] if env_state is not None else 0)
    action_dim = config.action_feature.shape[0]
    overrides = [
        f"model={config.model}",
        "task=synthetic",  # only its dimensions are used: a LeRobot dataset brings its own tasks
        f"task.state_dim={state_dim}",
        f"task.action_dim={action_dim}",
        f"data.horizon={config.horizon}",
        *(["++model.encoder.type=state_image", f"++task.image_size={config.image_size}"] if config.camera() else []),
        *config.overrides,
    ]
    with initialize_config_dir(config_dir=CONF_DIR, version_base="1.3"):
        return compose(config_name="train", overrides=overrides)


def build_dfx_policy(config: DfxDiscreteForcingConfig):
    """The dfx policy of ``config`` (dfx's own factory)."""
    from dfx.policies.factory import build_policy

    return build_policy(dfx_config(config))


class DfxDiscreteForcingPolicy(PreTrainedPolicy):
    """``forward`` (training loss), ``predict_action_chunk`` (H actions) and ``select_action`` (one action,
    from a queue refilled every ``n_action_steps``) over dfx's policy. Inputs: ``observation.state`` (and
    ``observation.environment_state`` where the dataset has it, joined after it, as dfx's data loader does),
    ``task``, and the camera the config names (``config.camera()``), as dfx's ``observation.image``."""

    config_class = DfxDiscreteForcingConfig
    name = "dfx_df"

    def __init__(self, config: DfxDiscreteForcingConfig, **kwargs):
        super().__init__(config)
        config.validate_features()
        self.config = config
        self.camera = config.camera()  # checked once here, read at every call
        self.dfx = build_dfx_policy(config)
        self.reset()
        if "libero.libero" in sys.modules:  # lerobot-eval in LeRobot's LIBERO env: its scenes from the installed
            from dfx.envs.libero import require_assets  # assets (dfx.envs.libero), never the hub

            require_assets()

    def get_optim_params(self):
        return self.dfx.parameters()

    def reset(self) -> None:
        self._queue: deque[Tensor] = deque(maxlen=self.config.n_action_steps)

    @staticmethod
    def _tasks(batch: dict, n: int) -> list[str]:
        task = batch.get("task")
        if task is None:
            raise ValueError("dfx policies read the instruction: the batch needs a 'task' entry")
        return [task] * n if isinstance(task, str) else list(task)

    def _state(self, batch: dict) -> Tensor:
        """``observation.state`` with ``observation.environment_state`` joined after it, as the policy was
        trained; an env whose features cannot feed it says which feature is missing or of another size."""
        robot, env = self.config.robot_state_feature, self.config.env_state_feature
        if "observation.state" not in batch:
            raise ValueError("this dfx policy reads observation.state, which the batch (the env's features) lacks")
        state = batch["observation.state"]
        if state.shape[-1] != robot.shape[0]:
            raise ValueError(f"observation.state has {state.shape[-1]} dims here, the policy was trained on "
                             f"{robot.shape[0]}: this env's robot state cannot feed this checkpoint")
        if env is not None and "observation.environment_state" not in batch:
            raise ValueError(f"the policy was trained with observation.environment_state ({env.shape[0]} dims: "
                             "object poses), which this env does not give: it cannot feed this checkpoint")
        if "observation.environment_state" in batch and env is not None:
            state = torch.cat([state, batch["observation.environment_state"]], dim=-1)
        return state

    def _images(self, batch: dict) -> dict[str, Tensor]:
        """The camera's frames as dfx's ``observation.image``, float (B, 3, s, s) in [0, 1] at the config's
        ``image_size`` (resized as dfx resizes a dataset's frames), or {} for a state-only policy."""
        key = self.camera
        if key is None:
            return {}
        if key not in batch:
            raise ValueError(f"the policy was trained on camera {key}, which the batch (the env's features) lacks: "
                             "it cannot feed this checkpoint")
        frames = batch[key]
        if frames.ndim != 4 or frames.shape[1] != 3:
            raise ValueError(f"{key} has shape {tuple(frames.shape)}: expected (batch, 3, height, width) frames")
        size = self.config.image_size
        if tuple(frames.shape[-2:]) != (size, size):
            frames = torch.stack([resize_item_frame(f, size) for f in frames.detach().float().cpu()]).to(frames.device)
        return {IMAGE: frames.float()}

    def forward(self, batch: dict[str, Tensor]) -> tuple[Tensor, dict]:
        state = self._state(batch)
        inputs = {**batch, "observation.state": state, "task": self._tasks(batch, len(state)), **self._images(batch)}
        loss, logs = self.dfx(inputs)
        return loss, {k: float(v) for k, v in logs.items()}

    @torch.no_grad()
    def predict_action_chunk(self, batch: dict[str, Tensor], **kwargs) -> Tensor:
        state = self._state(batch)
        generator = kwargs.get("generator")
        images = self._images(batch) or None
        return self.dfx.predict_chunk(state, self._tasks(batch, len(state)), nfe=self.config.nfe, generator=generator,
                                      images=images)

    @torch.no_grad()
    def select_action(self, batch: dict[str, Tensor], **kwargs) -> Tensor:
        self.eval()
        if not self._queue:
            chunk = self.predict_action_chunk(batch, **kwargs)[:, : self.config.n_action_steps]
            self._queue.extend(chunk.transpose(0, 1))
        return self._queue.popleft()


class DfxFlowMatchingPolicy(DfxDiscreteForcingPolicy):
    config_class = DfxFlowMatchingConfig
    name = "dfx_fm"
