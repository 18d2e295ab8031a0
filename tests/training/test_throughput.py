"""The training-throughput bench times the same training in both loops (so its ratio is overhead)."""

import copy
import json

import lightning as L
import torch

from dfx.training.run import make_datamodule, make_module
from dfx.training.throughput import bare_block, block_config, lightning_block
from tests.conftest import make_cfg, run_main


def test_bare_loop_trains_exactly_like_dfx_lightning_step(synthetic_root):
    cfg = block_config(make_cfg("model=df_tiny", "task=synthetic", f"data.root={synthetic_root}"), 6)
    L.seed_everything(0, verbose=False)
    data = make_datamodule(cfg, synthetic_root)
    module = make_module(cfg, data)
    bare = copy.deepcopy(module.policy)
    initial = torch.cat([p.detach().flatten().clone() for p in bare.parameters()])
    torch.manual_seed(1)
    assert len(lightning_block(cfg, data, module)) == 6
    torch.manual_seed(1)
    assert len(bare_block(cfg, data, bare)) == 6
    trained = torch.cat([p.detach().flatten() for p in module.policy.parameters()])
    assert torch.equal(trained, torch.cat([p.detach().flatten() for p in bare.parameters()]))
    assert not torch.equal(trained, initial)  # six optimizer steps happened


def test_train_mode_of_the_bench_prints_and_writes_both_loops(synthetic_root, tmp_path):
    out = run_main("dfx.bench", "mode=train", "model=df_tiny", "task=synthetic", f"data.root={synthetic_root}",
                  "train_steps=6", "train_rounds=2", "train_skip=2", f"out={tmp_path}").stdout
    assert "| lightning |" in out and "| bare |" in out and "Lightning overhead over the bare loop" in out
    result = json.loads((tmp_path / "train_bench.json").read_text())
    for loop in ("lightning", "bare"):
        assert result[loop]["steps"] == 8 and result[loop]["median_ms"] > 0  # 2 rounds × (6 - 2) steps
    assert abs(result["overhead"] - (result["lightning"]["median_ms"] / result["bare"]["median_ms"] - 1)) < 1e-9
    bad = run_main("dfx.bench", "mode=training", "model=df_tiny", check=False)
    assert bad.returncode == 1 and "mode='training' is not one of latency, train" in bad.stdout + bad.stderr
