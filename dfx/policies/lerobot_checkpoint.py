"""A LeRobot checkpoint of a dfx policy (``lerobot-train --policy.type=dfx_df``) behind dfx's interface.

``lerobot-train`` writes ``<output>/checkpoints/<step>/pretrained_model/`` (config, weights and the
pre/post-processors with the dataset's statistics). :func:`load_lerobot_checkpoint` loads that
folder through LeRobot and wraps it so that dfx's evaluator runs it like any dfx checkpoint.
"""

from __future__ import annotations

from pathlib import Path

import torch

from dfx.errors import CheckpointError

PLUGIN_TYPES = ("dfx_df", "dfx_fm")


def is_lerobot_checkpoint(path: Path) -> bool:
    return Path(path).is_dir() and (Path(path) / "config.json").is_file()


class LeRobotCheckpointPolicy:
    """``predict_chunk(state, tasks, nfe, generator)`` through LeRobot's own processors and policy."""

    image_keys: list[str] = []

    def __init__(self, lerobot_policy, preprocessor, postprocessor):
        self.lerobot, self.pre, self.post = lerobot_policy, preprocessor, postprocessor
        self.dfx = lerobot_policy.dfx
        self.method, self.default_nfe = self.dfx.method, self.dfx.default_nfe
        config = lerobot_policy.config  # a dataset with observation.environment_state: dfx's state is both, joined
        self.robot_dim = config.robot_state_feature.shape[0] if config.env_state_feature is not None else None

    def eval(self):
        self.lerobot.eval()
        return self

    @torch.inference_mode()
    def predict_chunk(self, state, tasks, nfe=None, generator=None, images=None) -> torch.Tensor:
        state = state.float()
        inputs = {"observation.state": state}
        if self.robot_dim is not None:  # LeRobot normalizes the two parts with their own statistics
            inputs = {"observation.state": state[:, : self.robot_dim],
                      "observation.environment_state": state[:, self.robot_dim :]}
        batch = self.pre({**inputs, "task": list(tasks)})
        chunk = self.dfx.predict_chunk(self.lerobot._state(batch), list(tasks), nfe=nfe, generator=generator)
        return self.post(chunk)


def load_lerobot_checkpoint(folder: Path):
    """``(policy, cfg)``: the wrapped policy and the dfx config of its preset, sized like the checkpoint."""
    from lerobot.configs.policies import PreTrainedConfig
    from lerobot.policies.factory import get_policy_class, make_pre_post_processors
    from lerobot_policy_dfx.modeling_dfx import dfx_config  # importing the plugin registers its types

    config = PreTrainedConfig.from_pretrained(folder)
    if config.type not in PLUGIN_TYPES:
        raise CheckpointError(
            f"{folder} holds a LeRobot '{config.type}' policy: dfx's evaluator runs LeRobot checkpoints of dfx's own "
            f"policy types ({', '.join(PLUGIN_TYPES)}); train peers with `python -m dfx.train model=lerobot_*` instead"
        )
    policy = get_policy_class(config.type).from_pretrained(folder)
    pre, post = make_pre_post_processors(config, pretrained_path=str(folder))  # with the dataset's statistics
    return LeRobotCheckpointPolicy(policy, pre, post).eval(), dfx_config(config)
