"""LeRobot's Diffusion Policy and ACT as dfx peers: inputs, normalization, training, checkpoints, rollouts."""

import json

import pytest
import torch

from dfx.eval.checkpoint_eval import evaluate_checkpoint
from dfx.eval.spec import EvalSpec, Output
from dfx.policies.checkpoint import load_policy
from dfx.policies.factory import build_policy
from tests.conftest import make_cfg, run_cli, run_main

PEERS = ("lerobot_act", "lerobot_diffusion")


def peer(model: str, *overrides: str):
    return build_policy(make_cfg(f"model={model}", "task=synthetic", *overrides))


def test_state_split_keeps_every_entry_once_and_appends_the_task_one_hot():
    policy = peer("lerobot_act")
    state = torch.arange(12.0).reshape(2, 6)
    obs = policy.split(state, ["move away from the goal", "reach the goal"])
    assert obs["observation.state"].shape == (2, 2) and obs["observation.environment_state"].shape == (2, 6)
    assert torch.equal(torch.cat([obs["observation.state"], obs["observation.environment_state"][:, :4]], 1), state)
    assert obs["observation.environment_state"][:, 4:].tolist() == [[0, 1], [1, 0]]  # the suite's task order
    blind = peer("lerobot_act", "model.task_signal=none").split(state, ["reach the goal"] * 2)
    assert blind["observation.environment_state"].shape == (2, 4)
    with pytest.raises(ValueError, match="not among the 2"):
        policy.split(state, ["open the door", "reach the goal"])


@pytest.mark.parametrize("model, mode", [("lerobot_act", "MEAN_STD"), ("lerobot_diffusion", "MIN_MAX")])
def test_normalization_follows_each_policys_lerobot_convention(model, mode):
    policy = peer(model)
    assert policy.config.normalization_mapping["STATE"].name == mode
    torch.manual_seed(0)
    states, actions = torch.randn(500, 6) * 3 + 1, torch.rand(500, 2) * 4 - 2
    policy.fit_normalizers(states, actions)
    tasks = ["reach the goal"] * 500
    batch = policy._normalized(policy.split(states, tasks), actions)
    env, act = batch["observation.environment_state"][:, :4], batch["action"]
    if mode == "MEAN_STD":
        assert env.mean(0).abs().max() < 1e-4 and (env.std(0) - 1).abs().max() < 1e-3
    else:
        assert torch.allclose(env.min(0).values, -torch.ones(4), atol=1e-5)
        assert torch.allclose(act.max(0).values, torch.ones(2), atol=1e-5)
    # the one-hot stays a clean code: {0, 1} (MEAN_STD) or {-1, 1} (MIN_MAX)
    code = batch["observation.environment_state"][:, 4:]
    assert set(code.unique().tolist()) == ({0.0, 1.0} if mode == "MEAN_STD" else {-1.0, 1.0})


@pytest.mark.parametrize("model", PEERS)
def test_peer_trains_through_dfx_train_and_its_checkpoint_predicts(model, synthetic_root, tmp_path):
    run_cli(
        "dfx.train", f"model={model}", "task=synthetic", f"data.root={synthetic_root}", "trainer.max_steps=20",
        "data.batch_size=8", "trainer.val_check_interval=10", "trainer.limit_val_batches=2",
        "trainer.enable_progress_bar=false",
        f"hydra.run.dir={tmp_path / 'run'}",
    )
    metrics = json.loads((tmp_path / "run" / "metrics.json").read_text())
    assert metrics["global_step"] == 20 and metrics["method"] == model.removeprefix("lerobot_")
    assert metrics["params"]["total"] > 0 and "val/loss" in metrics["final"]
    policy, cfg = load_policy(tmp_path / "run" / "checkpoints" / "last.ckpt")
    state = torch.randn(3, 6)
    tasks = ["reach the goal", "move away from the goal", "reach the goal"]
    one = policy.predict_chunk(state, tasks, nfe=cfg.model.eval_nfe[-1], generator=torch.Generator().manual_seed(1))
    two = policy.predict_chunk(state, tasks, nfe=cfg.model.eval_nfe[-1], generator=torch.Generator().manual_seed(1))
    assert one.shape == (3, 8, 2) and torch.equal(one, two)  # raw actions, seeded: deterministic


def test_peer_rolls_out_in_dfx_evaluator(tmp_path):
    from dfx.training.run import train

    cfg = make_cfg("model=lerobot_act", "task=reach-v3", "task.episodes_per_task=2", f"paths.data_dir={tmp_path}",
                   "debug=smoke")
    ckpt = train(cfg, tmp_path / "run")["checkpoint"]
    result = evaluate_checkpoint(
        ckpt, EvalSpec(episodes_per_task=1, max_steps=16), output=Output(out=tmp_path / "r.json", tensorboard=False)
    )
    task = result["by_nfe"]["1"]["tasks"]["reach-v3"]
    assert task["episodes"] == 1 and 0 < task["episodes_detail"][0]["steps"] <= 16
    bad = run_main("dfx.evaluate", f"ckpt={ckpt}", "nfe=2", check=False)
    assert bad.returncode == 1 and "ACT predicts a chunk in one pass" in bad.stdout + bad.stderr
    # dfx.diagnose replays a peer's episodes; its chunk figures (dfx's encoder and sampler) are skipped, not a crash
    from dfx.cli.diagnose import diagnose

    d = diagnose(tmp_path / "run", nfe=1, episodes_per_task=1, out=tmp_path / "diagnose.json")
    assert d["by_nfe"]["1"]["rollouts"]["episodes"] == 1 and "chunks" not in d["by_nfe"]["1"]


def test_bench_times_a_peer_next_to_df(tmp_path):
    out = run_main("dfx.bench", "model=lerobot_act", "calls=3", "warmup=1", f"out={tmp_path}").stdout
    rows = [
        line
        for line in (tmp_path / "bench.md").read_text().splitlines()
        if line.startswith("| lerobot_act") or line.startswith("| df_small")
    ]
    assert "End-to-end latency, model=lerobot_act vs DF@2" in out and len(rows) == 2
    assert all(float(r.split(" | ")[2]) > 0 for r in rows)


def test_params_reports_a_peers_size():
    out = run_main("dfx.params", "model=lerobot_act").stdout
    assert "model=lerobot_act (LeRobot act): 3,057,604 parameters" in out
