"""Latency in the loop: a policy call costs the world round(latency / control period) steps."""

import numpy as np
import pytest
import torch

from dfx.errors import ConfigError
from dfx.eval.closed_loop import rollout_batch
from dfx.eval.latency import Latency, parse

PERIOD_MS = 12.5  # Meta-World at 80 Hz


class RecordingPolicy:
    """Chunk j of episode b is [[100·j + 10·b + t]*4 for t in 0..7]: every executed action names its origin."""

    method, default_nfe = "fm", 10

    def __init__(self):
        self.calls = 0

    def predict_chunk(self, state, tasks, nfe=None, generator=None):
        j, self.calls = self.calls, self.calls + 1
        rows = [[[100 * j + 10 * b + t] * 4 for t in range(8)] for b in range(len(state))]
        return torch.tensor(rows, dtype=torch.float32)


class RecordingEnv:
    def __init__(self):
        self.executed = []

    def seed(self, s):
        pass

    def reset(self):
        return np.zeros(39, np.float32), {}

    def step(self, action):
        self.executed.append(float(action[0]))
        return np.zeros(39, np.float32), 0.0, False, False, {"success": False}


def executed(latency_steps: int, max_steps: int = 24) -> list[list[float]]:
    envs = [RecordingEnv(), RecordingEnv()]
    latency = Latency(latency_steps * PERIOD_MS, "fm", 10, 80) if latency_steps else None
    rollout_batch(RecordingPolicy(), envs, [1, 2], "reach", 10, max_steps, None, [], latency=latency)
    return [env.executed for env in envs]


def test_without_latency_every_chunk_runs_whole():
    first, second = executed(0)
    assert first == [100 * j + t for j in range(3) for t in range(8)]
    assert second == [100 * j + 10 + t for j in range(3) for t in range(8)]


def test_a_latency_of_k_steps_holds_the_last_action_and_skips_the_first_k_of_each_chunk():
    first, second = executed(3, max_steps=20)
    # call 0: 3 steps at rest (zeros), then actions 3..7; call 1: 3 steps holding 7, then 103..107; ...
    assert first == [0, 0, 0, 3, 4, 5, 6, 7, 7, 7, 7, 103, 104, 105, 106, 107, 107, 107, 107, 203]
    assert second[:8] == [0, 0, 0, 13, 14, 15, 16, 17]
    assert len(first) == 20  # held steps count towards max_steps


def test_a_latency_longer_than_a_chunk_leaves_the_robot_holding():
    first, _ = executed(9, max_steps=18)
    assert first == [0] * 18  # every chunk arrives too late to execute any of its actions


def test_latency_settings_parse_or_say_what_is_allowed():
    assert parse(None, "df", 2) == ("none", None) and parse("none", "df", 2) == ("none", None)
    assert parse("measured", "df", 2) == ("measured", None)
    assert parse(25, "df", 2) == ("fixed", 25.0) and parse("paper", "fm", 10) == ("fixed", 145.46)
    assert parse({"df": {2: 30}}, "df", 2) == ("fixed", 30.0)
    assert Latency(37.5, "df", 2, 80).delay_steps(0.0) == 3
    assert Latency("measured", "df", 2, 80).delay_steps(0.050) == 4  # 50 ms / 12.5 ms
    with pytest.raises(ConfigError, match="no entry for fm at NFE 4"):
        parse({"fm": {10: 145}}, "fm", 4)
    with pytest.raises(ConfigError, match="is not one of none, measured"):
        parse("fast", "df", 2)
    with pytest.raises(ConfigError, match="must be >= 0"):
        parse(-5, "df", 2)


def test_latency_none_gives_todays_results_on_a_real_env():
    from dfx.envs.metaworld_env import make_env

    def run(latency):
        envs = [make_env("reach-v3") for _ in range(2)]
        out = rollout_batch(SteadyPolicy(), envs, [5, 6], "reach", 10, 24, None, [], latency=latency)
        return [(r.success, r.steps, r.fault) for r in out], [e.data.qpos.copy() for e in envs]

    base, with_none, with_zero = run(None), run(Latency("none", "fm", 10, 80)), run(Latency(0, "fm", 10, 80))
    for other in (with_none, with_zero):
        assert other[0] == base[0] and all(np.array_equal(a, b) for a, b in zip(other[1], base[1]))


class SteadyPolicy:
    method, default_nfe = "fm", 10

    def predict_chunk(self, state, tasks, nfe=None, generator=None):
        return torch.full((len(state), 8, 4), 0.3)


def test_a_latency_of_a_whole_chunk_is_named_in_the_log_and_recorded(caplog):
    from dfx.eval.closed_loop import evaluate_policy

    policy = SteadyPolicy()
    policy.horizon, policy.eval = 8, lambda: None
    with caplog.at_level("WARNING", logger="dfx.eval.closed_loop"):
        out = evaluate_policy(policy, ["reach-v3"], episodes_per_task=1, nfe=10, max_steps=24, latency="paper")
    assert "at least the chunk length H=8" in caplog.text  # FM@10 in the paper: 145.46 ms = 12 steps at 80 Hz
    assert out["latency"] == "145.46 ms (12 steps)" and out["latency_steps_mean"] == 12.0
    quick = evaluate_policy(policy, ["reach-v3"], episodes_per_task=1, nfe=10, max_steps=24, latency=25)
    assert quick["latency_steps_mean"] == 2.0
