"""Latency in the loop: a policy call costs the world ceil(latency / control period) steps."""

import numpy as np
import pytest
import torch

from dfx.errors import ConfigError
from dfx.eval.latency import Latency, parse
from dfx.eval.rollout import RolloutSpec, rollout_batch
from dfx.eval.spec import EvalSpec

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


def rollout(latency_steps: int, max_steps: int = 24, mode: str = "sync"):
    envs = [RecordingEnv(), RecordingEnv()]
    latency = Latency(latency_steps * PERIOD_MS, "fm", 10, 80) if latency_steps is not None else None
    results = rollout_batch(RecordingPolicy(), envs, [1, 2], RolloutSpec("reach", max_steps, 10, latency, mode))
    return [env.executed for env in envs], results


def executed(latency_steps, max_steps: int = 24, mode: str = "sync") -> list[list[float]]:
    return rollout(latency_steps, max_steps, mode)[0]


def test_without_latency_every_chunk_runs_whole():
    first, second = executed(None)
    assert first == [100 * j + t for j in range(3) for t in range(8)]
    assert second == [100 * j + 10 + t for j in range(3) for t in range(8)]


@pytest.mark.parametrize("mode", ["sync", "async"])
def test_a_latency_of_zero_is_no_latency_in_both_modes(mode):
    assert executed(0, mode=mode) == executed(None)


def test_sync_holds_still_during_each_call_then_runs_the_new_chunk_from_its_start():
    (first, second), results = rollout(3, max_steps=22)
    # held steps are a zero motion (the gripper keeps its last command; action[0] is a motion component)
    assert first == [0, 0, 0, *range(8), 0, 0, 0, *range(100, 108)]
    assert second[:11] == [0, 0, 0, *range(10, 18)]
    assert results[0].held_steps == 6 and results[0].chunk_steps == [8, 8] and results[0].steps == 22


def test_sync_with_a_delay_longer_than_a_chunk_still_acts():
    first, _ = executed(9, max_steps=17)
    assert first == [0] * 9 + list(range(8))  # no method sits at 0 because of the execution model alone


def test_the_hold_action_keeps_the_gripper_and_stops_the_motion():
    from dfx.envs.metaworld import MetaWorldAdapter

    hold_action = MetaWorldAdapter().hold_action
    assert hold_action(None, 4).tolist() == [0, 0, 0, 0]
    assert hold_action(np.array([0.3, -0.2, 0.1, 1.0]), 4).tolist() == [0, 0, 0, 1.0]


def test_async_runs_its_queue_during_the_call_and_switches_at_the_elapsed_index():
    (first, _), results = rollout(3, max_steps=22, mode="async")
    # call 0: nothing queued, 3 held steps, then 0..3 run and 4..7 are kept (delay 3 + margin 1);
    # call 1 runs while 4, 5, 6 execute, its chunk starts at index 3: 103 runs, 104..107 are kept; ...
    assert first == [0, 0, 0, 0, 1, 2, 3, 4, 5, 6, 103, 104, 105, 106, 203, 204, 205, 206, 303, 304, 305, 306]
    assert results[0].held_steps == 3  # only before the first chunk
    assert results[0].chunk_steps[:3] == [7, 4, 4]  # chunk 0: 0..6; chunk 1: 103..106; chunk 2: 203..206


def test_async_with_a_delay_longer_than_a_chunk_holds_when_the_queue_runs_dry():
    (first, _), results = rollout(9, max_steps=18, mode="async")
    # chunk 0 runs whole during call 1, whose chunk is stale on arrival (index 8 of 8): one held step
    assert first == [0] * 9 + list(range(8)) + [0]
    assert results[0].held_steps == 10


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
        out = rollout_batch(SteadyPolicy(), envs, [5, 6], RolloutSpec("reach", 24, 10, latency))
        return [(r.success, r.steps, r.fault) for r in out], [e.data.qpos.copy() for e in envs]

    base, with_none, with_zero = run(None), run(Latency("none", "fm", 10, 80)), run(Latency(0, "fm", 10, 80))
    for other in (with_none, with_zero):
        assert other[0] == base[0] and all(np.array_equal(a, b) for a, b in zip(other[1], base[1]))


class SteadyPolicy:
    method, default_nfe = "fm", 10

    def predict_chunk(self, state, tasks, nfe=None, generator=None):
        return torch.full((len(state), 8, 4), 0.3)


@pytest.mark.parametrize("mode", ["sync", "async"])
def test_an_evaluation_under_latency_records_its_mode_rate_and_held_steps(mode):
    from dfx.eval.closed_loop import evaluate_policy

    policy = SteadyPolicy()
    policy.horizon, policy.eval = 8, lambda: None
    out = evaluate_policy(
        policy,
        ["reach-v3"],
        EvalSpec(episodes_per_task=1, batch_size=20, max_steps=24, latency="paper", latency_mode=mode),
        nfe=10,
    )
    # FM@10 in the paper: 145.46 ms = 12 steps at 80 Hz, longer than a chunk of 8: the robot still acts
    assert out["latency"] == "145.46 ms (12 steps)" and out["latency_steps_mean"] == 12.0
    assert out["latency_mode"] == mode and out["control_hz"] == 80 and 0 < out["held_share"] < 1
    episode = out["tasks"]["reach-v3"]["episodes_detail"][0]
    assert episode["held_steps"] >= 12 and episode["chunk_steps"]
    slow_robot = evaluate_policy(
        policy,
        ["reach-v3"],
        EvalSpec(episodes_per_task=1, batch_size=20, max_steps=24, latency="paper", latency_mode=mode, control_hz=20),
        nfe=10,
    )
    assert slow_robot["latency_steps_mean"] == 3.0  # 145.46 ms at 20 Hz
    quick = evaluate_policy(
        policy, ["reach-v3"], EvalSpec(episodes_per_task=1, batch_size=20, max_steps=24, latency=25), nfe=10
    )
    assert quick["latency_steps_mean"] == 2.0
    plain = evaluate_policy(policy, ["reach-v3"], EvalSpec(episodes_per_task=1, batch_size=20, max_steps=24), nfe=10)
    assert "held_steps" not in plain["tasks"]["reach-v3"]["episodes_detail"][0]  # records without latency unchanged


