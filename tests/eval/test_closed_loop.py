"""Closed-loop evaluation: real MuJoCo rollouts of a tiny policy, results.json, clear failures."""

import json

import numpy as np
import pytest
import torch

from dfx.eval.checkpoint_eval import evaluate_checkpoint
from dfx.eval.rollout import RolloutSpec, rollout_batch
from dfx.eval.spec import EvalSpec, Output
from dfx.policies.checkpoint import CheckpointError
from dfx.training.run import train
from tests.conftest import make_cfg, run_main


@pytest.fixture(scope="module")
def tiny_mw_checkpoint(tmp_path_factory):
    """df_tiny trained for a few steps on 2 reach-v3 demos (enough to be a real checkpoint)."""
    tmp = tmp_path_factory.mktemp("mw")
    cfg = make_cfg(
        "model=df_tiny",
        "task=reach-v3",
        "task.episodes_per_task=2",
        f"paths.data_dir={tmp / 'data'}",
        "debug=smoke",
    )
    return train(cfg, tmp / "run")["checkpoint"]


def test_tiny_evaluation_writes_well_formed_results(tiny_mw_checkpoint, tmp_path):
    out = tmp_path / "results.json"
    run_main(
        "dfx.evaluate", f"ckpt={tiny_mw_checkpoint}", "episodes_per_task=2", "max_steps=24", f"out={out}", "nfe=[2,1]"
    )
    r = json.loads(out.read_text())
    assert r["suite"] == "reach-v3" and set(r["by_nfe"]) == {"2", "1"}
    res = r["by_nfe"]["2"]
    task = res["tasks"]["reach-v3"]
    assert task["episodes"] == 2 and len(task["episodes_detail"]) == 2
    assert 0 <= task["success"] <= 1 and task["ci95"][0] <= task["success"] <= task["ci95"][1]
    assert all(0 < e["steps"] <= 24 for e in task["episodes_detail"])
    assert res["policy_calls"] >= 3 and res["policy_call_ms"] > 0  # 24 steps / H=8, both episodes per call
    assert res["success_ci95"][0] <= res["success"] <= res["success_ci95"][1]


def test_evaluation_is_paired_and_deterministic(tiny_mw_checkpoint, tmp_path):
    a = evaluate_checkpoint(
        tiny_mw_checkpoint,
        EvalSpec(episodes_per_task=2, max_steps=16),
        output=Output(out=tmp_path / "a.json", tensorboard=False),
    )
    b = evaluate_checkpoint(
        tiny_mw_checkpoint,
        EvalSpec(episodes_per_task=2, max_steps=16),
        output=Output(out=tmp_path / "b.json", tensorboard=False),
    )
    da, db = (x["by_nfe"]["2"]["tasks"]["reach-v3"]["episodes_detail"] for x in (a, b))
    assert da == db


def test_an_episodes_noise_does_not_depend_on_its_batch(tiny_mw_checkpoint, tmp_path):
    """Protocol 2: episode j draws its noise from (task, j, call), so batch size (which episodes share a
    call) changes nothing, and the record says which protocol made it."""
    from dfx.eval.spec import PROTOCOL

    runs = [
        evaluate_checkpoint(
            tiny_mw_checkpoint,
            EvalSpec(episodes_per_task=3, batch_size=bs, max_steps=24),
            output=Output(out=tmp_path / f"bs{bs}.json", tensorboard=False),
        )
        for bs in (1, 3)
    ]
    one, three = (r["by_nfe"]["2"]["tasks"]["reach-v3"]["episodes_detail"] for r in runs)
    assert one == three
    assert runs[0]["protocol"] == runs[0]["by_nfe"]["2"]["protocol"] == PROTOCOL == 2


