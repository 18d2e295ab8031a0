"""The latency bench and the structure analysis run end to end and write what they promise."""

import csv
import json

import pytest

from dfx.cli.bench import COLUMNS
from dfx.training.run import train
from tests.conftest import make_cfg, run_main


def test_bench_writes_the_table_in_the_papers_shape(tmp_path):
    out = run_main("dfx.bench", "model=df_tiny", "calls=3", "warmup=1", f"out={tmp_path}").stdout
    assert "DF@2 / FM@10" in out and "threads" in out
    rows = list(csv.DictReader(open(tmp_path / "bench.csv")))
    assert list(rows[0]) == COLUMNS
    names = {(r["method"], r["nfe"]) for r in rows}
    for setting in ("eager", "+kv_cache", "+inference_mode"):
        assert {(f"DF ({setting})", "2"), *((f"FM ({setting})", n) for n in ("10", "4", "2"))} <= names
    assert len(rows) == 12
    assert all(float(r[k]) > 0 for r in rows for k in COLUMNS[2:])


def test_calls_mode_times_each_model_at_each_nfe_into_calls_json(tmp_path):
    run_main("dfx.bench", "mode=calls", "models=[df_tiny,fm_tiny]", "+calls_nfe.df_tiny=[2,1]", "calls=2",
             "warmup=1", f"out={tmp_path}")
    medians = json.loads((tmp_path / "calls.json").read_text())["p50_ms"]
    assert {m: sorted(n) for m, n in medians.items()} == {"df_tiny": ["1", "2"], "fm_tiny": ["1", "10", "2", "4"]}
    assert all(ms > 0 for nfes in medians.values() for ms in nfes.values())
    bad = run_main("dfx.bench", "mode=calls", "models=[df_tiny]", "+calls_nfe.df_tiny=[0]", check=False)
    assert bad.returncode == 1 and "calls_nfe.df_tiny=[0] has [0]" in bad.stderr


def test_passes_mode_times_each_pass_at_each_batch_size():
    out = run_main("dfx.bench", "mode=passes", "model=df_tiny", "calls=2", "warmup=1", "batch_sizes=[1,3]").stdout
    # mt10's chunk: H = 8 steps of D = 4 → 32 discrete tokens, 8 continuous ones
    assert "DF discrete pass (32 tokens) | DF continuous pass (8 tokens) | baseline step (8 tokens)" in out
    rows = [line.split(" | ") for line in out.splitlines() if line.startswith(("| 1 |", "| 3 |"))]
    assert [r[0] for r in rows] == ["| 1", "| 3"]
    assert all(float(x.strip(" |")) > 0 for r in rows for x in r[1:])
    bad = run_main("dfx.bench", "mode=passes", "model=fm_tiny", check=False)
    assert bad.returncode != 0 and "model=fm_tiny is not a DF model" in bad.stderr
    bad = run_main("dfx.bench", "mode=passes", "model=df_tiny", "batch_sizes=[1,0]", check=False)
    assert bad.returncode != 0 and "batch_sizes=[1, 0] must list positive integers" in bad.stderr


@pytest.fixture(scope="module")
def df_and_fm_checkpoints(tmp_path_factory, synthetic_root):
    ckpts = {}
    for model in ("df_tiny", "fm_tiny"):
        tmp = tmp_path_factory.mktemp(model)
        cfg = make_cfg(
            f"model={model}",
            "task=synthetic",
            f"data.root={synthetic_root}",
            "debug=smoke",
            "trainer.max_steps=5",
        )
        ckpts[model] = train(cfg, tmp / "run")["checkpoint"]
    return ckpts


def test_structure_analysis_end_to_end(df_and_fm_checkpoints, tmp_path):
    run_main(
        "dfx.structure",
        f"ckpt={df_and_fm_checkpoints['df_tiny']}",
        f"baseline={df_and_fm_checkpoints['fm_tiny']}",
        "chunks_per_task=10",
        f"out={tmp_path}",
    )
    rows = list(csv.DictReader(open(tmp_path / "structure.csv")))
    assert [r["name"] for r in rows] == ["DF@1", "DF@2", *[f"baseline@{n}" for n in range(1, 11)]]
    for r in rows:
        assert float(r["dir_sim_lo"]) <= float(r["dir_sim"]) <= float(r["dir_sim_hi"])
        assert int(r["chunks"]) == 20  # 2 tasks × 10 chunks
    assert (tmp_path / "structure_metrics.png").stat().st_size > 0
    assert (tmp_path / "structure_trajectories.png").stat().st_size > 0


def test_structure_refuses_swapped_checkpoints(df_and_fm_checkpoints, tmp_path):
    proc = run_main(
        "dfx.structure",
        f"ckpt={df_and_fm_checkpoints['fm_tiny']}",
        f"baseline={df_and_fm_checkpoints['df_tiny']}",
        f"out={tmp_path}",
        check=False,
    )
    assert proc.returncode != 0 and "must be a DF checkpoint" in proc.stderr


def test_the_cost_modes_time_a_frame_a_simulator_step_and_the_pixel_policy_against_the_state_one(tmp_path,
                                                                                                monkeypatch):
    """mode=pixels, aloha_step and libero_step (what docs/suites.md quotes) at tiny sizes: every figure is there and
    positive, the rollouts keep to their step limit, and the JSON says what was printed."""
    out = run_main("dfx.bench", "mode=pixels", "calls=2", "warmup=0", "pixel_train_steps=1", "pixel_batch=2",
                   "pixel_episodes=1", "pixel_max_steps=10", f"out={tmp_path}").stdout
    costs = json.loads((tmp_path / "pixels.json").read_text())
    assert costs["frame_ms"] > 0 and costs["sim_step_ms"] > 0
    assert set(costs["models"]) == {"df_small", "df_small_pixels"}
    for name, m in costs["models"].items():
        assert m["train_step_ms"] > 0 and m["call_ms"] > 0 and 0 < m["steps_per_episode"] <= 10
        assert f"{name}: training step (batch 2) {m['train_step_ms']:.0f} ms" in out
    out = run_main("dfx.bench", "mode=aloha_step", "calls=3", "warmup=1", f"out={tmp_path}").stdout
    steps = json.loads((tmp_path / "aloha_step.json").read_text())
    assert steps["dfx adapter"] > 0 and f"ratio {steps['gym-aloha env'] / steps['dfx adapter']:.0f}x" in out
    monkeypatch.setenv("HF_HUB_OFFLINE", "1")
    out = run_main("dfx.bench", "mode=libero_step", "calls=2", "warmup=0", f"out={tmp_path}").stdout
    libero = json.loads((tmp_path / "libero_step.json").read_text())
    assert libero["task"] == "libero_object_0" and all(libero[k] > 0 for k in libero if k not in ("task", "where"))
    assert f"ratio {libero['with cameras step'] / libero['without cameras step']:.0f}x a step" in out
    assert "mode='nope' is not one of latency, train, passes, calls, pixels, aloha_step, libero_step" in run_main(
        "dfx.bench", "mode=nope", check=False).stderr