def test_latency_settings_name_what_they_charge():
    from dfx.eval.latency import check_mode

    assert parse("paper_action", "df", 2) == ("fixed", 24.91) and parse("paper_e2e", "fm", 4) == ("fixed", 119.86)
    assert parse({"ms_per_nfe": 2.5, "fixed_ms": 4}, "fm", 10) == ("fixed", 29.0)
    with pytest.raises(ConfigError, match="unknown keys"):
        parse({"ms_per_nfe": 2.5, "fixed": 4}, "fm", 10)
    for mode, hz, words in (
        ("later", None, "latency_mode='later' must be one of sync, async"),
        ("sync", 0, "control_hz=0 must be a rate"),
        ("async", -5, "control_hz=-5"),
    ):
        with pytest.raises(ConfigError, match=words):
            check_mode(mode, hz)


class HorizonPolicy(RecordingPolicy):
    """RecordingPolicy with chunks of ``horizon`` actions."""

    def __init__(self, horizon: int):
        super().__init__()
        self.horizon = horizon

    def predict_chunk(self, state, tasks, nfe=None, generator=None):
        j, self.calls = self.calls, self.calls + 1
        rows = [[[100 * j + 10 * b + t] * 4 for t in range(self.horizon)] for b in range(len(state))]
        return torch.tensor(rows, dtype=torch.float32)


def run_one(delay: int, horizon: int, mode: str, max_steps: int):
    env = RecordingEnv()
    latency = Latency(delay * PERIOD_MS, "fm", 10, 80)
    result = rollout_batch(HorizonPolicy(horizon), [env], [1], RolloutSpec("reach", max_steps, 10, latency, mode))[0]
    return env.executed, result


@pytest.mark.parametrize("delay", [8, 12])
def test_async_waits_as_sync_once_the_delay_reaches_the_chunk(delay):
    """k ≥ H: a chunk cannot cover its own call, so async asks only when its queue is empty, never for a chunk
    that must arrive stale: it executes what sync executes, hold for hold."""
    for mode in ("async", "sync"):
        done, result = run_one(delay, 8, mode, 3 * (delay + 8))
        assert done == (
            [0] * delay + list(range(8)) + [0] * delay + list(range(100, 108)) + [0] * delay + list(range(200, 208))
        )
        assert result.held_steps == 3 * delay


def test_lerobots_client_blends_the_overlap_and_asks_at_half_a_chunk():
    """lerobot_async at k = 3 < H = 8: the call starts with 4 (half a chunk) queued; 3 run during it; the
    new chunk from index 3 meets the queue's last action, 0.3 · 7 + 0.7 · 103; the rest is the new chunk's."""
    done, result = run_one(3, 8, "lerobot_async", 18)
    assert done == pytest.approx(
        [0, 0, 0, 0, 1, 2, 3, 4, 5, 6, 0.3 * 7 + 0.7 * 103, 104, 105, 106, 0.3 * 107 + 0.7 * 203, 204, 205, 206]
    )
    assert result.held_steps == 3


@pytest.mark.parametrize("delay, share", [(8, 0.5), (12, 4 / 12)])
def test_lerobots_client_at_and_beyond_the_chunk_runs_half_chunks(delay, share):
    """k ≥ H: the call starts at half a chunk, so half of each new chunk is already covered on arrival: at
    k = H it acts as much as sync (8 of 16), beyond it less (4 of 12 against sync's 8 of 20)."""
    done, result = run_one(delay, 8, "lerobot_async", delay + 8 + 10 * delay)
    acted = len(done) - result.held_steps
    tail = done[delay + 8 :]  # after the first call and its chunk's first half
    assert tail[: delay - 4] == [0] * (delay - 4) and tail[delay - 4 : delay] == [104, 105, 106, 107]
    assert acted / len(done) == pytest.approx(share, abs=0.06)


def test_async_acts_at_least_as_often_as_sync_at_every_delay_and_chunk_length():
    for horizon in (4, 8, 16):
        for delay in range(0, 2 * horizon + 2):
            steps = 20 * (horizon + delay)
            shares = {}
            for mode in ("sync", "async"):
                done, result = run_one(delay, horizon, mode, steps)
                shares[mode] = (len(done) - result.held_steps) / len(done)
            assert shares["async"] >= shares["sync"] - 1e-9, (horizon, delay, shares)


def test_a_call_costs_the_steps_it_reaches_into_ceil_as_real_time_chunking_charges():
    """At 80 Hz (12.5 ms a step) the paper's action / end-to-end latencies (Table 5)."""
    steps = {
        ms: Latency(ms, "df", 2, 80).fixed_steps for ms in (24.91, 145.46, 58.05, 29.20, 78.95, 200.43, 119.86, 93.29)
    }
    assert steps == {24.91: 2, 145.46: 12, 58.05: 5, 29.20: 3, 78.95: 7, 200.43: 17, 119.86: 10, 93.29: 8}
    assert Latency(37.5, "df", 2, 80).fixed_steps == 3 and Latency(37.6, "df", 2, 80).fixed_steps == 4
