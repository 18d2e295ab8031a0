"""Chunks gathered from the parquet columns are exactly what LeRobot's delta_timestamps return."""

import torch

from dfx.data.chunks import materialize
from dfx.data.datamodule import ChunkDataModule
from dfx.data.datasets import horizon_timestamps, open_dataset


def test_materialized_chunks_equal_lerobot_items(synthetic_root):
    ds = open_dataset(synthetic_root, horizon_timestamps(8, 10))
    chunks = materialize(ds)
    assert len(chunks.state) == len(ds)
    for i in (0, 1, 33, 39, 40, 41, len(ds) - 1):  # episode starts, ends and the last frame
        item = ds[i]
        assert torch.equal(chunks.state[i], item["observation.state"])
        assert torch.equal(chunks.action[i], item["action"])
        assert torch.equal(chunks.action_is_pad[i], item["action_is_pad"])
        assert chunks.tasks[int(chunks.task_index[i])] == item["task"]


def test_batches_carry_states_chunks_padding_and_instructions(synthetic_root):
    data = ChunkDataModule(synthetic_root, horizon=4, batch_size=16, state_dim=6, action_dim=2)
    data.setup()
    batch = next(iter(data.train_dataloader()))
    assert batch["observation.state"].shape == (16, 6) and batch["action"].shape == (16, 4, 2)
    assert batch["action_is_pad"].dtype == torch.bool and len(batch["task"]) == 16
    assert set(batch["task"]) <= {"reach the goal", "move away from the goal"}
    states, actions = data.train_states_and_actions()
    assert len(states) == len(actions) == 36 * 40  # 36 of 40 episodes train, 40 frames each


def test_the_synthetic_task_depends_on_the_instruction(synthetic_root):
    """Reaching moves towards the goal, fleeing away from it: text is needed to predict the action."""
    data = ChunkDataModule(synthetic_root, horizon=1, batch_size=8, val_fraction=0.0)
    data.setup()
    s = data.train_set.chunks
    to_goal = s.state[:, 2:4] - s.state[:, :2]
    towards = (s.action[:, 0] * to_goal).sum(-1) > 0
    reach = torch.tensor([s.tasks[i] == "reach the goal" for i in s.task_index.tolist()])
    far = to_goal.norm(dim=-1) > 0.1  # at the goal a reaching point only jitters
    assert (towards == reach)[far].float().mean() > 0.99
