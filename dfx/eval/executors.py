"""What the robot does while the policy computes its next chunk: one executor per ``eval.latency_mode``.

Each executor takes an episode (``dfx.eval.rollout.RunningEpisode``: ``run``, ``hold``, its ``queue``)
and the chunk a call returned after costing ``k`` control steps, runs what it runs of it, and returns how
many of the new chunk's actions ran before the next call. The rollout engine calls them alike.
"""

from __future__ import annotations

import numpy as np

ASYNC_MARGIN = 1  # async: ask for the next chunk when the queue holds (expected delay + 1) actions
# lerobot 0.6.1 RobotClientConfig defaults: chunk_size_threshold, and weighted_average's weight of the old action
LEROBOT_THRESHOLD, LEROBOT_OLD_WEIGHT = 0.5, 0.3


def async_keep(delay: int, horizon: int) -> int:
    """``async``: how many actions of a new chunk stay queued when the next call starts, for an expected
    delay of ``delay`` steps and chunks of ``horizon`` actions.

    With q actions queued at the call, the robot acts q steps of it and holds ``delay − q``; the new chunk
    replaces the queue from index q. In steady state a cycle acts ``H − q`` of ``H − 2q + delay`` steps, whose
    derivative in q has the sign of ``H − delay``: while a chunk can cover its call (delay < H) asking
    earlier pays, up to q = delay + margin (the robot never holds) or H / 2 (earlier, the new chunk's
    unrun part would be shorter than the queue it must outlast); once it cannot (delay ≥ H), any q > 0 only
    makes chunks arrive stale, so the next call waits for an empty queue, which is ``sync``. Never fewer
    acting steps than sync, at any delay and H (tested over a grid)."""
    if delay <= 0 or delay >= horizon:
        return 0
    return min(delay + ASYNC_MARGIN, horizon // 2)


def lerobot_merge(queue: list, new: list) -> list:
    """LeRobot's async client (lerobot 0.6.1, ``aggregate_fn_name=weighted_average``): where the new chunk
    and the queue cover the same steps, 0.3 · old + 0.7 · new; beyond them, whichever has actions."""
    n = min(len(queue), len(new))
    w = LEROBOT_OLD_WEIGHT
    return [w * old + (1 - w) * fresh for old, fresh in zip(queue[:n], new[:n])] + new[n:] + queue[n:]


class Sync:
    """``sync``: hold still for the call's ``k`` steps, then run the new chunk whole from its first action."""

    def run(self, ep, chunk: np.ndarray, k: int, expected: int, dim: int) -> int:
        ep.hold(k, dim)
        return ep.run(list(chunk))


class Async:
    """``async`` [dfx]: keep running the queue during the call (hold if it runs dry), switch to the new chunk
    at the first action the call did not cover, and ask again when :func:`async_keep` actions are left."""

    def run(self, ep, chunk: np.ndarray, k: int, expected: int, dim: int) -> int:
        covered = ep.run(ep.queue[:k])  # the call runs while the robot works through its queue
        if ep.result.chunk_steps:
            ep.result.chunk_steps[-1] += covered
        ep.hold(k - covered, dim)
        new = self.switched(ep.queue[covered:], list(chunk[covered:]), k)
        keep = self.keep(expected, k, len(chunk))
        ran = ep.run(new[: max(0, len(new) - keep)])
        ep.queue = new[max(0, len(new) - keep):]
        return ran

    def switched(self, queued: list, new: list, k: int) -> list:
        """What runs from the switch on: the new chunk (the queue is dropped)."""
        return new

    def keep(self, expected: int, k: int, horizon: int) -> int:
        return async_keep(expected or k, horizon)


class LeRobotAsync(Async):
    """``lerobot_async``: LeRobot's async client: the overlap blended (:func:`lerobot_merge`), the next call
    at ``LEROBOT_THRESHOLD`` of a chunk."""

    def switched(self, queued: list, new: list, k: int) -> list:
        return lerobot_merge(queued, new) if k > 0 else new

    def keep(self, expected: int, k: int, horizon: int) -> int:
        return int(LEROBOT_THRESHOLD * horizon) if max(expected, k) > 0 else 0


EXECUTORS = {"sync": Sync(), "async": Async(), "lerobot_async": LeRobotAsync()}


def executor(mode: str):
    """The executor of ``eval.latency_mode`` (checked by ``dfx.eval.latency.check_mode`` before any rollout)."""
    return EXECUTORS[mode]
