"""dfx.diagnose: how a run fails (dfx/eval/diagnostics.py). The error accounting against hand computations,
twin's goal coordinate, and the whole command on a tiny twin run, whose replayed evaluation must end as its
record did, episode by episode."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch

from dfx.config import ConfigError
from dfx.data.demos import ensure_demos
from dfx.envs.adapter import adapter
from dfx.envs.twin_goal import TWIN_SLOTS, position_between
from dfx.eval.checkpoint_eval import evaluate_checkpoint
from dfx.eval.diagnostics import ChunkErrors, describe
from dfx.eval.spec import EvalSpec, Output
from dfx.training.run import train
from tests.conftest import make_cfg


def test_chunk_errors_count_valid_steps_only_and_jitter_is_relative_to_the_demonstrations():
    t = torch.arange(4.0)
    target = (0.1 * t**2)[None, :, None].expand(2, 4, 3).clone()  # second difference 0.2 everywhere
    pred = target.clone()
    pred[..., 0] += 0.05 * (-1) ** t  # dim 0 off by 0.05, alternating in sign
    valid = torch.ones(2, 4, 1)
    valid[1, 3] = 0  # a padded step: what is there must not count
    pred[1, 3] += 100.0
    errors = ChunkErrors()
    errors.batch(target, valid)
    errors.add("2", pred, target, valid)
    figures = errors.figures("2")
    assert figures["mse"] == pytest.approx(7 * 0.0025 / 21)  # 7 valid steps × 0.05² on dim 0, over 7 × 3 values
    # demonstrations: 0.2² per dim at centres t = 1, 2 of chunk 0 and t = 1 of chunk 1 → 0.04 × 3 = 0.12; the
    # prediction's dim 0 adds +0.2 to the second difference at t = 1 ((0.4² + 2·0.04)/3 = 0.08) and −0.2 at
    # t = 2 ((0 + 2·0.04)/3)
    assert figures["jitter_vs_demos"] == pytest.approx((0.08 + 0.08 / 3 + 0.08) / 0.12)


def test_twins_coordinate_is_0_midway_and_plus_minus_1_at_the_goals():
    obs = np.zeros(39)
    obs[-3:], obs[TWIN_SLOTS] = [0.2, 0.6, 0.1], [-0.2, 0.6, 0.1]
    for hand, f in (([0.0, 0.6, 0.1], 0.0), ([0.2, 0.6, 0.1], 1.0), ([-0.2, 0.6, 0.1], -1.0), ([0.1, 0.5, 0.3], 0.5)):
        obs[:3] = hand
        assert position_between(obs) == pytest.approx(f)


@pytest.fixture(scope="module")
def twin_run(tmp_path_factory):
    base = tmp_path_factory.mktemp("twin")
    cfg = make_cfg("task=twin", "model=df_tiny", "debug=smoke", "eval.episodes_per_task=3", "eval.nfe=[2,3]")
    root = ensure_demos(cfg.task, base, root=base / "twin", episodes_per_task=2)
    cfg = make_cfg("task=twin", "model=df_tiny", "debug=smoke", "eval.episodes_per_task=3", "eval.nfe=[2,3]",
                   f"data.root={root}")
    checkpoint = train(cfg, base / "run")["checkpoint"]
    # the end-of-training evaluation, as dfx.train runs it: the run's results.json
    evaluate_checkpoint(
        checkpoint,
        EvalSpec(
            nfe=cfg.eval.nfe,
            episodes_per_task=cfg.eval.episodes_per_task,
            batch_size=cfg.eval.batch_size,
            max_steps=cfg.task.max_episode_steps,
        ),
        task_cfg=cfg.task,
        output=Output(run_state="finished"),
    )
    return base / "run"


def test_diagnose_replays_the_records_episodes_and_says_how_twin_fails(twin_run, capsys):
    from dfx.cli.diagnose import main

    main([f"run={twin_run}", "val_batches=1"])
    out = capsys.readouterr().out
    d = json.loads((twin_run / "evals" / "diagnose.json").read_text())
    record = json.loads((twin_run / "results.json").read_text())
    assert set(d["by_nfe"]) == {"2", "3"}
    for nfe, figures in d["by_nfe"].items():
        r = figures["rollouts"]
        assert r["episodes"] == 3 and r["differs_from_record"] == 0
        assert r["successes"] == record["by_nfe"][nfe]["tasks"]["reach-twin-v3"]["successes"]
        assert r["failures"] == 3 - r["successes"] and len(r["failure_ends"]) == r["failures"]
        assert 0 <= r["failures_between_goals"] <= r["failures"] and 0 <= r["picks_a_goal"] <= 3
        c = figures["chunks"]
        assert c["mse"] > 0 and c["jitter_vs_demos"] > 0 and 0 <= c["token_exact"] <= c["token_within_4"] <= 1
        assert describe(int(nfe), "df", figures).splitlines()[0] in out
    assert "DF@3: " in out and "episodes end otherwise than the record" in out
    from dfx.cli.diagnose import diagnose

    with pytest.raises(ConfigError, match="diagnose.json exists: pass overwrite=true"):
        diagnose(twin_run)
    print(out)


def test_on_a_moving_goal_the_replay_follows_the_hand_goal_distance():
    """reach-moving-v3: each episode's closest approach and where failures end, from the observations the
    policy saw (hand state[:3], goal state[-3:]); an untrained policy over 12 steps fails every episode."""
    from dfx.eval.diagnostics import WatchedEnv, rollouts
    from dfx.policies.factory import build_policy

    sim = adapter("metaworld")
    env = WatchedEnv(sim.make("reach-moving-v3", {"goal_radius": 0.08, "goal_period_s": 4.0}), False, moving=True)
    sim.reset(env, 0)
    seen = [env.step(np.zeros(4, np.float32))[0] for _ in range(5)]
    distances = [float(np.linalg.norm(o[:3] - o[-3:])) for o in seen]
    assert env.distance == pytest.approx(distances[-1]) and env.closest == pytest.approx(min(distances))
    assert env.closest_step == 1 + int(np.argmin(distances))
    sim.close(env.env)
    cfg = make_cfg("task=moving", "model=df_tiny", "task.max_episode_steps=12")
    policy = build_policy(cfg)
    policy.fit_normalizers(-torch.ones(2, 39), torch.ones(2, 4))
    r = rollouts(policy, cfg, 2, 2, 2, None)
    assert r["episodes"] == 2 and r["failures"] == 2 - r["successes"] == len(r["failure_end_cm"])
    assert 0 < r["median_closest_cm"] <= max(r["failure_end_cm"]) and 1 <= r["median_closest_step"] <= 12
    assert "of the moving goal (median, at step" in describe(2, "df", {"rollouts": r})


def test_diagnose_refuses_a_folder_without_a_checkpoint(tmp_path):
    from dfx.cli.diagnose import diagnose

    with pytest.raises(ConfigError, match="has no checkpoints/last.ckpt"):
        diagnose(tmp_path)


def test_a_sweep_is_diagnosed_run_by_run_where_a_checkpoint_and_no_diagnosis_lie(tmp_path):
    from dfx.cli.diagnose import undiagnosed_runs
    from tests.test_aggregate_paired import write_sweep

    sweep = write_sweep(tmp_path)  # 6 finished runs on suite "toy", none with a checkpoint
    assert undiagnosed_runs(sweep, None) == []
    for run in sorted(sweep.glob("variant=*/seed=*")):
        (run / "checkpoints").mkdir()
        (run / "checkpoints" / "last.ckpt").write_bytes(b"")
    (sweep / "variant=new" / "seed=0" / "evals").mkdir()
    (sweep / "variant=new" / "seed=0" / "evals" / "diagnose.json").write_text("{}")
    assert len(undiagnosed_runs(sweep, None)) == 5 and undiagnosed_runs(sweep, ["twin"]) == []