def test_episode_generators_are_keyed_by_task_index_and_call():
    from dfx.eval.rollout import episode_generator
    from dfx.policies.noise import randn

    draw = lambda *key: torch.randn(3, generator=episode_generator(*key))  # noqa: E731
    assert torch.equal(draw("reach-v3", 4, 1), draw("reach-v3", 4, 1))
    for other in (("push-v3", 4, 1), ("reach-v3", 5, 1), ("reach-v3", 4, 2)):
        assert not torch.equal(draw("reach-v3", 4, 1), draw(*other))
    gens = lambda: [episode_generator("reach-v3", j, 0) for j in range(3)]  # noqa: E731
    rows = randn((3, 2, 4), gens())
    assert torch.equal(rows[1], randn((1, 2, 4), gens()[1:2])[0])  # a row is its own generator's draw
    with pytest.raises(ValueError, match="one per row"):
        randn((2, 2, 4), gens())


class NaNPolicy:
    """Stands in for a policy that breaks on the first episode of the batch (its first call only)."""

    default_nfe = 1

    def __init__(self):
        self.calls = 0

    def predict_chunk(self, state, tasks, nfe=None, generator=None):
        out = torch.zeros(len(tasks), 8, 4)
        if self.calls == 0:
            out[0] = float("nan")
        self.calls += 1
        return out


def test_a_fault_fails_one_episode_and_the_others_go_on():
    from dfx.envs.metaworld_env import make_env

    envs = [make_env("reach-v3") for _ in range(2)]
    results = rollout_batch(NaNPolicy(), envs, [1, 2], RolloutSpec("reach", 16))
    assert results[0].fault and "non-finite" in results[0].fault and not results[0].success
    assert results[1].fault is None and results[1].steps == 16


def test_missing_checkpoint_fails_clearly(tmp_path):
    with pytest.raises(CheckpointError, match="does not exist"):
        evaluate_checkpoint(tmp_path / "none.ckpt")
    bad = tmp_path / "bad.ckpt"
    bad.write_bytes(b"\x00garbage")
    with pytest.raises(CheckpointError, match="corrupted"):
        evaluate_checkpoint(bad)


def test_incompatible_checkpoints_fail_clearly(tiny_mw_checkpoint, tmp_path, synthetic_root):
    with pytest.raises(CheckpointError, match="state_dim"):
        evaluate_checkpoint(tiny_mw_checkpoint, task_cfg=make_cfg("task=synthetic").task)
    ckpt = torch.load(tiny_mw_checkpoint, map_location="cpu", weights_only=False)
    ckpt["hyper_parameters"]["cfg"]["model"]["dim"] = 32  # config no longer fits the weights
    torch.save(ckpt, tmp_path / "other.ckpt")
    with pytest.raises(CheckpointError, match="do not fit|does not match"):
        evaluate_checkpoint(tmp_path / "other.ckpt")


def test_unknown_task_name_lists_the_choices(tiny_mw_checkpoint):
    proc = run_main("dfx.evaluate", f"ckpt={tiny_mw_checkpoint}", "task=reach-v9", check=False)
    assert proc.returncode != 0 and "task/reach-v9" in proc.stderr and "reach-v3" in proc.stderr


def test_chunk_paths_figure():
    from dfx.eval.chunk_paths import chunk_paths_figure, end_effector_path

    a = np.ones((2, 3, 4))
    assert np.allclose(end_effector_path(a[0])[:, 0], [0, 1, 2, 3])
    fig = chunk_paths_figure(a, {"df@2": a * 0.5})
    assert len(fig.axes) >= 2


def test_evaluate_takes_every_kind_of_latency_setting(tiny_mw_checkpoint, tmp_path):
    cases = {
        "measured": "measured",
        "30": "30 ms (3 steps)",
        "{df:{2:30}}": "30 ms (3 steps)",
        "paper": "24.91 ms (2 steps)",
    }
    for i, (setting, charged) in enumerate(cases.items()):
        out = tmp_path / f"{i}.json"
        run_main(
            "dfx.evaluate",
            f"ckpt={tiny_mw_checkpoint}",
            "episodes_per_task=1",
            "max_steps=16",
            f"latency={setting}",
            f"out={out}",
        )
        assert json.loads(out.read_text())["by_nfe"]["2"]["latency"] == charged
    bad = run_main("dfx.evaluate", f"ckpt={tiny_mw_checkpoint}", "latency={fm:{10:145}}", check=False)
    assert bad.returncode == 1 and "no entry for df at NFE 2" in bad.stdout + bad.stderr
